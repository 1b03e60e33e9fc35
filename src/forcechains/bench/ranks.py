"""One whole compression on 2 MPI ranks against 1, per step, against the number of discs.

The input of the retired ``execution.wide_tail`` (its ``cost.TWO_RANKS``: 36508d1). Each size
runs the same creeping case (D_size 1, D_cohesion 0, seed 1, the default protocol, checks and
output included, as the pipeline runs it) on 1 and on 2 ranks, in alternation, ``--repeats``
times, each run to its stop or capped at ``--max-steps`` steps. Two ranks follow another
round-off trajectory, so the runs are compared per step: speed-up = median seconds per step on
1 rank / on 2 ranks. The first steps of a compression are not its average: capped at 60,000
steps the 2-rank speed-up at 10,000 discs came out well above that of whole runs
(``ranks_60k.md``), so ``TWO_RANKS`` took the whole runs (``ranks.md``).

    .venv/bin/python -m forcechains.bench ranks --repeats 1
    .venv/bin/python -m forcechains.bench ranks --max-steps 60000 --out docs/benchmarks/ranks_60k.md

Run it with nothing else on the machine (both cores are timed).
"""

from __future__ import annotations

import argparse
import dataclasses
import tempfile

from ..config.build import physics_of, protocol_of, system_of
from ..model.params import Case
from ..model.protocol import SERIAL, Execution
from ..simulate.runner import simulate_in
from .suite import Report
from .timing import median

RANKS = {1: SERIAL, 2: Execution(tasks=2, omp_threads=1)}


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--sizes", type=int, nargs="+", default=[20, 50, 100], help="sites per row = rows")
    p.add_argument("--repeats", type=int, default=2, help="rounds of 1 and 2 ranks in alternation")
    p.add_argument(
        "--max-steps", type=int, default=None, help="cap of each run (default: the default protocol's)"
    )


def timed(size: int, ranks: int, max_steps: int) -> dict:
    """One compression of the case at ``size`` x ``size`` sites on ``ranks`` ranks, at most
    ``max_steps`` steps."""
    system = system_of(size, size)
    protocol = dataclasses.replace(protocol_of("fast"), max_steps=max_steps)
    with tempfile.TemporaryDirectory() as tmp:
        run = simulate_in(tmp, system, physics_of(), protocol, Case(1.0, 0.0, 1), execution=RANKS[ranks])
    return {
        "discs": system.n_grains,
        "ranks": ranks,
        "steps": run.steps,
        "seconds": round(run.wall_seconds, 3),
        "us_per_step": round(1e6 * run.wall_seconds / run.steps, 2),
    }


def run(args: argparse.Namespace) -> Report:
    cap = args.max_steps or protocol_of("fast").max_steps
    rows = []
    for size in args.sizes:
        for r in range(args.repeats):
            for ranks in (1, 2) if r % 2 == 0 else (2, 1):
                rows.append({"repeat": r + 1} | timed(size, ranks, cap))
                print(rows[-1], flush=True)
    lines = [
        "D_size 1, D_cohesion 0, seed 1, the default protocol, each run to its stop or capped at",
        f"{cap:,} steps; {args.repeats} run(s) per size and rank count in alternation",
        "(every run: the CSV beside this file).",
        "",
        "| discs | s/step x 1e6, 1 rank | s/step x 1e6, 2 ranks | speed-up |",
        "|---|---|---|---|",
    ]
    for discs in sorted({x["discs"] for x in rows}):
        here = [x for x in rows if x["discs"] == discs]
        per = {k: median([x["us_per_step"] for x in here if x["ranks"] == k]) for k in RANKS}
        lines.append(f"| {discs:,} | {per[1]:.1f} | {per[2]:.1f} | {per[1] / per[2]:.3f} |")
    return Report("One compression on 2 MPI ranks against 1", lines, records=rows)
