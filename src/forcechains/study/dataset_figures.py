"""Figures of the paper from the aggregated dataset (seaborn on matplotlib, Agg).

With several seeds a curve is the mean over converged seeds with a 95 % t-interval
over the seeds (``claim_statistics.t_interval``; a bootstrap band is unreliable with 3-5 seeds);
every non-converged case is drawn as a red cross at its value and
left out of the mean, and the legend says so.
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import seaborn as sns  # noqa: E402
import xarray as xr  # noqa: E402

from ..model.params import radii  # noqa: E402
from . import look  # noqa: E402
from .claim_statistics import t_interval  # noqa: E402

HEX_PEAKS = (1.0, math.sqrt(3.0), 2.0, math.sqrt(7.0), 3.0)


def _table(ds: xr.Dataset, var: str) -> pd.DataFrame:
    df = ds[[var, "converged"]].to_dataframe().reset_index()
    return df[df["converged"] >= 0]


def _mark_unconverged(ax: plt.Axes, df: pd.DataFrame, x: str, var: str) -> None:
    """Red crosses at their value for cases that ran but did not converge; red
    triangles on the x axis for cases that failed (no value)."""
    ran = df["converged"] == 0
    bad = df[ran & np.isfinite(df[var])]
    if len(bad):
        ax.scatter(bad[x], bad[var], marker="x", color="red", **look.MARK, label="not converged (excluded)")
    failed = df[ran & ~np.isfinite(df[var])]
    if len(failed):
        ax.scatter(
            failed[x],
            np.zeros(len(failed)),
            marker="v",
            color="red",
            **look.MARK,
            clip_on=False,
            label="failed: no result (see dataset)",
        )


def _seeds_note(ds: xr.Dataset) -> str:
    n = ds.sizes["seed"]
    return f"{n} seed{'s' if n > 1 else ''}" + (": mean and 95 % t-interval" if n > 1 else "")


def nf_vs_disorder(ds: xr.Dataset) -> plt.Figure:
    """Paper fig. 4.1: N_F against D_size, cohesionless (the cases at D_cohesion 0)."""
    D_cohesion = 0.0
    fig, ax = plt.subplots(**look.PANEL)
    df = _table(ds.sel(D_cohesion=D_cohesion), "N_F")
    good = df[df["converged"] == 1]
    sns.lineplot(data=good, x="D_size", y="N_F", marker="o", errorbar=t_interval, ax=ax, label="converged")
    _mark_unconverged(ax, df, "D_size", "N_F")
    ax.set_xscale("symlog", linthresh=0.01)
    ax.set_xlim(left=-0.001)
    ax.set_xlabel(r"$D_\mathrm{size}$ (symlog axis)")
    ax.set_ylabel(r"$N_F$ (fraction of grains in force chains)")
    ax.set_title(rf"$D_\mathrm{{cohesion}} = {D_cohesion:g}$; {_seeds_note(ds)}", **look.TITLE)
    ax.legend(**look.TEXT)
    return fig


def nf_vs_cohesion(ds: xr.Dataset, D_sizes: list[float]) -> plt.Figure:
    """Paper fig. 4.3: N_F against D_cohesion, one curve per D_size."""
    fig, ax = plt.subplots(**look.PANEL)
    df = _table(ds.sel(D_size=D_sizes), "N_F")
    good = df[df["converged"] == 1].copy()
    good["D_size"] = good["D_size"].map(lambda v: f"{v:g}")
    sns.lineplot(data=good, x="D_cohesion", y="N_F", hue="D_size", marker="o", errorbar=t_interval, ax=ax)
    _mark_unconverged(ax, df, "D_cohesion", "N_F")
    positive = sorted(v for v in ds["D_cohesion"].values if v > 0)
    if positive and positive[-1] / positive[0] > 30:
        # the onset values (0.001 ... 0.03) and the paper's (0.1 ... 1) on one axis:
        # logarithmic above the smallest nonzero value, linear from 0 to it
        ax.set_xscale("symlog", linthresh=positive[0], linscale=0.5)
        ax.set_xlim(left=0.0, right=positive[-1] * 1.3)
    ax.set_xlabel(r"$D_\mathrm{cohesion} = K_\mathrm{att}/K_\mathrm{rep}$")
    ax.set_ylabel(r"$N_F$")
    ax.set_title(_seeds_note(ds), **look.TITLE)
    ax.legend(title=r"$D_\mathrm{size}$", **look.TEXT)
    return fig


def rdf_panels(ds: xr.Dataset, D_sizes: list[float]) -> plt.Figure:
    """Paper fig. 4.2: g(r) per D_size against r/a, hex-lattice peaks marked; cohesionless
    (the cases at D_cohesion 0)."""
    D_cohesion = 0.0
    n = len(D_sizes)
    cols = 2 if n > 1 else 1
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(
        rows,
        cols,
        figsize=(look.RDF_PANEL[0] * cols, look.RDF_PANEL[1] * rows),
        squeeze=False,
        sharex=True,
        layout="constrained",
    )
    for ax, dsz in zip(axes.flat, D_sizes, strict=False):
        sub = ds.sel(D_size=dsz, D_cohesion=D_cohesion)
        ok = sub["converged"] == 1
        a = 2 * max(radii(dsz))
        if int(ok.sum()):
            g = sub["g_r"].where(ok).mean("seed")
            ax.plot(sub["r"] / a, g, **look.CURVE, color="k")
            if "ref_g_r" in ds and bool(np.isclose(ds["ref_D_size"].values, dsz).any()):
                ref = ds.sel(ref_D_size=dsz, method="nearest")
                n_ref = int((ref["ref_converged"] == 1).sum())
                g_ref = ref["ref_g_r"].where(ref["ref_converged"] == 1).mean("ref_seed")
                label = f"amorphous reference ({n_ref} seeds)"
                ax.plot(ds["r"] / a, g_ref, **look.REFERENCE, color="tab:blue", label=label)
                ax.legend(**look.SMALL)
        else:
            ax.text(0.5, 0.5, "no converged case", transform=ax.transAxes, ha="center", color="red")
        for p in HEX_PEAKS:
            ax.axvline(p, color="tab:orange", **look.GUIDE)
        n_bad = int((sub["converged"] == 0).sum())
        note = f", {n_bad} not converged (excluded)" if n_bad else ""
        ax.set_title(rf"$D_\mathrm{{size}} = {dsz:g}$ ({int(ok.sum())} seeds{note})", **look.TITLE)
        ax.set_ylabel("g(r)")
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    for col in range(cols):  # the lowest shown panel of each column carries the x axis
        ax = [axes[row, col] for row in range(rows) if row * cols + col < n][-1]
        ax.xaxis.set_tick_params(labelbottom=True)
        ax.set_xlabel(r"$r/a$ ($a$ = largest diameter; dotted: hex peaks 1, $\sqrt{3}$, 2, $\sqrt{7}$, 3)")
    return fig


# ---------------------------------------------------------------------------------
# Per-case figures of the paper (2.1b, 2.2, 2.3, 2.4, 4.4) and N_F against order


def contact_law(delta: float) -> plt.Figure:
    """Paper fig. 2.1b: the force law for R_i = R_j = 0.5, K_rep = K_att = 1, drawn
    from ``contact.force``; repulsion positive."""
    from ..model.contact import distances, force

    r_rep, r_mid, r_cut = distances(0.5, 0.5, delta)
    r = np.linspace(r_rep - 3 * (r_cut - r_rep), r_cut + (r_cut - r_rep), 1201)
    fig, ax = plt.subplots(**look.LAW_PANEL)
    ax.plot(r, force(r, 0.5, 0.5, 1.0, 1.0, delta), color="k")
    ax.axhline(0, **look.ZERO)
    for v, name in ((r_rep, r"$r_\mathrm{rep}$"), (r_mid, r"$r_\mathrm{mid}$"), (r_cut, r"$r_\mathrm{cut}$")):
        ax.axvline(v, color="tab:orange", **look.GUIDE)
        ax.annotate(name, (v, ax.get_ylim()[1]), ha="center", va="bottom", **look.TEXT)
    ax.set_xlabel(r"centre distance $r_{ij}$  [d]")
    ax.set_ylabel(r"normal force $F$ (repulsion > 0)  [$K$ d]")
    ax.set_title(
        rf"$R_i = R_j = 0.5$, $K_\mathrm{{rep}} = K_\mathrm{{att}} = 1$, $\delta = {delta:g}$", **look.TITLE
    )
    return fig


def _reference_points(ds: xr.Dataset, var: str) -> tuple[np.ndarray, np.ndarray]:
    """(order measure, N_F) of the amorphous reference's converged packings (empty without)."""
    if f"ref_{var}" not in ds or "ref_N_F" not in ds:
        return np.array([]), np.array([])
    ok = (ds["ref_converged"] == 1).values.ravel()
    return ds[f"ref_{var}"].values.ravel()[ok], ds["ref_N_F"].values.ravel()[ok]


def nf_vs_order(ds: xr.Dataset) -> plt.Figure:
    """N_F against the packing order (cohesionless cases), one colour per D_size: the local
    |psi_6| (mean of |psi_6,i|) and the global |<psi_6>| (modulus of the mean); the amorphous
    reference's packings as black stars, the perfect lattice at 1."""
    fig, axes = plt.subplots(1, 2, **look.ORDER_PANELS, sharey=True, layout="constrained")
    cols = ["N_F", "psi6", "converged"] + (["psi6_global"] if "psi6_global" in ds else [])
    df = ds.sel(D_cohesion=0.0)[cols].to_dataframe().reset_index()
    good = df[df["converged"] == 1].copy()
    good["D_size"] = good["D_size"].map(lambda v: f"{v:g}")
    bad = df[df["converged"] == 0]
    panels = (
        ("psi6", r"local order $\langle|\psi_{6,i}|\rangle$ (1 = triangular lattice)"),
        ("psi6_global", r"global order $|\langle\psi_{6,i}\rangle|$ (1 = triangular lattice)"),
    )
    for ax, (var, label) in zip(axes, panels, strict=True):
        if var not in df:
            ax.set_visible(False)
            continue
        sns.scatterplot(data=good, x=var, y="N_F", hue="D_size", ax=ax, **look.POINT, legend=var == "psi6")
        if len(bad):
            ax.scatter(bad[var], bad["N_F"], marker="x", color="red", label="not converged")
        rx, ry = _reference_points(ds, var)
        if rx.size:
            sizes = ", ".join(f"{v:g}" for v in ds["ref_D_size"].values)
            label = f"amorphous reference (D_size {sizes})"
            ax.scatter(rx, ry, marker="*", **look.STAR, color="k", label=label)
            # a legend made again keeps the D_size key's title only if given it again
            ax.legend(title=r"$D_\mathrm{size}$" if var == "psi6" else None, **look.SMALL)
        ax.set_xlabel(label)
    axes[0].set_ylabel(r"$N_F$")
    fig.suptitle(rf"$D_\mathrm{{cohesion}} = 0$; {_seeds_note(ds)}", **look.TITLE)
    return fig


def study(ds: xr.Dataset, x: str, title: str) -> plt.Figure:
    """How N_F responds to a study's variants, per (D_size, D_cohesion); mean and 95 %
    t-interval over converged seeds. With ``x = n_grains`` a second panel shows the seed spread
    (standard deviation of N_F) against system size."""
    df = ds[["N_F", "converged", "n_grains"]].to_dataframe().reset_index()
    df = df[df["converged"] == 1].copy()
    df["case"] = [f"D_size {a:g}, D_coh {b:g}" for a, b in zip(df["D_size"], df["D_cohesion"], strict=True)]
    n_bad = int((ds["converged"] == 0).sum())
    note = f"; {n_bad} not converged (excluded)" if n_bad else ""
    if x == "n_grains":
        fig, (a1, a2) = plt.subplots(1, 2, **look.SIZE_PANELS)
        sns.lineplot(data=df, x="n_grains", y="N_F", hue="case", marker="o", errorbar=t_interval, ax=a1)
        a1.set_xscale("log")
        a1.set_xlabel("grains per case")
        a1.set_title(f"{title}: mean and 95 % t-interval over seeds{note}", **look.TITLE)
        spread = df.groupby(["case", "n_grains"])["N_F"].std(ddof=1).reset_index()
        sns.lineplot(data=spread, x="n_grains", y="N_F", hue="case", marker="o", ax=a2, legend=False)
        a2.set_xscale("log")
        a2.set_yscale("log")
        a2.set_xlabel("grains per case")
        a2.set_ylabel(r"seed-to-seed std of $N_F$")
        sizes = sorted(set(int(n) for n in df["n_grains"]))
        for ax in (a1, a2):
            ax.set_xticks(sizes, [str(n) for n in sizes])
            ax.minorticks_off()
        a2.set_title("seed spread", **look.TITLE)
    else:
        fig, a1 = plt.subplots(figsize=(max(5, 0.9 * ds.sizes["variant"] + 2) + 2.2, 3.8))
        sns.pointplot(
            data=df,
            x="variant",
            y="N_F",
            hue="case",
            errorbar=t_interval,
            dodge=0.4,
            ax=a1,
            linestyle="none",
            markersize=4,
        )
        a1.tick_params(axis="x", rotation=30)
        a1.set_title(f"{title}: mean and 95 % t-interval over seeds{note}", **look.TITLE)
    a1.set_ylabel(r"$N_F$")
    # outside the axes, right: with many groups a legend inside covers the last variants
    a1.legend(**look.OUTSIDE)
    fig.tight_layout()
    return fig
