"""Real LAMMPS runs on small systems: equilibrium checks, flags and failures."""

import math
import shutil

import numpy as np
import pytest

from forcechains.config.build import physics_of, system_of
from forcechains.model.params import Case
from forcechains.simulate import engine
from forcechains.simulate.engine import SimulationError
from forcechains.simulate.readers import read_summary
from forcechains.simulate.runner import simulate_in
from forcechains.steps import extract
from tests.conftest import analysis, model_chains, protocol

pytestmark = pytest.mark.lammps

FAST = dict(timestep=5e-4, damping=1.0, thermostat="viscous")


SMALL = system_of(8, 8)


def run_case(tmp_path, case, system=SMALL, **settings):
    run = simulate_in(
        tmp_path, system, physics_of(), protocol(**{**FAST, "max_steps": 300_000, **settings}), case
    )
    attrs = {
        "D_size": case.D_size,
        "D_cohesion": case.D_cohesion,
        "seed": case.seed,
        "K_rep": 1e5,
        "pressure": 4.0,
    }
    ds = extract(
        tmp_path / "atoms.dump",
        tmp_path / "pairs.dump",
        tmp_path / "run.json",
        tmp_path / "packing.json",
        tmp_path / "state.nc",
        attrs,
        stress_tol=analysis()["stress_tol"],
    )
    return run, ds


def test_perfect_lattice_analytic_limit(tmp_path):
    """D_size = 0, D_cohesion = 0: each column carries P a, so every inclined contact
    carries P a / (2 cos 30°) and the horizontal ones (at r = r_rep in the fixed periodic
    box) none; sigma_yy is uniform in the bulk; N_F = 0."""
    run, ds = run_case(tmp_path, Case(0.0, 0.0, 1), stop="force", force_tol=1e-5, balance_tol=1e-7)
    assert run.done == 1 and ds.attrs["converged"] == 1
    f = ds["force"].values
    expected = 4.0 * 1.0 / (2 * math.cos(math.radians(30)))
    inclined = f > 1e-3 * expected
    assert inclined.sum() == 2 * 8 * 7  # 8 sites per row, 7 pairs of rows
    assert f[inclined] == pytest.approx(expected, rel=1e-4)
    assert np.abs(f[~inclined]).max(initial=0.0) < 1e-6 * expected
    y = ds["y"].values
    bulk = (y > 1.0) & (y < ds.attrs["y_indenter"] - 1.0)
    s = ds["sigma_yy"].values[bulk]
    assert np.ptp(s) / abs(s.mean()) < 1e-4
    res = model_chains(ds["id"].values, ds["sigma_yy"].values, ds["pair_i"].values, ds["pair_j"].values, f)
    assert res.N_F == 0.0


def test_not_converged_is_flagged(tmp_path):
    """A run stopped by max_steps is kept but flagged, with the reason."""
    run, ds = run_case(tmp_path, Case(1.0, 0.0, 1), max_steps=2000)
    assert run.done == 0 and run.steps == 2000
    assert ds.attrs["converged"] == 0
    assert "not met in 2000 steps" in ds.attrs["not_converged_reason"]


@pytest.mark.parametrize("stop, threshold", [("ke", "ke_threshold"), ("force", "force_tol")])
def test_the_balance_clause_keeps_an_unbalanced_state_running(tmp_path, stop, threshold):
    """The stop is "criterion AND both balances". With the criterion's own threshold out of
    the way (1e3: true at every check, KE and contact residual alike), the run must still
    go on until the wall and the indenter balance the load; the same LAMMPS input with the
    balance clause deleted stops at the first check (step 50), the wall far from balance.
    Either arm alone would prove nothing. (No unloaded stage, and the first check that meets
    the criterion stops: hold 0, so that the first check is step 50.)"""
    settings = {"stop": stop, threshold: 1e3, "check_every": 50, "settle": False, "hold": 0.0}
    run, _ = run_case(tmp_path / "with", Case(0.1, 0.0, 1), **settings)
    assert run.done == 1 and run.steps > 50
    assert max(run.wall_residual, run.indenter_residual) < 1e-4
    text = (tmp_path / "with" / "in.lmp").read_text()
    assert text.count("&&v_balanced") == 1
    bare = tmp_path / "without"
    bare.mkdir()
    shutil.copy(tmp_path / "with" / "in.data", bare / "in.data")
    (bare / "in.lmp").write_text(text.replace("&&v_balanced", ""))
    engine.run("in.lmp", "log.lammps", cwd=bare, label="no balance clause")
    summary = read_summary(bare / "summary.json")
    assert summary["steps"] == 50 and summary["done"] == 1
    assert summary["wall_residual"] > 0.1


def test_unstable_timestep_fails_clearly(tmp_path):
    """dt = 0.02 is far beyond the Verlet limit 2/sqrt(2 K/m) ~ 4.5e-3: LAMMPS must
    stop with an error naming the case, and no run record may be left behind."""
    case = Case(1.0, 1.0, 1)
    with pytest.raises(SimulationError, match=r"Dsize1.0_Dcoh1.0_seed1.*numerical instability"):
        run_case(tmp_path, case, timestep=0.02, max_steps=20000)
    assert not (tmp_path / "run.json").exists()


def test_viscous_equals_langevin_at_zero_temperature(tmp_path):
    """Langevin at T = 0 is the drag -m v / damping with a random force of amplitude
    sqrt(T) = 0, i.e. fix viscous with gamma = m / damping: same trajectory."""
    case = Case(1.0, 0.5, 2)
    out = {}
    for thermostat in ("langevin", "viscous"):
        d = tmp_path / thermostat
        d.mkdir()
        run, ds = run_case(d, case, thermostat=thermostat, max_steps=5000)
        out[thermostat] = (run, ds)
    (r1, d1), (r2, d2) = out["langevin"], out["viscous"]
    assert r1.steps == r2.steps == 5000
    assert np.abs(d1["y"].values - d2["y"].values).max() < 1e-12
    assert np.abs(d1["sigma_yy"].values - d2["sigma_yy"].values).max() < 1e-9 * np.abs(d1["sigma_yy"]).max()


def test_lammps_error_in_the_log_names_the_case_and_the_line(tmp_path):
    """An input LAMMPS rejects: SimulationError carries LAMMPS' ERROR line."""
    (tmp_path / "bad.lmp").write_text("units lj\nfix oops all nonsense_style 1\n")
    with pytest.raises(SimulationError, match=r"case demo: ERROR.*(nonsense_style|Unrecognized)"):
        engine.run("bad.lmp", "log.lammps", cwd=tmp_path, label="demo")


def test_the_default_protocol_converges_a_small_cohesive_case(tmp_path):
    """The default protocol (`fast`: dt 1e-3, damping time 1, viscous, contact-force stop
    1e-2 P a) through LAMMPS: the run stops with every grain's contact residual below
    force_tol x P a and both balances within balance_tol, and the state is converged."""
    from forcechains.config.build import protocol_of

    proto = protocol_of("fast")
    run = simulate_in(tmp_path, SMALL, physics_of(), proto, Case(1.0, 0.5, 1))
    assert run.done == 1 and 0 < run.steps < proto.max_steps
    assert run.fmax_rel < proto.force_tol
    assert max(run.wall_residual, run.indenter_residual) < proto.balance_tol


@pytest.mark.parametrize(
    "settings, criterion",
    [
        ({"stop": "ke"}, "ke"),
        ({"stop": "force", "force_tol": 1e-3}, "force"),
        ({"stop": "velocity", "velocity_tol": 1e-5}, "velocity"),
    ],
)
def test_every_stop_branch_ends_on_its_own_criterion(tmp_path, settings, criterion):
    """Each stop branch of the LAMMPS input runs and ends where its criterion says: KE per
    particle, the largest contact residual / (P a) or the indenter speed below its
    tolerance, with both balances within balance_tol."""
    run, ds = run_case(tmp_path, Case(1.0, 0.5, 1), **settings)
    proto = protocol(**{**FAST, "max_steps": 300_000, **settings})
    assert run.done == 1, run
    value, tol = {
        "ke": (run.ke_per_particle, proto.ke_threshold),
        "force": (run.fmax_rel, proto.force_tol),
        "velocity": (run.indenter_speed, proto.velocity_tol),
    }[criterion]
    assert value < tol
    assert max(run.wall_residual, run.indenter_residual) < proto.balance_tol
    assert ds.attrs["converged"] == 1, ds.attrs["not_converged_reason"]


def test_the_point_row_stays_pinned_in_x(tmp_path):
    """The point-row indenter is a rigid row that only translates in y: on a disordered
    cohesive packing, whose grains push it sideways, every point keeps its x to the last bit
    (indenter_x_drift = 0 in the state) and the case converges."""
    run, ds = run_case(tmp_path, Case(1.0, 0.5, 1), system=system_of(8, 8, indenter="points"))
    assert run.done == 1 and run.indenter == "points"
    assert ds.attrs["indenter_x_drift"] == 0.0
    assert ds.attrs["converged"] == 1, ds.attrs["not_converged_reason"]


def test_a_bare_run_runs_every_step_of_its_budget_and_writes_no_state(tmp_path):
    """The benchmarks' bare run (``render(checks=False)``): the same dynamics with no stop
    or blow-up check, so it runs all max_steps steps even past the point where the checked
    run stops converged, and writes no final dumps (equal work for every timed setting)."""
    import re

    from forcechains.model.lattice import build_packing, write_data_file
    from forcechains.simulate.lammps_input import render

    case = Case(1.0, 0.5, 1)
    checked = simulate_in(tmp_path / "checked", SMALL, physics_of(), protocol(**FAST), case)
    assert checked.done == 1
    budget = 2 * checked.steps
    work = tmp_path / "bare"
    work.mkdir()
    packing = build_packing(SMALL, case.D_size, case.seed)
    write_data_file(packing, work / "in.data")
    names = dict(data_file="in.data", atoms_dump="atoms.dump", pairs_dump="pairs.dump", summary_file="s.json")
    text = render(
        case, packing, physics_of(), protocol(**{**FAST, "max_steps": budget}), checks=False, **names
    )
    (work / "in.lmp").write_text(text)
    engine.run("in.lmp", "log.lammps", cwd=work, label="bare")
    log = (work / "log.lammps").read_text()
    loops = [int(n) for n in re.findall(r"Loop time of \S+ on \d+ procs for (\d+) steps", log)]
    assert max(loops) == budget
    assert not any((work / f).exists() for f in ("atoms.dump", "pairs.dump", "s.json"))
