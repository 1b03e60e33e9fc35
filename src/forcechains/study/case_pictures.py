"""Per-case pictures: packings, stress maps and force-chain networks, discs drawn at
their true radii (matplotlib collections in data units, so they stay exact at any size),
and the paper's per-case figures made of them (2.2, 2.3, 2.4, 4.4)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import networkx as nx  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection, LineCollection  # noqa: E402
from matplotlib.colors import Normalize, TwoSlopeNorm  # noqa: E402

from ..analyse.periodic import minimum_image  # noqa: E402
from ..model.lattice import TYPE_A, TYPE_B, TYPE_INDENTER, Packing  # noqa: E402
from . import look  # noqa: E402

COLOURS = {TYPE_A: "tab:red", TYPE_B: "tab:blue"}


def discs(ax: plt.Axes, x, y, radius, colors=None, values=None, cmap=None, norm=None, lw=0.0):
    """Draw discs of the given radii in data units; returns the collection."""
    d = 2 * np.asarray(radius)
    coll = EllipseCollection(
        d,
        d,
        np.zeros_like(d),
        units="xy",
        offsets=np.column_stack([x, y]),
        offset_transform=ax.transData,
        edgecolors="k",
        linewidths=lw,
    )
    if values is not None:
        coll.set_array(np.asarray(values))
        coll.set_cmap(cmap)
        coll.set_norm(norm)
    else:
        coll.set_facecolors(colors)
    ax.add_collection(coll)
    return coll


def _frame(ax: plt.Axes, Lx: float, top: float) -> None:
    ax.axhline(0.0, **look.FLOOR)
    ax.set_xlim(0, Lx)
    ax.set_ylim(-0.5, top + 0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x  [d]")
    ax.set_ylabel("y  [d]")


def _edge_lw(n: int) -> float:
    return 0.3 if n <= 3000 else 0.0


def packing_picture(ax: plt.Axes, packing: Packing, title: str = "") -> None:
    """Fig. 2.2: initial packing, A red, B blue, indenter yellow."""
    g = packing.type != TYPE_INDENTER
    colors = [COLOURS[int(t)] for t in packing.type[g]]
    discs(ax, packing.x[g], packing.y[g], packing.radius[g], colors=colors, lw=_edge_lw(int(g.sum())))
    top = packing.y_indenter + look.INDENTER_BAND
    ax.fill_between([0, packing.Lx], packing.y_indenter, top, color="gold", lw=0)
    _frame(ax, packing.Lx, top)
    ax.set_title(title, **look.TITLE)


def stress_map(ax: plt.Axes, state, pressure: float, vlim: float | None = None):
    """Fig. 2.3: sigma_yy / P per grain (tension positive: compression is negative)."""
    s = state["sigma_yy"].values / pressure
    lim = vlim or float(np.percentile(np.abs(s), 99))
    # white = unloaded, blue = compression, red = tension (only when there is tension);
    # a grey background keeps the pale discs visible
    if s.max() > 0:
        cmap, norm = "RdBu_r", TwoSlopeNorm(vcenter=0.0, vmin=-lim, vmax=lim)
    else:
        cmap, norm = "Blues_r", Normalize(vmin=-lim, vmax=0.0)
    ax.set_facecolor("0.55")
    coll = discs(
        ax, state["x"].values, state["y"].values, state["radius"].values, values=s, cmap=cmap, norm=norm
    )
    y_ind = state.attrs["y_indenter"]
    ax.fill_between([0, state.attrs["Lx"]], y_ind, y_ind + look.INDENTER_BAND, color="gold", lw=0)
    _frame(ax, state.attrs["Lx"], y_ind + look.INDENTER_BAND)
    return coll


def network_picture(ax: plt.Axes, state, graph: nx.Graph, kept_only: bool, smax: float | None = None):
    """Fig. 2.4: force-chain network; edge width proportional to force, node colour =
    normalized stress s (black = highest). ``kept_only``: after removing small subgraphs."""
    pos = dict(
        zip(state["id"].values.tolist(), zip(state["x"].values, state["y"].values, strict=True), strict=True)
    )
    Lx = state.attrs["Lx"]
    nodes = [n for n, d in graph.nodes(data=True) if (d.get("kept", 1) == 1 or not kept_only)]
    sub = graph.subgraph(nodes)
    segs, widths = [], []
    for i, j, d in sub.edges(data=True):
        (x1, y1), (x2, y2) = pos[int(i)], pos[int(j)]
        x2 = x1 + minimum_image(x2 - x1, Lx)  # periodic image: draw to the nearer copy
        segs.append([(x1, y1), (x2, y2)])
        widths.append(d["force"])
    if widths:
        w = np.asarray(widths)
        ax.add_collection(
            LineCollection(segs, linewidths=0.3 + 2.5 * w / w.max(), colors="0.35", **look.EDGES)
        )
    s = np.array([sub.nodes[n]["s"] for n in sub.nodes])
    xy = np.array([pos[int(n)] for n in sub.nodes]).reshape(-1, 2)
    sc = ax.scatter(
        xy[:, 0],
        xy[:, 1],
        c=s,
        cmap="gray_r",
        vmin=1.0,
        vmax=smax or max(float(s.max(initial=1.0)), 1.01),
        s=6 if len(s) > 3000 else 14,
        **look.NODES,
    )
    _frame(ax, Lx, state.attrs["y_indenter"])
    return sc


def cumulative(ax: plt.Axes, values: np.ndarray, label: str) -> None:
    """Empirical cumulative distribution of ``values``."""
    v = np.sort(np.asarray(values))
    ax.step(v, np.arange(1, v.size + 1) / v.size, where="post", label=label, **look.STEP)


# ---------------------------------------------------------------------------------
# The paper's per-case figures


def case_title(attrs: dict) -> str:
    """'D_size = ..., D_cohesion = ...' in mathtext."""
    return rf"$D_\mathrm{{size}} = {attrs['D_size']:g}$, $D_\mathrm{{cohesion}} = {attrs['D_cohesion']:g}$"


def _grid(n: int, width: float, height: float, sharey: bool = False):
    """One row of ``n`` panels, laid out so that no label overlaps a neighbour."""
    fig, axes = plt.subplots(
        1, n, figsize=(width * n, height), squeeze=False, sharey=sharey, layout="compressed"
    )
    return fig, list(axes.flat)


def _height(width: float, aspect: float, extra: float = 1.0) -> float:
    """Figure height for panels of ``width`` inches holding a box of height/width ``aspect``
    at equal scale, plus ``extra`` inches of titles and labels: no empty margin."""
    return width * aspect + extra


def _first_y_label_only(axes: list) -> None:
    """Panels side by side with one y axis: its label on the first panel only."""
    for ax in axes[1:]:
        ax.set_ylabel("")


def initial_packings(packings: list[tuple[float, object]]) -> plt.Figure:
    """Paper fig. 2.2: initial packings (A red, B blue, indenter yellow)."""
    aspect = max((p.y_indenter + look.INDENTER_BAND) / p.Lx for _, p in packings)
    w = look.PICTURE_WIDTH
    fig, axes = _grid(len(packings), w, _height(w, aspect), sharey=True)
    for ax, (dsz, p) in zip(axes, packings, strict=True):
        packing_picture(ax, p, rf"$D_\mathrm{{size}} = {dsz:g}$: {p.n_grains} discs (A red, B blue)")
    _first_y_label_only(axes)
    return fig


def stress_maps(states: list, pressure: float) -> plt.Figure:
    """Paper fig. 2.3: sigma_yy / P at equilibrium, tension positive."""
    aspect = max((s.attrs["y_indenter"] + look.INDENTER_BAND) / s.attrs["Lx"] for s in states)
    w = look.PICTURE_WIDTH
    fig, axes = _grid(len(states), w, _height(w, aspect), sharey=True)
    lim = max(float(np.percentile(np.abs(s["sigma_yy"].values / pressure), 99)) for s in states)
    coll = None
    for ax, s in zip(axes, states, strict=True):
        coll = stress_map(ax, s, pressure, vlim=lim)
        ax.set_title(case_title(s.attrs), **look.TITLE)
    _first_y_label_only(axes)
    cb = fig.colorbar(coll, ax=axes, **look.COLORBAR)
    cb.set_label(r"$\sigma_{yy}/P$ (tension positive: compression < 0)")
    return fig


def network(state, graph) -> plt.Figure:
    """Paper fig. 2.4: force-chain network before and after removing small subgraphs."""
    aspect = (state.attrs["y_indenter"] + look.INDENTER_BAND) / state.attrs["Lx"]
    w = look.PICTURE_WIDTH
    fig, axes = _grid(2, w, _height(w, aspect, extra=1.3), sharey=True)
    smax = float(np.percentile([d["s"] for _, d in graph.nodes(data=True)] or [1.0], 99))
    sc = None
    for ax, kept, title in (
        (axes[0], False, "nodes and strong edges"),
        (axes[1], True, "after removing subgraphs < 4"),
    ):
        sc = network_picture(ax, state, graph, kept_only=kept, smax=smax)
        ax.set_title(title, **look.TITLE)
    _first_y_label_only(axes)
    cb = fig.colorbar(sc, ax=axes, **look.COLORBAR)
    cb.set_label(r"normalized stress $s = \sigma_{yy}/\langle\sigma_{yy}\rangle$ (black = highest)")
    fig.suptitle(f"{case_title(state.attrs)}; edge width ∝ force", **look.TITLE)
    return fig


def stress_cdfs(groups: dict[float, dict[float, np.ndarray]], n_seeds: int) -> plt.Figure:
    """Paper fig. 4.4: cumulative distribution of s per cohesion, one panel per D_size.
    ``groups[D_size][D_cohesion]`` holds s of all converged seeds pooled."""
    fig, axes = _grid(len(groups), *look.DISTRIBUTION_PANEL, sharey=True)
    for ax, (dsz, by_coh) in zip(axes, sorted(groups.items()), strict=True):
        for dc, s in sorted(by_coh.items()):
            cumulative(ax, s, rf"$D_\mathrm{{cohesion}} = {dc:g}$")
        ax.axvline(1.0, color="0.5", **look.MARKER)
        ax.axvline(0.0, color="0.5", **look.GUIDE)
        ax.set_xlabel(r"normalized stress $s$ ($s < 0$: tension; $s > 1$: chain candidates)")
        ax.set_ylabel("cumulative fraction of grains")
        ax.set_title(rf"$D_\mathrm{{size}} = {dsz:g}$ ({n_seeds} seeds pooled)", **look.TITLE)
        ax.legend(**look.SMALL)
    _first_y_label_only(axes)
    return fig
