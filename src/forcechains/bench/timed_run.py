"""The wall time of a whole sweep from nothing, with the CPU time the host stole meanwhile.

`snakemake --cores 2` on a config whose results do not exist yet, timed, with what it ran. A
shared machine's timings are only comparable with the steal beside them. Refuses to start if
any case of the config was already simulated: the time would not be that of the whole sweep,
and nothing computed is deleted here (move or remove results/ yourself). Writes the record as
JSON beside the Markdown (``--out docs/results/paper/paper_run_time.md`` makes the
``paper_run_time.json`` that config/studies/paper.yaml's ``docs.run_time`` names).

    .venv/bin/python -m forcechains.bench timed_run --configfile config/studies/paper.yaml \\
        --out docs/results/paper/paper_run_time.md
"""

from __future__ import annotations

import argparse
import json
import subprocess
import time
from datetime import date

from ..infra.provenance import project_version
from .suite import Report
from .timing import ROOT, SNAKEMAKE, cpu_jiffies, planned_jobs, steal_fraction


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--configfile", default=None, help="the sweep's config (default: config/config.yaml)")


def run(args: argparse.Namespace) -> Report:
    before = planned_jobs(args.configfile)
    cases = before.get("simulate", 0)
    if not cases or before.get("analyse", 0) != cases:
        raise SystemExit(
            f"timed_run: results of this config exist already ({before}); start from empty results"
        )
    extra = ["--configfile", args.configfile] if args.configfile else []
    j0, t0 = cpu_jiffies(), time.perf_counter()
    proc = subprocess.run([SNAKEMAKE, "--cores", "2", *extra], cwd=ROOT)
    seconds, j1 = time.perf_counter() - t0, cpu_jiffies()
    if proc.returncode:
        raise SystemExit(f"timed_run: snakemake failed (exit {proc.returncode}); no time recorded")
    record = {
        "command": " ".join(["snakemake --cores 2", *extra]),
        "configfile": args.configfile or "config/config.yaml",
        "wall_seconds": round(seconds, 1),
        "jobs": sum(before.values()),
        "cases": cases,
        "date": date.today().isoformat(),
        "project_version": project_version(),
    }
    if j0 and j1:
        record["cpu_steal_fraction"] = round(steal_fraction(j0, j1), 3)
    return Report(
        f"Wall time of `{record['command']}` from nothing",
        [
            "| wall seconds | jobs | cases | CPU steal | date |",
            "|---|---|---|---|---|",
            f"| {record['wall_seconds']} | {record['jobs']} | {record['cases']} "
            f"| {record.get('cpu_steal_fraction', 'not recorded')} | {record['date']} |",
            "",
            f"The record: `{args.out.with_suffix('.json').name}` beside this file.",
        ],
        files={".json": json.dumps(record, indent=1) + "\n"},
    )
