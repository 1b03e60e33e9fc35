"""Every clause is necessary: for each clause of the force-chain criterion (chains.force_chains,
docs/model.md "Force chains") and of the per-grain stress (stress.virial_stress, docs/model.md
"Measurements"), a hand-built case whose answer changes when that clause is removed or
loosened. The numbers in the comments are worked by hand; mutmut judges these kernels against
these tests (`make mutations`, docs/mutations.md)."""

import numpy as np
import pandas as pd
import pytest

from forcechains.analyse.stress import stress_balance_residual, virial_stress
from tests.conftest import model_chains


def chains(sigma, pairs, **kw):
    """force_chains of grains 1..len(sigma) (sigma_yy, compression negative) and pairs
    (i, j, F), F signed, repulsion positive."""
    ids = np.arange(1, len(sigma) + 1)
    pi, pj, f = (np.array(c) for c in zip(*pairs, strict=True))
    return model_chains(ids, -np.asarray(sigma, float), pi, pj, f.astype(float), **kw)


#: Weak pairs between the non-nodes 5-6 and 7-8 of the eight-grain cases below.
WEAK = [(5, 6, 1.0), (7, 8, 1.0)]
#: Grains 1-4 at s = 2 / 1.05 = 1.905 (mean sigma -(4 x 2 + 4 x 0.1) / 8 = -1.05), 5-8 at 0.095.
FOUR_NODES = [2, 2, 2, 2, 0.1, 0.1, 0.1, 0.1]


def test_node_threshold_is_the_mean_stress():
    """Nodes are grains with s > 1. Grains 1-3 at s = 2, grain 4 at s = 0.95, grains 5-8 at
    0.2625 (sum 6.95 + 4 x 0.2625 = 8: the mean is exactly -1), on a path 1-2-3-4 of F = 10
    (mean |F| = (30 + 2) / 5 = 6.4: all three are edges). Grain 4 is no node: {1, 2, 3} is
    removed, N_F = 0; with the threshold loosened to 0.9 the path of 4 would stay (N_F = 1/2)."""
    sigma = [2, 2, 2, 0.95, 0.2625, 0.2625, 0.2625, 0.2625]
    res = chains(sigma, [(1, 2, 10), (2, 3, 10), (3, 4, 10), *WEAK])
    assert res.normalized_stress[3] == pytest.approx(0.95, rel=1e-12)
    assert res.n_nodes_before == 3 and res.N_F == 0.0


def test_a_stress_equal_to_the_mean_is_not_above_it():
    """'Exceeds' is strict (>, not >=), even without a tie margin: eight equal stresses give
    s = 1 exactly, so at tie_tol = 0 no grain is a node, although 1-2-3-4 is a path of edges
    (F = 10 against mean |F| 6.4). With >= all eight would be nodes and N_F = 4 / 8."""
    res = chains([1.0] * 8, [(1, 2, 10), (2, 3, 10), (3, 4, 10), *WEAK], tie_tol=0.0)
    assert np.all(res.normalized_stress == 1.0)
    assert res.n_nodes_before == 0 and res.N_F == 0.0


def test_a_force_equal_to_the_mean_is_no_edge():
    """The edge threshold is strict too: every pair at F = 2 makes mean |F| = 2 exactly, so at
    tie_tol = 0 the nodes 1-4 have no edge (N_F = 0). With >= the path 1-2-3-4 would stay."""
    res = chains(FOUR_NODES, [(1, 2, 2), (2, 3, 2), (3, 4, 2), (5, 6, 2), (7, 8, 2)], tie_tol=0.0)
    assert res.n_nodes_before == 4 and res.graph_before.number_of_edges() == 0 and res.N_F == 0.0


@pytest.mark.parametrize("s4, nodes", [(1.0005, 3), (1.002, 4)])
def test_the_node_tie_margin_is_a_thousandth(s4, nodes):
    """The default tie margin (1e-3): a grain 5e-4 above the mean stress is not above it; one
    2e-3 above is. Grains 1-3 at s = 2, grain 4 at s4, grains 5-8 at (8 - 6 - s4) / 4, so the
    mean is exactly -1; path 1-2-3-4 of edges (F = 10 against 6.4). At s4 = 1.0005 grain 4 is
    no node and {1, 2, 3} is removed (N_F = 0; without the margin it would be 4 / 8); at
    s4 = 1.002 it is a node and the path stays (N_F = 4 / 8; a wider margin would drop it)."""
    w = (8 - 6 - s4) / 4
    res = chains([2, 2, 2, s4, w, w, w, w], [(1, 2, 10), (2, 3, 10), (3, 4, 10), *WEAK])
    assert res.normalized_stress[3] == pytest.approx(s4, rel=1e-12)
    assert res.n_nodes_before == nodes
    assert res.N_F == (0.0 if nodes == 3 else 0.5)


@pytest.mark.parametrize("f34, weak, edge", [(8.004, 5.998, False), (8.02, 5.99, True)])
def test_the_edge_tie_margin_is_a_thousandth(f34, weak, edge):
    """The same margin on the edge threshold. Nodes 1-4 on a path with F = 10, 10, f34; the
    weak pairs 5-6, 7-8 at ``weak`` make the sum 40 and mean |F| = 8 exactly. f34 = 8.004 is
    5e-4 above it: no edge, {1, 2, 3} removed, N_F = 0 (without the margin 4 / 8); f34 = 8.02
    is 2.5e-3 above: an edge, N_F = 4 / 8."""
    res = chains(FOUR_NODES, [(1, 2, 10), (2, 3, 10), (3, 4, f34), (5, 6, weak), (7, 8, weak)])
    assert res.graph_before.has_edge(3, 4) == edge
    assert res.N_F == (0.5 if edge else 0.0)


def test_the_mean_is_over_every_pair_not_only_those_between_nodes():
    """The population of the edge mean is every grain-grain pair with a nonzero force,
    between non-nodes too. Nodes 1-4 on a path with F = 10, 10, 6 and the non-node pairs 5-6,
    7-8 at F = 1: mean |F| = 28 / 5 = 5.6 < 6, so 3-4 is an edge and N_F = 4 / 8. Over the
    three node-node pairs only, the mean would be 26 / 3 = 8.67 and N_F = 0."""
    res = chains(FOUR_NODES, [(1, 2, 10), (2, 3, 10), (3, 4, 6), *WEAK])
    assert res.graph_before.has_edge(3, 4) and res.N_F == 0.5


def test_zero_force_pairs_are_not_in_the_population():
    """... and zero-force pairs (exactly 0, or round-off of 1e-13 against forces of 10) are not
    in it. Nodes 1-4 on a path with F = 10, 10, 4; weak 5-6, 7-8 at F = 1: mean |F| =
    26 / 5 = 5.2 > 4, so {1, 2, 3} is removed and N_F = 0. Counting the three zero pairs the mean
    would be 26 / 8 = 3.25 and N_F = 4 / 8; counting the two round-off ones as forces
    26 / 7 = 3.71, the same."""
    zeros = [(5, 7, 0.0), (6, 8, 3e-13), (5, 8, -2e-13)]
    res = chains(FOUR_NODES, [(1, 2, 10), (2, 3, 10), (3, 4, 4), *WEAK, *zeros])
    assert not res.graph_before.has_edge(3, 4) and res.N_F == 0.0


def test_an_edge_joins_two_nodes():
    """Only pairs of two nodes can be edges. Nodes 1-3 (s = 2 / 0.8125 = 2.46; grains 4-8 at
    0.123, mean sigma -(3 x 2 + 5 x 0.1) / 8 = -0.8125) on a path 1-2-3 of F = 10, and a pair
    3-4 of F = 10 to a non-node (mean |F| = 32 / 5 = 6.4). {1, 2, 3} has 3 nodes: removed,
    N_F = 0. If a pair with one node end were an edge, grain 4 would join: 4 nodes, N_F = 4 / 8."""
    res = chains([2, 2, 2, 0.1, 0.1, 0.1, 0.1, 0.1], [(1, 2, 10), (2, 3, 10), (3, 4, 10), *WEAK])
    assert 4 not in res.graph_before and res.N_F == 0.0


def test_a_weak_pair_between_nodes_is_no_edge():
    """The edge threshold is on the pair's force, not on its ends' stress: nodes 1-4 on a path
    with F = 10, 1, 10 and the weak pairs (mean |F| = 23 / 5 = 4.6): 2-3 is no edge, the
    components {1, 2} and {3, 4} are removed, N_F = 0. Were every pair of two nodes an edge,
    the path of 4 would stay (N_F = 4 / 8)."""
    res = chains(FOUR_NODES, [(1, 2, 10), (2, 3, 1), (3, 4, 10), *WEAK])
    assert res.graph_before.number_of_edges() == 2 and res.N_F == 0.0


def test_the_edge_threshold_is_on_the_force_magnitude():
    """Edges by |F| against mean |F| (the model's reading): the attractive pair 2-3 (F = -10)
    between nodes is as strong as the repulsive ones. Path 1-2-3-4 with F = 10, -10, 10 and
    the weak pairs: mean |F| = 32 / 5 = 6.4, all three are edges, N_F = 4 / 8. On the signed F
    the mean would be (10 - 10 + 10 + 2) / 5 = 2.4 and -10 no edge: N_F = 0."""
    res = chains(FOUR_NODES, [(1, 2, 10), (2, 3, -10), (3, 4, 10), *WEAK])
    assert res.graph_before.has_edge(2, 3) and res.N_F == 0.5


def test_components_of_fewer_than_four_nodes_are_removed():
    """Minimum component size 4 (the default): nodes 1-12 (s = 2 / 1.525 = 1.31, mean sigma
    -(12 x 2 + 4 x 0.1) / 16 = -1.525) form a path of 4 (1-4), one of 3 (5-7) and one of 5
    (8-12), F = 10 against mean |F| = (9 x 10 + 2) / 11 = 8.36; grains 13-16 are weak. N_F =
    (4 + 5) / 16. A minimum of 3 would keep 12 / 16, a minimum of 5 only 5 / 16."""
    paths = [(1, 2), (2, 3), (3, 4), (5, 6), (6, 7), (8, 9), (9, 10), (10, 11), (11, 12)]
    res = chains([2] * 12 + [0.1] * 4, [(i, j, 10) for i, j in paths] + [(13, 14, 1), (15, 16, 1)])
    assert res.chain_sizes == [5, 4] and res.N_F == 9 / 16


# ---- the per-grain stress: a column of three discs between the wall and the plate
K, R, F = 1.0e5, 0.5, 10.0
#: every contact carries F = 10 (overlap F / K = 1e-4): grains at y = R - 1e-4 + k (1 - 1e-4),
#: the plate at 1e-4 less than R above the top one
Y = np.array([0.4999, 1.4998, 2.4997])
Y_PLATE = 2.9996


def column():
    """The column's atoms (three grains of type 1 at x = 0.7, the plate's atom of type 3,
    R = 0) and its two pairs (1, 2) and (2, 3), each F = 10, in a box of width L_x = 2."""
    atoms = pd.DataFrame(
        {
            "id": [1, 2, 3, 4],
            "type": [1, 1, 1, 3],
            "radius": [R, R, R, 0.0],
            "x": [0.7, 0.7, 0.7, 1.0],
            "y": [*Y, Y_PLATE],
        }
    )
    pairs = pd.DataFrame({"i": [1, 2], "j": [2, 3], "force": [F, F]})
    return atoms, pairs


def test_the_pair_term_is_half_each():
    """The middle grain's S_yy is its two pairs' virial, half of each: each pair's
    r_y f_y = 0.9999 x 10, half of it 4.9995 to each end, so S_yy = -2 x 4.9995 = -9.999
    (tension positive). Giving a pair's virial to one end only would leave -4.9995."""
    atoms, pairs = column()
    S = virial_stress(atoms, pairs, 2.0, K, plate_y=Y_PLATE)
    assert S["yy"][1] == pytest.approx(-9.999, rel=1e-12)
    assert S["xx"][1] == 0.0 and S["xy"][1] == 0.0


def test_the_wall_contact_counts_in_full():
    """The bottom grain: half its pair, 4.9995, plus its whole wall contact, F_wall y =
    K (R - y) y = 10 x 0.4999 = 4.999: S_yy = -9.9985. Without the wall term -4.9995; with
    half of it -7.49925; a wall that also pulled (K (R - y) unclipped) would give the middle
    grain -K (R - y_2) y_2 = +1.4995e5 more."""
    atoms, pairs = column()
    S = virial_stress(atoms, pairs, 2.0, K, plate_y=Y_PLATE)
    assert S["yy"][0] == pytest.approx(-9.9985, rel=1e-9)
    assert S["yy"][1] == pytest.approx(-9.999, rel=1e-12)


def test_the_plate_contact_counts_in_full():
    """The top grain: half its pair plus its whole plate contact, F_plate (y_p - y) =
    10 x 0.4999: S_yy = -9.9985, the bottom grain's (docs/model.md: both boundary rows count
    their contacts in full). Without the plate term -4.9995, with half of it -7.49925. The
    plate's atom takes no share: S_yy = 0."""
    atoms, pairs = column()
    S = virial_stress(atoms, pairs, 2.0, K, plate_y=Y_PLATE)
    assert S["yy"][2] == pytest.approx(-9.9985, rel=1e-9)
    assert S["yy"][3] == 0.0


def test_the_column_balances_the_load():
    """The virial theorem: sum S_yy = -P L_x h, with P L_x = F = 10 (P = 5, L_x = 2) and
    h = y_p = 2.9996: -(9.9985 + 9.999 + 9.9985) = -29.996; the balance residual is 0. Any
    boundary term dropped or halved moves it by 5.0 or 2.5 (17 or 8 %)."""
    atoms, pairs = column()
    S = virial_stress(atoms, pairs, 2.0, K, plate_y=Y_PLATE)
    assert S["yy"].sum() == pytest.approx(-29.996, rel=1e-9)
    assert stress_balance_residual(S["yy"].sum(), 5.0, 2.0, Y_PLATE) < 1e-9
    assert stress_balance_residual(-0.95 * 29.996, 5.0, 2.0, Y_PLATE) == pytest.approx(0.05, rel=1e-9)


def test_a_pair_across_the_periodic_boundary_uses_the_minimum_image():
    """Two grains at x = 0.2 and 2.2001 in a box of width 3 touch across x = 0: their
    minimum-image separation is dx = 0.9999, so each gets S_xx = -0.9999 x 10 / 2 = -4.9995.
    Without the minimum image dx = -2.0001 and S_xx would be -10.0005."""
    atoms = pd.DataFrame(
        {"id": [1, 2], "type": [1, 1], "radius": [R, R], "x": [0.2, 2.2001], "y": [5.0, 5.0]}
    )
    pairs = pd.DataFrame({"i": [1], "j": [2], "force": [F]})
    S = virial_stress(atoms, pairs, 3.0, K)
    assert S["xx"] == pytest.approx([-4.9995, -4.9995], rel=1e-9)
    assert np.all(S["yy"] == 0.0)


def test_the_wall_and_the_plate_act_on_grains_only():
    """The boundaries' contacts are grain contacts: an atom of the indenter (type 3) within a
    radius of the wall or of the plate takes no wall or plate term (its S_yy stays 0), while a
    grain at the same place takes its full K (R - d) d. A type-3 atom of radius R at y = 0.3
    under a plate at 0.6 would otherwise get K (R - 0.3) 0.3 = 6e3 from each."""
    atoms = pd.DataFrame({"id": [1, 2], "type": [3, 1], "radius": [R, R], "x": [0.2, 1.2], "y": [0.3, 0.3]})
    pairs = pd.DataFrame({"i": pd.Series([], dtype=int), "j": pd.Series([], dtype=int), "force": []})
    S = virial_stress(atoms, pairs, 3.0, K, plate_y=0.6)
    assert S["yy"][0] == 0.0
    assert S["yy"][1] == pytest.approx(-2 * K * (R - 0.3) * 0.3, rel=1e-12)
    assert S["xx"].tolist() == [0.0, 0.0] and S["xy"].tolist() == [0.0, 0.0]
