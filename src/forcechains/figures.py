"""Figures of the paper from the aggregated dataset (seaborn on matplotlib, Agg).

With several seeds a curve is the mean over converged seeds with seaborn's 95 %
bootstrap band; every non-converged case is drawn as a red cross at its value and
left out of the mean, and the legend says so.
"""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
import seaborn as sns  # noqa: E402
import xarray as xr  # noqa: E402

from .params import radii  # noqa: E402

HEX_PEAKS = (1.0, math.sqrt(3.0), 2.0, math.sqrt(7.0), 3.0)


def save(fig: plt.Figure, stem: str | Path) -> list[Path]:
    """Save as ``stem.png`` (200 dpi) and ``stem.pdf``; close the figure."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    paths = [stem.with_suffix(".png"), stem.with_suffix(".pdf")]
    fig.savefig(paths[0], dpi=200, bbox_inches="tight")
    fig.savefig(paths[1], bbox_inches="tight")
    plt.close(fig)
    return paths


def _table(ds: xr.Dataset, var: str) -> pd.DataFrame:
    df = ds[[var, "converged"]].to_dataframe().reset_index()
    return df[df["converged"] >= 0]


def _mark_unconverged(ax: plt.Axes, df: pd.DataFrame, x: str, var: str) -> None:
    bad = df[df["converged"] == 0]
    if len(bad):
        ax.scatter(
            bad[x], bad[var], marker="x", color="red", s=40, zorder=5, label="not converged (excluded)"
        )


def _seeds_note(ds: xr.Dataset) -> str:
    n = ds.sizes["seed"]
    return f"{n} seed{'s' if n > 1 else ''}" + (": mean and 95 % CI" if n > 1 else "")


def nf_vs_disorder(ds: xr.Dataset, D_cohesion: float = 0.0) -> plt.Figure:
    """Paper fig. 4.1: N_F against D_size, cohesionless."""
    fig, ax = plt.subplots(figsize=(5, 3.6))
    df = _table(ds.sel(D_cohesion=D_cohesion), "N_F")
    good = df[df["converged"] == 1]
    sns.lineplot(data=good, x="D_size", y="N_F", marker="o", errorbar=("ci", 95), ax=ax, label="converged")
    _mark_unconverged(ax, df, "D_size", "N_F")
    ax.set_xscale("symlog", linthresh=0.01)
    ax.set_xlim(left=-0.001)
    ax.set_xlabel(r"$D_\mathrm{size}$ (symlog axis)")
    ax.set_ylabel(r"$N_F$ (fraction of grains in force chains)")
    ax.set_title(rf"$D_\mathrm{{cohesion}} = {D_cohesion:g}$; {_seeds_note(ds)}", fontsize=9)
    ax.legend(fontsize=8)
    return fig


def nf_vs_cohesion(ds: xr.Dataset, D_sizes: list[float]) -> plt.Figure:
    """Paper fig. 4.3: N_F against D_cohesion, one curve per D_size."""
    fig, ax = plt.subplots(figsize=(5, 3.6))
    df = _table(ds.sel(D_size=D_sizes), "N_F")
    good = df[df["converged"] == 1].copy()
    good["D_size"] = good["D_size"].map(lambda v: f"{v:g}")
    sns.lineplot(data=good, x="D_cohesion", y="N_F", hue="D_size", marker="o", errorbar=("ci", 95), ax=ax)
    _mark_unconverged(ax, df, "D_cohesion", "N_F")
    ax.set_xlabel(r"$D_\mathrm{cohesion} = K_\mathrm{att}/K_\mathrm{rep}$")
    ax.set_ylabel(r"$N_F$")
    ax.set_title(_seeds_note(ds), fontsize=9)
    ax.legend(title=r"$D_\mathrm{size}$", fontsize=8)
    return fig


def rdf_panels(ds: xr.Dataset, D_sizes: list[float], D_cohesion: float = 0.0) -> plt.Figure:
    """Paper fig. 4.2: g(r) per D_size against r/a, hex-lattice peaks marked."""
    n = len(D_sizes)
    cols = 2 if n > 1 else 1
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 2.8 * rows), squeeze=False, sharex=True)
    for ax, dsz in zip(axes.flat, D_sizes, strict=False):
        sub = ds.sel(D_size=dsz, D_cohesion=D_cohesion)
        ok = sub["converged"] == 1
        a = 2 * max(radii(dsz))
        if int(ok.sum()):
            g = sub["g_r"].where(ok).mean("seed")
            ax.plot(sub["r"] / a, g, lw=1, color="k")
        else:
            ax.text(0.5, 0.5, "no converged case", transform=ax.transAxes, ha="center", color="red")
        for p in HEX_PEAKS:
            ax.axvline(p, color="tab:orange", lw=0.6, ls=":")
        n_bad = int((sub["converged"] == 0).sum())
        note = f", {n_bad} not converged (excluded)" if n_bad else ""
        ax.set_title(rf"$D_\mathrm{{size}} = {dsz:g}$ ({int(ok.sum())} seeds{note})", fontsize=9)
        ax.set_ylabel("g(r)")
    for ax in axes[-1]:
        ax.set_xlabel(r"$r/a$ ($a$ = largest diameter; dotted: hex peaks 1, $\sqrt{3}$, 2, $\sqrt{7}$, 3)")
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    fig.tight_layout()
    return fig
