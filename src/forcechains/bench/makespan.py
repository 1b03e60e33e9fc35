"""The makespan of a sweep's simulations against the start order of its cases, simulated.

By list scheduling of the seconds each case measured (a committed ``*_cases.csv``): each core
takes the next case in the order when it frees up, as Snakemake does with ready jobs of equal
cost. Orders compared, side by side on the same case times:

- ``arbitrary``: without priorities Snakemake starts equal-priority jobs in an order that
  knows nothing of their cost; modelled as a random order (mean and worst of 1,000);
- ``expected cost``: the rules' priority (forcechains.bench.cost), longest expected first;
- ``measured``: the measured seconds, longest first (the best a ranking can do);
- the lower bound max(total / cores, longest case).

(The retired ``execution.wide_tail`` had a row here too, widening no case of either run:
36508d1 holds it.) The times are the cases' own, as measured in their run (a shared machine:
compare the orders with each other, not with another run). By default both committed runs:

    .venv/bin/python -m forcechains.bench makespan        # or `make makespan`
"""

from __future__ import annotations

import argparse

import numpy as np
import pandas as pd

from ..config import build
from . import cost
from .suite import Report

#: the committed runs: (case table, the config its cases ran under)
RUNS = [
    ("docs/results/default_run_cases.csv", "config/config.yaml"),
    ("docs/results/paper/paper_run_cases.csv", "config/studies/paper.yaml"),
]


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--run",
        nargs=2,
        action="append",
        metavar=("CASES", "CONFIGFILE"),
        help="a *_cases.csv (D_size, D_cohesion, seed, wall_seconds) and the config its cases ran "
        f"under; repeat for more runs (default: {'; '.join(' '.join(r) for r in RUNS)})",
    )
    p.add_argument("--cores", type=int, default=2, help="cores the cases are scheduled on")


def orders(cases: pd.DataFrame, configfile: str, cores: int) -> dict[str, float]:
    """The makespan of each start order of ``cases`` on ``cores`` cores, and the lower bound."""
    cfg = build.load(configfile)
    system, protocol = build.system(cfg), build.protocol(cfg)
    expected = [cost.expected_cost(system, protocol, r.D_size, r.D_cohesion) for r in cases.itertuples()]
    t = cases["wall_seconds"].to_numpy(float)
    rng = np.random.default_rng(1)
    arbitrary = np.array([cost.list_makespan(list(rng.permutation(t)), cores) for _ in range(1000)])
    return {
        "arbitrary (mean of 1,000 random orders)": float(arbitrary.mean()),
        "arbitrary (worst of 1,000)": float(arbitrary.max()),
        "expected cost first (the rules' priority)": cost.list_makespan(
            list(t[cost.longest_first(expected)]), cores
        ),
        "measured seconds first": cost.list_makespan(sorted(t, reverse=True), cores),
        "lower bound max(sum / cores, longest)": max(t.sum() / cores, t.max()),
    }


def run(args: argparse.Namespace) -> Report:
    lines, rows = [], []
    for cases_file, configfile in args.run or RUNS:
        cases = pd.read_csv(cases_file)
        t = cases["wall_seconds"].to_numpy(float)
        spans = orders(cases, configfile, args.cores)
        bound = spans["lower bound max(sum / cores, longest)"]
        lines += [
            f"{len(t)} cases from {cases_file}, {args.cores} cores; "
            f"sum {t.sum():.0f} s, longest {t.max():.0f} s",
            "",
            "| start order | makespan (s) | / lower bound |",
            "|---|---|---|",
            *(f"| {name} | {value:.0f} | {value / bound:.3f} |" for name, value in spans.items()),
            "",
        ]
        rows += [
            {"cases": cases_file, "cores": args.cores, "order": name, "makespan_seconds": round(value, 1)}
            for name, value in spans.items()
        ]
    return Report("Makespan against start order", lines, records=rows)
