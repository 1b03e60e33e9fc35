"""psi_6 from freud (``analyse.order``: ``Hexatic(k=6)`` over the 6 nearest neighbours of an
AABB query) against its definition computed over all pairs in double precision, on states
LAMMPS wrote and on 10,000-disc packings; and the laws psi_6 obeys: |psi_6,i| = 1 on a
triangular lattice, a rotation by theta multiplies psi_6,i by exp(6 i theta), a shift along
the periodic x leaves it alone, and y is not periodic (the slab's boundary rows see no grain
across it)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from forcechains.analyse.order import bond_order, order_parameters
from forcechains.analyse.periodic import minimum_image
from forcechains.config.build import system_of
from forcechains.model.lattice import build_packing, hex_lattice

#: freud computes in single precision (float32 positions, complex64 psi_6): a coordinate of
#: order 10 carries ~1e-6 of rounding, a bond angle ~1e-6 / bond length, psi_6,i six times that.
#: Per grain the test allows 1e-4 (1e-3 at 10,000 discs, coordinates up to 110); the means over
#: the grains, which the dataset records, 1e-6.
GRAIN_TOL = 1e-4
MEAN_TOL = 1e-6


def definition(x, y, Lx: float, H: float, wall_gap: float = 1.5) -> tuple[np.ndarray, np.ndarray]:
    """psi_6,i = (1/6) sum over the 6 nearest neighbours j of exp(6 i theta_ij), theta_ij the
    angle of the bond i -> j at its minimum image in x, y not periodic; every pair's distance
    in double precision, for the grains at least ``wall_gap`` from the wall and the indenter.
    Also each grain's gap between its 7th and 6th neighbour distances, relative to the 6th."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    inner = np.flatnonzero((y > wall_gap) & (y < H - wall_gap))
    dx = minimum_image(x[None, :] - x[inner, None], Lx)
    dy = y[None, :] - y[inner, None]
    d2 = dx * dx + dy * dy
    d2[np.arange(inner.size), inner] = np.inf
    nn = np.argpartition(d2, 6, axis=1)[:, :6]
    theta = np.arctan2(np.take_along_axis(dy, nn, 1), np.take_along_axis(dx, nn, 1))
    d6, d7 = np.sqrt(np.partition(d2, (5, 6), axis=1)[:, 5:7]).T
    return np.exp(6j * theta).mean(axis=1), (d7 - d6) / d6


def psi6(x, y, Lx: float, H: float, wall_gap: float = 1.5) -> np.ndarray:
    """The definition's psi_6,i (:func:`definition`)."""
    return definition(x, y, Lx, H, wall_gap)[0]


def test_freud_equals_the_definition_on_the_lammps_state(fixture_state):
    """The fixture state (LAMMPS, 6 x 6 at equilibrium under the plate): every interior grain's
    psi_6 within single precision (1e-4) of the all-pairs definition, the local and global
    means within 1e-6."""
    x, y = fixture_state["x"].values, fixture_state["y"].values
    Lx, H = fixture_state.attrs["Lx"], fixture_state.attrs["y_indenter"]
    expected, psi = psi6(x, y, Lx, H), bond_order(x, y, Lx, H)
    assert psi.size == expected.size > 0
    assert np.abs(psi - expected).max() <= GRAIN_TOL
    local, glob = order_parameters(x, y, Lx, H)
    assert local == pytest.approx(np.abs(expected).mean(), abs=MEAN_TOL)
    assert glob == pytest.approx(abs(expected.mean()), abs=MEAN_TOL)


@pytest.mark.parametrize(("D_size", "start"), [(0.05, "lattice"), (1.0, "amorphous")])
def test_freud_equals_the_definition_on_10000_discs(D_size, start):
    """A 100 x 100 packing as the pipeline builds it (the lattice at D_size 0.05; the amorphous
    reference's random start at D_size 1): per grain within 1e-3 (single precision, coordinates
    up to 110), and the local and global |psi_6| within 1e-6 of the definition's, over the grains
    whose 7th neighbour is farther than their 6th by 1e-5 of it or more. Where the two are
    nearer than that, single precision may take either as the 6th (a random start has a few
    such grains in 10,000): psi_6,i itself is not defined to that precision there."""
    p = build_packing(system_of(100, 100, start=start), D_size, 3)
    expected, gap = definition(p.x, p.y, p.Lx, p.y_indenter)
    psi = bond_order(p.x, p.y, p.Lx, p.y_indenter)
    clear = gap >= 1e-5
    assert psi.size == expected.size > 9000 and clear.sum() >= psi.size - 5
    assert np.abs(psi - expected)[clear].max() < 1e-3
    assert np.abs(psi[clear]).mean() == pytest.approx(np.abs(expected[clear]).mean(), abs=MEAN_TOL)
    assert abs(psi[clear].mean()) == pytest.approx(abs(expected[clear].mean()), abs=MEAN_TOL)


def cluster(seed: int = 4, n: int = 200):
    """Random points in a disc of radius 8 at the centre of a 30 x 30 box, none closer than
    0.3 to another: far from the walls and the periodic boundary."""
    rng = np.random.default_rng(seed)
    pts: list[tuple[float, float]] = []
    while len(pts) < n:
        r, phi = 8 * math.sqrt(rng.uniform()), rng.uniform(0, 2 * math.pi)
        q = (15 + r * math.cos(phi), 15 + r * math.sin(phi))
        if all((q[0] - a) ** 2 + (q[1] - b) ** 2 > 0.09 for a, b in pts):
            pts.append(q)
    return np.array(pts).T


@pytest.mark.parametrize("theta", [0.1, 0.7, 2.0])
def test_a_rotation_multiplies_psi6_by_exp_6i_theta(theta):
    """Rotating a cluster by theta about its centre turns every bond by theta: psi_6,i becomes
    psi_6,i exp(6 i theta), grain by grain (to single precision, 1e-4)."""
    x, y = cluster()
    c, s = math.cos(theta), math.sin(theta)
    xr, yr = 15 + c * (x - 15) - s * (y - 15), 15 + s * (x - 15) + c * (y - 15)
    psi, rotated = bond_order(x, y, 30.0, 30.0), bond_order(xr, yr, 30.0, 30.0)
    assert psi.size == rotated.size == x.size
    assert np.abs(rotated - psi * np.exp(6j * theta)).max() < GRAIN_TOL
    assert np.abs(psi - psi6(x, y, 30.0, 30.0)).max() < GRAIN_TOL


def test_a_shift_along_the_periodic_x_leaves_psi6_alone():
    """A triangular lattice scrambled a little, shifted by a third of the box in x and wrapped:
    each grain keeps its neighbours through the periodic boundary, so its psi_6 (to single
    precision, 1e-4)."""
    x, y = hex_lattice(20, 20, 1.0, 0.5)
    rng = np.random.default_rng(5)
    x, y = x + rng.normal(0, 0.1, x.size), y + rng.normal(0, 0.1, y.size)
    H = y.max() + 0.5
    shifted = np.mod(x + 20 / 3, 20.0)
    psi, moved = bond_order(x, y, 20.0, H), bond_order(shifted, y, 20.0, H)
    assert np.abs(moved - psi).max() < GRAIN_TOL
    assert np.abs(psi - psi6(x, y, 20.0, H)).max() < GRAIN_TOL


def test_a_triangular_lattice_has_psi6_one_and_its_bottom_row_one_third():
    """Every interior grain of a triangular lattice has |psi_6,i| = 1; a grain of the bottom
    row, counted too (no wall gap), has 4 neighbours at a (angles 0, 60, 120, 180 degrees) and
    two of those at sqrt(3) a (30, 90 or 150 degrees, each exp(6 i theta) = -1): psi_6 = 1/3.
    Were y periodic, the top row would stand in for the missing ones and give 1. (Both to
    single precision, 1e-4.)"""
    a = 1.1
    x, y = hex_lattice(20, 20, a, 0.5 * a)
    H = y.max() + 0.5 * a
    assert np.abs(np.abs(bond_order(x, y, 20 * a, H)) - 1).max() < GRAIN_TOL
    everyone = bond_order(x, y, 20 * a, H, wall_gap=-1.0)
    bottom = np.isclose(y, y.min())
    assert bottom.sum() == 20
    assert np.abs(everyone[bottom] - 1 / 3).max() < GRAIN_TOL


def test_too_few_grains_and_too_narrow_a_box_are_refused():
    """psi_6 needs 7 grains or more, and a box wider than twice the sixth-neighbour distance
    (else a neighbour could count twice through the periodic boundary): either gets an error
    naming the value and what is allowed."""
    with pytest.raises(ValueError, match="more than 6 grains, got 5"):
        bond_order(np.arange(5.0), np.full(5, 5.0), 10.0, 10.0)
    x, y = hex_lattice(3, 20, 1.0, 0.5)
    with pytest.raises(ValueError, match=r"Lx = 3\.0: .*allowed is Lx above"):
        bond_order(x, y, 3.0, y.max() + 0.5)


def test_grains_on_the_wall_gap_are_out_and_six_grains_are_too_few():
    """Only grains strictly farther than wall_gap from the wall and the indenter carry psi_6
    (rows at y = 2 and y = H - 2 = 9 are out); none left gives an empty complex array; six
    grains are refused (a grain needs six others), naming the count."""
    x, y = np.meshgrid(np.arange(12.0), np.arange(1.0, 11.0))
    x, y = x.ravel(), y.ravel()
    psi = bond_order(x, y, 12.0, 11.0, wall_gap=2.0)
    assert psi.size == 12 * 6 and psi.dtype == complex
    none = bond_order(x, y, 12.0, 2.0)
    assert none.size == 0 and none.dtype == complex
    with pytest.raises(ValueError) as err:
        bond_order(np.arange(6.0), np.full(6, 5.0), 12.0, 10.0)
    assert str(err.value) == "psi_6 needs more than 6 grains, got 6"


def test_a_box_of_twice_the_sixth_neighbour_distance_is_refused_and_a_wider_one_taken():
    """Two rows of grains spaced 1, 3 apart: at L_x = 6 a grain's neighbours lie at 1, 1, 2, 2,
    3 (in x) and 3 (above or below), so the 6th is L_x / 2 away: refused, word for word; at
    L_x = 7 the 6th is still 3, below 3.5, and psi_6 is computed."""

    def rows(n):
        return np.tile(np.arange(float(n)), 2), np.repeat([5.0, 8.0], n)

    with pytest.raises(ValueError) as err:
        bond_order(*rows(6), 6.0, 13.0)
    assert str(err.value) == (
        "Lx = 6.0: a grain's 6th neighbour is 3 away, at least Lx / 2, so one neighbour could count"
        " twice (through the periodic boundary); allowed is Lx above 6"
    )
    assert bond_order(*rows(7), 7.0, 13.0).size == 14
