"""The relative-drag compaction stage (protocol.compaction_damping, docs/model.md
"Loading"): the drag LAMMPS applies is the stated law, a drag on the pairs' relative normal
velocities that a rigid translation does not feel; the stage runs between the unloaded stage
and the paper's drag, ends at the compaction front's arrival, and leaves a compression that
converges with both balances (real LAMMPS, small systems)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.contact import force
from forcechains.model.params import Case, radii
from forcechains.simulate import engine
from forcechains.simulate.lammps_input import pair_coefficients, relative_drag_lines
from forcechains.simulate.readers import FRONT_TOL, read_thermo

R_A, R_B = radii(1.0)
C = 10.0


def drag_forces(tmp_path, pairs, u=(0.0, 0.0), D_coh=0.0):
    """Forces (fx, fy per atom, in order) LAMMPS applies to hand-placed pairs under the
    compaction stage's pair style: ``pairs`` = (type_i, type_j, separation r along x, the
    right atom's velocity relative to the left one (vx, vy)); every atom also moves with
    ``u``. Pairs 4 d apart in x."""
    physics = physics_of()
    n_terms, coeffs = pair_coefficients(R_A, R_B, physics, D_coh)
    lines = [
        "units lj", "dimension 2", "boundary p p p", "atom_style atomic", "atom_modify map array",
        f"region box block 0 {4.0 * len(pairs) + 2} 0 10 -0.5 0.5", "create_box 3 box",
    ]  # fmt: skip
    velocities = []
    for k, (ti, tj, r, (vx, vy)) in enumerate(pairs):
        x0 = 4.0 * k + 1.0
        lines += [f"create_atoms {ti} single {x0!r} 5.0 0.0", f"create_atoms {tj} single {x0 + r!r} 5.0 0.0"]
        velocities += [(u[0], u[1]), (u[0] + vx, u[1] + vy)]
    lines += ["mass * 1.0", "comm_modify vel yes", *relative_drag_lines(R_A, R_B, n_terms, coeffs, C)]
    lines += ["neighbor 0.3 bin"]
    lines += [f"set atom {i + 1} vx {vx!r} vy {vy!r}" for i, (vx, vy) in enumerate(velocities)]
    lines += ["run 0", "write_dump all custom f.dump id fx fy modify sort id format float %.17g"]
    (tmp_path / "in.lmp").write_text("\n".join(lines) + "\n")
    engine.run("in.lmp", "log.lammps", cwd=tmp_path, label="drag")
    return np.loadtxt(tmp_path / "f.dump", skiprows=9)[:, 1:]


@pytest.mark.lammps
def test_the_drag_is_minus_c_times_the_normal_relative_velocity_at_contact(tmp_path):
    """At contact (r = R_i + R_j, where the law's force is 0) the right atom of a pair
    separating at v_n feels -C v_n along the line of centres and the left one +C v_n
    (action and reaction): the rate C per unit mass the config states. A tangential relative
    velocity, and a pair beyond the drag's reach, feel nothing; inside the reach
    (r_c = 1.1 (R_i + R_j)) the weight is (1 - (r / r_c)^8) / (1 - 1.1^-8) of it; an overlap
    adds the law's force."""
    R = {1: R_A, 2: R_B}
    rows = [
        (1, 1, 2 * R_A, (0.3, 0.0)),  # separating along x at contact
        (1, 2, R_A + R_B, (-0.2, 0.0)),  # approaching
        (2, 2, 2 * R_B, (0.0, 0.4)),  # tangential only
        (1, 2, 1.05 * (R_A + R_B), (0.3, 0.0)),  # inside the reach, not touching
        (1, 1, 1.2 * 2 * R_A, (0.3, 0.0)),  # beyond the reach
        (2, 2, 0.999 * 2 * R_B, (0.1, 0.0)),  # overlapping: law + drag
    ]
    f = drag_forces(tmp_path, rows)
    reach = 1.1  # the stated reach (docs/model.md, the schema), not the code's constant
    w0 = 1 - reach**-8
    for k, (ti, tj, r, (vx, _)) in enumerate(rows):
        rc = reach * (R[ti] + R[tj])
        weight = max(1 - (r / rc) ** 8, 0.0) / w0
        law = force(r, R[ti], R[tj], physics_of().K_rep, 0.0, 0.01)[()]  # > 0: repulsive
        expected_right = law - C * weight * vx
        left, right = f[2 * k], f[2 * k + 1]
        assert right[0] == pytest.approx(expected_right, rel=1e-9, abs=1e-12), (k, right, expected_right)
        assert left[0] == pytest.approx(-expected_right, rel=1e-9, abs=1e-12)
        assert left[1] == 0.0 and right[1] == 0.0  # the drag is normal: no y force on x-aligned pairs
    assert f[1][0] == pytest.approx(-C * 0.3, rel=1e-9)  # the first: exactly -C v_n
    assert np.all(f[8:10] == 0.0)  # beyond the reach


@pytest.mark.lammps
def test_a_rigid_translation_feels_no_drag(tmp_path):
    """Galilean invariance, what sets the relative drag apart from the damping fix: adding
    one velocity to every atom leaves every force as it was (to round-off), cohesive law
    included, so the compacted block moves under the load undamped as a whole."""
    rows = [
        (1, 2, R_A + R_B, (0.3, -0.1)),
        (1, 1, 0.999 * 2 * R_A, (-0.2, 0.05)),
        (2, 2, 2 * R_B * 1.004, (0.1, 0.1)),
    ]
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    still = drag_forces(tmp_path / "a", rows, D_coh=0.01)
    moving = drag_forces(tmp_path / "b", rows, u=(0.7, -1.3), D_coh=0.01)
    assert np.abs(still).max() > 1.0  # the pairs do feel forces
    np.testing.assert_allclose(moving, still, rtol=1e-12, atol=1e-12 * np.abs(still).max())


@pytest.mark.lammps
def test_the_stage_ends_at_the_fronts_arrival_and_the_run_converges(tmp_path):
    """A 12 x 12 loose packing (D_size 1) with the stage: the input switches from the drag
    of the pairs back to the contact law and the damping fix after the unloaded stage; the
    stage stops at the first check where the bottom wall carries the load within FRONT_TOL
    (the run's front_steps), and the compression then meets the stop criterion with both
    balances, as the paper's drag alone does."""
    from forcechains.simulate.runner import simulate_in

    proto = protocol_of({"preset": "fast", "compaction_damping": C})
    run = simulate_in(tmp_path, system_of(12, 12), physics_of(), proto, Case(1.0, 0.0, 3))
    text = (tmp_path / "in.lmp").read_text()
    settle_end = text.index("unfix           settle_hold")
    stage, main = text.index("bpm/spring"), text.index("fix             stop")
    restored = text.index("fix             damp", stage)
    assert settle_end < stage < restored < main
    assert text[stage:restored].count("unfix           damp") == 0  # off before, on after
    assert text.rindex("unfix           damp", 0, stage) > settle_end
    assert run.done == 1 and max(run.wall_residual, run.indenter_residual) < proto.balance_tol
    # the stage's own run ended at the first check with the wall loaded within FRONT_TOL
    # (the thermo lines, every thermo_every steps, say the front had not arrived before)
    log = (tmp_path / "log.lammps").read_text()
    assert "Fix halt condition for fix-id front_stop met" in log
    ended = re.search(r"compaction stage ended at step (\d+): wall residual (\S+)", log)
    end, residual = int(ended[1]), float(ended[2])
    assert run.settle_steps < end <= run.front_steps and residual < FRONT_TOL
    thermo = read_thermo(tmp_path / "log.lammps")
    before = thermo[(thermo["Step"] > run.settle_steps) & (thermo["Step"] < end)]["v_wall_res"]
    assert len(before) >= 2 and (before >= FRONT_TOL).all()
    assert run.settled == 1


@pytest.mark.lammps
@pytest.mark.parametrize(
    "D_size, D_coh",
    [
        (1.0, 1.0),  # the stiffest cohesive well, the loosest packing: the longest stage
        (0.05, 1.0),  # cohesive near-lattice: six bonds per grain
        (1.0, 0.0),  # cohesionless, loose
    ],
)
def test_the_largest_rate_the_schema_allows_is_stable_at_the_default_step(tmp_path, D_size, D_coh):
    """compaction_damping at the schema's maximum (100: a pair's relative normal motion
    damped at rate 200 beside contact frequencies of 447) with dt 1e-3 on hard cases at
    20 x 20: no blow-up (the run would fail once its kinetic energy passed
    ``ke_blowup_bound``, 10x what the load and the bonds can supply), the front arrives,
    and the compression converges with both balances."""
    import yaml

    from forcechains.simulate.runner import simulate_in

    schema = yaml.safe_load((Path(__file__).parents[1] / "workflow/schemas/config.schema.yaml").read_text())
    top = schema["properties"]["protocol"]["properties"]["compaction_damping"]["maximum"]
    assert top == 100
    proto = protocol_of({"preset": "fast", "compaction_damping": float(top)})
    run = simulate_in(tmp_path, system_of(20, 20), physics_of(), proto, Case(D_size, D_coh, 1))
    assert run.done == 1 and not run.failed
    assert np.isfinite(run.ke_per_particle) and run.front_steps > run.settle_steps
