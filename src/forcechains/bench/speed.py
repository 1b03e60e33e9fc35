"""Speed against error: protocols compared with a reference protocol, case by case.

A *protocol* is one variant of a benchmark config (config/benchmark.yaml); every variant
runs the same cases (same lattice, same seed), so a protocol is compared with the
reference case by case. For each case k = (D_size, D_cohesion, seed) and observable m the
*paired distance* e_k of the protocol's case to the reference's same case is

- N_F and the indenter's final height y_indenter (d): |cand - ref|; for these two also the
  signed paired difference d_k = cand - ref;
- the normalized sigma_yy of the grains (s = sigma_yy / mean), ``stress_ks``: the
  Kolmogorov-Smirnov distance between the two cases' samples;
- g(r), ``g_r_l2``: the L2 distance sqrt(integral (g_cand - g_ref)^2 dr).

The *round-off floor* comes from the reference's twin (``benchmark.twin``: the reference
with only the neighbour skin changed, i.e. another force summation order): its paired
distances f_k to the reference, computed the same way. A chaotic quench ends in another
microstate under round-off alone, so no protocol can be told from the reference more
finely than the reference from itself. Per group (D_size, D_cohesion) and observable the
floor is mean_k f_k and the ratio mean_k e_k / mean_k f_k (0 if both are 0, inf if only
the floor is). A case enters the distances only where the protocol, the reference and the
twin all converged on it.

Acceptance rule (``ERROR_FACTOR``, ``CONFIDENCE``): a protocol is accepted on a set of
seeds when (a) every one of its cases on those seeds converged, and (b) for every
observable m, over all cases of all groups on those seeds, the one-sided 95 % upper
confidence bound (Student t) of mean_k (e_k - f_k) is at most 0.5 x mean_k f_k -- its
errors are at most 1.5 x the round-off floor at 95 % confidence -- and (c) for N_F and
y_indenter, no group shows a systematic shift beyond its floor: no group whose 95 %
t-interval of mean d_k lies entirely outside [-floor, +floor].

Held-out seeds: the comparison is made separately on ``benchmark.choose_seeds`` and on
``benchmark.confirm_seeds``. The *chosen* protocol is the cheapest (LAMMPS steps x
particles, summed over its cases on the choose seeds) of those accepted on the choose
seeds, the reference and the twin excepted; it is *confirmed* if it is accepted on the
confirm seeds too (the choice stands either way). Costs: LAMMPS steps x particles (grains
plus indenter points) and wall seconds, summed over a seed set's cases; speed-ups over the
reference and, if the config names one (``benchmark.viscous_reference``), over the
reference with viscous drag instead of Langevin, so that no gain is counted that is only a
cheaper thermostat.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from ..infra.atomic import write_text_atomic
from ..infra.stats import t_interval
from ..model.params import case_name

#: Observables compared (module docstring); ``SIGNED`` ones also have signed differences d_k.
METRICS = ("N_F", "y_indenter", "stress_ks", "g_r_l2")
SIGNED = ("N_F", "y_indenter")
#: Rule (b): a protocol's mean error may be at most this multiple of the mean floor.
ERROR_FACTOR = 1.5
#: Rule (b): one-sided confidence of the upper bound; rule (c): of the two-sided interval.
CONFIDENCE = 0.95
#: The acceptance rule, word for word as the module docstring and the Markdown state it.
ACCEPTANCE_RULE = (
    "a protocol is accepted on a set of seeds when (a) every one of its cases on those seeds "
    "converged, and (b) for every observable m, over all cases of all groups on those seeds, the "
    "one-sided 95 % upper confidence bound (Student t) of mean_k (e_k - f_k) is at most "
    "0.5 x mean_k f_k -- its errors are at most 1.5 x the round-off floor at 95 % confidence -- "
    "and (c) for N_F and y_indenter, no group shows a systematic shift beyond its floor: no group "
    "whose 95 % t-interval of mean d_k lies entirely outside [-floor, +floor]."
)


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
    wall_seconds: float  # NaN for a run resumed from a checkpoint (its seconds are a segment's)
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


def resumed_run(run_json: str | Path) -> bool:
    """Whether the simulation a ``run.json`` records resumed from a checkpoint (then its
    ``wall_seconds`` time only the last segment)."""
    return int(json.loads(Path(run_json).read_text()).get("resumed_from_step", 0)) > 0


def load_case(case_dir: str | Path) -> CaseResult:
    """Read one case of a finished sweep (state.nc, chains.json, rdf.nc, packing.json, run.json)."""
    d = Path(case_dir)
    with xr.open_dataset(d / "state.nc") as st:
        st = st.load()
    with xr.open_dataset(d / "rdf.nc") as rd:
        rd = rd.load()
    meta = json.loads((d / "packing.json").read_text())
    chains = json.loads((d / "chains.json").read_text())
    resumed = resumed_run(d / "run.json")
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
        # a resumed run's wall_seconds time only its last segment: its seconds are unknown
        wall_seconds=math.nan if resumed else float(st.attrs["wall_seconds"]),
        converged=converged,
    )


def load_variant(cases_dir: str | Path, cases: list[tuple[float, float, int]]) -> dict:
    """``{(D_size, D_cohesion, seed): CaseResult}`` of the given cases under ``cases_dir``."""
    return {c: load_case(Path(cases_dir) / case_name(*c)) for c in cases}


def distances(case: CaseResult, ref: CaseResult) -> dict[str, float]:
    """Paired distances of ``case`` to the reference's same case, one per ``METRICS``, and
    the signed differences ``d_N_F``, ``d_y_indenter`` (case - reference)."""
    out = {
        "N_F": abs(case.N_F - ref.N_F),
        "y_indenter": abs(case.y_indenter - ref.y_indenter),
        "stress_ks": ks_distance(case.s, ref.s),
        "g_r_l2": l2_distance(ref.r, case.g_r, ref.g_r),
    }
    return out | {f"d_{m}": getattr(case, m) - getattr(ref, m) for m in SIGNED}


def ratio(error: float, floor: float) -> float:
    """error / floor; 0 when both are 0, inf when only the floor is, NaN when either is."""
    if math.isnan(error) or math.isnan(floor):
        return math.nan
    if error == 0.0:
        return 0.0
    return error / floor if floor > 0 else math.inf


def upper_bound(values: np.ndarray, confidence: float = CONFIDENCE) -> float:
    """One-sided ``confidence`` upper bound (Student t) of the mean of the finite values;
    inf with fewer than two (no spread to bound the mean by)."""
    v = np.asarray(values, float)
    if np.isfinite(v).sum() < 2:
        return math.inf
    return t_interval(v, 2.0 * confidence - 1.0)[1]


def _mean(values: np.ndarray) -> float:
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    return float(v.mean()) if v.size else math.nan


def _interval(values) -> tuple[float, float]:
    """Two-sided ``CONFIDENCE`` t-interval of the mean of the finite values; NaN with fewer
    than two."""
    v = np.asarray(values, float)
    return t_interval(v, CONFIDENCE) if np.isfinite(v).sum() >= 2 else (math.nan, math.nan)


def paired_cases(variants: dict[str, dict], reference: str, twin: str) -> pd.DataFrame:
    """One row per protocol and case: convergence, cost, wall seconds, the paired distances
    ``e_<m>`` and differences ``d_<m>`` to the reference and the twin's ``f_<m>``; NaN on a
    case where the protocol, the reference or the twin did not converge."""
    ref, tw = variants[reference], variants[twin]
    missing = dict.fromkeys(
        [f"e_{m}" for m in METRICS] + [f"d_{m}" for m in SIGNED] + [f"f_{m}" for m in METRICS], math.nan
    )
    floor = {k: distances(tw[k], ref[k]) for k in ref if ref[k].converged and tw[k].converged}
    rows = []
    for name, cases in variants.items():
        for k in sorted(cases):
            c = cases[k]
            row = {"protocol": name, "D_size": k[0], "D_cohesion": k[1], "seed": k[2]}
            row |= {"converged": c.converged, "cost": c.steps * c.particles, "wall_seconds": c.wall_seconds}
            row |= missing
            if c.converged and k in floor:
                e = distances(c, ref[k])
                row |= {f"e_{m}": e[m] for m in METRICS} | {f"d_{m}": e[f"d_{m}"] for m in SIGNED}
                row |= {f"f_{m}": floor[k][m] for m in METRICS}
            rows.append(row)
    return pd.DataFrame(rows)


def _group_row(cases: pd.DataFrame) -> dict:
    """Paired means, floors, ratios and the shift intervals of one group's cases."""
    row = {"cases": len(cases), "converged": int(cases["converged"].sum())}
    # an aborted run's steps are unknown: the cost counts the runs that ended; the seconds
    # are unknown if any run's are (resumed from a checkpoint)
    seconds = float(cases["wall_seconds"].sum(skipna=False))
    row |= {"cost": float(np.nansum(cases["cost"])), "wall_seconds": seconds}
    for m in METRICS:
        row[f"e_{m}"], row[f"floor_{m}"] = _mean(cases[f"e_{m}"]), _mean(cases[f"f_{m}"])
        row[f"ratio_{m}"] = ratio(row[f"e_{m}"], row[f"floor_{m}"])
        # the 95 % t-interval of the mean paired error (NaN with fewer than 2 seeds)
        row[f"e_{m}_lo"], row[f"e_{m}_hi"] = _interval(cases[f"e_{m}"])
    for m in SIGNED:
        d = cases[f"d_{m}"].to_numpy(float)
        lo, hi = _interval(d)
        row |= {f"d_{m}": _mean(d), f"d_{m}_lo": lo, f"d_{m}_hi": hi}
        row[f"shifted_{m}"] = bool(lo > row[f"floor_{m}"] or hi < -row[f"floor_{m}"])
    row["worst_ratio"] = float(np.max([row[f"ratio_{m}"] for m in METRICS]))
    return row


def _pooled_row(cases: pd.DataFrame, groups: pd.DataFrame) -> dict:
    """Costs, worst ratios, rule (b)'s bounds and the verdict of one protocol on one seed set."""
    row = {"cases": len(cases), "converged": int(cases["converged"].sum())}
    seconds = float(groups["wall_seconds"].sum(skipna=False))
    row |= {"cost": float(groups["cost"].sum()), "wall_seconds": seconds}
    row |= {f"worst_ratio_{m}": float(groups[f"ratio_{m}"].max(skipna=False)) for m in METRICS}
    row["worst_ratio"] = float(groups["worst_ratio"].max(skipna=False))
    for m in METRICS:
        # the pooled ratio: mean error over mean floor across all the set's cases (rule b's
        # quantity without its confidence margin), not dominated by a group whose floor is ~0
        row[f"pooled_ratio_{m}"] = ratio(_mean(cases[f"e_{m}"]), _mean(cases[f"f_{m}"]))
        row[f"ucb_{m}"] = upper_bound(cases[f"e_{m}"] - cases[f"f_{m}"])
        row[f"limit_{m}"] = (ERROR_FACTOR - 1.0) * _mean(cases[f"f_{m}"])
    row["pooled_ratio"] = float(np.max([row[f"pooled_ratio_{m}"] for m in METRICS]))
    row["shifted_groups"] = int(groups[[f"shifted_{m}" for m in SIGNED]].any(axis=1).sum())
    row["accepted"] = bool(
        row["converged"] == row["cases"]
        and all(row[f"ucb_{m}"] <= row[f"limit_{m}"] for m in METRICS)
        and row["shifted_groups"] == 0
    )
    return row


def compare(
    variants: dict[str, dict],
    reference: str,
    twin: str,
    seed_sets: dict[str, list[int]] | None = None,
    viscous_reference: str | None = None,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Per-group table and per-protocol summary of every variant against ``reference``.

    Parameters
    ----------
    variants
        Protocol name -> ``{(D_size, D_cohesion, seed): CaseResult}``; all hold the same cases.
    reference, twin
        The reference protocol and its round-off twin (module docstring).
    seed_sets
        ``{"choose": seeds, "confirm": seeds}`` (``config.benchmark_seed_sets``); ``confirm``
        optional; default: every seed is a choose seed.
    viscous_reference
        Optional: the reference with viscous drag, a second base of the speed-ups.

    Returns
    -------
    table
        One row per seed set, protocol and group: paired means ``e_<m>`` with their
        t-interval ``e_<m>_lo``, ``e_<m>_hi`` (NaN with fewer than 2 seeds), floors, ratios,
        mean shifts ``d_<m>`` with their t-interval (NaN with fewer than 2 seeds), costs.
    summary
        One row per seed set and protocol: costs and speed-ups, worst ratios, rule (b)'s
        upper bounds ``ucb_<m>`` and limits ``limit_<m>`` (an upper bound is inf with fewer
        than 2 cases), the groups shifted by rule (c), ``accepted``, ``chosen``, ``confirmed``.
    """
    for key, name in (("reference", reference), ("twin", twin), ("viscous reference", viscous_reference)):
        if name is not None and name not in variants:
            raise ValueError(f"{key} protocol {name!r}: not among {sorted(variants)}")
    keys = sorted(variants[reference])
    for name, cases in variants.items():
        if sorted(cases) != keys:
            raise ValueError(f"protocol {name!r}: its cases differ from the reference's")
    seeds = sorted({k[2] for k in keys})
    seed_sets = seed_sets or {"choose": seeds}
    for set_name, set_seeds in seed_sets.items():
        if not set_seeds or set(set_seeds) - set(seeds):
            raise ValueError(f"seed set {set_name!r} = {set_seeds}: allowed is a non-empty subset of {seeds}")
    frame = paired_cases(variants, reference, twin)
    rows, pooled = [], []
    for set_name, set_seeds in seed_sets.items():
        on_set = frame[frame["seed"].isin(set_seeds)]
        for name in variants:
            mine = on_set[on_set["protocol"] == name]
            groups = pd.DataFrame(
                [
                    {"protocol": name, "seed_set": set_name, "D_size": ds, "D_cohesion": dc} | _group_row(g)
                    for (ds, dc), g in mine.groupby(["D_size", "D_cohesion"], sort=True)
                ]
            )
            rows.append(groups)
            seed_text = " ".join(map(str, sorted(set_seeds)))
            pooled.append(
                {"protocol": name, "seed_set": set_name, "seeds": seed_text} | _pooled_row(mine, groups)
            )
    table, summary = pd.concat(rows, ignore_index=True), pd.DataFrame(pooled)
    for prefix, base in (("speedup", reference), ("speedup_viscous", viscous_reference)):
        for what, suffix in (("cost", ""), ("wall_seconds", "_seconds")):
            if base is None:
                summary[prefix + suffix] = math.nan
                continue
            of_base = summary[summary["protocol"] == base].set_index("seed_set")[what]
            # a zero cost (every run aborted) is an infinite speed-up
            summary[prefix + suffix] = summary["seed_set"].map(of_base) / summary[what]
    speedups = summary.columns[summary.columns.str.startswith("speedup")].tolist()
    first = ["protocol", "seed_set", "seeds", "cases", "converged", "cost", "wall_seconds", *speedups]
    summary = summary[first + [c for c in summary.columns if c not in first]]
    choice = summary[
        (summary["seed_set"] == "choose") & summary["accepted"] & ~summary["protocol"].isin([reference, twin])
    ].sort_values(["cost", "protocol"])
    chosen = choice["protocol"].iloc[0] if len(choice) else None
    summary["chosen"] = summary["protocol"] == chosen
    summary["confirmed"] = ""
    confirm = summary[(summary["seed_set"] == "confirm") & summary["chosen"]]
    if len(confirm):
        summary.loc[summary["chosen"], "confirmed"] = (
            "confirmed" if confirm["accepted"].iloc[0] else "not confirmed"
        )
    return table, summary


#: Marker of each seed set in the figure (filled for the choose seeds, hollow otherwise).
SET_MARKERS = {"choose": "o", "confirm": "s"}


def _point(ax, x: float, y: float, colour: str, seed_set: str, **kw) -> None:
    marker = SET_MARKERS.get(seed_set, "^")
    if seed_set == "choose":
        ax.scatter(x, y, c=colour, marker=marker, s=46, zorder=3, **kw)
    else:  # hollow and larger: a held-out point on top of its choose point shows both
        ax.scatter(
            x, y, facecolors="none", edgecolors=colour, linewidths=1.5, marker=marker, s=90, zorder=3, **kw
        )


def pareto_figure(summary: pd.DataFrame, reference: str, target: float = 20.0):
    """Cost against error: speed-up over the reference in steps x particles (left) and in
    wall seconds (right) against the pooled ratio mean error / mean round-off floor over the
    set's cases, worst observable (``pooled_ratio``), one numbered point per protocol and
    seed set (marker: seed set; hollow: held out). Green: accepted; red: rejected; grey at
    the top: not every case converged; ringed: the chosen protocol. Drawn: the ratio
    ``ERROR_FACTOR`` and the speed-up target."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import seaborn as sns

    sns.set_theme(style="whitegrid", context="paper")
    fig, axes = plt.subplots(1, 3, figsize=(15, 5.6), gridspec_kw={"width_ratios": [1, 1, 0.62]})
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
                ax.scatter(row[xkey], y.iloc[k], facecolors="none", edgecolors="k", s=180, zorder=4)
            ax.annotate(
                str(number[row["protocol"]]),
                (row[xkey], y.iloc[k]),
                fontsize=7,
                xytext=(4, 2),
                textcoords="offset points",
            )
        for set_name in dict.fromkeys(summary["seed_set"]):
            seeds = summary.loc[summary["seed_set"] == set_name, "seeds"].iloc[0]
            _point(ax, [], [], "0.3", set_name, label=f"{set_name} seeds {seeds}")
        ax.axhline(ERROR_FACTOR, color="k", lw=1, ls="--", label=f"{ERROR_FACTOR:g} x the round-off floor")
        ax.axvline(target, color="tab:blue", lw=1, ls=":", label=f"target {target:g}x")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(5e-3, top * 2)
        ax.set_xlabel(label)
        ax.legend(loc="best", fontsize=7)
    axes[0].set_ylabel(
        "mean error / mean round-off floor over all cases, worst of\n"
        "N_F, indenter height, KS of s, g(r) L2 (0 drawn at 0.01)"
    )
    axes[2].axis("off")
    lines = [f"{k:2d}  {name}" for name, k in number.items()]
    axes[2].text(0.0, 1.0, "\n".join(lines), va="top", ha="left", family="monospace", fontsize=7.5)
    fig.suptitle(
        f"Speed against error vs '{reference}', paired by case (green: accepted; red: rejected; "
        "grey: not all converged; ringed: chosen)",
        fontsize=10,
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
