"""Speed against error: protocols compared with a reference protocol, case by case.

A *protocol* is one variant of a benchmark config (config/benchmarks/benchmark.yaml); every variant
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

import math

import numpy as np
import pandas as pd

from ..study.claim_statistics import t_interval
from .distance import METRICS, SIGNED, distances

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
        ``{"choose": seeds, "confirm": seeds}`` (``config.variants.benchmark_seed_sets``); ``confirm``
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
    seed_sets = _checked_seed_sets(variants, reference, twin, viscous_reference, seed_sets)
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
    table = pd.concat(rows, ignore_index=True)
    summary = _with_speedups(pd.DataFrame(pooled), reference, viscous_reference)
    return table, _with_choice(summary, reference, twin)


def _checked_seed_sets(
    variants: dict[str, dict],
    reference: str,
    twin: str,
    viscous_reference: str | None,
    seed_sets: dict[str, list[int]] | None,
) -> dict[str, list[int]]:
    """The seed sets (every seed a choose seed by default), after checking that the named
    protocols exist, that all hold the reference's cases and that each set is a non-empty
    subset of the seeds."""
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
    return seed_sets


def _with_speedups(summary: pd.DataFrame, reference: str, viscous_reference: str | None) -> pd.DataFrame:
    """The summary with each protocol's speed-ups in cost and seconds over the reference (and
    the viscous one), those columns after the costs."""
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
    return summary[first + [c for c in summary.columns if c not in first]]


def _with_choice(summary: pd.DataFrame, reference: str, twin: str) -> pd.DataFrame:
    """The summary with the rule's choice (the cheapest accepted candidate on the choose
    seeds) and whether the confirm seeds confirm it."""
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
    return summary
