"""The flat, frictionless, rigid plate indenter, whole boundary contacts in the stress, the
stop on contact forces, and the edge readings (real LAMMPS; docs/model.md)."""

import json
import math

import numpy as np
import pytest

from forcechains.config.build import physics_of, system_of
from forcechains.model.lattice import TYPE_INDENTER, Packing, read_packing
from forcechains.model.params import Case, Physics, System
from forcechains.simulate.probe import run_probe
from forcechains.simulate.readers import read_thermo
from forcechains.simulate.runner import simulate_in
from forcechains.steps import extract
from tests.conftest import analysis, fast, model_chains, protocol

pytestmark = pytest.mark.lammps
K, P = 1.0e5, 4.0
DEFAULT = fast()  # the default protocol (config/config.yaml)


def extract_in(d, case, **extra):
    attrs = {
        "D_size": case.D_size,
        "D_cohesion": case.D_cohesion,
        "seed": case.seed,
        "K_rep": K,
        "pressure": P,
        "delta_cohesion": 0.01,
        **extra,
    }
    return extract(
        d / "atoms.dump",
        d / "pairs.dump",
        d / "run.json",
        d / "packing.json",
        d / "state.nc",
        attrs,
        stress_tol=analysis()["stress_tol"],
    )


def write_meta(d, packing: Packing) -> None:
    d.mkdir(parents=True, exist_ok=True)
    (d / "packing.json").write_text(
        json.dumps(
            {
                "Lx": packing.Lx,
                "a": packing.a,
                "R_A": packing.R_A,
                "R_B": packing.R_B,
                "y_indenter": packing.y_indenter,
            }
        )
    )


def hand_packing(xg, yg, Lx, y_plate, R=0.5, types=None, y_box_hi=None) -> Packing:
    """Grains of radius R (type 1 unless ``types``) and the plate's atom at (Lx/2, y_plate)."""
    n = len(xg)
    t = np.ones(n, np.int32) if types is None else np.asarray(types, np.int32)
    return Packing(
        x=np.append(np.asarray(xg, float), Lx / 2),
        y=np.append(np.asarray(yg, float), y_plate),
        type=np.append(t, TYPE_INDENTER).astype(np.int32),
        radius=np.append(np.full(n, R), 0.0),
        Lx=Lx,
        y_indenter=y_plate,
        y_box_hi=y_box_hi or 2 * y_plate,
        a=2 * R,
        R_A=R,
        R_B=R,
        indenter="plate",
        start="lattice",
        indenter_mass=Lx / (2 * R),
    )


def contact_residuals(ds) -> np.ndarray:
    """|net contact force| on every grain, recomputed from positions and the law: pair
    forces along the centre line (minimum image in x), K_rep (R - y)_+ up from the wall and
    K_rep (R - (y_p - y))_+ down from the plate (nothing else acts at rest)."""
    ids = ds["id"].values
    at = {int(i): k for k, i in enumerate(ids)}
    x, y, R, Lx = ds["x"].values, ds["y"].values, ds["radius"].values, ds.attrs["Lx"]
    f = np.zeros((ids.size, 2))
    for i, j, F in zip(ds["pair_i"].values, ds["pair_j"].values, ds["force"].values, strict=True):
        a, b = at[int(i)], at[int(j)]
        dx = x[a] - x[b]
        dx -= Lx * round(dx / Lx)
        dy = y[a] - y[b]
        r = math.hypot(dx, dy)
        f[a] += F * np.array([dx, dy]) / r
        f[b] -= F * np.array([dx, dy]) / r
    f[:, 1] += K * np.clip(R - y, 0, None) - K * np.clip(R - (ds.attrs["y_indenter"] - y), 0, None)
    return np.hypot(f[:, 0], f[:, 1])


@pytest.mark.parametrize("D_coh", [0.0, 1.0])
def test_plate_pushes_straight_down_and_only_repels(D_coh):
    """Grains at any x under the plate (at y_p = 6) feel exactly K_rep (R - d)_+ straight
    down at distance d below it, no lateral force at all, and no attraction at full
    cohesion (frictionless, flat, repulsive: docs/model.md)."""
    R = {1: 0.55, 2: 0.45}
    gaps = np.array([0.98, 0.999, 0.99999, 1.0 + 1e-7, 1.005, 1.02])
    x, y, t, expected = [], [], [], []
    for k, (ti, g) in enumerate((ti, g) for ti in (1, 2) for g in gaps):
        x.append(2.5 * k + 0.37 * (k % 3) + 1.0)  # irregular x: a flat plate does not care
        y.append(6.0 - g * R[ti])
        t.append(ti)
        expected.append(K * max(R[ti] - g * R[ti], 0.0))
    x.append(1.0)
    y.append(6.0)
    t.append(3)
    atoms, _ = run_probe(
        x,
        y,
        t,
        Lx=2.5 * len(gaps) * 2 + 2,
        y_hi=12.0,
        R_A=0.55,
        R_B=0.45,
        physics=Physics(K, P, 0.01),
        D_cohesion=D_coh,
        timestep=1e-4,
        thermo_every=100,
        skin=0.3,
        indenter="plate",
    )
    grains = atoms["type"].to_numpy() != 3
    assert np.all(atoms["fx"].to_numpy()[grains] == 0.0)
    assert -atoms["fy"].to_numpy()[grains] == pytest.approx(np.array(expected), abs=1e-9 * K * 0.02)
    assert np.all(atoms["fy"].to_numpy()[grains] <= 0.0)


def test_single_column_under_the_plate(tmp_path):
    """A column of 6 discs under the plate in a box of width 2 carries the whole load
    F = P L_x in every contact; wall and plate react F (recomputed from positions); the
    top and bottom grains, each with one neighbour and one boundary contact counted in full,
    have the same sigma_yy = -(r/2 + R - F/K_rep) F / (pi R^2), r = 2R - F/K_rep the bond
    length, and the interior ones -r F / (pi R^2); nothing moves sideways."""
    Lx, R, n = 2.0, 0.5, 6
    yg = R + 2 * R * np.arange(n)
    packing = hand_packing(np.full(n, 0.7), yg, Lx, yg[-1] + R)
    write_meta(tmp_path, packing)
    run = simulate_in(
        tmp_path,
        System(2, n, 0.5, 0.1, "plate", "lattice"),
        physics_of(),
        DEFAULT,
        Case(0.0, 0.0, 1),
        packing=packing,
    )
    ds = extract_in(tmp_path, Case(0.0, 0.0, 1))
    assert run.done == 1 and ds.attrs["converged"] == 1, ds.attrs["not_converged_reason"]
    F = P * Lx
    y, y_p = ds["y"].values, ds.attrs["y_indenter"]
    assert K * (R - y[0]) == pytest.approx(F, rel=1e-4)  # wall
    assert K * (R - (y_p - y[-1])) == pytest.approx(F, rel=1e-4)  # plate
    assert ds["force"].values == pytest.approx(F, rel=1e-4)
    r = 2 * R - F / K
    area = math.pi * R**2
    s = ds["sigma_yy"].values
    assert s[1:-1] == pytest.approx(-r * F / area, rel=1e-4)
    assert s[0] == pytest.approx(-(r / 2 + R - F / K) * F / area, rel=1e-4)
    assert s[-1] == pytest.approx(s[0], rel=1e-4)  # both boundary contacts in full
    assert np.all(ds["x"].values == 0.7)
    assert ds.attrs["indenter_x_drift"] == 0.0


def lattice_s_by_hand(rows: int) -> tuple[float, float]:
    """(s of a bulk row, s of a boundary row) of the loaded perfect lattice, a = 1, R = 1/2.

    Each column carries P a; every inclined bond carries f = P a / (2 cos 30 deg), has
    length d = a - f/K_rep, so the rows sit h = sqrt(d^2 - a^2/4) apart. The virial of a bulk
    grain (four inclined bonds, half each) is h P a; of a boundary grain (two bonds, half
    each, and the wall or plate in full at distance R - P a / K_rep) (h/2 + R - P a/K_rep) P a.
    s divides by the mean over all rows, boundary rows included."""
    a, R = 1.0, 0.5
    f = P * a / (2 * math.cos(math.pi / 6))
    h = math.sqrt((a - f / K) ** 2 - a**2 / 4)
    bulk, boundary = h, h / 2 + R - P * a / K
    mean = ((rows - 2) * bulk + 2 * boundary) / rows
    return bulk / mean, boundary / mean


@pytest.mark.parametrize("shortcut", [True, False])
def test_perfect_lattice_boundary_rows_at_the_hand_derived_stress(tmp_path, shortcut):
    """D_size 0, 12 x 12 discs under the plate: bulk rows at s = 0.98728 and both boundary
    rows at s = 1.06361 (hand derivation in lattice_s_by_hand, ratio ~ (1 + cos 30)/(2 cos 30)
    = 1.077), every grain within 1e-4, in the symmetry short-circuit and in the full damped run
    (stopped at a strict 1e-5 P a). No chain: the boundary rows are nodes, but no edge joins
    them (their horizontal pairs carry no force), so N_F = 0."""
    proto = fast(**{"force_tol": 1e-5, "balance_tol": 1e-7})
    run = simulate_in(
        tmp_path, system_of(12, 12), physics_of(), proto, Case(0.0, 0.0, 1), lattice_shortcut=shortcut
    )
    ds = extract_in(tmp_path, Case(0.0, 0.0, 1))
    assert ds.attrs["converged"] == 1, ds.attrs["not_converged_reason"]
    assert run.shortcut == int(shortcut)
    s = ds["sigma_yy"].values / ds["sigma_yy"].values.mean()
    y = ds["y"].values
    boundary = (y < 0.6) | (y > y.max() - 0.1)
    assert boundary.sum() == 24
    s_bulk, s_boundary = lattice_s_by_hand(12)
    assert np.abs(s[~boundary] - s_bulk).max() < 1e-4
    assert np.abs(s[boundary] - s_boundary).max() < 1e-4
    res = model_chains(
        ds["id"].values, ds["sigma_yy"].values, ds["pair_i"].values, ds["pair_j"].values, ds["force"].values
    )
    assert res.n_nodes_before == 24 and res.N_F == 0.0


def test_disordered_cohesive_equilibrium_under_the_plate(tmp_path):
    """D_size 1, D_cohesion 1, 12 x 12, the default protocol: the plate only moved in y
    (its x is L_x / 2 to the last bit); wall and plate reactions recomputed from the final
    positions equal P L_x within balance_tol; every grain's net contact force recomputed from
    positions and the law is below force_tol P a and equals the recorded residual. The
    recorded largest grain speed is that of the same state's kinetic energy (unit masses):
    the grains' KE, the total ke_per_particle x (grains + plate) less the plate's
    M v_I^2 / 2, lies between N_g v_max^2 / 2 (every grain at the largest speed) and
    v_max^2 / 2 (one grain moving)."""
    case = Case(1.0, 1.0, 2)
    run = simulate_in(tmp_path, system_of(12, 12), physics_of(), DEFAULT, case)
    ds = extract_in(tmp_path, case)
    a = ds.attrs
    assert run.done == 1 and a["converged"] == 1, a["not_converged_reason"]
    assert a["indenter"] == "plate" and a["indenter_x_drift"] == 0.0
    y, R, y_p, load = ds["y"].values, ds["radius"].values, a["y_indenter"], P * a["Lx"]
    assert K * np.clip(R - y, 0, None).sum() == pytest.approx(load, rel=DEFAULT.balance_tol)
    assert K * np.clip(R - (y_p - y), 0, None).sum() == pytest.approx(load, rel=DEFAULT.balance_tol)
    residual = contact_residuals(ds) / (P * a["lattice_spacing"])
    assert residual.max() < DEFAULT.force_tol
    assert residual.max() == pytest.approx(a["contact_force_residual"], rel=1e-6)
    n_grains = ds.sizes["particle"]
    plate_mass = read_packing(tmp_path / "in.data", tmp_path / "packing.json").indenter_mass
    ke_grains = run.ke_per_particle * (n_grains + 1) - plate_mass * run.indenter_speed**2 / 2
    v_max = a["max_grain_speed"]
    assert v_max == run.max_grain_speed and 0.0 < ke_grains
    assert v_max**2 / 2 <= ke_grains * (1 + 1e-9) and ke_grains <= n_grains * v_max**2 / 2 * (1 + 1e-9)


def test_contact_force_stop_refuses_a_creeping_state(tmp_path):
    """A column at its exact equilibrium under the plate (both balances hold from the start)
    and, beside it, two overlapping discs pushing apart under heavy damping (gamma = 1e4).
    Overdamped, their net force m a is ~ 2e-3 of the contact force: LAMMPS' fmax after the
    drag falls below force_tol P a while the contacts are still far from balance. The stop
    must refuse those states (the run goes on) and end only when the contact force itself
    is below force_tol P a, as recomputed from the final positions: the pair's K_rep (2R - r)_+
    and every grain's net contact force."""
    Lx, R = 4.0, 0.5
    F = P * Lx
    gap = R - F / K
    yg = gap + (2 * R - F / K) * np.arange(5)
    xs = np.concatenate([np.full(5, 1.0), [2.5, 3.499]])  # the pair: overlap 1e-3
    ys = np.concatenate([yg, [2.5, 2.5]])
    packing = hand_packing(xs, ys, Lx, yg[-1] + gap)
    write_meta(tmp_path, packing)
    tol = 1e-2
    proto = protocol(
        timestep=5e-5,
        damping=1e-4,
        thermostat="viscous",
        stop="force",
        force_tol=tol,
        max_steps=100_000,
        check_every=100,
        thermo_every=100,
        balance_tol=1e-4,
    )
    run = simulate_in(tmp_path, system_of(4, 5), physics_of(), proto, Case(0.0, 0.0, 1), packing=packing)
    th = read_thermo(tmp_path / "log.lammps")
    balanced = (th["v_wall_res"] < 1e-4) & (th["v_ind_res"] < 1e-4)
    blind = th[balanced & (th["v_fnet_rel"] < tol) & (th["Step"] > 0)]
    assert len(blind) > 0  # the drag-blind test would have stopped at blind["Step"].min()
    assert (blind["v_fmax_rel"] > 10 * tol).any()  # ... with contacts unbalanced 10x over
    assert run.done == 1 and run.steps > blind["Step"].min() + 1000
    assert run.fmax_rel < tol
    ds = extract_in(tmp_path, Case(0.0, 0.0, 1))
    # the pushing pair's contact force from the final positions, listed by LAMMPS or not
    # (once apart it is not), and every grain's net contact force, recomputed: below tol P a
    at = {int(i): k for k, i in enumerate(ds["id"].values)}
    x, y = ds["x"].values, ds["y"].values
    r67 = math.hypot(x[at[6]] - x[at[7]], y[at[6]] - y[at[7]])
    assert K * max(2 * R - r67, 0.0) < tol * P * 1.0
    assert contact_residuals(ds).max() < tol * P * 1.0


def test_magnitude_and_signed_edge_readings_count_by_hand(tmp_path):
    """A hand-built cohesive network evaluated by LAMMPS (run 0, D_cohesion 1): a block of
    2 columns x 3 rows whose vertical bonds repel with F = K_rep 3e-3 = 300 and whose
    horizontal bonds sit at r_mid (r = 1.005, the strongest pull, F = -500), and 4 separate
    weakly loaded pairs (F = 1). The block's 6 grains are the nodes (s = 1.75 and 3.5; the
    horizontal bonds add nothing to sigma_yy, the weak pairs' grains s = 0.006).
    - magnitude: mean |F| = (4*300 + 3*500 + 4)/11 = 245.8: all 7 block bonds are edges, one
      component of 6 nodes: N_F = 6/14.
    - signed: mean F = (1200 - 1500 + 4)/11 = -26.9: only the vertical bonds pass, two
      columns of 3 nodes, both removed: N_F = 0.
    - repulsive: mean of F > 0 = 1204/8 = 150.5: again the columns only: N_F = 0."""
    x, y = [], []
    for col in (0.0, 1.005):
        for row in range(3):
            x.append(10.0 + col)
            y.append(5.0 + 0.997 * row)
    for k in range(4):  # weak pairs, overlap 1e-5
        x += [2.0 + 2.0 * k, 2.0 + 2.0 * k]
        y += [3.0, 3.0 + 0.99999]
    packing = hand_packing(x, y, 20.0, 12.0, types=np.ones(len(x)), y_box_hi=14.0)
    write_meta(tmp_path, packing)
    proto = fast(**{"max_steps": 0})  # run 0: LAMMPS only evaluates
    simulate_in(tmp_path, system_of(20, 12), physics_of(), proto, Case(0.0, 1.0, 1), packing=packing)
    ds = extract_in(tmp_path, Case(0.0, 1.0, 1))
    F = ds["force"].values
    assert sorted(np.round(F, 6)) == pytest.approx([-500.0] * 3 + [1.0] * 4 + [300.0] * 4, abs=1e-3)
    args = (ds["id"].values, ds["sigma_yy"].values, ds["pair_i"].values, ds["pair_j"].values, F)
    magnitude = model_chains(*args, edge_mean="magnitude")
    assert magnitude.n_nodes_before == 6
    assert magnitude.chain_sizes == [6] and magnitude.N_F == pytest.approx(6 / 14)
    assert model_chains(*args, edge_mean="signed").N_F == 0.0
    assert model_chains(*args, edge_mean="repulsive").N_F == 0.0


def test_default_timestep_quenches_a_case_that_locks_at_a_larger_one(tmp_path):
    """A hard case of numerical stability: D_size 0.05, D_cohesion 0.003, seed 2, 50 x 50
    discs, damping time 1. At dt 1.5e-3 (the schema's largest) one cohesive pair locks into
    an oscillation of period 10 steps across a kink of the law that the drag never removes:
    KE < 1e-9 per particle and both balances within 1e-4 (the paper's test and the balances
    would accept it), but the contact residual keeps returning above 1e-2 P a, so the held
    stop refuses it. At
    the default dt 1e-3 the same case converges. The lock is on the path loaded at t = 0
    (settle off): after the unloaded stage this case reaches another packing, which converges
    at dt 1.5e-3 too (26,700 steps, measured), so the lock is a property of a path, not of
    the case."""
    case, system = Case(0.05, 0.003, 2), system_of(50, 50)
    locked = fast(**{"timestep": 1.5e-3, "max_steps": 30_000, "settle": False})
    run = simulate_in(tmp_path / "locked", system, physics_of(), locked, case)
    assert run.done == 0
    # the last 10,000 steps: KE and balances would pass at every thermo line, yet the
    # residual keeps coming back above the tolerance (the oscillation, aliased by thermo)
    tail = read_thermo(tmp_path / "locked" / "log.lammps").tail(11)
    assert (tail["v_ke_pp"] < 1e-9).all()
    assert (tail[["v_wall_res", "v_ind_res"]].max(axis=1) < 1e-4).all()
    assert (tail["v_fmax_rel"] > locked.force_tol).sum() >= 3, tail["v_fmax_rel"].tolist()
    ok = simulate_in(tmp_path / "default", system, physics_of(), DEFAULT, case)
    assert DEFAULT.timestep == 1e-3 and ok.done == 1 and ok.fmax_rel < DEFAULT.force_tol
