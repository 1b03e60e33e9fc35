"""Wall time of a whole sweep from nothing: `snakemake --cores 2` on a config whose results
do not exist yet, timed, with what it ran and the share of CPU time the host stole from this
virtual machine meanwhile (a shared machine's timings are only comparable with it).
Refuses to start if any case of the config was already simulated (the time would not be that
of the whole sweep, and nothing computed is deleted here: move or remove results/ yourself).

    .venv/bin/python benchmarks/timed_run.py [--configfile config/studies/paper.yaml] \
        --out docs/results/default_run_time.json
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
import time
from datetime import date
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))


def planned_jobs(configfile: str | None) -> dict[str, int]:
    """Jobs per rule that a dry run schedules."""
    extra = ["--configfile", configfile] if configfile else []
    out = subprocess.run(
        [SNAKEMAKE, "-n", "--cores", "2", *extra], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout
    table = out[out.index("Job stats:") :] if "Job stats:" in out else ""
    return {m[1]: int(m[2]) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M) if m[1] != "total"}


def cpu_jiffies() -> dict[str, int]:
    """The machine's CPU time so far by kind (``/proc/stat``, all CPUs): user, nice, system,
    idle, iowait, irq, softirq, steal; empty where /proc/stat is not there."""
    try:
        fields = Path("/proc/stat").read_text().splitlines()[0].split()[1:9]
    except OSError:
        return {}
    names = ("user", "nice", "system", "idle", "iowait", "irq", "softirq", "steal")
    return dict(zip(names, map(int, fields), strict=True))


def steal_fraction(before: dict[str, int], after: dict[str, int]) -> float:
    """A shared virtual machine: the share of its CPU time the host took for others between
    two ``cpu_jiffies`` readings."""
    delta = {k: after[k] - before[k] for k in before}
    return delta["steal"] / max(sum(delta.values()), 1)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--configfile", default=None)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    before = planned_jobs(args.configfile)
    cases = before.get("simulate", 0)
    if not cases or before.get("analyse", 0) != cases:
        sys.exit(f"timed_run: results of this config exist already ({before}); start from empty results")
    extra = ["--configfile", args.configfile] if args.configfile else []
    j0 = cpu_jiffies()
    t0 = time.perf_counter()
    proc = subprocess.run([SNAKEMAKE, "--cores", "2", *extra], cwd=ROOT)
    seconds = time.perf_counter() - t0
    j1 = cpu_jiffies()
    if proc.returncode:
        sys.exit(f"timed_run: snakemake failed (exit {proc.returncode}); no time recorded")
    describe = subprocess.run(
        ["git", "describe", "--always", "--dirty"], cwd=ROOT, capture_output=True, text=True
    ).stdout.strip()
    record = {
        "command": f"snakemake --cores 2{' --configfile ' + args.configfile if args.configfile else ''}",
        "configfile": args.configfile or "config/config.yaml",
        "wall_seconds": round(seconds, 1),
        "jobs": sum(before.values()),
        "cases": cases,
        "date": date.today().isoformat(),
        "project_version": describe,
    }
    if j0 and j1:
        record["cpu_steal_fraction"] = round(steal_fraction(j0, j1), 3)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(record, indent=1) + "\n")
    print(json.dumps(record, indent=1))


if __name__ == "__main__":
    main()
