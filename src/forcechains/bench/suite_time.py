"""The test suite's wall time from a fresh clone: `make test` as CI runs it, its slowest tests.

Clones this checkout's HEAD into a temporary directory, creates its venv (``make
.venv/.installed``, not timed), then times ``make test`` with ``--durations`` and records the
wall time, pytest's own time and result line, the slowest tests, the CPU steal meanwhile and
whether a SLURM controller answered. CI runs ``make test`` with one up (``.ci/run``), so the
SLURM profile test runs rather than skips; with SLURM's tools installed and no controller,
every Snakemake call also waits for the plugin's ``scontrol`` (docs/operations.md).

    .venv/bin/python -m forcechains.bench suite_time --slowest 15
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import tempfile
import time
from datetime import date

from .suite import Report
from .timing import ROOT, cpu_jiffies, steal_fraction

DURATION = re.compile(r"^([0-9.]+)s (call|setup|teardown)\s+(\S+)$", re.M)
RESULT = re.compile(r"^=*\s*(.*\b(passed|failed|error|errors|no tests ran)\b.*?) in ([0-9.]+)s", re.M)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--slowest", type=int, default=15, help="list this many slowest tests")


def slurm_up() -> bool:
    """Whether ``sinfo`` reaches a SLURM controller with a usable node."""
    if shutil.which("sinfo") is None:
        return False
    try:
        proc = subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        return False
    return proc.returncode == 0 and any(s in proc.stdout for s in ("idle", "mixed", "alloc"))


def parse(output: str, slowest: int) -> tuple[str, float | None, list[tuple[float, str, str]]]:
    """pytest's result line, its own seconds, and the ``slowest`` durations (s, phase, test)."""
    result = RESULT.findall(output)
    line, seconds = (result[-1][0], float(result[-1][2])) if result else ("no result line", None)
    durations = [(float(s), phase, test) for s, phase, test in DURATION.findall(output)]
    return line.strip("= "), seconds, sorted(durations, reverse=True)[:slowest]


def run(args: argparse.Namespace) -> Report:
    where = tempfile.mkdtemp(prefix="suite-time-")
    try:
        clone = os.path.join(where, "clone")
        subprocess.run(["git", "clone", "-q", str(ROOT), clone], check=True)
        subprocess.run(["make", ".venv/.installed"], cwd=clone, check=True, capture_output=True)
        checkout = subprocess.run(
            ["git", "describe", "--always", "--dirty"], cwd=clone, capture_output=True, text=True
        ).stdout.strip()
        env = dict(os.environ, PYTEST_ADDOPTS=f"--durations={args.slowest}")
        up = slurm_up()
        j0, t0 = cpu_jiffies(), time.perf_counter()
        proc = subprocess.run(["make", "test"], cwd=clone, env=env, capture_output=True, text=True)
        wall, j1 = time.perf_counter() - t0, cpu_jiffies()
    finally:
        shutil.rmtree(where, ignore_errors=True)
    line, pytest_s, slow = parse(proc.stdout + proc.stderr, args.slowest)
    steal = f"{steal_fraction(j0, j1):.3f}" if j0 and j1 else "not recorded"
    lines = [
        "| checkout | date | `make test` wall s | pytest s | result | exit | SLURM up | CPU steal |",
        "|---|---|---|---|---|---|---|---|",
        f"| {checkout} | {date.today().isoformat()} | {wall:.1f} | {pytest_s or 'n/a'} | {line} "
        f"| {proc.returncode} | {'yes' if up else 'no'} | {steal} |",
        "",
        f"The {len(slow)} slowest tests (pytest `--durations`, seconds on one of the two workers):",
        "",
        "| s | phase | test |",
        "|---|---|---|",
        *(f"| {s:.1f} | {phase} | `{test}` |" for s, phase, test in slow),
    ]
    records = [dict(seconds=s, phase=phase, test=test) for s, phase, test in slow]
    return Report("`make test` from a fresh clone", lines, records)
