"""The run's stages on the real LAMMPS: the paper's unloaded stage before the load, and a
stop criterion that must hold over consecutive checks spanning a damping time."""

import json

import numpy as np
import pytest

from forcechains.config.build import physics_of, system_of
from forcechains.model.params import Case
from forcechains.simulate.lammps_input import hold_checks
from forcechains.simulate.readers import read_thermo
from forcechains.simulate.runner import simulate_in
from forcechains.steps import extract
from tests.conftest import analysis, fast

pytestmark = pytest.mark.lammps

SMALL = system_of(10, 10)


def _run(tmp_path, case, **settings):
    physics = physics_of(delta_cohesion=0.01) if case.D_cohesion else physics_of()
    return simulate_in(tmp_path, SMALL, physics, fast(**settings), case)


def test_the_unloaded_stage_moves_only_a_lattice_that_cohesion_pulls(tmp_path):
    """The paper's unloaded stage (damped dynamics, indenter held): a cohesionless lattice is
    force-free unloaded, its kinetic energy stays 0 and the stage ends at the first full hold
    window (hold_checks x check_every steps); at D_size 0.05 the A-B gaps (0.005) lie inside
    the cohesive range (0.01), so cohesion sets the lattice moving and the stage lasts longer.
    Both settle, and the settled state then converges under the load."""
    p = fast()
    window = hold_checks(p) * p.check_every
    free = _run(tmp_path / "free", Case(0.05, 0.0, 1))
    pulled = _run(tmp_path / "pulled", Case(0.05, 0.1, 1))
    assert free.settled == 1 and free.settle_steps == window
    assert pulled.settled == 1 and pulled.settle_steps > 2 * window
    assert free.done == 1 and pulled.done == 1
    assert free.steps > free.settle_steps and pulled.steps > pulled.settle_steps


def test_an_unloaded_stage_that_does_not_settle_is_flagged(tmp_path):
    """A budget that ends inside the unloaded stage leaves it unsettled: the run record says
    so, and the state is flagged not converged with that reason, never used as equilibrium."""
    case = Case(0.05, 0.1, 1)
    run = _run(tmp_path, case, max_steps=2_000)
    assert run.settled == 0 and run.settle_steps == 2_000 and run.done == 0
    attrs = {"D_size": 0.05, "D_cohesion": 0.1, "seed": 1, "K_rep": 1e5, "pressure": 4.0}
    files = [tmp_path / n for n in ("atoms.dump", "pairs.dump", "run.json", "packing.json", "state.nc")]
    ds = extract(*files, attrs, stress_tol=analysis()["stress_tol"])
    assert ds.attrs["converged"] == 0
    assert "the unloaded stage did not settle in 2000 steps" in ds.attrs["not_converged_reason"]


def test_the_stop_holds_at_every_check_of_its_window(tmp_path):
    """With hold = 1 damping time the run stops only when the stop criterion (contact-force
    residual < force_tol, both balances within balance_tol) has held at the last hold_checks
    consecutive checks, which span at least one damping time; with hold = 0 the first check
    that meets it stops the run, earlier. Read from thermo printed at every check."""
    case = Case(1.0, 0.0, 1)
    p = fast(thermo_every=100)
    k = hold_checks(p)
    assert (k - 1) * p.check_every * p.timestep >= p.damping
    held = _run(tmp_path / "held", case, thermo_every=100, settle=False)
    snap = _run(tmp_path / "snap", case, thermo_every=100, settle=False, hold=0.0)
    assert held.done == 1 and snap.done == 1 and held.steps > snap.steps
    for run, d in ((held, tmp_path / "held"), (snap, tmp_path / "snap")):
        th = read_thermo(d / "log.lammps").set_index("Step")
        ok = (
            (th["v_fmax_rel"] < p.force_tol)
            & (th["v_wall_res"] < p.balance_tol)
            & (th["v_ind_res"] < p.balance_tol)
        )
        assert ok.loc[run.steps]
        if run is held:
            window = ok.loc[run.steps - (k - 1) * p.check_every : run.steps]
            assert len(window) == k and window.all()
            assert not ok.loc[: run.steps - p.check_every].rolling(k).sum().eq(k).any()
        else:
            assert not ok.loc[: run.steps - p.check_every].any()
    record = json.loads((tmp_path / "held" / "run.json").read_text())
    assert np.isfinite(record["max_grain_speed"])
