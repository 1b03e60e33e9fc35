"""Initial packing (docs/model.md "Particles and packing")."""

import math

import numpy as np
import pytest

from forcechains.build import system_of
from forcechains.lattice import TYPE_A, TYPE_B, TYPE_INDENTER, assign_types, build_packing, hex_lattice
from forcechains.params import System, radii


def min_periodic_distance(x, y, Lx):
    dx = x[:, None] - x[None, :]
    dx -= Lx * np.round(dx / Lx)
    d = np.hypot(dx, y[:, None] - y[None, :])
    np.fill_diagonal(d, np.inf)
    return d


@pytest.mark.parametrize("D_size", [0.0, 0.05, 1.0])
def test_counts_spacing_and_no_overlap(D_size):
    p = build_packing(system_of(10, 8), D_size, seed=3)
    R_A, R_B = radii(D_size)
    assert p.n_grains == 80
    assert p.a == pytest.approx(2 * max(R_A, R_B))  # spacing = largest diameter
    g = p.type != TYPE_INDENTER
    d = min_periodic_distance(p.x[g], p.y[g], p.Lx)
    # nearest neighbours at exactly a (6 of them in the bulk), never closer: no overlap
    assert d.min() == pytest.approx(p.a, rel=1e-12)
    rsum = p.radius[g][:, None] + p.radius[g][None, :]
    assert np.all(d >= rsum - 1e-12)
    assert p.Lx == pytest.approx(10 * p.a)


@pytest.mark.parametrize("indenter", ["plate", "points"])
def test_lowest_row_touches_wall_and_indenter_touches_top(indenter):
    """The lowest row touches the wall, the indenter the top row. The plate is one atom at
    L_x / 2 of mass sites_per_row (about one per column); the point row has unit masses at
    spacing <= 0.1, evenly spread."""
    p = build_packing(system_of(10, 8, indenter=indenter), 1.0, seed=3)
    g = p.type != TYPE_INDENTER
    assert p.y[g].min() == pytest.approx(max(p.R_A, p.R_B))
    assert p.y_indenter == pytest.approx(p.y[g].max() + max(p.R_A, p.R_B))
    ind = ~g
    assert np.all(p.y[ind] == p.y_indenter)
    assert p.indenter == indenter
    if indenter == "plate":
        assert p.n_indenter == 1 and p.x[ind][0] == p.Lx / 2 and p.indenter_mass == 10.0
        return
    assert p.indenter_mass == 1.0
    spacing = np.diff(np.sort(p.x[ind]))
    assert spacing.max() <= 0.1 + 1e-12
    assert np.allclose(spacing, spacing[0])


def test_bad_indenter_kind_is_refused():
    with pytest.raises(ValueError, match=r"system.indenter = 'wall': allowed are \['plate', 'points'\]"):
        System(10, 8, 0.5, 0.1, indenter="wall")


def test_fraction_and_seed_reproducibility():
    t1 = assign_types(1000, 0.5, seed=11)
    assert np.count_nonzero(t1 == TYPE_A) == 500 and np.count_nonzero(t1 == TYPE_B) == 500
    assert np.array_equal(t1, assign_types(1000, 0.5, seed=11))
    assert not np.array_equal(t1, assign_types(1000, 0.5, seed=12))
    assert np.count_nonzero(assign_types(10, 0.3, seed=1) == TYPE_A) == 3


def test_hex_lattice_has_six_neighbours_in_bulk():
    x, y = hex_lattice(8, 8, 1.0, 0.5)
    Lx = 8.0
    d = min_periodic_distance(x, y, Lx)
    interior = (y > 1.0) & (y < y.max() - 0.5)
    counts = (np.abs(d - 1.0) < 1e-9).sum(axis=1)
    assert np.all(counts[interior] == 6)
    assert math.isclose(np.unique(np.round(np.diff(np.unique(y)), 12))[0], math.sqrt(3) / 2)


def test_bad_system_is_refused():
    with pytest.raises(ValueError, match="D_size"):
        build_packing(system_of(10, 8), 1.5, seed=1)
    with pytest.raises(ValueError, match="fraction_A"):
        assign_types(10, 1.2, seed=1)
