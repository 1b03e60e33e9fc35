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


def net_forces(p, R):
    """Each grain's net contact force (fx, fy) with the wall K (R - y)_+ and the indenter's
    particles K (R - r)_+ (a plate: K (R - (y_I - y))_+), minimum image in x."""
    grain = p.type != TYPE_INDENTER
    x, y = p.x[grain], p.y[grain]

    def pushes(x1, y1, x2, y2, reach):
        dx = x1[:, None] - x2[None, :]
        dx -= p.Lx * np.round(dx / p.Lx)
        dy = y1[:, None] - y2[None, :]
        r = np.hypot(dx, dy)
        r[r == 0] = np.inf
        f = K * np.clip(reach - r, 0.0, None)
        return (f * dx / r).sum(axis=1), (f * dy / r).sum(axis=1)

    fx, fy = pushes(x, y, x, y, 2 * R)
    fy += K * np.clip(R - y, 0.0, None)
    if p.indenter == "plate":
        fy -= K * np.clip(R - (p.y_indenter - y), 0.0, None)
    else:
        ix, iy = pushes(x, y, p.x[~grain], p.y[~grain], R)
        fx, fy = fx + ix, fy + iy
    return fx, fy


@pytest.mark.parametrize("spacing", [0.1, 0.05])
def test_under_a_point_row_every_grain_is_in_equilibrium_and_each_top_grain_carries_p_a(spacing):
    """Under the point row (spacing 0.1 and 0.05: every top grain sees the same points), every
    grain's net force is below 1e-6 P a; the row sits at one height above the top row, at which
    the points push each top grain down with P a; no grain moves in x."""
    start = build_packing(system_of(12, 12, indenter="points", indenter_spacing=spacing), 0.0, 1)
    p = lattice_equilibrium(start, physics_of())
    grain = p.type != TYPE_INDENTER
    fx, fy = net_forces(p, 0.5)
    assert np.hypot(fx, fy).max() < 1e-6 * P * p.a
    assert np.unique(p.y[~grain]).size == 1 and p.y_indenter == p.y[~grain][0]
    assert np.array_equal(p.x, start.x)
    top = grain & (p.y == p.y[grain].max())
    ix, iy = p.x[~grain], p.y[~grain]
    for x, y in zip(p.x[top], p.y[top], strict=True):
        dx = (ix - x + 0.5 * p.Lx) % p.Lx - 0.5 * p.Lx
        r = np.hypot(dx, iy - y)
        assert float(np.sum(K * np.clip(0.5 - r, 0.0, None) * (iy - y) / r)) == pytest.approx(
            P * p.a, rel=1e-9
        )


def test_the_shortcut_holds_at_any_grain_diameter():
    """The same lattice at twice the size (a = 2, R = 1): each column still carries F = P a, so
    the bottom row sits at R - P a / K and wall and plate carry P L_x, every grain balanced."""
    from dataclasses import replace

    s = build_packing(system_of(12, 12), 0.0, 1)
    big = replace(s, x=2 * s.x, y=2 * s.y, radius=2 * s.radius, Lx=2 * s.Lx, y_indenter=2 * s.y_indenter,
                  y_box_hi=2 * s.y_box_hi, a=2 * s.a, R_A=2 * s.R_A, R_B=2 * s.R_B)  # fmt: skip
    p = lattice_equilibrium(big, physics_of())
    fx, fy = net_forces(p, 1.0)
    grain = p.type != TYPE_INDENTER
    assert np.hypot(fx, fy).max() < 1e-6 * P * p.a
    assert p.y[grain].min() == pytest.approx(1.0 - P * 2.0 / K, rel=1e-12)
    assert K * np.clip(1.0 - p.y[grain], 0.0, None).sum() == pytest.approx(P * p.Lx, rel=1e-9)


def test_no_shortcut_off_the_lattice_for_one_row_or_an_amorphous_start():
    """A grain 5e-9 off its lattice site (the tolerance is 1e-9), a single row, or an amorphous
    start: None, the case runs in full; two rows already have the symmetry."""
    from dataclasses import replace

    phys = physics_of()
    s = build_packing(system_of(12, 12), 0.0, 1)
    y = s.y.copy()
    y[5] += 5e-9
    assert lattice_equilibrium(replace(s, y=y), phys) is None
    y[5] = s.y[5] + 5e-10
    assert lattice_equilibrium(replace(s, y=y), phys) is not None
    assert lattice_equilibrium(replace(s, start="amorphous"), phys) is None
    grain = s.type != TYPE_INDENTER
    rows = np.rint((s.y[grain] - 0.5) / (s.a * math.sqrt(3) / 2)).astype(int)
    for kept, want in ((0, None), (1, "a packing")):
        keep = np.concatenate([rows <= kept, np.ones(np.count_nonzero(~grain), bool)])
        one = replace(s, x=s.x[keep], y=s.y[keep], type=s.type[keep], radius=s.radius[keep])
        got = lattice_equilibrium(one, phys)
        assert (got is None) == (want is None), kept


def test_the_root_search_refuses_a_root_it_does_not_bracket():
    """A decreasing f with f(lo) > 0 > f(hi) gets its root; a bracket whose end is the root
    itself, or that holds none, is refused by name."""
    from forcechains.simulate.shortcut import _bisect

    assert _bisect(lambda v: 2.0 - v, 0.0, 3.0) == pytest.approx(2.0, abs=1e-12)
    for lo, hi in ((2.0, 3.0), (0.0, 2.0), (3.0, 4.0)):
        with pytest.raises(ValueError, match="^lattice_equilibrium: root not bracketed$"):
            _bisect(lambda v: 2.0 - v, lo, hi)
