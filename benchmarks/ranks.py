"""Speed-up of one whole compression on 2 MPI ranks over 1 rank, against the number of
discs: the input of the retired ``execution.wide_tail`` (its ``cost.TWO_RANKS``: 36508d1).

Each size runs the same creeping case (D_size 1, D_cohesion 0, seed 1, the default
protocol, checks and output included, as the pipeline runs it) on 1 and on 2 ranks, in
alternation, ``--repeats`` times, each run to its stop or capped at ``--max-steps`` steps.
Two ranks follow another round-off trajectory, so the runs are compared per step:
speed-up = median seconds per step on 1 rank / on 2 ranks. Writes a CSV (every run) and a
Markdown table (per size). The first steps of a compression are not its average: capped at
60,000 steps the 2-rank speed-up at 10,000 discs came out well above that of whole runs
(``ranks_60k.md``), so ``TWO_RANKS`` took the whole runs (``ranks.md``).

    .venv/bin/python benchmarks/ranks.py --repeats 1 --out docs/benchmarks/ranks.md
    .venv/bin/python benchmarks/ranks.py --max-steps 60000 --out docs/benchmarks/ranks_60k.md

Run it with nothing else on the machine (both cores are timed).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import tempfile
from pathlib import Path

from _bench import median, write_csv

from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.params import Case
from forcechains.model.protocol import SERIAL, Execution
from forcechains.simulate.runner import simulate_in

RANKS = {1: SERIAL, 2: Execution(tasks=2, omp_threads=1)}


def timed(size: int, ranks: int, max_steps: int) -> dict:
    """One compression of the case at ``size`` x ``size`` sites on ``ranks`` ranks."""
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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[20, 50, 100])
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--max-steps", type=int, default=1_000_000)
    ap.add_argument("--out", default="docs/benchmarks/ranks.md")
    args = ap.parse_args()
    rows = []
    for size in args.sizes:
        for r in range(args.repeats):
            for ranks in (1, 2) if r % 2 == 0 else (2, 1):
                rows.append({"repeat": r + 1} | timed(size, ranks, args.max_steps))
                print(rows[-1], flush=True)
    out = Path(args.out)
    write_csv(rows, out.with_suffix(".csv"))
    lines = [
        "# One compression on 2 MPI ranks against 1 (`benchmarks/ranks.py`)",
        "",
        f"`.venv/bin/python benchmarks/ranks.py {' '.join(sys.argv[1:])}`: D_size 1, D_cohesion 0,",
        f"seed 1, the default protocol, each run to its stop or capped at {args.max_steps:,} steps;",
        f"{args.repeats} run(s) per size and rank count in alternation (every run: the CSV beside it).",
        "",
        "| discs | s/step x 1e6, 1 rank | s/step x 1e6, 2 ranks | speed-up |",
        "|---|---|---|---|",
    ]
    for discs in sorted({x["discs"] for x in rows}):
        here = [x for x in rows if x["discs"] == discs]
        per = {k: median([x["us_per_step"] for x in here if x["ranks"] == k]) for k in RANKS}
        lines.append(f"| {discs:,} | {per[1]:.1f} | {per[2]:.1f} | {per[1] / per[2]:.3f} |")
    out.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
