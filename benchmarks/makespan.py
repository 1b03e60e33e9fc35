"""Makespan of a sweep's simulations on a few cores: the start order of the cases against
the wall time, by list scheduling of the seconds each case measured (a committed
``*_cases.csv``). Each core takes the next case in the order when it frees up, as
Snakemake does with ready jobs of equal cost. Orders compared, side by side on the same
case times:

- ``arbitrary``: without priorities Snakemake starts equal-priority jobs in an order that
  knows nothing of their cost; modelled as a random order (mean and worst of 1,000);
- ``expected cost``: the rules' priority (forcechains.bench.cost), longest expected first;
- ``measured``: the measured seconds, longest first (the best a ranking can do);
- the lower bound max(total / cores, longest case).

(The retired ``execution.wide_tail`` had a row here too, widening no case of either run:
36508d1 holds it.)

    .venv/bin/python benchmarks/makespan.py docs/results/default_run_cases.csv config/config.yaml
    .venv/bin/python benchmarks/makespan.py docs/results/paper/paper_run_cases.csv config/studies/paper.yaml

Writes the table to stdout (Markdown). The times are the cases' own, as measured in their
run (a shared machine: compare the orders with each other, not with another run).
"""

from __future__ import annotations

import argparse

import numpy as np
import pandas as pd

from forcechains.bench import cost
from forcechains.config import build


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cases", help="a *_cases.csv with D_size, D_cohesion, seed, wall_seconds")
    ap.add_argument("configfile", help="the config the cases ran under (its system and protocol)")
    ap.add_argument("--cores", type=int, default=2)
    args = ap.parse_args()
    cases = pd.read_csv(args.cases)
    cfg = build.load(args.configfile)
    system, protocol = build.system(cfg), build.protocol(cfg)
    expected = [cost.expected_cost(system, protocol, r.D_size, r.D_cohesion) for r in cases.itertuples()]
    t = cases["wall_seconds"].to_numpy(float)
    rng = np.random.default_rng(1)
    arbitrary = np.array([cost.list_makespan(list(rng.permutation(t)), args.cores) for _ in range(1000)])
    by_cost = cost.longest_first(expected)
    by_expected = cost.list_makespan(list(t[by_cost]), args.cores)
    by_measured = cost.list_makespan(sorted(t, reverse=True), args.cores)
    bound = max(t.sum() / args.cores, t.max())
    head = f"{len(t)} cases from {args.cases}, {args.cores} cores"
    print(f"{head}; sum {t.sum():.0f} s, longest {t.max():.0f} s\n")
    print("| start order | makespan (s) | / lower bound |")
    print("|---|---|---|")
    for name, value in (
        ("arbitrary (mean of 1,000 random orders)", arbitrary.mean()),
        ("arbitrary (worst of 1,000)", arbitrary.max()),
        ("expected cost first (the rules' priority)", by_expected),
        ("measured seconds first", by_measured),
        ("lower bound max(sum / cores, longest)", bound),
    ):
        print(f"| {name} | {value:.0f} | {value / bound:.3f} |")


if __name__ == "__main__":
    main()
