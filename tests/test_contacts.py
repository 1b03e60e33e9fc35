"""The contact number of the non-rattler grains (``contacts``): contacts are pairs with a
nonzero force and boundary touches; rattlers (fewer than d + 1 = 3 contacts in 2D) are
removed iteratively; on a packing real LAMMPS held at equilibrium the count obeys Maxwell's
bound for a rigid frictionless network, C_gg + C_b >= 2 N (2 degrees of freedom per grain)."""

import numpy as np
import pytest

from forcechains.analyse.contacts import MIN_CONTACTS, contact_number, contacts

H = 100.0  # the plate far above every grain unless a test puts one under it


def state(pairs, forces, y=None, radius=None, n=None, y_indenter=H):
    """Ids 1..n; grains at y = 10 (no boundary) unless given."""
    n = n or max(max(p) for p in pairs)
    y = np.full(n, 10.0) if y is None else np.asarray(y, dtype=float)
    radius = np.full(n, 0.5) if radius is None else np.asarray(radius, dtype=float)
    pi, pj = (np.array(v) for v in zip(*pairs, strict=True))
    return np.arange(1, n + 1), radius, y, y_indenter, pi, pj, np.asarray(forces, dtype=float)


def test_rattlers_are_removed_until_none_is_left():
    """A rigid core (grains 1, 2, 3, 6, every pair touching: 3 contacts each) with a tail
    3-4-5-7; grains 5 and 7 touch the wall. Pass 1: grain 4 (z = 2) and grain 7 (its bond
    to 5 and the wall: z = 2) go; grain 5 has 3 (4, 7, the wall) and stays. Pass 2: grain
    5 is left with the wall alone and goes. The core stays: Z = 3, rattler fraction 3/7.
    Counting once without recounting would keep grain 5 and count grain 3's bond to 4:
    Z = 16/5."""
    core = [(1, 2), (1, 3), (1, 6), (2, 3), (2, 6), (3, 6)]
    y = [10, 10, 10, 10, 0.4, 10, 0.4]
    args = state([*core, (3, 4), (4, 5), (5, 7)], [1.0] * 9, y=y)
    assert contacts(*args)[2].tolist() == [0, 0, 0, 0, 1, 0, 1]
    Z, rattlers = contact_number(*args)
    assert MIN_CONTACTS == 3
    assert Z == 3.0 and rattlers == pytest.approx(3 / 7)


def test_boundary_contacts_count_one_each_and_only_when_touching():
    """Grain 1 has two grain contacts and touches the wall (y = 0.49 < R = 0.5): z = 3, it
    stays; at y = R exactly it does not touch, has z = 2 and goes, and with it the rest of
    the triangle. The plate counts the same way (y_I - y < R)."""
    tri = [(1, 2), (1, 3), (2, 3)]
    on_wall = state(tri, [1.0] * 3, y=[0.49, 0.49, 0.49])
    assert contact_number(*on_wall) == (3.0, 0.0)
    assert contacts(*on_wall)[2].tolist() == [1, 1, 1]
    at_r = state(tri, [1.0] * 3, y=[0.5, 0.5, 0.5])
    Z, rattlers = contact_number(*at_r)
    assert np.isnan(Z) and rattlers == 1.0
    under_plate = state(tri, [1.0] * 3, y=[10, 10, 10], y_indenter=10.49)
    assert contacts(*under_plate)[2].tolist() == [1, 1, 1]
    both = state(tri, [1.0] * 3, y=[0.3, 0.3, 0.3], y_indenter=0.6)
    assert contacts(*both)[2].tolist() == [2, 2, 2]
    assert contact_number(*both) == (4.0, 0.0)


def test_attractive_pairs_are_contacts_and_round_off_forces_are_not():
    """The pair population of the chains: a pair held by cohesion (F = -5) is a contact,
    a force of 1e-12 of the largest is round-off (the lattice's horizontal pairs at
    r = r_rep) and is not. K4 with one bond attractive: every grain keeps z = 3; with that
    bond at round-off two grains fall to z = 2 and the rest follow."""
    k4 = [(1, 2), (1, 3), (1, 4), (2, 3), (2, 4), (3, 4)]
    assert contact_number(*state(k4, [1, 1, 1, 1, 1, -5.0])) == (3.0, 0.0)
    Z, rattlers = contact_number(*state(k4, [1, 1, 1, 1, 1, 1e-12]))
    assert np.isnan(Z) and rattlers == 1.0


@pytest.mark.parametrize("unit", [1e-3, 1.0, 1e3])
def test_round_off_is_judged_relative_to_the_largest_force(unit):
    """The round-off cut is relative (``ZERO_FORCE`` times the largest |F|), so the contacts
    do not depend on the unit of force: K4 with one bond at 1e-10 of the others is a rattler
    cascade in every unit, and at 1e-8 of them (above the cut) is held, z = 3 everywhere."""
    k4 = [(1, 2), (1, 3), (1, 4), (2, 3), (2, 4), (3, 4)]
    Z, rattlers = contact_number(*state(k4, [unit] * 5 + [1e-10 * unit]))
    assert np.isnan(Z) and rattlers == 1.0
    assert contact_number(*state(k4, [unit] * 5 + [1e-8 * unit])) == (3.0, 0.0)


def test_a_packing_lammps_held_obeys_maxwell_counting(fixture_state):
    """Maxwell: a rigid network of frictionless discs has at least as many contacts as
    degrees of freedom, C_gg + C_b >= 2 N_left, i.e. Z >= 4 - C_b / N_left, on the fixture
    (6 x 6, D_size 1, cohesive, equilibrium to 1e-6 of the load). A contact count that
    lost a pair or a boundary touch, or kept a rattler, would fall below it; Z is also at
    most the kissing number of discs of radius ratio 1.22 (7), and an isolated count
    per grain never exceeds the grains it can touch."""
    st = fixture_state
    args = (
        *(st[v].values for v in ("id", "radius", "y")),
        float(st.attrs["y_indenter"]),
        *(st[v].values for v in ("pair_i", "pair_j", "force")),
    )
    Z, rattlers = contact_number(*args)
    n = st.sizes["particle"]
    left = round(n * (1 - rattlers))
    assert 0 < left <= n
    boundary = contacts(*args)[2]
    assert Z >= 4 - boundary.sum() / left - 1e-12
    assert Z <= 7


def test_zero_forces_are_no_contacts_and_counts_are_integers():
    """A packing whose pair forces are all exactly zero has no grain-grain contact (0 is not
    above ZERO_FORCE times the largest, 0), so only the boundaries count; ``contacts`` returns
    row indices and boundary counts as integers, also when no pair touches."""
    k4 = [(1, 2), (1, 3), (1, 4), (2, 3), (2, 4), (3, 4)]
    a, b, boundary = contacts(*state(k4, [0.0] * 6))
    assert a.size == b.size == 0
    assert a.dtype.kind == b.dtype.kind == boundary.dtype.kind == "i"
    Z, rattlers = contact_number(*state(k4, [0.0] * 6))
    assert np.isnan(Z) and rattlers == 1.0
    a, b, boundary = contacts(*state(k4, [1.0] * 6))
    assert a.dtype.kind == b.dtype.kind == "i" and (a.tolist(), b.tolist()) == (
        [0, 0, 0, 1, 1, 2],
        [1, 2, 3, 2, 3, 3],
    )


def test_a_boundary_at_exactly_one_radius_is_no_contact():
    """A boundary contact is an overlap: the wall's and the plate's force K (R - d)_+ vanish at
    distance d = R, so a grain at exactly one radius from either has no contact with it, and
    one a hair closer has (R = 0.5, exact in binary)."""
    args = dict(radius=[0.5, 0.5, 0.5], n=3, y_indenter=2.0)
    _, _, boundary = contacts(*state([(1, 2)], [1.0], y=[0.5, 1.5, 1.0], **args))
    assert boundary.tolist() == [0, 0, 0]
    _, _, boundary = contacts(*state([(1, 2)], [1.0], y=[0.4999, 1.5001, 1.0], **args))
    assert boundary.tolist() == [1, 1, 0]


def test_no_grains_and_all_rattlers_give_nan_without_a_warning():
    """With no grain, and with every grain a rattler, Z is NaN; with no grain the rattler
    fraction is NaN too. Neither takes a mean of nothing (no numpy warning)."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        Z, rattlers = contact_number(np.array([], dtype=int), [], [], H, [], [], [])
        assert np.isnan(Z) and np.isnan(rattlers)
        Z, rattlers = contact_number(*state([(1, 2)], [1.0]))
        assert np.isnan(Z) and rattlers == 1.0
