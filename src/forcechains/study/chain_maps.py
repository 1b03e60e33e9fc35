"""Pictures of force chains on their packing: every grain at its true radius (pale), the
grains in chains dark, their links drawn between centres (to the nearer periodic image).
Used by ``forcechains chains --png`` and the definitions figure of a sweep."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import networkx as nx  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

from ..analyse.periodic import minimum_image  # noqa: E402
from . import look  # noqa: E402
from .case_pictures import discs  # noqa: E402


def draw_chains(ax: plt.Axes, state, graph: nx.Graph, title: str = "") -> None:
    """The packing of ``state`` with the chains of ``graph`` (nodes: grain ids) on ``ax``."""
    ids = state["id"].values
    x, y, radius = (state[v].values for v in ("x", "y", "radius"))
    in_chain = np.isin(ids, list(graph.nodes))
    lw = 0.2 if ids.size <= 3000 else 0.0
    discs(ax, x, y, radius, colors=np.where(in_chain, "0.25", "0.88"), lw=lw)
    row = {int(i): k for k, i in enumerate(ids)}
    Lx = float(state.attrs["Lx"])
    segs = []
    for i, j in graph.edges:
        a, b = row[int(i)], row[int(j)]
        segs.append([(x[a], y[a]), (x[a] + minimum_image(x[b] - x[a], Lx), y[b])])
    if segs:
        links = LineCollection(segs, colors="tab:orange", **look.LINKS)  # pragma: no mutate: colour
        ax.add_collection(links)
    ax.set_xlim(float((x - radius).min()), float((x + radius).max()))
    ax.set_ylim(float((y - radius).min()), float((y + radius).max()))
    ax.set_aspect("equal")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_title(title, **look.TITLE)


def chains_picture(state, graph: nx.Graph, title: str) -> plt.Figure:
    """One packing and its chains."""
    width = float(np.ptp(state["x"].values)) or 1.0
    height = float(np.ptp(state["y"].values)) or 1.0
    w = look.CHAINS_WIDTH
    fig, ax = plt.subplots(figsize=(w, max(2.0, w * height / width)), layout="constrained")
    draw_chains(ax, state, graph, title)
    return fig


def chains_side_by_side(state, graphs: dict[str, nx.Graph], suptitle: str) -> plt.Figure:
    """One packing's chains under several definitions, one panel each (``graphs``: title ->
    network)."""
    width = float(np.ptp(state["x"].values)) or 1.0
    height = float(np.ptp(state["y"].values)) or 1.0
    n = len(graphs)
    fig, axes = plt.subplots(
        1,
        n,
        figsize=(look.PICTURE_WIDTH * n, max(2.0, look.PICTURE_WIDTH * height / width) + 0.6),
        squeeze=False,  # pragma: no mutate: equivalent: matplotlib reads squeeze=None as False
        sharey=True,
        layout="constrained",
    )
    for ax, (title, graph) in zip(axes.flat, graphs.items(), strict=True):  # pragma: no mutate: strict
        draw_chains(ax, state, graph, title)
    fig.suptitle(suptitle, **look.TITLE)
    return fig
