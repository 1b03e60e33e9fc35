"""Pictures of force chains on their packing (``study.chain_maps``): every grain at its radius,
the chains' grains dark and the others pale, each link drawn from its first grain to the nearer
periodic image of its second, the view fitted to the packing at equal scale."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import networkx as nx  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402
from matplotlib.collections import EllipseCollection, LineCollection  # noqa: E402
from matplotlib.colors import to_rgba  # noqa: E402
from matplotlib.layout_engine import ConstrainedLayoutEngine  # noqa: E402

from forcechains.study import chain_maps, look  # noqa: E402

LX = 10.0


def packing(x, y, radius) -> xr.Dataset:
    """A state of grains 1..n at (x, y) with their radii, in a box periodic in x (LX)."""
    n = len(x)
    return xr.Dataset(
        {"id": ("particle", np.arange(1, n + 1)), "x": ("particle", x), "y": ("particle", y)}
        | {"radius": ("particle", radius)},
        attrs={"Lx": LX},
    )


@pytest.fixture
def drawn():
    """Four grains; grains 1, 2 and 4 in chains; 1-2 a link inside the box, 1-4 one across its
    x period (4 sits at 9.5, 1 at 0.5: its nearer image is at -0.5)."""
    state = packing([0.5, 1.5, 5.0, 9.5], [1.0, 2.0, 3.0, 1.5], [0.5, 0.4, 0.5, 0.45])
    graph = nx.Graph([(1, 2), (1, 4)])
    fig, ax = plt.subplots()
    chain_maps.draw_chains(ax, state, graph, "a title")
    yield state, ax
    plt.close(fig)


def test_grains_in_chains_are_dark_and_the_others_pale(drawn):
    """One disc per grain at its diameter; grains 1, 2, 4 (in the graph) grey 0.25, grain 3 grey
    0.88; a thin black edge on each disc (few grains)."""
    state, ax = drawn
    (discs,) = [c for c in ax.collections if isinstance(c, EllipseCollection)]
    diameters = 2 * state["radius"].values
    assert np.allclose(discs.get_widths(), diameters) and np.allclose(discs.get_heights(), diameters)
    assert np.allclose(discs.get_offsets(), np.column_stack([state["x"], state["y"]]))
    dark, pale = to_rgba("0.25"), to_rgba("0.88")
    assert [tuple(c) for c in discs.get_facecolor()] == [dark, dark, pale, dark]
    assert list(discs.get_linewidths()) == [0.2]


def test_each_link_goes_to_the_nearer_image_of_its_second_grain(drawn):
    """Links 1-2 from (0.5, 1) to (1.5, 2) and 1-4 from (0.5, 1) to (-0.5, 1.5), the image of
    grain 4 one period left, in orange over the discs."""
    _, ax = drawn
    (links,) = [c for c in ax.collections if isinstance(c, LineCollection)]
    segments = sorted(s.tolist() for s in links.get_segments())
    assert segments == sorted([[[0.5, 1.0], [1.5, 2.0]], [[0.5, 1.0], [-0.5, 1.5]]])
    assert tuple(links.get_color()[0]) == to_rgba("tab:orange")
    assert links.get_zorder() > ax.collections[0].get_zorder()


def test_the_view_fits_the_packing_at_equal_scale_with_its_axes_named(drawn):
    """x from the leftmost disc's edge to the rightmost's, y from the lowest to the highest;
    equal aspect; the axes named x and y; the title given."""
    state, ax = drawn
    x, y, r = (state[v].values for v in ("x", "y", "radius"))
    assert ax.get_xlim() == pytest.approx((min(x - r), max(x + r)))
    assert ax.get_ylim() == pytest.approx((min(y - r), max(y + r)))
    assert ax.get_aspect() == 1.0
    assert (ax.get_xlabel(), ax.get_ylabel(), ax.get_title()) == ("x", "y", "a title")
    assert ax.title.get_fontsize() == look.TITLE["fontsize"]


def test_a_network_without_links_draws_discs_only_and_a_large_packing_no_edges():
    """No edge: no line collection, every disc pale; 3,001 grains: the discs lose their black
    edge (it would hide them), 3,000 keep it."""
    for n, width in ((3000, 0.2), (3001, 0.0)):
        state = packing(np.arange(n) % 50 + 0.5, np.arange(n) // 50 + 0.5, np.full(n, 0.5))
        fig, ax = plt.subplots()
        chain_maps.draw_chains(ax, state, nx.Graph())
        assert not [c for c in ax.collections if isinstance(c, LineCollection)]
        (discs,) = ax.collections
        assert {tuple(c) for c in discs.get_facecolor()} == {to_rgba("0.88")}
        assert list(discs.get_linewidths()) == [width] and ax.get_title() == ""
        plt.close(fig)


def test_one_picture_and_panels_side_by_side_keep_the_packings_proportions():
    """A picture alone is CHAINS_WIDTH wide and as high as the packing's proportion asks (2 in at
    least); side by side, one panel per network under its title, PICTURE_WIDTH each, one y axis,
    the title above all; a packing of one column (no width) is drawn as if it were 1 wide."""
    state = packing([0.5, 4.5], [0.5, 2.5], [0.5, 0.5])  # 4 wide, 2 high between centres
    graphs = {"first": nx.Graph([(1, 2)]), "second": nx.Graph()}
    fig = chain_maps.chains_picture(state, graphs["first"], "one")
    w = look.CHAINS_WIDTH
    assert tuple(fig.get_size_inches()) == pytest.approx((w, max(2.0, w * 2 / 4)))
    assert [ax.get_title() for ax in fig.axes] == ["one"]
    assert isinstance(fig.get_layout_engine(), ConstrainedLayoutEngine)  # no label cut off
    plt.close(fig)
    for flat, size in (
        (packing([1.0, 1.0], [0.5, 3.5], [0.5] * 2), (w, w * 3)),
        (packing([0.5, 3.5], [1.0] * 2, [0.5] * 2), (w, 2.0)),
    ):
        fig = chain_maps.chains_picture(flat, nx.Graph(), "")
        assert tuple(fig.get_size_inches()) == pytest.approx(size)  # no width: 1; no height: 1, then 2 in
        plt.close(fig)
    fig = chain_maps.chains_side_by_side(state, graphs, "both")
    w = look.PICTURE_WIDTH
    assert tuple(fig.get_size_inches()) == pytest.approx((2 * w, max(2.0, w * 2 / 4) + 0.6))
    assert [ax.get_title() for ax in fig.axes] == ["first", "second"]
    left, right = (ax.get_position() for ax in fig.axes)
    assert right.x0 > left.x1 and right.y0 == pytest.approx(left.y0)  # one row
    assert fig.axes[0].get_shared_y_axes().joined(fig.axes[0], fig.axes[1])
    assert isinstance(fig.get_layout_engine(), ConstrainedLayoutEngine)
    assert fig.get_suptitle() == "both" and fig._suptitle.get_fontsize() == look.TITLE["fontsize"]
    plt.close(fig)
    column = packing([1.0, 1.0], [0.5, 3.5], [0.5, 0.5])  # no width, 3 high
    fig = chain_maps.chains_side_by_side(column, {"only": nx.Graph()}, "")
    assert tuple(fig.get_size_inches()) == pytest.approx((w, w * 3 / 1 + 0.6))
    plt.close(fig)
    flat = packing([0.5, 3.5], [1.0, 1.0], [0.5, 0.5])  # no height: 1, and the 2 in floor
    fig = chain_maps.chains_side_by_side(flat, {"only": nx.Graph()}, "")
    assert tuple(fig.get_size_inches()) == pytest.approx((w, max(2.0, w * 1 / 3) + 0.6))
    plt.close(fig)
