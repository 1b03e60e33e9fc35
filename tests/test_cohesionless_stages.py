"""The stages of cohesionless cases only (protocol.COHESIONLESS_KEYS, docs/model.md
"Loading"). The approach stage (approach_damping): the compression runs under the paper's
drag until the compaction front arrives (the bottom wall carries the load within
FRONT_TOL), then under the damping fix of the stage's damping time to the stop, which it
meets with both balances. The staged load (compaction_load): the indenter pushes with lam P
L_x until the wall carries that (force balance at the stage's end), then with P L_x, which
wall and indenter carry at the stop. A cohesive case runs as without either (real LAMMPS,
small systems)."""

from __future__ import annotations

import re

import pytest

from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.params import Case
from forcechains.simulate.readers import FRONT_TOL, read_thermo
from forcechains.simulate.runner import simulate_in

TAU = 3.0
LAM = 4.0


@pytest.mark.lammps
def test_the_stage_starts_at_the_fronts_arrival_and_the_run_converges(tmp_path):
    """A 12 x 12 loose packing (D_size 1, no cohesion): after the unloaded stage the run
    goes on under the paper's drag (viscous 1 / damping) until the first check at which the
    bottom wall carries the load within FRONT_TOL, which the thermo lines before it never
    show; then the damping fix is 1 / approach_damping, and the compression meets the stop
    criterion with both balances within balance_tol, the stop holding over `hold` damping
    times of the paper's drag."""
    proto = protocol_of({"preset": "fast", "approach_damping": TAU})
    run = simulate_in(tmp_path, system_of(12, 12), physics_of(), proto, Case(1.0, 0.0, 3))
    text = (tmp_path / "in.lmp").read_text()
    settle_end = text.index("unfix           settle_hold")
    stage_end = text.index("approach stage from step")
    swap = text.index(f"fix             damp grains viscous {1.0 / TAU!r}")
    assert settle_end < stage_end < swap < text.index("fix             stop")
    assert text.count(f"fix             damp grains viscous {1.0 / proto.damping!r}") == 1
    assert text.index(f"viscous {1.0 / proto.damping!r}") < settle_end
    assert run.done == 1 and max(run.wall_residual, run.indenter_residual) < proto.balance_tol
    assert run.fmax_rel < proto.force_tol
    log = (tmp_path / "log.lammps").read_text()
    assert "Fix halt condition for fix-id front_stop met" in log
    began = re.search(r"approach stage from step (\d+): wall residual (\S+)", log)
    start, residual = int(began[1]), float(began[2])
    assert run.settle_steps < start < run.steps and residual < FRONT_TOL
    thermo = read_thermo(tmp_path / "log.lammps")
    before = thermo[(thermo["Step"] > run.settle_steps) & (thermo["Step"] < start)]["v_wall_res"]
    assert len(before) >= 2 and (before >= FRONT_TOL).all()
    # the stop held: it came at least `hold` damping times of the paper's drag after the swap
    assert run.steps - start >= proto.hold * proto.damping / proto.timestep


@pytest.mark.lammps
@pytest.mark.parametrize("indenter", ["plate", "points"])
def test_the_staged_load_is_carried_then_released(tmp_path, indenter):
    """A 12 x 12 loose packing (D_size 1, no cohesion) under compaction_load 4: after the
    unloaded stage the indenter pushes with 4 P L_x; the stage ends at the first check at
    which the bottom wall carries 4 P L_x within FRONT_TOL (force balance of the whole
    packing under the larger load), which no thermo line before it shows; then the load is
    P L_x again, which wall and indenter carry within balance_tol at the stop."""
    proto = protocol_of({"preset": "fast", "compaction_load": LAM})
    system = system_of(12, 12, indenter=indenter)
    run = simulate_in(tmp_path, system, physics_of(), proto, Case(1.0, 0.0, 3))
    log = (tmp_path / "log.lammps").read_text()
    ended = re.search(r"staged load ended at step (\d+): wall residual (\S+), wall force (\S+)\n", log)
    end, residual, wall = int(ended[1]), float(ended[2].rstrip(",")), float(ended[3])
    # the run's front_steps is the first thermo line at which the wall carries P L_x: after
    # the release (the stage's last line is written again under P L_x by the next run)
    assert residual < FRONT_TOL and run.settle_steps < end < run.front_steps < run.steps
    assert wall == pytest.approx(LAM * run.indenter_load, rel=FRONT_TOL)
    thermo = read_thermo(tmp_path / "log.lammps")
    before = thermo[(thermo["Step"] > run.settle_steps) & (thermo["Step"] < end)]
    assert len(before) >= 2 and (before["v_wall_res"] >= FRONT_TOL).all()
    assert run.done == 1 and max(run.wall_residual, run.indenter_residual) < proto.balance_tol
    assert run.wall_reaction == pytest.approx(run.indenter_load, rel=proto.balance_tol)


@pytest.mark.lammps
@pytest.mark.parametrize("key, value", [("approach_damping", TAU), ("compaction_load", LAM)])
def test_a_cohesive_case_runs_as_without_the_stage(tmp_path, key, value):
    """The stages are cohesionless only (protocol.cohesionless_stage): a cohesive case's input
    is the paper's protocol's byte for byte, and so is its run (same steps, same final
    height)."""
    case, system, physics = Case(1.0, 0.01, 3), system_of(12, 12), physics_of()
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    with_key = simulate_in(tmp_path / "a", system, physics, protocol_of({"preset": "fast", key: value}), case)
    plain = simulate_in(tmp_path / "b", system, physics, protocol_of("fast"), case)
    assert (tmp_path / "a/in.lmp").read_text() == (tmp_path / "b/in.lmp").read_text()
    log = (tmp_path / "a/log.lammps").read_text()
    assert "approach stage from" not in log and "staged load ended at" not in log
    assert (with_key.steps, with_key.y_indenter) == (plain.steps, plain.y_indenter)
