"""Figures of the force chains under each definition (``readings.DEFINITIONS``): the paper's
stated one, the authors' prototype and Peters et al. (2005) at three tolerance angles; N_F
read from the dataset's ``N_F_reading`` (evaluated per case by the chains step)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import networkx as nx  # noqa: E402
import pandas as pd  # noqa: E402
import seaborn as sns  # noqa: E402
import xarray as xr  # noqa: E402

from ..analyse.readings import compared_definitions, label, peters_of  # noqa: E402
from . import look  # noqa: E402
from .chain_maps import chains_side_by_side  # noqa: E402
from .claim_statistics import t_interval  # noqa: E402

#: The two readings of the paper's own chains the front door compares (``compared_definitions``).
PAPER_AND_PROTOTYPE = ("paper (stated reading)", "authors' prototype")


def _long(ds: xr.Dataset, definitions: tuple[str, ...] | None = None) -> pd.DataFrame:
    """N_F of every converged case under every definition (or those named), one row per case
    and definition."""
    names = {name: label(r) for name, r in compared_definitions().items() if name in (definitions or (name,))}
    nf = ds["N_F_reading"].sel(reading=list(names.values()))
    nf = nf.where(ds["converged"] == 1).assign_coords(reading=list(names))
    df = nf.rename("N_F").to_dataframe().reset_index()
    return df.dropna(subset=["N_F"]).rename(columns={"reading": "definition"})


def nf_by_definition(ds: xr.Dataset) -> plt.Figure:
    """N_F against D_size (no cohesion) and, where the sweep has cohesion, against D_cohesion
    at its largest D_size, one curve per definition (mean and 95 % t-interval over seeds)."""
    df = _long(ds)
    sizes = sorted({d for d in df["D_size"] if (df[df["D_size"] == d]["D_cohesion"].nunique() > 1)})
    panels = 2 if sizes else 1
    width, height = look.DEFINITION_PANEL
    fig, axes = plt.subplots(1, panels, figsize=(width * panels, height), squeeze=False, layout="constrained")
    left = df[df["D_cohesion"] == 0.0]
    sns.lineplot(
        data=left, x="D_size", y="N_F", hue="definition", marker="o", errorbar=t_interval, ax=axes[0, 0]
    )
    axes[0, 0].set_xscale("symlog", linthresh=0.01)
    axes[0, 0].set_xlim(left=-0.001)
    axes[0, 0].set_xlabel(r"$D_\mathrm{size}$ (symlog axis); $D_\mathrm{cohesion} = 0$")
    axes[0, 0].set_ylabel(r"$N_F$ (fraction of grains in force chains)")
    axes[0, 0].legend(**look.SMALL)
    if sizes:
        right = df[df["D_size"] == sizes[-1]]
        ax = axes[0, 1]
        sns.lineplot(
            data=right, x="D_cohesion", y="N_F", hue="definition", marker="o", errorbar=t_interval, ax=ax
        )
        positive = sorted(v for v in right["D_cohesion"].unique() if v > 0)
        if positive:
            ax.set_xscale("symlog", linthresh=positive[0], linscale=0.5)
            ax.set_xlim(left=0.0, right=positive[-1] * 1.3)
        ax.set_xlabel(rf"$D_\mathrm{{cohesion}}$ at $D_\mathrm{{size}} = {sizes[-1]:g}$")
        ax.set_ylabel(r"$N_F$")
        ax.get_legend().remove()
    n = ds.sizes["seed"]
    fig.suptitle(f"N_F under each chain definition; {n} seed(s), mean and 95 % t-interval", **look.TITLE)
    return fig


def nf_paper_and_prototype(ds: xr.Dataset) -> plt.Figure:
    """N_F against D_size without cohesion under the paper's stated reading and the authors'
    prototype reading (mean and 95 % t-interval over seeds), the span where the paper calls
    N_F constant shaded: the README's figure."""
    df = _long(ds, PAPER_AND_PROTOTYPE)
    df = df[df["D_cohesion"] == 0.0]
    fig, ax = plt.subplots(**look.FRONT_PANEL, layout="constrained")
    positive = sorted(d for d in df["D_size"].unique() if d > 0)
    if positive:
        ax.axvspan(positive[0], 0.1, color="0.92", zorder=0, label="the paper: N_F constant here")
    sns.lineplot(data=df, x="D_size", y="N_F", hue="definition", marker="o", errorbar=t_interval, ax=ax)
    ax.set_xscale("symlog", linthresh=0.01)
    ax.set_xlim(left=-0.001)
    ax.set_xlabel(r"$D_\mathrm{size}$ (symlog axis); $D_\mathrm{cohesion} = 0$")
    ax.set_ylabel(r"$N_F$ (fraction of grains in force chains)")
    ax.legend(**look.SMALL, loc="lower right")
    n = ds.sizes["seed"]
    ax.set_title(
        f"N_F under two readings of the paper; {n} seed(s), mean and 95 % t-interval", **look.SMALL_TITLE
    )
    return fig


def chains_by_definition(state: xr.Dataset, graph: nx.Graph, settings: dict) -> plt.Figure:
    """One packing's chains under the paper's definition (``graph``: the chains step's
    network, the nodes it kept) and Peters' (at ``settings``' tolerance and length)."""
    paper = graph.subgraph([n for n, d in graph.nodes(data=True) if d.get("kept", 1) == 1])
    peters = peters_of(
        state,
        tolerance=settings["peters_tolerance"],
        min_length=settings["peters_min_length"],
        tie_tol=settings["tie_tol"],
    )
    n = state.sizes["particle"]
    a = state.attrs
    return chains_side_by_side(
        state,
        {
            f"paper: N_F = {paper.number_of_nodes() / n:.3f}": paper,
            f"Peters et al., {settings['peters_tolerance']:g} deg: N_F = {peters.N_F:.3f}": peters.graph,
        },
        f"D_size {a['D_size']:g}, D_cohesion {a['D_cohesion']:g}, seed {a['seed']}; {n} grains",
    )
