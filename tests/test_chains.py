"""Force-chain criteria (docs/model.md "Force chains") on hand-built systems."""

import numpy as np
import pytest

from forcechains.analyse.chains import normalized_stress
from tests.conftest import model_chains


def chain_system():
    """Ten grains. Grains 1-5 carry twice the mean stress in a path 1-2-3-4-5 of strong
    pairs; grains 6-7 are a strong pair of nodes (component of 2: removed); 8-10 are
    weak (s < 1). Stresses are negative (LAMMPS: compression)."""
    ids = np.arange(1, 11)
    sigma = -np.array([2, 2, 2, 2, 2, 2, 2, 0.1, 0.1, 0.1])  # mean -1.43
    pairs = [(1, 2, 10), (2, 3, 10), (3, 4, 10), (4, 5, 10), (6, 7, 10), (5, 6, 0.1), (8, 9, 1), (9, 10, 1)]
    pi, pj, f = (np.array(c) for c in zip(*pairs, strict=True))
    return ids, sigma, pi, pj, f.astype(float)


def test_counted_by_hand():
    res = model_chains(*chain_system())
    # mean |F| = (5 x 10 + 0.1 + 2 x 1) / 8 = 52.1 / 8 = 6.51: the five pairs with F = 10 are
    # edges (6-7 among them, a component of 2: removed); 5-6 (0.1) is not.
    assert res.n_nodes_before == 7
    assert res.n_chains == 1 and res.chain_sizes == [5]
    assert res.N_F == pytest.approx(5 / 10)


def test_fewer_than_four_nodes_removed():
    ids, sigma, pi, pj, f = chain_system()
    res = model_chains(ids, sigma, pi[1:], pj[1:], f[1:])  # drop edge 1-2: path 2-3-4-5 of 4 stays
    assert res.chain_sizes == [4]
    res = model_chains(ids, sigma, pi[2:], pj[2:], f[2:])  # path 3-4-5 of 3 nodes: removed
    assert res.N_F == 0.0 and res.n_chains == 0


def test_signed_reading_attractive_pairs_lower_the_mean_and_never_form_edges():
    """Signed mean (option): attractive pairs lower the mean and never pass it."""
    ids = np.arange(1, 6)
    sigma = -np.array([2.0, 2.0, 2.0, 2.0, 0.0])
    pi = np.array([1, 2, 3, 1])
    pj = np.array([2, 3, 4, 4])
    f = np.array([1.0, 1.0, 1.0, -9.0])  # mean = -1.5: every repulsive pair passes
    res = model_chains(ids, sigma, pi, pj, f, edge_mean="signed")
    assert res.chain_sizes == [4]
    assert not res.graph.has_edge(1, 4)
    # with the attractive pair omitted the mean is 1.0 and no edge passes (ties)
    res2 = model_chains(ids, sigma, pi[:3], pj[:3], f[:3], edge_mean="signed")
    assert res2.N_F == 0.0


def test_magnitude_reading_is_the_default_and_weighs_attraction_by_its_size():
    """|F| against mean |F| (docs/model.md, the paper's "magnitude"): the strong attractive
    pair 1-4 (|F| = 9 against mean |F| = 3) is the only edge; the weak repulsive ones are
    not. Components: {1, 4} of 2 nodes, removed: N_F = 0, where the signed reading keeps the
    path 1-2-3-4 (N_F = 0.8)."""
    ids = np.arange(1, 6)
    sigma = -np.array([2.0, 2.0, 2.0, 2.0, 0.0])
    pi, pj = np.array([1, 2, 3, 1]), np.array([2, 3, 4, 4])
    f = np.array([1.0, 1.0, 1.0, -9.0])
    res = model_chains(ids, sigma, pi, pj, f)
    assert res.graph_before.number_of_edges() == 1 and res.graph_before.has_edge(1, 4)
    assert res.N_F == 0.0
    assert model_chains(ids, sigma, pi, pj, f, edge_mean="signed").N_F == pytest.approx(0.8)


def test_zero_force_pairs_are_not_in_the_population():
    """The pair population is the pairs with nonzero force (docs/model.md): pairs inside the
    cutoff with F = 0 (the kink at r_rep, round-off ~1e-13 of a cohesive coefficient) are
    left out of the edge mean, under every reading, so N_F has no jump from how many such
    pairs the cutoff happens to list.

    Nodes 1-4 (s = 2 / 1.05 = 1.90; grains 5-8 at s = 0.095) on a path 1-2-3-4 with F = 10,
    10, 4, and weak pairs 5-6, 7-8 with F = 1. Without the zero pairs: mean |F| = 26 / 5 =
    5.2, so 3-4 (4) is no edge, {1, 2, 3} is removed, N_F = 0. Counting the three zero
    pairs: mean 26 / 8 = 3.25 < 4, the path of 4 stays and N_F would be 4 / 8 (the signed
    mean likewise; the repulsive mean would count 3e-13 as a repulsive pair: 26 / 6 = 4.33)."""
    ids = np.arange(1, 9)
    sigma = -np.array([2, 2, 2, 2, 0.1, 0.1, 0.1, 0.1])  # mean -8.4 / 8 = -1.05
    pi, pj = np.array([1, 2, 3, 5, 7]), np.array([2, 3, 4, 6, 8])
    f = np.array([10.0, 10.0, 4.0, 1.0, 1.0])
    zi, zj, zeros = np.array([5, 6, 5]), np.array([7, 8, 8]), np.array([0.0, 3e-13, -2e-13])
    for reading in ("magnitude", "signed", "repulsive"):
        base = model_chains(ids, sigma, pi, pj, f, edge_mean=reading)
        assert base.n_nodes_before == 4 and base.N_F == 0.0, reading
        more = model_chains(
            ids,
            sigma,
            np.concatenate([pi, zi]),
            np.concatenate([pj, zj]),
            np.concatenate([f, zeros]),
            edge_mean=reading,
        )
        assert more.N_F == 0.0 and more.graph_before.number_of_edges() == 2, reading


def test_uniform_lattice_has_no_chains():
    """All stresses and forces equal (to round-off) on a 30 x 30 grid: nothing exceeds
    its mean, N_F = 0. The literal criterion (tie_tol = 0) lets round-off make chains."""
    rng = np.random.default_rng(0)
    n = 30
    ids = np.arange(n * n) + 1
    grid = ids.reshape(n, n)
    pi = np.concatenate([grid[:, :-1].ravel(), grid[:-1, :].ravel()])
    pj = np.concatenate([grid[:, 1:].ravel(), grid[1:, :].ravel()])
    sigma = -1.0 * (1 + 1e-9 * rng.standard_normal(ids.size))
    f = 2.3 * (1 + 1e-9 * rng.standard_normal(pi.size))
    assert model_chains(ids, sigma, pi, pj, f).N_F == 0.0
    assert model_chains(ids, sigma, pi, pj, f, tie_tol=0.0).N_F > 0.0


def test_tension_gives_negative_normalized_stress():
    """s_i = sigma_yy,i / mean_j sigma_yy,j (docs/model.md), sign-free: stresses -3, -2, +1
    (tension positive) have mean -4/3, so s = 9/4, 3/2 and -3/4: the grain in tension is
    below zero, and the same s comes from the compression-positive convention (3, 2, -1).
    A vanishing mean stress cannot normalize and is refused."""
    s = normalized_stress(np.array([-3.0, -2.0, 1.0]))
    assert s == pytest.approx([2.25, 1.5, -0.75], rel=1e-15)
    assert normalized_stress(np.array([3.0, 2.0, -1.0])) == pytest.approx([2.25, 1.5, -0.75], rel=1e-15)
    with pytest.raises(ValueError, match="mean sigma_yy"):
        normalized_stress(np.zeros(3))


def test_edge_mean_repulsive_ignores_attractive_pairs():
    """With edge_mean = repulsive the threshold is the mean of repulsive pairs only."""
    ids = np.arange(1, 6)
    sigma = -np.array([2.0, 2.0, 2.0, 2.0, 0.0])
    pi, pj = np.array([1, 2, 3, 1]), np.array([2, 3, 4, 4])
    f = np.array([1.0, 1.0, 1.0, -9.0])
    assert model_chains(ids, sigma, pi, pj, f, edge_mean="signed").N_F == pytest.approx(0.8)
    assert model_chains(ids, sigma, pi, pj, f, edge_mean="repulsive").N_F == 0.0  # 1.0 is not above 1.0
    with pytest.raises(ValueError, match="edge_mean"):
        model_chains(ids, sigma, pi, pj, f, edge_mean="median")


def test_excluded_grains_are_no_nodes_but_count_in_the_mean_and_the_total():
    """``exclude`` (the reading without the boundary rows): an excluded grain cannot be a node,
    but still counts in the mean stress and in the number of grains. On the ten-grain system:
    excluding grain 3 cuts the path 1-2-3-4-5 into {1, 2} and {4, 5}, both removed (N_F = 0);
    excluding grain 1 leaves the path 2-3-4-5 of 4 (N_F = 4 / 10). s is unchanged either way;
    no exclusion (None) is the plain criterion."""
    ids, sigma, pi, pj, f = chain_system()
    plain = model_chains(ids, sigma, pi, pj, f)
    assert model_chains(ids, sigma, pi, pj, f, exclude=None).N_F == plain.N_F == pytest.approx(0.5)
    cut = model_chains(ids, sigma, pi, pj, f, exclude=np.array([3]))
    assert cut.N_F == 0.0 and cut.n_nodes_before == 6 and 3 not in cut.graph_before
    end = model_chains(ids, sigma, pi, pj, f, exclude=np.array([1]))
    assert end.N_F == pytest.approx(4 / 10) and sorted(end.graph.nodes) == [2, 3, 4, 5]
    assert end.n_nodes_before == 6
    assert end.normalized_stress == pytest.approx(plain.normalized_stress, rel=0, abs=0)
    # a weak grain excluded changes nothing: it was no node
    assert model_chains(ids, sigma, pi, pj, f, exclude=np.array([8, 9])).N_F == plain.N_F


def test_the_network_carries_each_nodes_stress_and_each_edges_signed_force():
    """The graph (graphml, the network figure) holds s_i on every node and the pair's signed
    force on every edge: the values the criterion judged."""
    ids = np.arange(1, 6)
    sigma = -np.array([2.0, 2.0, 2.0, 2.0, 0.0])
    pi, pj = np.array([1, 2, 3, 1]), np.array([2, 3, 4, 4])
    f = np.array([3.0, 4.0, 5.0, -9.0])
    res = model_chains(ids, sigma, pi, pj, f, edge_mean="signed")  # mean 0.75: three edges
    s = res.normalized_stress
    assert s == pytest.approx([1.25, 1.25, 1.25, 1.25, 0.0])
    assert {n: d["s"] for n, d in res.graph.nodes(data=True)} == {
        k: pytest.approx(1.25) for k in (1, 2, 3, 4)
    }
    assert {(a, b): d["force"] for a, b, d in res.graph.edges(data=True)} == {
        (1, 2): 3.0,
        (2, 3): 4.0,
        (3, 4): 5.0,
    }
    # magnitude: mean |F| 5.25, only the attractive pair 1-4 is an edge, and it keeps its sign
    mag = model_chains(ids, sigma, pi, pj, f)
    assert dict(mag.graph_before.edges.items()) == {(1, 4): {"force": -9.0}}


def test_each_reading_weighs_and_averages_its_own_population():
    """edge_threshold: magnitude weighs |F| against mean |F|; signed weighs F against mean F;
    repulsive weighs F against the mean over F > 0 only (zero and attractive forces are not
    repulsive). Forces 0.5, 2, 4, 0, -1: means 1.5, 1.1 and 6.5 / 3. A population with no
    repulsive pair has an infinite threshold (no edge)."""
    from forcechains.analyse.chains import edge_threshold

    f = np.array([0.5, 2.0, 4.0, 0.0, -1.0])
    w, m = edge_threshold(f, "magnitude")
    assert w.tolist() == [0.5, 2.0, 4.0, 0.0, 1.0] and m == pytest.approx(1.5)
    w, m = edge_threshold(f, "signed")
    assert w.tolist() == f.tolist() and m == pytest.approx(1.1)
    w, m = edge_threshold(f, "repulsive")
    assert w.tolist() == f.tolist() and m == pytest.approx(6.5 / 3)
    assert edge_threshold(np.array([-1.0, 0.0]), "repulsive")[1] == np.inf
    assert edge_threshold(np.array([]), "magnitude")[1] == np.inf


def test_bad_readings_are_refused_naming_the_key_the_value_and_the_choices():
    """A reading outside its choices is refused with a message naming the key, the value
    given and every allowed value, for edge_mean, node_threshold and pair_rows."""
    from forcechains.analyse.chains import EDGE_MEANS, NODE_THRESHOLDS, PAIR_ROWS

    ids, sigma, pi, pj, f = chain_system()
    for key, allowed in (
        ("edge_mean", EDGE_MEANS),
        ("node_threshold", NODE_THRESHOLDS),
        ("pair_rows", PAIR_ROWS),
    ):
        with pytest.raises(ValueError) as err:
            model_chains(ids, sigma, pi, pj, f, **{key: "median"})
        assert str(err.value) == f"{key} = 'median': allowed are {list(allowed)}"
    with pytest.raises(ValueError) as err:
        normalized_stress(np.array([1.0, -1.0]))
    assert str(err.value) == "mean sigma_yy = 0.0: cannot normalize stresses (is the packing loaded?)"


@pytest.mark.parametrize("unit", [1e-3, 1.0, 1e3])
def test_a_nonzero_force_is_judged_relative_to_the_largest(unit):
    """``nonzero_pairs``: |F| above ZERO_FORCE (1e-9) times the largest |F| in any unit of
    force; a population of exact zeros has no nonzero pair (0 is not above 0); no pair, no
    mask. The attractive sign does not matter."""
    from forcechains.analyse.chains import nonzero_pairs, population_rows

    f = unit * np.array([1.0, -1e-8, 1e-10, 0.0, -1.0])
    assert nonzero_pairs(f).tolist() == [True, True, False, False, True]
    assert not nonzero_pairs(np.zeros(3)).any()
    assert nonzero_pairs(np.array([])).size == 0
    assert population_rows(f, "nonzero").tolist() == [True, True, False, False, True]
    rows = population_rows(f, "all")
    assert rows.dtype == bool and rows.tolist() == [True] * 5


def test_at_or_above_counts_a_tie_within_the_margin_as_at():
    """``at_or_above`` (the percentile reading): values >= threshold - tie_tol |threshold|, the
    margin relative to the threshold: threshold 2, tie_tol 0.25 puts the cut at 1.5 exactly
    (binary), so 1.5 is at it and 1.49 is not; ``exceeds`` puts it at 2.5, exclusive."""
    from forcechains.analyse.chains import at_or_above, exceeds

    v = np.array([1.49, 1.5, 1.6, 2.5, 2.51])
    assert at_or_above(v, 2.0, 0.25).tolist() == [False, True, True, True, True]
    assert exceeds(v, 2.0, 0.25).tolist() == [False, False, False, False, True]
    # a negative threshold: the margin still lies below it (|threshold|), the cut at -2.5
    assert at_or_above(-v, -2.0, 0.25).tolist() == [True, True, True, True, False]


def test_edge_threshold_refuses_an_unknown_reading_by_name():
    """Called on its own, ``edge_threshold`` refuses a reading outside EDGE_MEANS, naming the
    key, the value and the choices."""
    from forcechains.analyse.chains import EDGE_MEANS, edge_threshold

    with pytest.raises(ValueError) as err:
        edge_threshold(np.array([1.0]), "median")
    assert str(err.value) == f"edge_mean = 'median': allowed are {list(EDGE_MEANS)}"
