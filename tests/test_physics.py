"""The engine does what docs/model.md says: forces, energy, walls (real LAMMPS, small systems)."""

import numpy as np
import pytest

from forcechains.model.contact import distances, force
from forcechains.model.params import Physics, radii
from forcechains.simulate.probe import run_probe

pytestmark = pytest.mark.lammps
K = 1.0e5
DELTA = 0.01
R_A, R_B = radii(1.0)  # 0.55, 0.45: distinct radii so every type pair differs


def branch_separations(Ri, Rj, delta):
    """Separations across all four branches of the law, and its breakpoints +- 1e-7."""
    r_rep, r_mid, r_cut = distances(Ri, Rj, delta)
    inner = [r_rep * f for f in (0.98, 0.995, 0.9999)]
    well = list(np.linspace(r_rep, r_cut, 9)[1:-1])
    near = [r_rep - 1e-7, r_rep + 1e-7, r_mid - 1e-7, r_mid + 1e-7, r_cut - 1e-7]
    outside = [r_cut + 1e-7, r_cut * 1.02]
    return inner + well + near + outside


def probe_columns(x, y, t, columns: int, D_coh: float, pair_library=None):
    """Forces LAMMPS applies to hand-placed atoms in ``columns`` columns 3 d apart (the law
    as the plugin ``pair_library``, or as harmonic/cut terms)."""
    atoms, _ = run_probe(
        x,
        y,
        t,
        Lx=3.0 * columns + 2,
        y_hi=10.0,
        R_A=R_A,
        R_B=R_B,
        physics=Physics(K, 4.0, DELTA),
        D_cohesion=D_coh,
        timestep=1e-4,
        thermo_every=100,
        skin=0.3,
        indenter="points",
        pair_library=pair_library,
    )
    return atoms


@pytest.mark.parametrize("D_coh", [0.0, 0.5, 1.0])
def test_pair_forces_equal_the_law(D_coh, law_library):
    """A-A, A-B, B-B pairs at separations across all branches: the force LAMMPS applies
    equals contact.force to 1e-9 relative (of the largest force), under either pair style."""
    R = {1: R_A, 2: R_B}
    x, y, t, expected = [], [], [], []
    col = 0
    for ti, tj in ((1, 1), (1, 2), (2, 2)):
        for r in branch_separations(R[ti], R[tj], DELTA):
            x0 = 3.0 * col + 1.0
            x += [x0, x0 + r]
            y += [5.0, 5.0]
            t += [ti, tj]
            expected.append(force(r, R[ti], R[tj], K, D_coh * K, DELTA)[()])
            col += 1
    atoms = probe_columns(x, y, t, col, D_coh, law_library)
    fx = atoms["fx"].to_numpy()
    # force on the left atom of a pair is -F (repulsion pushes it to -x); right: +F
    left, right = -fx[0::2], fx[1::2]
    expected = np.array(expected)
    scale = np.abs(expected).max()
    assert np.abs(left - expected).max() <= 1e-9 * scale
    assert np.abs(right - expected).max() <= 1e-9 * scale
    assert np.abs(atoms["fy"]).max() == 0.0
    if D_coh > 0:
        assert (expected < 0).sum() >= 9  # the cohesive branches were sampled


@pytest.mark.parametrize("D_coh", [0.0, 1.0])
def test_wall_and_indenter_repel_only(D_coh, law_library):
    """Grain-wall (y = 0) and grain-indenter-point forces are K_rep (R - d)_+ at
    distance d, never attractive, also at full cohesion."""
    ds = np.array([0.98, 0.999, 0.99999, 1.0 + 1e-7, 1.005, 1.02])
    x, y, t, kind, expected = [], [], [], [], []
    col = 0
    for ti, R in ((1, R_A), (2, R_B)):
        for d in ds * R:
            # wall: grain at height d
            x.append(3.0 * col + 1.0)
            y.append(d)
            t.append(ti)
            kind.append("wall")
            expected.append(K * max(R - d, 0.0))
            col += 1
            # indenter point above a grain at distance d (grain high above the wall)
            x += [3.0 * col + 1.0, 3.0 * col + 1.0]
            y += [5.0, 5.0 + d]
            t += [ti, 3]
            kind += ["ind", "point"]
            expected.append(K * max(R - d, 0.0))
            col += 1
    atoms = probe_columns(x, y, t, col, D_coh, law_library)
    fy = atoms["fy"].to_numpy()
    grains = np.array([k in ("wall", "ind") for k in kind])
    # wall pushes up (+y); the indenter point above pushes the grain down (-y)
    sign = np.array([1.0 if k == "wall" else -1.0 for k in np.array(kind)[grains]])
    got = sign * fy[grains]
    assert got == pytest.approx(np.array(expected), abs=1e-9 * K * 0.02)
    assert np.all(got >= 0.0)  # never attractive


def cohesive_nve(dt, steps, pair_library=None):
    """Undamped NVE, D_cohesion = 1: a bound A-A pair oscillating through contact and
    the cohesive well, and a 7-grain hex patch of A grains with every bond at r_rep (the
    inner edge of its well), kicked with small velocities so it stays bound."""
    h = np.sqrt(3) / 2
    a = 2 * R_A
    x, y = [5.0, 5.0 + a], [20.0, 20.0]
    vel = ["1 vx 0.3", "2 vx -0.3"]
    patch = [(0, 0), (a, 0), (-a, 0), (a / 2, a * h), (-a / 2, a * h), (a / 2, -a * h), (-a / 2, -a * h)]
    for k, (px, py) in enumerate(patch):
        x.append(20.0 + px)
        y.append(20.0 + py)
        vel.append(f"{3 + k} vx {0.2 * np.cos(k)} vy {0.2 * np.sin(k)}")
    _, thermo = run_probe(
        x,
        y,
        [1] * 9,
        Lx=40.0,
        y_hi=40.0,
        R_A=R_A,
        R_B=R_B,
        physics=Physics(K, 4.0, DELTA),
        D_cohesion=1.0,
        nve_steps=steps,
        velocities=vel,
        timestep=dt,
        thermo_every=max(1, steps // 200),
        skin=0.3,
        indenter="points",
        pair_library=pair_library,
    )
    e = thermo["TotEng"].to_numpy()
    assert thermo["PotEng"].max() < 0  # every bond stayed engaged in its well
    return np.abs(e - e[0]).max() / thermo["KinEng"].max()


def test_energy_conserved_in_cohesive_contacts(law_library):
    """1e5 steps at the paper's dt = 1e-4: total energy stays within 1e-3 of the largest
    kinetic energy (measured 3.8e-4), and halving dt cuts the error about 4x: velocity
    Verlet's second order, which a jump in the force law would break (first order). Under
    either pair style: the plugin's energy is the potential of its force."""
    err = cohesive_nve(1e-4, 100_000, law_library)
    err_half = cohesive_nve(5e-5, 200_000, law_library)
    assert err < 1e-3, err
    assert err / err_half > 3.0, (err, err_half)


# ---------------------------------------------------------------------------------
# Compression runs: balance, stress from forces, analytic limits, stability, criterion

import math  # noqa: E402

from forcechains.config.build import physics_of, system_of  # noqa: E402
from forcechains.model.lattice import TYPE_INDENTER, Packing  # noqa: E402
from forcechains.model.params import Case, System  # noqa: E402
from forcechains.simulate.engine import SimulationError  # noqa: E402
from forcechains.simulate.readers import read_thermo  # noqa: E402
from forcechains.simulate.runner import simulate_in  # noqa: E402
from forcechains.steps import extract  # noqa: E402
from tests.conftest import analysis, protocol  # noqa: E402
from tests.test_engine import run_case  # noqa: E402


def test_equilibrium_balances_and_stress_from_forces(tmp_path):
    """D_size = 1, D_cohesion = 1 at equilibrium: indenter load, wall reaction and grain
    reaction all equal P Lx to balance_tol (1e-4); the virial sum equals -P Lx h to the
    stress tolerance (1e-3); sigma recomputed from the pair list and wall contacts equals
    LAMMPS' stress/atom to 1e-8; the indenter is flat, did not move in x; no grain escaped.
    The phases partition the run: the unloaded stage, the compaction until the wall carries
    the load (front_steps), the approach to the stop."""
    run, ds = run_case(tmp_path, Case(1.0, 1.0, 3))
    a = ds.attrs
    assert a["converged"] == 1, a["not_converged_reason"]
    assert run.settle_steps < a["front_steps"] <= a["steps"], (run.settle_steps, a["front_steps"])
    load = 4.0 * a["Lx"]
    assert a["indenter_load"] == pytest.approx(load, rel=1e-12)
    assert a["wall_reaction"] == pytest.approx(load, rel=1e-4)
    assert a["indenter_reaction"] == pytest.approx(load, rel=1e-4)
    assert a["stress_balance_residual"] < 1e-3
    assert a["stress_recompute_residual"] < 1e-8
    assert a["indenter_tilt"] == 0.0 and a["indenter_x_drift"] == 0.0
    assert a["grains_above_indenter"] == 0 and a["grains_below_wall"] == 0


def column_packing(rows: int, Lx: float = 2.0) -> Packing:
    """One vertical column of equal discs (R = 0.5) on the wall, directly under one
    indenter point, in a periodic box of width Lx; the whole load P Lx goes down it."""
    R = 0.5
    n_ind = round(Lx / 0.1)
    xi = (np.arange(n_ind) + 0.5) * (Lx / n_ind)
    xc = xi[n_ind // 2]
    yg = R + 2 * R * np.arange(rows)
    y_ind = yg[-1] + R
    return Packing(
        x=np.concatenate([np.full(rows, xc), xi]),
        y=np.concatenate([yg, np.full(n_ind, y_ind)]),
        type=np.concatenate([np.ones(rows, np.int32), np.full(n_ind, TYPE_INDENTER, np.int32)]),
        radius=np.concatenate([np.full(rows, R), np.zeros(n_ind)]),
        Lx=Lx,
        y_indenter=y_ind,
        y_box_hi=y_ind + 2.0,
        a=1.0,
        R_A=R,
        R_B=R,
        indenter="points",
        start="lattice",
    )


def test_single_column_carries_its_share_exactly(tmp_path):
    """Every contact of a column under the whole indenter carries F = P Lx; the wall
    reacts P Lx; interior grains have sigma_yy = -r F / (pi R^2), r = 2R - F/K_rep. (A hard
    case for the stop: the 20-point indenter row sinks into the damped column in a slow
    oscillation whose balance residual crosses 1e-4 at step 262,900 and is 7e-4 again by
    300,000; the stop that must hold over a damping time waits until ~419,000 steps.)"""
    packing = column_packing(6)
    (tmp_path / "packing.json").write_text(
        f'{{"Lx": {packing.Lx}, "a": 1.0, "R_A": 0.5, "R_B": 0.5, "y_indenter": {packing.y_indenter}}}'
    )
    proto = protocol(timestep=5e-4, damping=1.0, max_steps=1_000_000, thermostat="viscous")
    simulate_in(
        tmp_path,
        System(1, 6, 0.5, 0.1, "points", "lattice"),
        physics_of(),
        proto,
        Case(0.0, 0.0, 1),
        packing=packing,
    )
    attrs = {"D_size": 0.0, "D_cohesion": 0.0, "seed": 1, "K_rep": K, "pressure": 4.0}
    t_ = tmp_path
    ds = extract(
        t_ / "atoms.dump",
        t_ / "pairs.dump",
        t_ / "run.json",
        t_ / "packing.json",
        t_ / "state.nc",
        attrs,
        stress_tol=analysis()["stress_tol"],
    )
    F = 4.0 * packing.Lx
    assert ds.attrs["converged"] == 1, ds.attrs["not_converged_reason"]
    assert len(ds["force"]) == 5
    assert ds["force"].values == pytest.approx(F, rel=1e-4)
    assert ds.attrs["wall_reaction"] == pytest.approx(F, rel=1e-4)
    r = 1.0 - F / K
    assert ds["sigma_yy"].values[1:-1] == pytest.approx(-r * F / (math.pi * 0.25), rel=1e-4)
    assert np.all(ds["x"].values == packing.x[0])  # no lateral motion at all


@pytest.mark.parametrize(
    "D_size, D_coh, delta",
    [
        (1.0, 1.0, 0.01),  # the stiffest cohesive well
        (1.0, 1.0, 0.001),  # the smallest delta allowed
        (0.1, 1.0, 0.01),  # cohesive near-lattice: six bonds per grain, the lowest limit
    ],
)
def test_schema_timestep_limit_is_stable_on_hard_cases(tmp_path, D_size, D_coh, delta):
    """dt = 1.5e-3, the schema's maximum, is stable on the hard cases under weak damping
    (damping time 1; strong damping raises the limits). Measured limits at damping 1
    (docs/benchmarks/archive/previous-model/stable_timestep.csv): cohesive near-lattice
    D_size 0.1 the lowest, then D_size 0.05, D_size 1 at full cohesion, the perfect
    lattice, cohesionless D_size 1."""
    proto = protocol(timestep=1.5e-3, damping=1.0, max_steps=20_000, thermostat="viscous")
    physics = physics_of(delta_cohesion=delta)
    run = simulate_in(tmp_path, system_of(20, 20), physics, proto, Case(D_size, D_coh, 1))
    assert math.isfinite(run.ke_per_particle) and run.ke_per_particle < 1e-3


def test_beyond_the_limit_fails_with_cause_and_leaves_no_result(tmp_path):
    """dt = 3e-3 > 2.34e-3 (first unstable dt of the stiffest well): LAMMPS fails; the
    message names the case and the cause; no run record is written."""
    with pytest.raises(SimulationError, match=r"Dsize1.0_Dcoh1.0_seed1: .*numerical instability"):
        run_case(tmp_path, Case(1.0, 1.0, 1), system=system_of(20, 20), timestep=3e-3, max_steps=20_000)
    assert not (tmp_path / "run.json").exists()
    assert not (tmp_path / "atoms.dump").exists()


def test_criterion_is_not_fooled_by_start_or_turning_points(tmp_path):
    """Nearly undamped compression of the perfect lattice (damping time 1000), thermo
    every step. (1) At the motionless start KE = 0, but the wall carries nothing: wall
    residual 1. (2) At each turning point of the oscillation KE falls below 3 % of its
    peak, while the wall and indenter are far from balance (residual > 0.1). (3) Then the
    same run with the KE threshold set to 3 % of that peak, so that KE alone would stop at
    the first deep turning point: it runs past it and past every later step of low KE, each
    with a balance off by more than 0.1, to the end of its budget (not converged)."""
    settings = dict(damping=1e3, max_steps=6000, thermo_every=1, check_every=1)
    run, _ = run_case(tmp_path / "probe", Case(0.0, 0.0, 1), **settings)
    assert run.done == 0
    th = read_thermo(tmp_path / "probe" / "log.lammps")
    ke, wall, ind = (th[c].to_numpy() for c in ("v_ke_pp", "v_wall_res", "v_ind_res"))
    assert ke[0] == 0.0 and wall[0] == 1.0
    turning = np.flatnonzero((ke[1:-1] < ke[:-2]) & (ke[1:-1] <= ke[2:])) + 1
    deep = turning[ke[turning] < 0.03 * ke.max()]
    assert len(deep) >= 3
    assert np.all(np.maximum(wall[deep], ind[deep]) > 0.1)
    first_deep = int(th["Step"].to_numpy()[deep[0]])
    threshold = 0.03 * ke.max()
    run2, _ = run_case(tmp_path / "threshold", Case(0.0, 0.0, 1), ke_threshold=threshold, **settings)
    assert run2.steps > first_deep
    th2 = read_thermo(tmp_path / "threshold" / "log.lammps")
    low = (th2["v_ke_pp"].to_numpy() < threshold) & (th2["Step"].to_numpy() > 0)
    assert low.sum() >= 3  # KE alone would have stopped it at each of these steps ...
    assert np.all(np.maximum(th2["v_wall_res"].to_numpy(), th2["v_ind_res"].to_numpy())[low] > 0.1)
    # ... the balances refused every one: it ran its whole budget and ends unbalanced
    assert run2.done == 0 and run2.steps == settings["max_steps"]
    assert max(run2.wall_residual, run2.indenter_residual) > 1e-4


def test_damped_motion_stays_in_the_plane_without_enforce2d(tmp_path):
    """Damped dynamics needs no enforce2d: no force has a z component (pairs of atoms at
    z = 0, walls and plate in y, drag on v_z = 0), so after 3,000 steps of a cohesive,
    disordered compression every atom's z, v_z and f_z is exactly 0. The input really has
    no enforce2d, and LAMMPS' spatial sort is off (the data file's order by type holds)."""
    from dataclasses import replace

    from forcechains.model.lattice import build_packing, write_data_file
    from forcechains.simulate import engine
    from forcechains.simulate.lammps_input import render

    case = Case(1.0, 1.0, 2)
    packing = build_packing(system_of(10, 10), case.D_size, case.seed)
    write_data_file(packing, tmp_path / "in.data")
    proto = replace(protocol(timestep=1e-3, damping=1.0, thermostat="viscous"), max_steps=3000)
    names = dict(data_file="in.data", atoms_dump="a.dump", pairs_dump="p.dump", summary_file="s.json")
    text = render(case, packing, physics_of(), proto, checks=False, **names)
    assert "enforce2d" not in text and "atom_modify     sort 0 0.0" in text
    text += "write_dump all custom z.dump id z vz fz vx vy modify sort id format float %.17g\n"
    (tmp_path / "in.lmp").write_text(text)
    engine.run("in.lmp", "log.lammps", cwd=tmp_path, label="plane")
    z = np.loadtxt(tmp_path / "z.dump", skiprows=9)
    assert z.shape == (packing.x.size, 6)
    assert np.all(z[:, 1:4] == 0.0), np.abs(z[:, 1:4]).max()
    assert np.abs(z[:, 4:]).max() > 1e-6  # the grains do move, in the plane
