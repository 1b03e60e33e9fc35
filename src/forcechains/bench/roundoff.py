"""Whether a protocol's errors are those of round-off: its paired errors against the twin's floor.

For a change that should alter only the force summation order (such as the plugin pair style
against the hybrid/overlay), the protocol is one more round-off twin of the reference. Its
paired distance e_k to the reference and the twin's f_k (forcechains.bench.speed) then have
the same distribution, so the expectation of e_k - f_k is 0. Per observable, over the cases
of each seed set and of all seeds (only cases where both e_k and f_k are finite), this
reports mean e / mean f and the one-sided 95 % Student t bounds of mean (e_k - f_k):

- the protocol is *inside the round-off floor* on a row when the lower bound is at most 0 (no
  evidence that its errors exceed the twin's; a protocol equal to the reference passes);
- the *largest factor not excluded*, (mean f + upper bound) / mean f, says how much larger
  than the floor its errors could be at that confidence: the test's power on few cases.

Each row is a 95 % statement; the verdict asks every row. A set of fewer than 2 pairs is
shown and left out of the verdict. This test is not the paired rule: rule (b) asks the
upper bound itself within 0.5 mean f, which the floor's own spread can fail on few cases.

    .venv/bin/python -m forcechains.bench roundoff --protocol plugin \\
        --cases docs/benchmarks/plugin_check/speed_vs_error_cases.csv \\
        --choose 51 52 --confirm 53 54 --out docs/benchmarks/plugin_check/roundoff.md
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from ..study.claim_statistics import t_interval
from .distance import METRICS
from .suite import Report

#: One-sided confidence of each bound (the two-sided interval of 2 x CONFIDENCE - 1).
CONFIDENCE = 0.95


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--cases", type=Path, required=True, help="speed_vs_error_cases.csv of a benchmark run")
    p.add_argument("--protocol", required=True, help="the protocol (variant) to test")
    p.add_argument("--choose", type=int, nargs="+", required=True, help="the choose seeds")
    p.add_argument("--confirm", type=int, nargs="+", default=[], help="the confirm seeds")


def row(e: np.ndarray, f: np.ndarray) -> dict:
    """The test of one observable on one set of cases: pairs, means, bounds, verdict."""
    keep = np.isfinite(e) & np.isfinite(f)
    e, f = e[keep], f[keep]
    out = dict(cases=int(keep.sum()), mean_e=np.nan, mean_f=np.nan, ratio=np.nan, lo=np.nan, hi=np.nan)
    out |= dict(largest_factor=np.nan, holds=None)
    if e.size < 2:
        return out
    lo, hi = t_interval(e - f, level=2 * CONFIDENCE - 1)
    mean_e, mean_f = float(e.mean()), float(f.mean())
    out |= dict(mean_e=mean_e, mean_f=mean_f, lo=lo, hi=hi, holds=bool(lo <= 0))
    if mean_f > 0:
        out |= dict(ratio=mean_e / mean_f, largest_factor=(mean_f + hi) / mean_f)
    return out


def rows(cases: pd.DataFrame, protocol: str, seed_sets: dict[str, list[int]]) -> list[dict]:
    """One record per seed set and observable (``row``), from the cases of ``protocol``."""
    mine = cases[(cases["protocol"] == protocol) & cases["converged"].astype(bool)]
    if mine.empty:
        raise SystemExit(f"roundoff: no converged case of protocol {protocol!r} in the table")
    out = []
    for name, seeds in seed_sets.items():
        q = mine[mine["seed"].isin(seeds)]
        for m in METRICS:
            test = row(q[f"e_{m}"].to_numpy(float), q[f"f_{m}"].to_numpy(float))
            out.append(dict(seeds=name, observable=m) | test)
    return out


def cell(x: float, fmt: str) -> str:
    """``x`` in ``fmt``, or "n/a" where it is undefined."""
    return "n/a" if x is None or not np.isfinite(x) else format(x, fmt)


def run(args: argparse.Namespace) -> Report:
    sets = {"choose " + " ".join(map(str, args.choose)): args.choose}
    if args.confirm:
        sets["confirm " + " ".join(map(str, args.confirm))] = args.confirm
        sets["all"] = sorted(set(args.choose + args.confirm))
    records = rows(pd.read_csv(args.cases), args.protocol, sets)
    judged = [r for r in records if r["holds"] is not None]
    pct = f"{100 * CONFIDENCE:.0f} %"
    lines = [
        f"Protocol `{args.protocol}` against the round-off floor, from `{args.cases}`.",
        f"Per observable: mean e / mean f, the one-sided {pct} bounds of mean (e_k - f_k),"
        " and the largest error factor over the floor they do not exclude.",
        "",
        "| seeds | observable | cases | mean e / mean f | mean (e - f) bounds | largest factor not excluded"
        " | lower bound ≤ 0 |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in records:
        holds = "n/a" if r["holds"] is None else ("yes" if r["holds"] else "no")
        lines.append(
            f"| {r['seeds']} | {r['observable']} | {r['cases']} | {cell(r['ratio'], '.2f')} | "
            f"[{cell(r['lo'], '+.3g')}, {cell(r['hi'], '+.3g')}] | {cell(r['largest_factor'], '.1f')} "
            f"| {holds} |"
        )
    inside = bool(judged) and all(r["holds"] for r in judged)
    verdict = "inside" if inside else "not inside"
    lines += [
        "",
        f"Verdict: `{args.protocol}` is {verdict} the round-off floor: no row's errors exceed the twin's"
        f" at {pct} ({len(judged)} rows judged, {len(records) - len(judged)} with fewer than 2 cases).",
    ]
    return Report(f"Round-off test of protocol {args.protocol}", lines, records)
