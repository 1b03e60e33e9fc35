"""Speed against error: protocols compared with a reference protocol on the same cases.

A *protocol* is one variant of a benchmark config (config/benchmark.yaml); every variant
runs the same cases (same lattices, same seeds). For each group of cases (one D_size and
D_cohesion, all seeds) and each observable the *error* of a protocol is the difference of
what the paper reports, computed from the protocol's and from the reference's cases:

- ``N_F`` and the indenter's final height ``y_indenter`` (d): |seed mean - reference seed mean|;
- the distribution of normalized sigma_yy (s = sigma_yy / mean, all seeds pooled):
  Kolmogorov-Smirnov distance to the reference's pooled distribution;
- g(r) (seed mean): L2 distance sqrt(integral (g - g_ref)^2 dr) to the reference's.

The *noise floor* of each observable is the reference's own seed-to-seed spread: the
standard deviation over seeds (N_F, y_indenter), the mean KS / L2 distance between two
reference seeds (distributions). A protocol is "as accurate" on a group when every error
is at most its floor (ratio error / floor <= 1). With a *twin* of the reference (the same
protocol, only the force summation order changed by another neighbour-list skin) the floor
of each observable is the larger of the seed spread and the twin's own error: a chaotic
quench ends in another microstate under round-off alone, and no protocol can be told from
the reference more finely than the reference from itself. Cost = LAMMPS steps x particles
(grains plus indenter points) and wall seconds, summed over the group's cases.

With 3 seeds the strict test (every ratio <= 1 on 6 groups x 4 observables) fails even for
a protocol that only lands in other microstates of the same statistics; so each row also
says whether the difference is *detectable* at all by this many seeds (:func:`resolution`),
and a protocol with no detectable difference on any group is *indistinguishable*.
"""

from __future__ import annotations

import itertools
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from .atomic import write_text_atomic
from .params import case_name

#: Observables compared, with their error and noise-floor definitions (module docstring).
METRICS = ("N_F", "stress_ks", "g_r_l2", "y_indenter")


@dataclass(frozen=True)
class CaseResult:
    """What the comparison needs of one case."""

    N_F: float
    y_indenter: float
    s: np.ndarray  # normalized sigma_yy of every grain (1 = the mean)
    r: np.ndarray
    g_r: np.ndarray
    steps: float  # NaN for a run LAMMPS aborted (unstable); its cost then counts as unknown
    particles: int  # grains + indenter points integrated by LAMMPS
    wall_seconds: float
    converged: bool


def ks_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Two-sample Kolmogorov-Smirnov statistic sup_x |F_a(x) - F_b(x)| of the empirical CDFs."""
    a, b = np.sort(np.asarray(a, float)), np.sort(np.asarray(b, float))
    if a.size == 0 or b.size == 0:
        raise ValueError("ks_distance: both samples must be non-empty")
    x = np.concatenate([a, b])
    fa = np.searchsorted(a, x, side="right") / a.size
    fb = np.searchsorted(b, x, side="right") / b.size
    return float(np.max(np.abs(fa - fb)))


def l2_distance(r: np.ndarray, g1: np.ndarray, g2: np.ndarray) -> float:
    """sqrt(integral (g1 - g2)^2 dr) on equally spaced bin centres r (units: sqrt(d))."""
    r = np.asarray(r, float)
    if r.size < 2 or np.asarray(g1).shape != r.shape or np.asarray(g2).shape != r.shape:
        raise ValueError("l2_distance: g1, g2 and r must have the same length >= 2")
    dr = float(r[1] - r[0])
    return float(np.sqrt(np.sum((np.asarray(g1) - np.asarray(g2)) ** 2) * dr))


def load_case(case_dir: str | Path) -> CaseResult:
    """Read one case of a finished sweep (state.nc, chains.json, rdf.nc, packing.json)."""
    d = Path(case_dir)
    with xr.open_dataset(d / "state.nc") as st:
        st = st.load()
    with xr.open_dataset(d / "rdf.nc") as rd:
        rd = rd.load()
    meta = json.loads((d / "packing.json").read_text())
    chains = json.loads((d / "chains.json").read_text())
    converged = int(st.attrs.get("converged", 0)) == 1
    sigma = st["sigma_yy"].values if "sigma_yy" in st else np.array([])
    return CaseResult(
        N_F=float(chains["N_F"]),
        y_indenter=float(st.attrs["y_indenter"]),
        s=sigma / sigma.mean() if sigma.size else sigma,
        r=rd["r"].values,
        g_r=rd["g_r"].values,
        steps=float(st.attrs["steps"]),
        particles=int(meta["n_grains"]) + int(meta["n_indenter"]),
        wall_seconds=float(st.attrs["wall_seconds"]),
        converged=converged,
    )


def load_variant(cases_dir: str | Path, cases: list[tuple[float, float, int]]) -> dict:
    """``{(D_size, D_cohesion, seed): CaseResult}`` of the given cases under ``cases_dir``."""
    return {c: load_case(Path(cases_dir) / case_name(*c)) for c in cases}


def _pairs_mean(values: list, distance) -> float:
    pairs = list(itertools.combinations(values, 2))
    return float(np.mean([distance(a, b) for a, b in pairs])) if pairs else float("nan")


def errors(reference: list[CaseResult], candidate: list[CaseResult]) -> dict:
    """Errors and noise floors of one group of cases (lists ordered by seed).

    Only converged cases enter; a group whose reference has fewer than two converged
    seeds has no floor (NaN).
    """
    ref = [c for c in reference if c.converged]
    cand = [c for c in candidate if c.converged]
    out: dict = {}
    if not ref or not cand:
        return {f"{k}_{m}": float("nan") for m in METRICS for k in ("error", "floor")}
    for key in ("N_F", "y_indenter"):
        rv = np.array([getattr(c, key) for c in ref])
        cv = np.array([getattr(c, key) for c in cand])
        out[f"error_{key}"] = float(abs(cv.mean() - rv.mean()))
        out[f"floor_{key}"] = float(rv.std(ddof=1)) if rv.size > 1 else float("nan")
    out["error_stress_ks"] = ks_distance(
        np.concatenate([c.s for c in cand]), np.concatenate([c.s for c in ref])
    )
    out["floor_stress_ks"] = _pairs_mean([c.s for c in ref], ks_distance)
    r = ref[0].r
    g_ref = np.mean([c.g_r for c in ref], axis=0)
    g_cand = np.mean([c.g_r for c in cand], axis=0)
    out["error_g_r_l2"] = l2_distance(r, g_cand, g_ref)
    out["floor_g_r_l2"] = _pairs_mean([c.g_r for c in ref], lambda a, b: l2_distance(r, a, b))
    return out


def resolution(metric: str, n_seeds: int) -> float:
    """The error / floor ratio above which a difference is resolved by ``n_seeds`` seeds.

    N_F and indenter height compare seed means: two means of n independent seeds differ
    by sqrt(2/n) x the seed spread in standard deviation, so a difference is detectable
    beyond 2 sqrt(2/n) (two standard errors; 1.63 for 3 seeds). KS and g(r) compare pooled
    distributions against a floor measured between single seeds, which is already larger
    than the pooled comparison's own noise: 1.
    """
    if metric in ("N_F", "y_indenter"):
        return 2.0 * float(np.sqrt(2.0 / n_seeds))
    return 1.0


def ratio(error: float, floor: float) -> float:
    """error / floor; 0 when both are 0, inf when only the floor is."""
    if error == 0.0:
        return 0.0
    return error / floor if floor > 0 else float("inf")


def compare(
    variants: dict[str, dict], reference: str, twin: str | None = None
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Per-group table and per-protocol summary of every variant against ``reference``.

    ``variants`` maps a protocol name to ``{(D_size, D_cohesion, seed): CaseResult}``;
    all must hold the same cases. ``twin`` names the reference's round-off twin (the same
    protocol with only the force summation order changed): where its error exceeds the
    seed spread, that error is the floor (``floor_*``), because no protocol can be told
    from the reference more finely than the reference from itself. ``floor_seed_*`` and
    ``ratio_seed_*`` keep the seed spread alone.
    """
    if reference not in variants:
        raise ValueError(f"reference protocol {reference!r}: not among {sorted(variants)}")
    if twin is not None and twin not in variants:
        raise ValueError(f"twin protocol {twin!r}: not among {sorted(variants)}")
    keys = sorted(variants[reference])
    for name, cases in variants.items():
        if sorted(cases) != keys:
            raise ValueError(f"protocol {name!r}: its cases differ from the reference's")
    groups = sorted({(k[0], k[1]) for k in keys})
    rows = []
    for name, cases in variants.items():
        for ds, dc in groups:
            gk = [k for k in keys if (k[0], k[1]) == (ds, dc)]
            ref = [variants[reference][k] for k in gk]
            cand = [cases[k] for k in gk]
            row = {"protocol": name, "D_size": ds, "D_cohesion": dc, "n_seeds": len(gk)}
            row["converged"] = sum(c.converged for c in cand)
            row["failed"] = sum(not np.isfinite(c.steps) for c in cand)
            row["steps_mean"] = float(np.nanmean([c.steps for c in cand])) if row["failed"] < len(gk) else 0.0
            row["particles"] = cand[0].particles
            # an aborted run's steps are unknown: its group's cost counts the runs that ended
            row["cost"] = float(np.nansum([c.steps * c.particles for c in cand]))
            row["wall_seconds"] = float(sum(c.wall_seconds for c in cand))
            row["speedup"] = sum(c.steps * c.particles for c in ref) / row["cost"] if row["cost"] else np.inf
            row["speedup_seconds"] = sum(c.wall_seconds for c in ref) / row["wall_seconds"]
            row.update(errors(ref, cand))
            twin_errors = errors(ref, [variants[twin][k] for k in gk]) if twin else {}
            for m in METRICS:
                row[f"floor_seed_{m}"] = row[f"floor_{m}"]
                row[f"twin_error_{m}"] = twin_errors.get(f"error_{m}", float("nan"))
                if twin and np.isfinite(row[f"twin_error_{m}"]):
                    row[f"floor_{m}"] = max(row[f"floor_seed_{m}"], row[f"twin_error_{m}"])
                row[f"ratio_{m}"] = ratio(row[f"error_{m}"], row[f"floor_{m}"])
                row[f"ratio_seed_{m}"] = ratio(row[f"error_{m}"], row[f"floor_seed_{m}"])
            row["worst_ratio"] = max(row[f"ratio_{m}"] for m in METRICS)
            row["worst_ratio_seed"] = max(row[f"ratio_seed_{m}"] for m in METRICS)
            for m in METRICS:
                row[f"resolution_{m}"] = resolution(m, len(gk))
            row["detectable"] = bool(
                row["converged"] < len(gk) or any(row[f"ratio_{m}"] > row[f"resolution_{m}"] for m in METRICS)
            )
            row["within_floor"] = bool(row["converged"] == len(gk) and row["worst_ratio"] <= 1.0)
            rows.append(row)
    table = pd.DataFrame(rows)
    summary = (
        table.groupby("protocol", sort=False)
        .agg(
            cost=("cost", "sum"),
            wall_seconds=("wall_seconds", "sum"),
            converged=("converged", "sum"),
            cases=("n_seeds", "sum"),
            worst_ratio=("worst_ratio", "max"),
            worst_ratio_seed=("worst_ratio_seed", "max"),
            groups_within_floor=("within_floor", "sum"),
            groups_detectable=("detectable", "sum"),
            groups=("within_floor", "size"),
            **{f"worst_ratio_{m}": (f"ratio_{m}", "max") for m in METRICS},
        )
        .reset_index()
    )
    ref_row = summary.set_index("protocol").loc[reference]
    summary.insert(1, "speedup", ref_row["cost"] / summary["cost"])
    summary.insert(2, "speedup_seconds", ref_row["wall_seconds"] / summary["wall_seconds"])
    summary["as_accurate"] = summary["groups_within_floor"] == summary["groups"]
    summary["indistinguishable"] = summary["groups_detectable"] == 0
    return table, summary


def pareto_figure(summary: pd.DataFrame, reference: str, target: float = 20.0, n_seeds: int = 3):
    """Cost against error, one numbered point per protocol: speed-up over the reference in
    steps x particles (left) and in wall seconds (right) against the worst error / noise
    floor over all groups and observables. Drawn: the floor (ratio 1), the resolution of
    ``n_seeds`` seeds for seed means (2 sqrt(2/n)), the speed-up target. Green: within the
    floor everywhere; orange: no difference the seeds can detect; red: a detectable
    difference; crosses at the top: not every case converged."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import seaborn as sns

    sns.set_theme(style="whitegrid", context="paper")
    fig, axes = plt.subplots(1, 3, figsize=(15, 5.6), gridspec_kw={"width_ratios": [1, 1, 0.62]})
    converged = summary["converged"] == summary["cases"]
    finite = summary["worst_ratio"].where(converged & np.isfinite(summary["worst_ratio"]))
    top = float(np.nanmax(finite)) * 2.5 if finite.notna().any() else 10.0
    y = finite.fillna(top).clip(lower=1e-2)
    colour = np.where(
        summary["as_accurate"], "tab:green", np.where(summary["indistinguishable"], "tab:orange", "tab:red")
    )
    res = resolution("N_F", n_seeds)
    for ax, xkey, label in (
        (axes[0], "speedup", "speed-up over the reference, LAMMPS steps x particles"),
        (axes[1], "speedup_seconds", "speed-up over the reference, wall seconds (same run)"),
    ):
        for k, (_, row) in enumerate(summary.iterrows()):
            marker = "o" if converged.iloc[k] else "X"
            ax.scatter(row[xkey], y.iloc[k], c=colour[k], marker=marker, s=46, zorder=3)
            ax.annotate(str(k), (row[xkey], y.iloc[k]), fontsize=7, xytext=(4, 2), textcoords="offset points")
        ax.axhline(1.0, color="k", lw=1, ls="--", label="noise floor: reference seed spread (or its twin)")
        ax.axhline(
            res, color="0.4", lw=1, ls="-.", label=f"resolution of {n_seeds} seeds: 2 sqrt(2/n) = {res:.2f}"
        )
        ax.axvline(target, color="tab:blue", lw=1, ls=":", label=f"target {target:g}x")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(5e-3, top * 2)
        ax.set_xlabel(label)
        ax.legend(loc="lower right", fontsize=7)
    axes[0].set_ylabel(
        "worst error / noise floor over all cases\n(N_F, KS of s, g(r) L2, indenter height; 0 drawn at 0.01)"
    )
    axes[2].axis("off")
    lines = [f"{k:2d}  {name}" for k, name in enumerate(summary["protocol"])]
    axes[2].text(0.0, 1.0, "\n".join(lines), va="top", ha="left", family="monospace", fontsize=7.5)
    fig.suptitle(
        f"Speed against error vs '{reference}' (green: within the floor everywhere; orange: "
        "no detectable difference; red: detectable; x: not all converged)",
        fontsize=10,
    )
    fig.tight_layout()
    return fig


def write_csv(table: pd.DataFrame, path: str | Path) -> None:
    """Write ``table`` to ``path`` through a temporary name (never a half-written CSV)."""
    write_text_atomic(table.to_csv(index=False, float_format="%.6g"), path)


def markdown(summary: pd.DataFrame) -> str:
    """The per-protocol summary as a Markdown table (README, logs)."""
    cols = [
        ("protocol", "protocol", "{}"),
        ("speedup", "speed-up (steps x particles)", "{:.1f}"),
        ("speedup_seconds", "speed-up (seconds)", "{:.1f}"),
        ("converged", "converged", "{:d}"),
        ("worst_ratio_N_F", "N_F", "{:.2f}"),
        ("worst_ratio_stress_ks", "KS(s)", "{:.2f}"),
        ("worst_ratio_g_r_l2", "g(r)", "{:.2f}"),
        ("worst_ratio_y_indenter", "indenter", "{:.2f}"),
        ("worst_ratio_seed", "worst vs seed spread alone", "{:.2f}"),
        ("as_accurate", "within floor", "{}"),
        ("indistinguishable", "indistinguishable", "{}"),
    ]
    lines = [
        "| " + " | ".join(h for _, h, _ in cols) + " |",
        "|" + "---|" * len(cols),
    ]
    for _, row in summary.iterrows():
        cells = []
        for key, _, fmt in cols:
            v = row[key]
            if key == "converged":
                cells.append(f"{int(v)}/{int(row['cases'])}")
            elif key in ("as_accurate", "indistinguishable"):
                cells.append("yes" if v else "no")
            else:
                cells.append(fmt.format(v))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"
