"""Throughput of the production compression input: particle-steps per second, where the time goes.

On one packing per case (default 100 x 100 sites, D_size 1 and 0.1, with and
without cohesion, seed 101, which no sweep uses), from each case's initial lattice.

1. Production: the input the runner renders (``lammps_input.render`` with checks: unloaded
   stage, held stop, blow-up check, thermo), for exactly ``--steps`` steps: the stop is
   out of reach (force tolerance 0; the unloaded stage ends as in production and its steps
   count, both stages run ``upto`` the budget); every run's step count is checked in its log.
   LAMMPS' loop time and its "MPI task timing breakdown", summed over the stages.
2. Per fix: the bare input (``render(checks=False)``)
   without one fix at a time (its ``unfix``/``fix_modify`` lines gone, its ``f_ID`` values
   in variables replaced by 0, thermo columns and other users of it removed), all variants
   and the production input in alternation.
3. Two side by side: the production inputs of two cases as two LAMMPS processes at once
   against each alone, in alternation.

    .venv/bin/python -m forcechains.bench throughput     # about 50 min
"""

from __future__ import annotations

import argparse
import math
import os
import tempfile
from dataclasses import replace
from datetime import date
from pathlib import Path

from ..config.build import physics_of, protocol_of, system_of
from ..model.params import Case
from ..simulate import engine
from .suite import Report
from .throughput_runs import ROW_KEYS, fmt
from .throughput_sections import Bench
from .timing import cpu_jiffies, steal_fraction

CASES = [Case(1.0, 0.0, 101), Case(1.0, 0.1, 101), Case(0.1, 0.0, 101), Case(0.1, 0.1, 101)]


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--size", type=int, default=100, help="sites per row = rows of the lattice")
    p.add_argument("--steps", type=int, default=20_000, help="steps of every run")
    p.add_argument("--repeats", type=int, default=3, help="rounds of every alternation")
    p.add_argument("--seed", type=int, default=101, help="the lattices' seed (no sweep uses 101)")


def run(args: argparse.Namespace) -> Report:
    system, physics = system_of(args.size, args.size), physics_of()
    # the default protocol; the held stop out of reach (force tolerance 0), so that every run
    # does all its steps; the unloaded stage ends as in production (its steps count)
    protocol = replace(protocol_of("fast"), max_steps=args.steps, force_tol=0.0)
    cases = [replace(c, seed=args.seed) for c in CASES]
    j0, started, load0 = cpu_jiffies(), date.today().isoformat(), os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="throughput-") as tmp:
        b = Bench(Path(tmp), cases, system, physics, protocol, args.steps, args.repeats)
        md = [
            f"Run on {started}: {os.cpu_count()} CPUs, LAMMPS {engine.lammps_version()}, one MPI rank per",
            f"run; {args.size} x {args.size} sites ({b.grains[cases[0]]} grains), {args.steps} steps per",
            f"run, {args.repeats} round(s) of every alternation, seed {args.seed}. Seconds are LAMMPS' loop",
            "time (summed over the runs of an input); particle-steps/s = grains x steps / loop seconds;",
            "medians over the rounds. Sections (Pair, Neigh, ...) are LAMMPS' timing breakdown, % of the",
            "loop time.",
            "",
        ]
        md += b.production() + [""] + b.fixes() + b.side_by_side()
    steal = steal_fraction(j0, cpu_jiffies()) if j0 else math.nan
    md += [
        "",
        f"CPU steal during the benchmark (/proc/stat): {fmt(100 * steal, 2)} %; 1-minute load average",
        f"{load0:.2f} at the start, {os.getloadavg()[0]:.2f} at the end. Every timing row: the CSV",
        "beside this file.",
    ]
    return Report("Throughput of the production input", md, records=b.rows, columns=ROW_KEYS)
