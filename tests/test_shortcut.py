"""The perfect-lattice short-circuit (forcechains.simulate.shortcut) equals the full damped run."""

import math

import numpy as np
import pytest

from forcechains.config.build import physics_of, system_of
from forcechains.model.lattice import TYPE_INDENTER, build_packing
from forcechains.model.params import Case
from forcechains.simulate.runner import simulate_in
from forcechains.simulate.shortcut import lattice_equilibrium, row_spacing
from forcechains.steps import chains, extract
from tests.conftest import analysis, protocol

K, P = 1.0e5, 4.0


def test_row_spacing_balances_one_grain_on_its_two_lower_neighbours():
    """2 f h / d = P a with f = K (a - d): the vertical balance of a lattice grain; f is
    the lattice contact force P a / (2 cos 30 deg) up to the O(P/K) change of angle."""
    a = 1.0
    h = row_spacing(a, K, P * a)
    d = math.hypot(a / 2, h)
    f = K * (a - d)
    assert 2 * f * h / d == pytest.approx(P * a, rel=1e-12)
    assert f == pytest.approx(P * a / (2 * math.cos(math.pi / 6)), rel=10 * P / K)


def test_shortcut_applies_only_where_the_symmetry_holds():
    """Bidisperse radii, or indenter points that sit differently above different top
    grains (spacing 0.07), break the symmetry: no short-circuit, the case runs in full."""
    phys = physics_of()

    def points(spacing):
        return system_of(12, 12, indenter="points", indenter_spacing=spacing)

    assert lattice_equilibrium(build_packing(system_of(12, 12), 0.0, 1), phys) is not None  # plate
    assert lattice_equilibrium(build_packing(system_of(12, 12), 0.1, 1), phys) is None
    assert lattice_equilibrium(build_packing(points(0.1), 0.0, 1), phys) is not None
    assert lattice_equilibrium(build_packing(points(0.05), 0.0, 1), phys) is not None
    assert lattice_equilibrium(build_packing(points(0.07), 0.0, 1), phys) is None


def test_the_short_circuit_is_an_equilibrium_grain_by_grain():
    """The positions lattice_equilibrium returns (12 x 12 discs, R = 1/2, under the plate),
    held to statics by hand: every grain's net force from its contacts K_rep (2R - r)_+
    (minimum image in x; the horizontal neighbours sit at r = 2R exactly and carry nothing),
    the wall's K_rep (R - y)_+ up and the plate's K_rep (R - (y_I - y))_+ down is below 1e-6
    P a; the bottom row sits at y_0 = R - P a / K_rep, the plate R - P a / K_rep above the top
    row, and wall and plate each carry the load P L_x, one column's P a per grain."""
    p = lattice_equilibrium(build_packing(system_of(12, 12), 0.0, 1), physics_of())
    assert p is not None and p.indenter == "plate"
    grain = p.type != TYPE_INDENTER
    x, y, R, a = p.x[grain], p.y[grain], 0.5, p.a
    dx = x[:, None] - x[None, :]
    dx -= p.Lx * np.round(dx / p.Lx)
    dy = y[:, None] - y[None, :]
    r = np.hypot(dx, dy)
    np.fill_diagonal(r, np.inf)
    f = K * np.clip(2 * R - r, 0.0, None)  # repulsion along the centre line
    fx, fy = (f * dx / r).sum(axis=1), (f * dy / r).sum(axis=1)
    wall = K * np.clip(R - y, 0.0, None)
    plate = K * np.clip(R - (p.y_indenter - y), 0.0, None)
    assert np.hypot(fx, fy + wall - plate).max() < 1e-6 * P * a
    assert y.min() == pytest.approx(R - P * a / K, rel=1e-12)
    assert p.y_indenter - y.max() == pytest.approx(R - P * a / K, rel=1e-9)
    assert p.y[~grain] == p.y_indenter
    assert wall.sum() == pytest.approx(P * p.Lx, rel=1e-9)
    assert plate.sum() == pytest.approx(P * p.Lx, rel=1e-9)
    assert np.count_nonzero(wall) == np.count_nonzero(plate) == 12


def run(tmp_path, D_coh, shortcut):
    d = tmp_path / f"coh{D_coh}_{shortcut}"
    # a strict stop (contact forces < 1e-5 P a, balances 1e-7), so that the full run's own
    # tolerance does not dominate the comparison
    proto = protocol(
        timestep=5e-4,
        damping=1.0,
        thermostat="viscous",
        max_steps=400_000,
        stop="force",
        force_tol=1e-5,
        balance_tol=1e-7,
    )
    case = Case(0.0, D_coh, 1)
    record = simulate_in(d, system_of(12, 12), physics_of(), proto, case, lattice_shortcut=shortcut)
    attrs = {"D_size": 0.0, "D_cohesion": D_coh, "seed": 1, "K_rep": K, "pressure": P}
    ds = extract(
        d / "atoms.dump",
        d / "pairs.dump",
        d / "run.json",
        d / "packing.json",
        d / "state.nc",
        attrs,
        stress_tol=analysis()["stress_tol"],
    )
    summary = chains(
        d / "state.nc",
        d / "chains.json",
        d / "graph.graphml",
        min_size=4,
        tie_tol=1e-3,
        edge_mean="magnitude",
        peters_tolerance=45.0,
        peters_min_length=3,
    )
    return record, ds, summary


@pytest.mark.lammps
@pytest.mark.parametrize("D_coh", [0.0, 1.0])
def test_lattice_shortcut_equals_the_full_run(tmp_path, D_coh):
    """Same positions (to 1e-6 d), contact forces (to 1e-4 of the mean) and stresses (to
    5 x balance_tol, the full run's own stopping tolerance), same force chains; the
    short-circuit takes no step and balances exactly. (N_F is 0 without cohesion; with it,
    the zero-force horizontal pairs inside the cohesive range lower the signed edge mean
    below the inclined contacts' force, and both runs find the same chains.)"""
    full_run, full, full_chains = run(tmp_path, D_coh, False)
    short_run, short, short_chains = run(tmp_path, D_coh, True)
    assert full.attrs["converged"] == 1 and short.attrs["converged"] == 1
    assert full_run.steps > 10_000 and full_run.shortcut == 0
    assert short_run.steps == 0 and short_run.shortcut == 1
    assert short_run.wall_residual < 1e-9 and short_run.indenter_residual < 1e-9
    assert np.abs(short["x"].values - full["x"].values).max() < 1e-6
    assert np.abs(short["y"].values - full["y"].values).max() < 1e-6
    assert short.attrs["y_indenter"] == pytest.approx(full.attrs["y_indenter"], abs=1e-6)

    def forces(ds):
        return {
            (int(i), int(j)): f
            for i, j, f in zip(ds["pair_i"], ds["pair_j"], ds["force"].values, strict=True)
        }

    ff, fs = forces(full), forces(short)
    contacts = {k for k, f in ff.items() if abs(f) > 1e-3}
    assert contacts == {k for k, f in fs.items() if abs(f) > 1e-3}
    scale = np.mean([abs(ff[k]) for k in contacts])
    assert max(abs(ff[k] - fs[k]) for k in contacts) < 1e-4 * scale
    s = full["sigma_yy"].values
    assert np.abs(short["sigma_yy"].values - s).max() < 5e-4 * np.abs(s).mean()
    assert short_chains["N_F"] == full_chains["N_F"]
    assert short_chains["chain_sizes"] == full_chains["chain_sizes"]
    if D_coh == 0.0:
        assert full_chains["N_F"] == 0.0
