"""The authors' prototype readings of the force-chain criteria (chains.py docstring): the node
threshold at the 60th percentile of compressive stress, the component cut, and the pair rows
of the edge mean, on hand-built cases whose answers differ between readings."""

import numpy as np
import pytest

from forcechains.analyse.chains import NODE_THRESHOLDS, PAIR_ROWS
from tests.conftest import model_chains


def ladder():
    """Ten grains 1..10 with compressive stress c_i = i (LAMMPS sign: sigma = -c), a path of
    strong pairs 1-2-...-10 (F = 10) and weak pairs i-(i+2) (F = 1): mean |F| = 98/17 = 5.8,
    so exactly the path's pairs are edges. Node sets: s > 1 (mean c 5.5) gives {6..10};
    compressive stress at or above its 60th percentile (6.4) gives {7..10}; the percentile
    of the signed sigma (the wrong sign) would give {1..4}."""
    ids = np.arange(1, 11)
    c = ids.astype(float)
    path = [(i, i + 1, 10.0) for i in range(1, 10)]
    weak = [(i, i + 2, 1.0) for i in range(1, 9)]
    pi, pj, f = (np.array(v) for v in zip(*(path + weak), strict=True))
    return ids, -c, pi, pj, f


def test_percentile_nodes_differ_from_mean_nodes_and_read_compression():
    ids, sigma, pi, pj, f = ladder()
    model = model_chains(ids, sigma, pi, pj, f)
    proto = model_chains(ids, sigma, pi, pj, f, node_threshold="percentile60")
    assert sorted(model.graph.nodes) == [6, 7, 8, 9, 10] and model.N_F == pytest.approx(0.5)
    assert sorted(proto.graph.nodes) == [7, 8, 9, 10] and proto.N_F == pytest.approx(0.4)
    # sign-free: the same stresses compression-positive give the same nodes
    again = model_chains(ids, -sigma, pi, pj, f, node_threshold="percentile60")
    assert sorted(again.graph.nodes) == [7, 8, 9, 10]
    assert NODE_THRESHOLDS[0] == "mean"


def test_percentile_is_at_or_above_and_a_tie_counts_as_at():
    """All grains at one stress to round-off (a perfect lattice's bulk): every grain is at
    the 60th percentile within the tie margin, so all are nodes; s > 1 picks none. Without
    the margin round-off alone decides which grains are nodes."""
    rng = np.random.default_rng(1)
    ids = np.arange(1, 11)
    sigma = -(1.0 + 1e-9 * rng.standard_normal(10))
    pi, pj = ids[:-1], ids[1:]
    f = np.full(9, 10.0)
    proto = model_chains(ids, sigma, pi, pj, f, node_threshold="percentile60")
    assert proto.n_nodes_before == 10
    assert model_chains(ids, sigma, pi, pj, f).n_nodes_before == 0
    literal = model_chains(ids, sigma, pi, pj, f, node_threshold="percentile60", tie_tol=0.0)
    assert 4 <= literal.n_nodes_before < 10


def paths(*sizes):
    """Disjoint paths of strong pairs (F = 10) with the given numbers of nodes, every grain
    a node (stress 2) and one weak grain per path (stress 0, F = 1 to its path's end), so
    that mean |F| < 10 and mean stress < 2."""
    ids, sigma, pairs, start = [], [], [], 1
    for n in sizes:
        ids += list(range(start, start + n + 1))
        sigma += [-2.0] * n + [0.0]
        pairs += [(k, k + 1, 10.0) for k in range(start, start + n - 1)]
        pairs += [(start + n - 1, start + n, 1.0)]
        start += n + 1
    pi, pj, f = (np.array(v) for v in zip(*pairs, strict=True))
    return np.array(ids), np.array(sigma), pi, pj, f


def test_prototype_cut_removes_components_of_up_to_25_nodes():
    """min_size 26 (the prototype's script, <= 25 removed) keeps only the 26-node path;
    min_size 4 (the paper's < 4, the prototype notebook's <= 3) keeps 4, 25 and 26 and
    drops 3."""
    ids, sigma, pi, pj, f = paths(3, 4, 25, 26)
    proto = model_chains(ids, sigma, pi, pj, f, min_size=26)
    model = model_chains(ids, sigma, pi, pj, f)
    assert proto.chain_sizes == [26] and proto.N_F == pytest.approx(26 / ids.size)
    assert model.chain_sizes == [26, 25, 4]


def test_every_pair_row_lowers_the_mean_and_makes_the_ties_edges():
    """A perfect-lattice-like case: every contact carries one force, so none exceeds the mean
    of the nonzero forces (no edge: N_F = 0). The prototype's mean is over every row of its
    pair dump, zero-force neighbours included: the mean falls to 5/8 of the force and every
    contact is an edge (N_F = 1; every grain is a node, at the percentile within the tie)."""
    ids = np.arange(1, 7)
    sigma = -np.array([1.0, 1.0, 1.0, 1.0, 1.0, 1.0])
    contact = [(1, 2), (2, 3), (3, 4), (4, 5), (5, 6)]
    gaps = [(1, 3), (2, 4), (3, 5)]  # neighbours within the prototype's 1.1 r_rep, F = 0
    pi = np.array([p[0] for p in contact + gaps])
    pj = np.array([p[1] for p in contact + gaps])
    f = np.r_[np.full(5, 10.0), np.zeros(3)]
    kw = dict(node_threshold="percentile60")
    assert model_chains(ids, sigma, pi, pj, f, **kw).N_F == 0.0
    every = model_chains(ids, sigma, pi, pj, f, pair_rows="all", **kw)
    assert every.N_F == 1.0 and every.graph.number_of_edges() == 5
    assert PAIR_ROWS == ("nonzero", "all")


def test_unknown_readings_are_refused():
    ids, sigma, pi, pj, f = ladder()
    with pytest.raises(ValueError, match="node_threshold"):
        model_chains(ids, sigma, pi, pj, f, node_threshold="median")
    with pytest.raises(ValueError, match="pair_rows"):
        model_chains(ids, sigma, pi, pj, f, pair_rows="some")


def state_of(x, y, radius, y_indenter, Lx=10.0, **attrs):
    """A minimal state (ids from 1) with the coordinates the readings read."""
    import xarray as xr

    n = len(x)
    return xr.Dataset(
        {"id": ("particle", np.arange(1, n + 1)), "x": ("particle", np.asarray(x, float)),
         "y": ("particle", np.asarray(y, float)), "radius": ("particle", np.asarray(radius, float))},
        attrs={"y_indenter": y_indenter, "Lx": Lx, **attrs},
    )  # fmt: skip


def test_boundary_rows_are_the_grains_touching_the_wall_or_the_indenter():
    """A grain touches the wall where y < R and the indenter where y_I - y < R (strictly: a
    gap of exactly R is no contact); grains in between are not boundary rows."""
    from forcechains.analyse.readings import boundary_rows

    y = [0.4, 0.5, 3.0, 9.5, 9.6]  # R 0.5, indenter at 10: ids 1 and 5 touch, 2 and 4 sit at R
    st = state_of([1.0, 2.0, 3.0, 4.0, 5.0], y, [0.5] * 5, 10.0)
    assert boundary_rows(st).tolist() == [1, 5]


def test_pairs_within_are_every_pair_closer_than_factor_r_rep_once():
    """pairs_within finds exactly the pairs a brute-force search finds (minimum image in x,
    distance strictly below factor (R_a + R_b)), each once, at any factor; none of none."""
    from forcechains.analyse.periodic import minimum_image
    from forcechains.analyse.readings import pairs_within

    rng = np.random.default_rng(11)
    x, y, R = rng.uniform(0, 8, 60), rng.uniform(0, 6, 60), rng.choice([0.45, 0.55], 60)
    cases = [(x, y, R, 8.0, f) for f in (1.0, 1.1, 1.7)] + [(5 * x, 5 * y, 5 * R, 40.0, 1.1)]  # R above 1 too
    for x, y, R, Lx, factor in cases:
        a, b = pairs_within(x, y, R, Lx, factor)
        got = {frozenset((int(i), int(j))) for i, j in zip(a, b, strict=True)}
        assert len(got) == a.size
        d = np.hypot(minimum_image(x[:, None] - x[None, :], Lx), y[:, None] - y[None, :])
        close = d < factor * (R[:, None] + R[None, :])
        want = {frozenset((i, j)) for i, j in zip(*np.nonzero(np.triu(close, 1)), strict=True)}
        assert got == want, factor
    a, b = pairs_within([0.0, 2.0], [1.0, 1.0], [0.5, 0.5], 8.0, 2.0)  # exactly 2 (R_a + R_b)
    assert a.size == b.size == 0
    assert pairs_within([], [], [], 8.0, 1.1)[0].size == 0


def test_reading_labels_name_every_choice_once():
    """The dataset's reading coordinate: every reading's label is distinct and names its
    choices (the model's three, then each extra choice, comma separated)."""
    from forcechains.analyse.readings import MODEL, all_readings, label

    labels = [label(r) for r in all_readings()]
    assert len(set(labels)) == len(labels)
    assert label(MODEL | {"node_threshold": "percentile60", "min_size": 26}) == (
        "magnitude, boundary included, sigma, nodes at or above the 60th percentile,"
        " components of <= 25 removed"
    )
