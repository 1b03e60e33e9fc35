"""The paper's per-case figures (forcechains.study.case_pictures: 2.2, 2.3, 2.4, 4.4) on
hand-made states and graphs: every disc, node and edge is drawn where its grain is, coloured and
sized by what it carries, and the panels, colour scales and labels name what they show."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import networkx as nx  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402
from matplotlib.collections import EllipseCollection, LineCollection, PathCollection  # noqa: E402
from matplotlib.colors import to_rgba  # noqa: E402

from forcechains.config.build import system_of  # noqa: E402
from forcechains.model.lattice import TYPE_A, TYPE_INDENTER, build_packing  # noqa: E402
from forcechains.study import case_pictures as cp  # noqa: E402


def state(x, y, sigma, Lx=6.0, y_indenter=4.0, D_size=1.0, D_cohesion=0.5):
    """A state with grains at (x, y), ids 1..n, radius 0.5 and sigma_yy ``sigma``."""
    n = len(x)
    return xr.Dataset(
        {
            "id": ("particle", np.arange(1, n + 1)),
            "x": ("particle", np.asarray(x, float)),
            "y": ("particle", np.asarray(y, float)),
            "radius": ("particle", np.full(n, 0.5)),
            "sigma_yy": ("particle", np.asarray(sigma, float)),
        },
        attrs={"Lx": Lx, "y_indenter": y_indenter, "D_size": D_size, "D_cohesion": D_cohesion},
    )


def chain_graph() -> nx.Graph:
    """Four nodes: a kept chain 1-2-3 (its edge 3-1 across the periodic boundary) and node 4
    hanging on 2 that the small-subgraph cut removed."""
    g = nx.Graph()
    for node, s, kept in ((1, 1.5, 1), (2, 2.0, 1), (3, 3.0, 1), (4, 1.2, 0)):
        g.add_node(node, s=s, kept=kept)
    g.add_edge(1, 2, force=1.0)
    g.add_edge(2, 3, force=2.0)
    g.add_edge(3, 1, force=4.0)
    g.add_edge(4, 2, force=0.5)
    return g


def expected_edges(nodes) -> dict:
    """The segments of the edges among ``nodes`` and their forces. Grain 3 (x = 5.5) is nearer
    1 and 2 across the periodic boundary x = 0 (Lx = 6): both edges end at its image, x = -0.5."""
    every = {
        (1, 2): (((0.5, 1.0), (2.0, 1.0)), 1.0),
        (1, 3): (((0.5, 1.0), (-0.5, 1.0)), 4.0),
        (2, 3): (((2.0, 1.0), (-0.5, 1.0)), 2.0),
        (2, 4): (((2.0, 1.0), (3.0, 3.0)), 0.5),
    }
    return dict(seg_f for (i, j), seg_f in every.items() if i in nodes and j in nodes)


X, Y = [0.5, 2.0, 5.5, 3.0], [1.0, 1.0, 1.0, 3.0]


def test_the_network_draws_each_node_at_its_grain_coloured_by_s_and_each_edge_by_its_force():
    """Fig. 2.4: before the cut every node, after it only the kept ones, each at its grain's
    (x, y) and coloured by s on a grey scale from 1 to the 99th percentile of s; each edge a
    segment to the nearer periodic image of its far end, its width 0.3 + 2.5 F / F_max."""
    graph = chain_graph()
    fig = cp.network(state(X, Y, [-1.0] * 4), graph)
    before, after = fig.axes[:2]
    smax = float(np.percentile([1.5, 2.0, 3.0, 1.2], 99))
    for ax, nodes in ((before, [1, 2, 3, 4]), (after, [1, 2, 3])):
        (sc,) = [c for c in ax.collections if isinstance(c, PathCollection)]
        assert sc.get_offsets().tolist() == [[X[n - 1], Y[n - 1]] for n in nodes]
        assert sc.get_array().tolist() == [graph.nodes[n]["s"] for n in nodes]
        assert (sc.norm.vmin, sc.norm.vmax) == pytest.approx((1.0, smax))
        assert sc.get_cmap().name == "gray_r" and sc.get_sizes().tolist() == [14]
        (edges,) = [c for c in ax.collections if isinstance(c, LineCollection)]
        segments = [tuple(map(tuple, seg.tolist())) for seg in edges.get_segments()]
        widths = dict(zip(segments, edges.get_linewidths(), strict=True))
        assert widths == pytest.approx({seg: 0.3 + 2.5 * f / 4.0 for seg, f in expected_edges(nodes).items()})
        assert ax.get_xlim() == (0.0, 6.0) and ax.get_ylim() == (-0.5, 4.5)
    assert (before.get_title(), after.get_title()) == (
        "nodes and strong edges",
        "after removing subgraphs < 4",
    )
    assert (before.get_ylabel(), after.get_ylabel()) == ("y  [d]", "")
    assert fig.get_suptitle() == r"$D_\mathrm{size} = 1$, $D_\mathrm{cohesion} = 0.5$; edge width ∝ force"
    assert fig.axes[2].get_ylabel().startswith(r"normalized stress $s")
    plt.close(fig)


def test_a_network_without_edges_draws_its_nodes_only():
    """Nodes without strong edges: no segments; the colour scale still starts at 1 and ends
    above it."""
    g = nx.Graph()
    g.add_node(1, s=1.0, kept=1)
    fig, ax = plt.subplots()
    sc = cp.network_picture(ax, state(X, Y, [0.0] * 4), g, kept_only=True)
    assert not [c for c in ax.collections if isinstance(c, LineCollection)]
    assert sc.get_offsets().tolist() == [[0.5, 1.0]] and (sc.norm.vmin, sc.norm.vmax) == (1.0, 1.01)
    plt.close(fig)


def test_stress_maps_share_one_colour_scale_of_sigma_over_p():
    """Fig. 2.3: each grain a disc at its place coloured by sigma_yy / P (tension positive), all
    panels on one scale: +-the largest of the panels' 99th percentiles of |sigma_yy / P|, white at
    0; one colour bar; the plate drawn gold above the indenter height."""
    states = [state(X, Y, [-2.0, -4.0, -6.0, 1.0]), state(X, Y, [-8.0, -1.0, -1.0, -1.0], D_cohesion=0.0)]
    fig = cp.stress_maps(states, pressure=2.0)
    lim = max(float(np.percentile(np.abs(s["sigma_yy"].values / 2.0), 99)) for s in states)
    for ax, s in zip(fig.axes[:2], states, strict=True):
        (coll,) = [c for c in ax.collections if isinstance(c, EllipseCollection)]
        assert coll.get_offsets().tolist() == [list(p) for p in zip(X, Y, strict=True)]
        assert coll.get_array().tolist() == (s["sigma_yy"].values / 2.0).tolist()
        assert (coll.norm.vmin, coll.norm.vmax) == pytest.approx(
            (-lim, lim if s["sigma_yy"].max() > 0 else 0.0)
        )
        plate = [c for c in ax.collections if not isinstance(c, EllipseCollection)]
        assert plate and plate[0].get_facecolor()[0].tolist() == list(to_rgba("gold"))
        assert ax.get_title() == cp.case_title(s.attrs)
    assert fig.axes[0].get_title() == r"$D_\mathrm{size} = 1$, $D_\mathrm{cohesion} = 0.5$"
    assert fig.axes[-1].get_ylabel() == r"$\sigma_{yy}/P$ (tension positive: compression < 0)"
    assert len(fig.axes) == 3
    plt.close(fig)


def test_initial_packings_draw_every_grain_in_its_class_colour_and_no_indenter_atom():
    """Fig. 2.2: one panel per D_size, every grain a disc at its place and radius, A red and B
    blue, the indenter's atoms not drawn as discs; the title counts the discs."""
    packings = [(s, build_packing(system_of(6, 6), s, 1)) for s in (0.1, 1.0)]
    fig = cp.initial_packings(packings)
    for ax, (s, p) in zip(fig.axes, packings, strict=True):
        (coll,) = [c for c in ax.collections if isinstance(c, EllipseCollection)]
        grains = p.type != TYPE_INDENTER
        assert coll.get_offsets().tolist() == np.column_stack([p.x[grains], p.y[grains]]).tolist()
        colours = [to_rgba("tab:red") if t == TYPE_A else to_rgba("tab:blue") for t in p.type[grains]]
        np.testing.assert_allclose(coll.get_facecolor(), colours)
        np.testing.assert_allclose(coll.get_linewidths(), 0.3)
        assert ax.get_title() == rf"$D_\mathrm{{size}} = {s:g}$: {p.n_grains} discs (A red, B blue)"
        bottom, top = ax.get_ylim()  # one y axis for the panels: each packing and its plate fit
        assert ax.get_xlim() == (0.0, p.Lx) and bottom == -0.5 and top >= p.y_indenter + 1.1 - 1e-12
    assert (fig.axes[0].get_ylabel(), fig.axes[1].get_ylabel()) == ("y  [d]", "")
    plt.close(fig)


def test_stress_cdfs_are_the_empirical_distribution_of_s_per_cohesion():
    """Fig. 4.4: one panel per D_size (ascending), one step curve per D_cohesion (ascending),
    the fraction of grains with s at most each value: (1 ... n) / n at the sorted s; s = 0 and
    s = 1 marked."""
    groups = {1.0: {0.5: np.array([3.0, -1.0, 1.0]), 0.0: np.array([2.0, 0.5])}, 0.1: {0.0: np.array([1.0])}}
    fig = cp.stress_cdfs(groups, n_seeds=3)
    small, large = fig.axes
    assert small.get_title() == r"$D_\mathrm{size} = 0.1$ (3 seeds pooled)"
    assert large.get_title() == r"$D_\mathrm{size} = 1$ (3 seeds pooled)"
    steps = [ln for ln in large.lines if ln.get_linestyle() == "-"]
    assert [ln.get_label() for ln in steps] == [r"$D_\mathrm{cohesion} = 0$", r"$D_\mathrm{cohesion} = 0.5$"]
    assert steps[0].get_xdata().tolist() == [0.5, 2.0] and steps[0].get_ydata().tolist() == [0.5, 1.0]
    assert steps[1].get_xdata().tolist() == [-1.0, 1.0, 3.0]
    assert steps[1].get_ydata().tolist() == pytest.approx([1 / 3, 2 / 3, 1.0])
    assert steps[1].get_drawstyle() == "steps-post"
    marks = sorted(ln.get_xdata()[0] for ln in large.lines if ln.get_linestyle() in ("--", ":"))
    assert marks == [0.0, 1.0]
    assert small.get_ylabel() == "cumulative fraction of grains" and large.get_ylabel() == ""
    plt.close(fig)
