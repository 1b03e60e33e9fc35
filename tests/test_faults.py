"""Faults: failures recorded not lost, checkpoints resumed, kills leave nothing that
looks complete, reruns are deterministic (real LAMMPS)."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from forcechains.config.build import physics_of, system_of
from forcechains.model.params import Case
from forcechains.model.protocol import Execution
from forcechains.simulate.runner import simulate_in
from forcechains.steps import chains, extract, radial_distribution
from forcechains.study.dataset import assemble, load_case
from tests.conftest import analysis, protocol

pytestmark = pytest.mark.lammps
SYSTEM = system_of(12, 12)
ATTRS = {"K_rep": 1e5, "pressure": 4.0, "delta_cohesion": 0.01}


def run(tmp, case, *, on_failure="raise", checkpoint=True, system=SYSTEM, **settings):
    proto = protocol(
        **{"timestep": 5e-4, "damping": 1.0, "thermostat": "viscous", "max_steps": 400_000, **settings}
    )
    return simulate_in(tmp, system, physics_of(), proto, case, checkpoints=checkpoint, on_failure=on_failure)


def downstream(tmp, case):
    attrs = {**ATTRS, "D_size": case.D_size, "D_cohesion": case.D_cohesion, "seed": case.seed}
    extract(
        tmp / "atoms.dump",
        tmp / "pairs.dump",
        tmp / "run.json",
        tmp / "packing.json",
        tmp / "state.nc",
        attrs,
        stress_tol=analysis()["stress_tol"],
    )
    chains(
        tmp / "state.nc",
        tmp / "chains.json",
        tmp / "chains.graphml",
        min_size=4,
        tie_tol=1e-3,
        edge_mean="magnitude",
        peters_tolerance=45.0,
        peters_min_length=3,
    )
    radial_distribution(tmp / "state.nc", tmp / "rdf.nc", r_max=3.0, dr=0.05)
    return load_case(tmp / "state.nc", tmp / "chains.json", tmp / "rdf.nc")


def test_failure_is_recorded_with_its_reason_and_flows_to_the_dataset(tmp_path):
    """An unstable case (dt = 0.02) in record mode: run.json says failed with LAMMPS'
    reason, the dumps are marked FAILED, state.nc has no particles and converged = 0,
    N_F and g(r) are NaN, and the dataset shows the case as failed beside a good one."""
    bad, good = Case(1.0, 1.0, 1), Case(1.0, 0.0, 1)
    r = run(tmp_path / "bad", bad, on_failure="record", timestep=0.02, max_steps=20_000)
    assert r.failed == 1 and "numerical instability" in r.reason and "Dsize1.0_Dcoh1.0_seed1" in r.reason
    assert (tmp_path / "bad" / "atoms.dump").read_text().startswith("# FAILED")
    assert not (tmp_path / "bad" / "ckpt").exists()
    rec_bad = downstream(tmp_path / "bad", bad)
    run(tmp_path / "good", good)
    rec_good = downstream(tmp_path / "good", good)
    ds = assemble([rec_bad, rec_good])
    assert ds.attrs["indenter"] == "plate"  # recorded even when the first case failed
    b = ds.sel(D_size=1.0, D_cohesion=1.0, seed=1)
    assert int(b["converged"]) == 0 and float(b["failed"]) == 1.0 and np.isnan(float(b["N_F"]))
    assert "simulation failed" in str(b["not_converged_reason"].values)
    assert np.all(np.isnan(b["g_r"].values))
    g = ds.sel(D_size=1.0, D_cohesion=0.0, seed=1)
    assert int(g["converged"]) == 1 and float(g["failed"]) == 0.0


def test_raising_max_steps_resumes_from_the_checkpoint(tmp_path):
    """A run stopped by max_steps keeps its checkpoints; the rerun with a larger budget
    starts from the newest one and reaches the same equilibrium as an uninterrupted
    run: same N_F; indenter height within 1e-5 d; the median load-bearing grain within
    1e-4 d and 90 % of them within 1e-3 d. The resumed run differs only in summation order
    once the neighbour lists are rebuilt, and a quench amplifies round-off where the packing
    is soft: between the frictionless wall and the frictionless plate a few near-rattlers
    settle elsewhere (measured up to 1.2e-2 d, bounded here by 5e-2 d), and the whole
    packing may translate in x (a symmetry), so positions
    are compared after removing the median x shift."""
    case = Case(0.1, 0.0, 1)
    run(tmp_path / "ref", case, checkpoint=False)
    ref_rec = downstream(tmp_path / "ref", case)
    first = run(tmp_path / "res", case, max_steps=20_000, checkpoint_every=5_000)
    assert first.done == 0 and sorted(p.name for p in (tmp_path / "res" / "ckpt").glob("ckpt.*"))[-1]
    second = run(tmp_path / "res", case, checkpoint_every=5_000)
    assert second.resumed_from_step == 20_000 and second.done == 1
    assert "read_restart" in (tmp_path / "res" / "in.lmp").read_text()
    assert not (tmp_path / "res" / "ckpt").exists()  # removed once converged
    rec = downstream(tmp_path / "res", case)
    assert rec["N_F"] == ref_rec["N_F"]
    with (
        xr.open_dataset(tmp_path / "ref" / "state.nc") as a,
        xr.open_dataset(tmp_path / "res" / "state.nc") as b,
    ):
        loaded = np.ones(a.sizes["particle"], bool)
        for s in (a, b):
            loaded &= np.isin(s["id"].values, np.concatenate([s["pair_i"].values, s["pair_j"].values]))
        Lx = a.attrs["Lx"]
        dx = a["x"].values - b["x"].values
        dx -= Lx * np.round(dx / Lx)
        dx -= np.median(dx[loaded])  # the rigid x translation
        d = np.hypot(dx, a["y"].values - b["y"].values)
        assert loaded.sum() > 0.8 * d.size
        assert np.median(d[loaded]) < 1e-4
        assert np.percentile(d[loaded], 90) < 1e-3
        assert d[loaded].max() < 5e-2
        assert abs(a.attrs["y_indenter"] - b.attrs["y_indenter"]) < 1e-5


def test_checkpoint_of_other_parameters_is_not_resumed(tmp_path):
    """A checkpoint resumes only the run it belongs to: after a timestep change (other
    dynamics) the rerun starts from step 0 and converges on its own."""
    case = Case(0.1, 0.0, 1)
    run(tmp_path, case, max_steps=10_000, checkpoint_every=5_000)
    again = run(tmp_path, case, checkpoint_every=5_000, timestep=4e-4)  # different physics of time
    assert again.resumed_from_step == 0 and again.done == 1


KILL_SCRIPT = """
import sys
from pathlib import Path
from tests.test_faults import run
from forcechains.model.params import Case
from forcechains.config.build import system_of
run(Path(sys.argv[1]), Case(1.0, 0.0, 2), checkpoint_every=2_000, system=system_of(20, 20))
"""


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL])
def test_killed_run_leaves_no_result_and_resumes(tmp_path, sig):
    """Kill a compression after its first checkpoint: no run record (the mark of a
    complete run) exists; the rerun resumes from a checkpoint and converges. (The kill waits
    for a second restart file: the first is then complete. A restart file cut short by the
    kill is skipped for an older one, or the start.)"""
    work = tmp_path / "case"
    proc = subprocess.Popen(
        [sys.executable, "-c", KILL_SCRIPT, str(work)],
        cwd=Path(__file__).resolve().parents[1],
        start_new_session=True,
    )
    deadline = time.time() + 60
    while time.time() < deadline and len(list((work / "ckpt").glob("ckpt.*"))) < 2:
        time.sleep(0.01)
    os.killpg(proc.pid, sig)
    proc.wait(timeout=30)
    assert not (work / "run.json").exists() and not (work / "atoms.dump").exists()
    assert list((work / "ckpt").glob("ckpt.*"))
    resumed = run(work, Case(1.0, 0.0, 2), checkpoint_every=2_000, system=system_of(20, 20))
    assert resumed.resumed_from_step > 0 and resumed.done == 1
    assert json.loads((work / "run.json").read_text())["failed"] == 0
    assert not list(work.glob(".simulate-*"))  # the killed run's scratch directory is gone


def test_rerun_is_bit_identical(tmp_path):
    """Same config and seed on the same machine and rank count: every state.nc
    variable bit-identical, and the same N_F (viscous damping draws no random numbers;
    a Langevin run at T = 0 adds zero-amplitude noise)."""
    case = Case(1.0, 0.5, 3)
    recs = []
    for d in ("a", "b"):
        run(tmp_path / d, case, checkpoint=False)
        recs.append(downstream(tmp_path / d, case))
    with xr.open_dataset(tmp_path / "a" / "state.nc") as a, xr.open_dataset(tmp_path / "b" / "state.nc") as b:
        for v in a.data_vars:
            assert np.array_equal(a[v].values, b[v].values), v
        assert a.attrs["params_hash"] == b.attrs["params_hash"]
    assert recs[0]["N_F"] == recs[1]["N_F"]


def test_two_mpi_ranks_agree_with_one_within_bound(tmp_path):
    """2 MPI ranks change the order of force summation, so the trajectory is not
    bitwise the same and a disordered packing ends in another microstate (20 x 20,
    D_size 1: median displacement 0.05 d). For this near-lattice case the equilibrium
    must agree: N_F within 0.02 (seed spread at this size ~0.03), load-bearing grains
    within 1e-3 d (median)."""
    case = Case(0.1, 0.0, 1)
    one = tmp_path / "one"
    two = tmp_path / "two"
    run(one, case, checkpoint=False)
    proto = protocol(timestep=5e-4, damping=1.0, thermostat="viscous", max_steps=400_000)
    r2 = simulate_in(two, SYSTEM, physics_of(), proto, case, execution=Execution(tasks=2, omp_threads=1))
    assert r2.done == 1 and r2.tasks == 2
    a, b = downstream(one, case), downstream(two, case)
    assert abs(a["N_F"] - b["N_F"]) <= 0.02
    with xr.open_dataset(one / "state.nc") as s1, xr.open_dataset(two / "state.nc") as s2:
        d = np.hypot(s1["x"].values - s2["x"].values, s1["y"].values - s2["y"].values)
        loaded = np.isin(s1["id"].values, s1["pair_i"].values) | np.isin(s1["id"].values, s1["pair_j"].values)
        assert np.median(d[loaded]) < 1e-3


def test_atomic_writer_leaves_no_partial_file_and_the_usual_mode(tmp_path):
    """An output is complete under its final name or absent: a failing writer leaves
    neither the final file nor a temporary one; a finished one has the process's usual
    file mode (0666 less the umask), not mkstemp's private 0600."""
    import os

    from forcechains.infra.atomic import replacing, write_text_atomic

    target = tmp_path / "out.txt"
    with pytest.raises(RuntimeError), replacing(target) as tmp:
        tmp.write_text("half")
        raise RuntimeError("killed mid-write")
    assert list(tmp_path.iterdir()) == []
    write_text_atomic("whole", target)
    mask = os.umask(0)
    os.umask(mask)
    assert target.read_text() == "whole" and (target.stat().st_mode & 0o777) == (0o666 & ~mask)
