"""Speed against error, written out (``forcechains.bench.speed``): the per-group table as CSV
and Markdown, the chosen protocol's line, and the speed-against-error (Pareto) figure.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

from ..infra.atomic import write_text_atomic
from .distance import METRICS
from .speed import ACCEPTANCE_RULE, ERROR_FACTOR

#: Marker of each seed set in the figure (filled for the choose seeds, hollow otherwise).
SET_MARKERS = {"choose": "o", "confirm": "s"}
#: The figure's look (sizes, weights, fonts; mutmut leaves module constants alone): what it
#: shows is tested, not how large or heavy it is drawn.
FILLED = dict(s=46, zorder=3)
HOLLOW = dict(linewidths=1.5, s=90, zorder=3)
RING = dict(s=180, zorder=4)
LABEL = dict(fontsize=7, xytext=(4, 2), textcoords="offset points")
LINE = dict(lw=1)
LEGEND = dict(loc="best", fontsize=7)
KEY = dict(va="top", ha="left", family="monospace", fontsize=7.5)
LAYOUT = dict(figsize=(15, 5.6), gridspec_kw={"width_ratios": [1, 1, 0.62]})
THEME = dict(style="whitegrid", context="paper")
TITLE = dict(fontsize=10)


def _point(ax, x: float, y: float, colour: str, seed_set: str, **kw) -> None:
    marker = SET_MARKERS.get(seed_set, "^")
    if seed_set == "choose":
        ax.scatter(x, y, c=colour, marker=marker, **FILLED, **kw)
    else:  # hollow and larger: a held-out point on top of its choose point shows both
        ax.scatter(x, y, facecolors="none", edgecolors=colour, marker=marker, **HOLLOW, **kw)


def pareto_figure(summary: pd.DataFrame, reference: str, target: float = 20.0):
    """Cost against error: speed-up over the reference in steps x particles (left) and in
    wall seconds (right) against the pooled ratio mean error / mean round-off floor over the
    set's cases, worst observable (``pooled_ratio``), one numbered point per protocol and
    seed set (marker: seed set; hollow: held out). Green: accepted; red: rejected; grey at
    the top: not every case converged; ringed: the chosen protocol. Drawn: the ratio
    ``ERROR_FACTOR`` and the speed-up target."""
    import matplotlib

    matplotlib.use("Agg")  # pragma: no mutate: backend
    import matplotlib.pyplot as plt
    import seaborn as sns

    sns.set_theme(**THEME)
    fig, axes = plt.subplots(1, 3, **LAYOUT)
    converged = summary["converged"] == summary["cases"]
    finite = summary["pooled_ratio"].where(converged & np.isfinite(summary["pooled_ratio"]))
    top = float(np.nanmax(finite)) * 2.5 if finite.notna().any() else 10.0
    y = finite.fillna(top).clip(lower=1e-2)
    colour = np.where(~converged, "0.5", np.where(summary["accepted"], "tab:green", "tab:red"))
    number = {name: k for k, name in enumerate(dict.fromkeys(summary["protocol"]))}
    for ax, xkey, label in (
        (axes[0], "speedup", "speed-up over the reference, LAMMPS steps x particles"),
        (axes[1], "speedup_seconds", "speed-up over the reference, wall seconds (same run)"),
    ):
        for k, (_, row) in enumerate(summary.iterrows()):
            _point(ax, row[xkey], y.iloc[k], colour[k], row["seed_set"])
            if row["chosen"]:
                ax.scatter(row[xkey], y.iloc[k], facecolors="none", edgecolors="k", **RING)
            ax.annotate(str(number[row["protocol"]]), (row[xkey], y.iloc[k]), **LABEL)
        for set_name in dict.fromkeys(summary["seed_set"]):
            seeds = summary.loc[summary["seed_set"] == set_name, "seeds"].iloc[0]
            _point(ax, [], [], "0.3", set_name, label=f"{set_name} seeds {seeds}")
        ax.axhline(ERROR_FACTOR, color="k", ls="--", label=f"{ERROR_FACTOR:g} x the round-off floor", **LINE)
        ax.axvline(target, color="tab:blue", ls=":", label=f"target {target:g}x", **LINE)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(5e-3, top * 2)
        ax.set_xlabel(label)
        ax.legend(**LEGEND)
    axes[0].set_ylabel(
        "mean error / mean round-off floor over all cases, worst of\n"
        "N_F, indenter height, KS of s, g(r) L2 (0 drawn at 0.01)"
    )
    axes[2].axis("off")
    lines = [f"{k:2d}  {name}" for name, k in number.items()]
    axes[2].text(0.0, 1.0, "\n".join(lines), **KEY)
    fig.suptitle(
        f"Speed against error vs '{reference}', paired by case (green: accepted; red: rejected; "
        "grey: not all converged; ringed: chosen)",
        **TITLE,
    )
    fig.tight_layout()
    return fig


def write_csv(table: pd.DataFrame, path: str | Path) -> None:
    """Write ``table`` to ``path`` through a temporary name (never a half-written CSV)."""
    write_text_atomic(table.to_csv(index=False, float_format="%.6g"), path)


def _cell(value: float, fmt: str) -> str:
    return "-" if isinstance(value, float) and math.isnan(value) else fmt.format(value)


def markdown(summary: pd.DataFrame, table: pd.DataFrame | None = None, exclude: tuple[str, ...] = ()) -> str:
    """The per-protocol summary as a Markdown table under the acceptance rule, and the choice;
    with ``table`` (``compare``'s first result) also the per-group table (``group_markdown``)
    of the protocols not in ``exclude``."""
    cols = [
        ("speedup", "speed-up (steps x particles)", "{:.1f}"),
        ("speedup_seconds", "speed-up (seconds)", "{:.1f}"),
        ("speedup_viscous", "vs viscous (steps x particles)", "{:.1f}"),
        ("speedup_viscous_seconds", "vs viscous (seconds)", "{:.1f}"),
        *[(f"pooled_ratio_{m}", f"pooled ratio {m}", "{:.2f}") for m in METRICS],
        *[(f"worst_ratio_{m}", f"worst group ratio {m}", "{:.2f}") for m in METRICS],
    ]
    head = ["protocol", "seeds", *[h for _, h, _ in cols[:4]], "converged", *[h for _, h, _ in cols[4:]]]
    head += [f"UCB / limit {m}" for m in METRICS] + ["shifted groups", "accepted", "chosen", "confirmed"]
    lines = [
        f"Acceptance rule: {ACCEPTANCE_RULE}",
        "",
        "| " + " | ".join(head) + " |",
        "|" + "---|" * len(head),
    ]
    for _, row in summary.iterrows():
        cells = [row["protocol"], f"{row['seed_set']} {row['seeds']}"]
        cells += [_cell(row[k], f) for k, _, f in cols[:4]] + [f"{int(row['converged'])}/{int(row['cases'])}"]
        cells += [_cell(row[k], f) for k, _, f in cols[4:]]
        cells += [f"{row[f'ucb_{m}']:.3g} / {row[f'limit_{m}']:.3g}" for m in METRICS]
        cells += [str(int(row["shifted_groups"])), "yes" if row["accepted"] else "no"]
        cells += ["yes" if row["chosen"] else "", row["confirmed"]]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", choice_line(summary, exclude[0] if exclude else None)]
    if table is not None:
        lines += ["", "## Per group", "", group_markdown(table, exclude)]
    return "\n".join(lines).rstrip("\n") + "\n"


def group_markdown(table: pd.DataFrame, exclude: tuple[str, ...] = ()) -> str:
    """Per protocol, seed set and group (D_size, D_cohesion): the paired mean error over the
    floor of each observable (``e / f``, the floor in brackets) and the signed N_F shift
    with its 95 % interval -- where a rejected protocol's error comes from."""
    head = ["protocol", "seeds", "D_size", "D_cohesion", "converged"]
    head += [f"{m}: e / floor (floor)" for m in METRICS] + ["d N_F [95 % interval]"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for _, row in table[~table["protocol"].isin(exclude)].iterrows():
        cells = [row["protocol"], row["seed_set"], f"{row['D_size']:g}", f"{row['D_cohesion']:g}"]
        cells.append(f"{int(row['converged'])}/{int(row['cases'])}")
        cells += [
            f"{_cell(row[f'ratio_{m}'], '{:.2f}')} ({_cell(row[f'floor_{m}'], '{:.2g}')})" for m in METRICS
        ]
        cells.append(
            f"{_cell(row['d_N_F'], '{:+.4f}')} [{_cell(row['d_N_F_lo'], '{:+.4f}')}, "
            f"{_cell(row['d_N_F_hi'], '{:+.4f}')}]"
        )
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def choice_line(summary: pd.DataFrame, reference: str | None = None) -> str:
    """One sentence: the chosen protocol, its speed-up, and whether the held-out seeds confirm
    it; with ``reference``, where nothing is chosen, also whether the reference passes the rule
    against its own floor (if not, the floor's spread alone defeats rule (b) on these cases)."""
    choose = summary[summary["seed_set"] == "choose"]
    seeds = choose["seeds"].iloc[0] if len(choose) else ""
    chosen = choose[choose["chosen"]]
    if not len(chosen):
        text = f"No candidate (a protocol other than the reference and its twin) is accepted on seeds {seeds}"
        own = choose[choose["protocol"] == reference]
        if len(own) and not own["accepted"].iloc[0]:
            text += (
                "; the reference itself, with zero error, is not accepted against its own floor: "
                "on these few cases the floor's own spread puts rule (b)'s bound above its limit"
            )
        return text + "."
    row = chosen.iloc[0]
    t = row["speedup_seconds"]
    seconds = f"{t:.1f} in seconds" if math.isfinite(t) else "seconds unknown (a run resumed)"
    text = (
        f"Chosen on seeds {seeds}: {row['protocol']} (the cheapest accepted; speed-up "
        f"{row['speedup']:.1f} in steps x particles, {seconds})"
    )
    confirm = summary[(summary["seed_set"] == "confirm") & summary["chosen"]]
    if len(confirm):
        text += f"; on the held-out seeds {confirm['seeds'].iloc[0]}: {row['confirmed']}"
    return text + "."
