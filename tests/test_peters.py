"""The Peters et al. (2005) chains (``analyse.peters``) on hand-built packings: each test
states the rule of the definition it checks (principal stress, the mean-compression
threshold, the alignment of principal axes with branch vectors, the fewest grains)."""

from __future__ import annotations

import numpy as np
import pytest

from forcechains.analyse.peters import (
    chain_orientation,
    highly_stressed,
    peters_chains,
    principal_compression,
)

LX = 100.0
TIE = 1e-3
#: Peters et al.'s values, the schema's defaults (test_defaults_are_peters_values).
PETERS_TOLERANCE, PETERS_MIN_LENGTH = 45.0, 3


def uniaxial(p: float, angle_deg: float, lateral: float = 0.0) -> tuple[float, float, float]:
    """(sxx, syy, sxy), tension positive, of a compression p along the axis at ``angle_deg``
    from x, and ``lateral`` (compression) normal to it."""
    t = np.radians(angle_deg)
    u, v = np.array([np.cos(t), np.sin(t)]), np.array([-np.sin(t), np.cos(t)])
    s = -p * np.outer(u, u) - lateral * np.outer(v, v)
    return s[0, 0], s[1, 1], s[0, 1]


class Packing:
    """Grains added one by one, with their stress and the contacts between them."""

    def __init__(self, Lx: float = LX):
        self.Lx = Lx
        self.xy, self.stress, self.pairs = [], [], []

    def grain(self, x: float, y: float, stress) -> int:
        self.xy.append((x, y))
        self.stress.append(stress)
        return len(self.xy)  # ids from 1

    def contact(self, i: int, j: int, force: float = 10.0) -> None:
        self.pairs.append((i, j, force))

    def background(self, n: int = 10) -> None:
        """Isolated, weakly and isotropically compressed grains far away: they pull the mean down."""
        for k in range(n):
            self.grain(50.0 + 2.0 * k, 50.0, (-1.0, -1.0, 0.0))

    def chains(self, **kw):
        xy, s = np.array(self.xy), np.array(self.stress)
        pi, pj, f = (np.array(c) for c in zip(*self.pairs, strict=True)) if self.pairs else ([], [], [])
        ids = np.arange(1, len(xy) + 1)
        kw = {"tie_tol": TIE, "tolerance": PETERS_TOLERANCE, "min_length": PETERS_MIN_LENGTH} | kw
        return peters_chains(ids, xy[:, 0], xy[:, 1], s[:, 0], s[:, 1], s[:, 2], pi, pj, f, self.Lx, **kw)


VERTICAL = uniaxial(10.0, 90.0, 1.0)


def column(pk: Packing, n: int, x0: float = 0.0, stress=VERTICAL) -> list[int]:
    ids = [pk.grain(x0, float(k), stress) for k in range(n)]
    for a, b in zip(ids, ids[1:], strict=False):
        pk.contact(a, b)
    return ids


def test_principal_compression_of_a_rotated_uniaxial_load():
    """The most compressive principal stress of R diag(-p, -q) R^T is p along the rotated
    axis, for every angle (the eigen-decomposition of a symmetric tensor)."""
    for angle in (0.0, 17.0, 45.0, 90.0, 133.0):
        sxx, syy, sxy = uniaxial(7.0, angle, 2.0)
        c, n, iso = principal_compression([sxx], [syy], [sxy], TIE)
        t = np.radians(angle)
        assert c[0] == pytest.approx(7.0, rel=1e-12)
        assert abs(n[0] @ [np.cos(t), np.sin(t)]) == pytest.approx(1.0, abs=1e-12)
        assert not iso[0]


def test_a_grain_in_tension_has_no_compression_and_an_isotropic_one_no_axis():
    """c = max(-lambda_min, 0): 0 for a grain in pure tension; equal principal stresses make
    the tensor isotropic (every direction principal)."""
    c, _, iso = principal_compression([1.0, -3.0, 2.0], [5.0, -3.0, -1.0], [0.0, 0.0, 0.0], TIE)
    assert c.tolist() == [0.0, 3.0, 1.0]
    assert iso.tolist() == [False, True, False]


def test_straight_column_is_one_vertical_chain():
    """Highly stressed grains in contact along their common principal axis form one chain;
    its long axis is the load axis (0 degrees)."""
    pk = Packing()
    col = column(pk, 5)
    pk.background()
    res = pk.chains()
    assert res.n_chains == 1
    assert res.chain_sizes == [5]
    assert sorted(res.graph.nodes) == col
    assert res.N_F == pytest.approx(5 / 15)
    assert res.orientations[0] == pytest.approx(0.0, abs=1e-9)


def test_bend_beyond_the_tolerance_splits_the_chain():
    """At a 90 degree bend the corner grain's axis is normal to the branch on: two chains of
    3 (vertical and horizontal); at a tolerance of 90 degrees every branch aligns: one."""
    pk = Packing()
    a, b, c = column(pk, 3)
    horizontal = uniaxial(10.0, 0.0, 1.0)
    d, e, f = (pk.grain(float(k), 2.0, horizontal) for k in (1, 2, 3))
    for p, q in ((c, d), (d, e), (e, f)):
        pk.contact(p, q)
    pk.background()
    res = pk.chains()
    assert res.chain_sizes == [3, 3]
    assert sorted(res.orientations) == pytest.approx([0.0, 90.0], abs=1e-9)
    assert not res.graph.has_edge(c, d)
    assert pk.chains(tolerance=90.0).chain_sizes == [6]


def test_bend_within_the_tolerance_keeps_one_chain_and_min_length_counts_grains():
    """A 30 degree turn is inside 45 degrees (one chain of 3) and outside 20 (a pair is left,
    below the fewest grains); min_length 4 drops the chain of 3."""
    pk = Packing()
    a, b = column(pk, 2)
    turn = uniaxial(10.0, 60.0, 1.0)  # its axis points along the turned branch
    c = pk.grain(np.cos(np.radians(60.0)), 1.0 + np.sin(np.radians(60.0)), turn)
    pk.contact(b, c)
    pk.background()
    assert pk.chains().chain_sizes == [3]
    assert pk.chains(tolerance=20.0).chain_sizes == []
    assert pk.chains(min_length=4).n_chains == 0
    assert pk.chains(min_length=2, tolerance=20.0).chain_sizes == [2]


def test_a_branch_is_one_chain():
    """A stem that forks at +-30 degrees: every link aligned within 45 degrees, the
    branched component is one chain of all 7 grains."""
    pk = Packing()
    stem = column(pk, 3)
    top = stem[-1]
    for side in (-1.0, 1.0):
        angle = 90.0 - side * 30.0
        u = np.array([np.cos(np.radians(angle)), np.sin(np.radians(angle))])
        prev = top
        for k in (1, 2):
            x, y = np.array([0.0, 2.0]) + k * u
            g = pk.grain(float(x), float(y), uniaxial(10.0, angle, 1.0))
            pk.contact(prev, g)
            prev = g
    pk.background()
    res = pk.chains()
    assert res.chain_sizes == [7]
    assert res.graph.degree(top) == 3


def test_uniform_lattice_under_uniaxial_load_has_no_chain():
    """Every grain of a loaded triangular lattice carries the same stress, to the precision of
    an equilibrium (1e-6 here): all tie with the mean, none exceeds it by the tie margin,
    N_F = 0; without the margin that round-off alone makes chains."""
    rows, sites = 6, 8
    pk = Packing(Lx=float(sites))
    index = {}
    noise = iter(np.random.default_rng(3).uniform(-1e-6, 1e-6, rows * sites))
    for r in range(rows):
        for s in range(sites):
            x = (s + 0.5 * (r % 2)) % sites
            index[r, s] = pk.grain(x, r * np.sqrt(3) / 2, uniaxial(2.0 * (1 + next(noise)), 90.0, 1.0))
    for r in range(rows):
        for s in range(sites):
            pk.contact(index[r, s], index[r, (s + 1) % sites], 1.0)
            if r + 1 < rows:
                pk.contact(index[r, s], index[r + 1, s], 2.0)
                pk.contact(index[r, s], index[r + 1, (s + (1 if r % 2 else -1)) % sites], 2.0)
    res = pk.chains()
    assert res.N_F == 0.0 and res.n_chains == 0
    assert pk.chains(tie_tol=0.0).N_F > 0.0


def test_a_grain_in_tension_is_never_a_node():
    """A tensile grain in the middle of a loaded column (c = 0) cuts it into two chains."""
    pk = Packing()
    col = column(pk, 7)
    pk.stress[col[3] - 1] = (1.0, 5.0, 0.0)
    pk.background()
    res = pk.chains()
    assert col[3] not in res.graph
    assert res.chain_sizes == [3, 3]


def test_a_cohesive_bond_is_not_a_contact():
    """Grains held only by cohesion (attractive force) do not touch: the link is not a
    contact, so an aligned column joined by one breaks there."""
    pk = Packing()
    col = column(pk, 6)
    pk.pairs[2] = (col[2], col[3], -3.0)
    pk.background()
    assert pk.chains().chain_sizes == [3, 3]


def test_chain_across_the_periodic_boundary_is_the_same_chain():
    """Translation invariance in x: a column tilted across x = Lx is found and oriented as
    the same column away from the boundary (minimum image of branches, unwrapped centres)."""

    def tilted(x0: float):
        pk = Packing()
        stress = uniaxial(10.0, 80.0, 1.0)
        u = np.array([np.cos(np.radians(80.0)), np.sin(np.radians(80.0))])
        ids = [pk.grain(float((x0 + k * u[0]) % LX), float(k * u[1]), stress) for k in range(6)]
        for a, b in zip(ids, ids[1:], strict=False):
            pk.contact(a, b)
        pk.background()
        return pk.chains()

    inside, across = tilted(10.0), tilted(LX - 0.3)
    assert inside.chain_sizes == across.chain_sizes == [6]
    assert inside.orientations == pytest.approx(across.orientations, abs=1e-9)
    assert inside.orientations[0] == pytest.approx(10.0, abs=1e-9)


def test_chain_orientation_of_a_horizontal_run():
    """The long axis of centres on a horizontal line is 90 degrees from the load axis."""
    import networkx as nx

    g = nx.path_graph([1, 2, 3])
    xy = {1: (0.0, 1.0), 2: (1.0, 1.0), 3: (2.0, 1.0)}
    assert chain_orientation(g, {1, 2, 3}, xy, LX) == pytest.approx(90.0)


def test_unloaded_packing_and_bad_parameters_are_refused_by_name():
    """No compressed grain: no mean to exceed; a tolerance outside 0-90 degrees and a length
    below 1 are refused, each message naming the parameter, its value and what is allowed."""
    with pytest.raises(ValueError, match=r"mean compressive principal stress = 0\.0: no grain is compressed"):
        highly_stressed(np.zeros(4), TIE)
    pk = Packing()
    column(pk, 3)
    with pytest.raises(ValueError, match=r"tolerance = 95\.0: allowed is an angle in degrees from 0 to 90"):
        pk.chains(tolerance=95.0)
    with pytest.raises(ValueError, match=r"min_length = 0: allowed is an integer >= 1"):
        pk.chains(min_length=0)


def test_defaults_are_peters_values():
    """The config's defaults are Peters et al.'s: a tolerance of 45 degrees and chains of at
    least 3 grains."""
    from tests.conftest import analysis

    a = analysis()
    assert (
        (a["peters_tolerance"], a["peters_min_length"]) == (PETERS_TOLERANCE, PETERS_MIN_LENGTH) == (45.0, 3)
    )


def test_an_isotropic_grain_aligns_with_every_branch():
    """Equal principal stresses make every direction principal: a corner grain under
    isotropic compression links both arms of a 90 degree bend into one chain."""
    pk = Packing()
    a, b, c = column(pk, 3)
    pk.stress[c - 1] = (-10.0, -10.0, 0.0)
    d, e = (pk.grain(float(k), 2.0, uniaxial(10.0, 0.0, 1.0)) for k in (1, 2))
    pk.contact(c, d)
    pk.contact(d, e)
    pk.background()
    assert pk.chains().chain_sizes == [5]


def test_a_larger_tolerance_never_loses_a_chain_grain():
    """Links at tolerance t are links at any t' > t, so the grains in chains only grow with
    the tolerance (random packings: random stresses and contacts)."""
    rng = np.random.default_rng(7)
    for _ in range(20):
        pk = Packing(Lx=10.0)
        n = 40
        for _ in range(n):
            pk.grain(
                *rng.uniform(0, 10, 2), uniaxial(rng.uniform(0, 10), rng.uniform(0, 180), rng.uniform(0, 2))
            )
        for _ in range(80):
            i, j = rng.choice(np.arange(1, n + 1), 2, replace=False)
            pk.contact(int(i), int(j), float(rng.uniform(-1, 5)))
        nodes = [set(pk.chains(tolerance=t).graph.nodes) for t in (0.0, 20.0, 45.0, 70.0, 90.0)]
        assert all(lo <= hi for lo, hi in zip(nodes, nodes[1:], strict=False))


def test_a_link_needs_both_grains_highly_stressed():
    """Peters' rule 3 links two *highly stressed* grains: a weakly compressed grain aligned
    with the top of a column touches it and stays out of the chain."""
    pk = Packing()
    col = column(pk, 4)
    weak = pk.grain(0.0, 4.0, uniaxial(1.0, 90.0, 0.1))  # below the mean, same axis
    pk.contact(col[-1], weak)
    pk.background()
    res = pk.chains()
    assert res.chain_sizes == [4] and weak not in res.graph
    assert res.N_F == pytest.approx(4 / 15)


def test_the_network_carries_each_grains_compression_and_each_links_force():
    """The chain network (the figure and the graphml read it): a node's ``c`` is its grain's
    compressive principal stress, an edge's ``force`` its contact's normal force; the result
    keeps every grain's compression and principal axis."""
    pk = Packing()
    col = column(pk, 3)
    pk.pairs[1] = (col[1], col[2], 7.5)
    pk.background()
    res = pk.chains()
    assert res.graph.nodes[col[0]]["c"] == pytest.approx(10.0, rel=1e-12)
    assert res.graph.edges[col[1], col[2]]["force"] == 7.5
    assert res.graph.edges[col[0], col[1]]["force"] == 10.0
    assert res.compression.shape == (13,) and res.compression[-1] == pytest.approx(1.0)
    assert res.direction.shape == (13, 2)
    assert abs(res.direction[0] @ [0.0, 1.0]) == pytest.approx(1.0, abs=1e-12)


def test_chains_are_listed_largest_first_then_by_smallest_id():
    """chain_sizes and orientations list the chains by size, largest first (ties: the chain
    with the smallest grain id first)."""
    pk = Packing()
    column(pk, 3, x0=0.0)  # ids 1-3: the smaller chain has the smaller ids
    column(pk, 5, x0=20.0)
    tilted = [pk.grain(40.0 + 0.5 * k, float(k), uniaxial(10.0, 63.43494882292201, 1.0)) for k in range(3)]
    for a, b in zip(tilted, tilted[1:], strict=False):
        pk.contact(a, b)
    pk.background()
    res = pk.chains()
    assert res.chain_sizes == [5, 3, 3]
    assert res.orientations == pytest.approx([0.0, 0.0, 26.56505117707799], abs=1e-9)


def test_a_strong_grain_outside_every_chain_is_not_counted():
    """N_F counts grains in chains only: a highly stressed grain with no aligned link is no
    chain of 3 (min_length 3) and adds nothing; with min_length 1 it is a chain of its own."""
    pk = Packing()
    col = column(pk, 5)
    lone = pk.grain(30.0, 0.0, VERTICAL)
    pk.background()
    res = pk.chains()
    assert sorted(res.graph.nodes) == col and res.N_F == pytest.approx(5 / 16)
    single = pk.chains(min_length=1)
    assert single.chain_sizes == [5, 1] and lone in single.graph
    assert pk.chains(min_length=2).chain_sizes == [5]


def test_alignment_is_an_angle_whatever_the_branch_length():
    """|n . b| >= cos(tolerance) |b| compares directions: the same 30 degree turn as in the
    unit-spaced test keeps or splits the chain alike at spacings 0.4 and 2.5."""
    for spacing in (0.4, 2.5):
        pk = Packing()
        a, b = (pk.grain(0.0, spacing * k, VERTICAL) for k in range(2))
        pk.contact(a, b)
        t = np.radians(60.0)
        c = pk.grain(spacing * np.cos(t), spacing * (1.0 + np.sin(t)), uniaxial(10.0, 60.0, 1.0))
        pk.contact(b, c)
        pk.background()
        assert pk.chains().chain_sizes == [3], spacing
        assert pk.chains(tolerance=20.0).chain_sizes == [], spacing


def test_isotropy_is_relative_to_the_largest_principal_magnitude():
    """A tensor is isotropic when lambda_max - lambda_min (as 2 radius) is within tie_tol of
    its largest principal magnitude |centre| + radius: radius 0.01 about -10 ties at 1e-3
    (0.01 / 10.01 < 1e-3), radius 0.0101 does not; the zero tensor has every direction
    principal."""
    _, _, iso = principal_compression([-10.01, -10.0101, 0.0], [-9.99, -9.9899, 0.0], [0.0, 0.0, 0.0], TIE)
    assert iso.tolist() == [True, False, True]


def test_the_mean_compression_decides_whatever_its_size():
    """The threshold is the mean of c over all grains, at any scale: compressions 0.2, 0.4,
    0.9 (mean 0.5) make only the last highly stressed; an empty packing is refused."""
    assert highly_stressed(np.array([0.2, 0.4, 0.9]), TIE).tolist() == [False, False, True]
    with pytest.raises(ValueError, match=r"mean compressive principal stress = 0\.0"):
        highly_stressed(np.zeros(0), TIE)


def test_round_off_forces_and_cohesive_pairs_make_no_contact():
    """A contact is a repulsive force beyond round-off (ZERO_FORCE of the largest |F|): a
    column joined by a 1e-10-relative force breaks there; a packing whose pairs are all
    cohesive, all without force, or that has no pairs, has no chain."""
    pk = Packing()
    col = column(pk, 6)
    for k in range(len(pk.pairs)):
        pk.pairs[k] = (*pk.pairs[k][:2], 1.0e4)
    pk.pairs[2] = (col[2], col[3], 1.0e-6)
    pk.background()
    assert pk.chains().chain_sizes == [3, 3]
    pk.pairs = [(p, q, -2.0) for p, q, _ in pk.pairs]
    assert pk.chains().n_chains == 0
    pk.pairs = [(p, q, 0.0) for p, q, _ in pk.pairs]  # touching at r_rep exactly: no force
    assert pk.chains().n_chains == 0
    pk.pairs = []
    assert pk.chains().n_chains == 0


def column_across_y(angle: float, y0: float, Ly: float) -> Packing:
    """Six grains in contact along the axis at ``angle`` degrees from x, from (10, y0), each
    compressed along it, and the background, all wrapped into 0 <= y < Ly."""
    pk = Packing()
    stress = uniaxial(10.0, angle, 1.0)
    u = np.array([np.cos(np.radians(angle)), np.sin(np.radians(angle))])
    ids = [pk.grain(float(10.0 + k * u[0]), float((y0 + k * u[1]) % Ly), stress) for k in range(6)]
    for a, b in zip(ids, ids[1:], strict=False):
        pk.contact(a, b)
    pk.background()
    for k, (x, y) in enumerate(pk.xy[6:], start=6):
        pk.xy[k] = (x, y % Ly)
    return pk


def test_a_packing_periodic_in_y_links_across_its_y_boundary():
    """Translation invariance in y where the box is periodic in y (``Ly``): a column across
    y = Ly is found and oriented as the same column inside; read as bounded in y (no Ly),
    the wrapped branch spans the box and the chain's long axis is not the column's."""
    LY = 30.0

    def tilted(y0: float, Ly):
        return column_across_y(80.0, y0, LY).chains(Ly=Ly)

    inside, across = tilted(5.0, LY), tilted(LY - 2.5, LY)
    assert inside.chain_sizes == across.chain_sizes == [6]
    assert across.orientations == pytest.approx(inside.orientations, abs=1e-9)
    assert inside.orientations[0] == pytest.approx(10.0, abs=1e-9)
    assert abs(tilted(LY - 2.5, None).orientations[0] - 10.0) > 5.0


def test_parameters_at_their_bounds():
    """tolerance 90 and min_length 1 are allowed; 90.5 degrees is refused by name."""
    pk = Packing()
    column(pk, 3)
    pk.background()
    assert pk.chains(tolerance=90.0, min_length=1).chain_sizes == [3]
    with pytest.raises(ValueError, match=r"tolerance = 90\.5: allowed is an angle in degrees from 0 to 90"):
        pk.chains(tolerance=90.5)


def test_the_peters_reading_of_a_state_is_peters_chains_with_its_box():
    """chains_under a Peters reading of a state is peters_chains on the state's grains, pairs
    and box: a state periodic in y (attribute ``Ly``) links across its y boundary, and the
    column across it gets the orientation of the same column inside."""
    import xarray as xr

    from forcechains.analyse.readings import MODEL, chains_under

    LY = 30.0
    pk = column_across_y(80.0, LY - 2.5, LY)
    xy, s = np.array(pk.xy), np.array(pk.stress)
    pi, pj, f = (np.array(c) for c in zip(*pk.pairs, strict=True))
    grains = {"id": np.arange(1, len(xy) + 1), "x": xy[:, 0], "y": xy[:, 1]}
    grains |= {f"sigma_{k}": s[:, n] for n, k in enumerate(("xx", "yy", "xy"))}
    pairs = {"pair_i": pi, "pair_j": pj, "force": f}
    state = xr.Dataset(
        {**{k: ("particle", v) for k, v in grains.items()}, **{k: ("pair", v) for k, v in pairs.items()}},
        attrs={"Lx": LX, "Ly": LY},
    )
    reading = MODEL | {"definition": "peters", "tolerance": PETERS_TOLERANCE}
    res = chains_under(state, reading, min_size=4, tie_tol=TIE, min_length=PETERS_MIN_LENGTH)
    assert res.chain_sizes == [6] and res.orientations[0] == pytest.approx(10.0, abs=1e-9)
    assert res.N_F == pk.chains(Ly=LY).N_F


def test_a_branch_across_the_y_boundary_is_judged_by_its_image():
    """The alignment test reads a branch across y = Ly as its minimum image: a column at 30
    degrees across the boundary is one chain of 6 with Ly; read without Ly the crossing branch
    points along -y, 62 degrees off the column's axis, so the column splits."""
    LY = 30.0

    pk = column_across_y(30.0, LY - 1.2, LY)
    assert pk.chains(Ly=LY).chain_sizes == [6]
    assert pk.chains(Ly=None).chain_sizes == [3, 3]
