"""Whether a protocol's errors are those of round-off: its paired errors against the twin's floor.

For a change that should alter only the force summation order (such as the plugin pair style
against the hybrid/overlay), the protocol is one more round-off twin of the reference. Its
paired distance e_k to the reference and the twin's f_k (forcechains.bench.speed) then have
the same distribution, so mean_k (e_k - f_k) = 0. Per observable, over the cases of each seed
set and of all seeds, this reports mean e / mean f and the two-sided 95 % Student t interval
of mean (e_k - f_k). The protocol is *inside the round-off floor* on a set when every interval
holds 0; rule (b) of the paired rule asks more, a bound within 0.5 mean f, which on a few
cases the floor's own spread can fail (as the reference against itself does).

    .venv/bin/python -m forcechains.bench roundoff --protocol plugin \\
        --cases docs/benchmarks/plugin_check/speed_vs_error_cases.csv \\
        --choose 51 52 --confirm 53 54 --out docs/benchmarks/plugin_check/roundoff.md
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from .distance import METRICS
from .suite import Report

CONFIDENCE = 0.95


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--cases", type=Path, required=True, help="speed_vs_error_cases.csv of a benchmark run")
    p.add_argument("--protocol", required=True, help="the protocol (variant) to test")
    p.add_argument("--choose", type=int, nargs="+", required=True, help="the choose seeds")
    p.add_argument("--confirm", type=int, nargs="+", default=[], help="the confirm seeds")


def interval(d: np.ndarray, confidence: float = CONFIDENCE) -> tuple[float, float, float]:
    """The mean of ``d`` and its two-sided Student t interval; NaN bounds for fewer than 2 values."""
    n = len(d)
    mean = float(np.mean(d))
    if n < 2:
        return mean, np.nan, np.nan
    half = stats.t.ppf(0.5 + confidence / 2, n - 1) * float(np.std(d, ddof=1)) / np.sqrt(n)
    return mean, mean - half, mean + half


def rows(cases: pd.DataFrame, protocol: str, seed_sets: dict[str, list[int]]) -> list[dict]:
    """One record per seed set and observable: cases, mean e, mean f, their ratio, the interval
    of mean (e - f) and whether it holds 0."""
    mine = cases[(cases["protocol"] == protocol) & cases["converged"].astype(bool)]
    if mine.empty:
        raise SystemExit(f"roundoff: no converged case of protocol {protocol!r} in the table")
    out = []
    for name, seeds in seed_sets.items():
        q = mine[mine["seed"].isin(seeds)]
        for m in METRICS:
            e, f = q[f"e_{m}"].to_numpy(float), q[f"f_{m}"].to_numpy(float)
            mean, lo, hi = interval(e - f)
            out.append(
                dict(seeds=name, observable=m, cases=len(q), mean_e=e.mean(), mean_f=f.mean(),
                     ratio=e.mean() / f.mean() if f.mean() > 0 else np.nan,
                     mean_e_minus_f=mean, lo=lo, hi=hi, holds_zero=bool(lo <= 0 <= hi))
            )  # fmt: skip
    return out


def run(args: argparse.Namespace) -> Report:
    sets = {"choose " + " ".join(map(str, args.choose)): args.choose}
    if args.confirm:
        sets["confirm " + " ".join(map(str, args.confirm))] = args.confirm
        sets["all"] = args.choose + args.confirm
    records = rows(pd.read_csv(args.cases), args.protocol, sets)
    inside = all(r["holds_zero"] for r in records)
    lines = [
        f"Protocol `{args.protocol}` against the round-off floor, from `{args.cases}`.",
        f"Per observable: mean e / mean f, and the two-sided {CONFIDENCE:.0%} t interval of"
        " mean (e_k - f_k).",
        "",
        "| seeds | observable | cases | mean e / mean f | mean (e - f) [95 % interval] | holds 0 |",
        "|---|---|---|---|---|---|",
    ]
    for r in records:
        holds = "yes" if r["holds_zero"] else "no"
        lines.append(
            f"| {r['seeds']} | {r['observable']} | {r['cases']} | {r['ratio']:.2f} | "
            f"{r['mean_e_minus_f']:+.3g} [{r['lo']:+.3g}, {r['hi']:+.3g}] | {holds} |"
        )
    verdict = "inside" if inside else "not inside"
    lines += ["", f"Verdict: `{args.protocol}` is {verdict} the round-off floor (every interval holds 0)."]
    return Report(f"Round-off test of protocol {args.protocol}", lines, records)
