"""What the suite's measurements share: the checkout they run in, the machine's CPU counters
(the host's steal, other processes' load), Snakemake's job counts, settings timed in
alternation and medians."""

from __future__ import annotations

import os
import re
import statistics
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

#: The checkout the suite measures (the package is installed from it, editable).
ROOT = Path(__file__).resolve().parents[3]
#: The Snakemake of the environment the suite runs in.
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))
#: The kinds of CPU time /proc/stat counts, in its order.
CPU_KINDS = ("user", "nice", "system", "idle", "iowait", "irq", "softirq", "steal")


def cpu_jiffies() -> dict[str, int]:
    """The machine's CPU time so far by kind (``/proc/stat``, all CPUs): user, nice, system,
    idle, iowait, irq, softirq, steal; empty where /proc/stat is not there."""
    try:
        fields = Path("/proc/stat").read_text().splitlines()[0].split()[1:9]
    except OSError:
        return {}
    return dict(zip(CPU_KINDS, map(int, fields), strict=True))


def steal_fraction(before: dict[str, int], after: dict[str, int]) -> float:
    """A shared virtual machine: the share of its CPU time the host took for others between
    two ``cpu_jiffies`` readings."""
    delta = {k: after[k] - before[k] for k in before}
    return delta["steal"] / max(sum(delta.values()), 1)


def other_load(j0: dict[str, int], j1: dict[str, int], own_cpu_s: float, seconds: float) -> float:
    """Share of the machine's CPU time (all CPUs, ``seconds`` of wall time) that was busy
    but not spent by the measured processes (``own_cpu_s``, their user + system time)."""
    hz = os.sysconf("SC_CLK_TCK")
    busy = sum(j1[k] - j0[k] for k in ("user", "nice", "system", "irq", "softirq")) / hz
    return max(busy - own_cpu_s, 0.0) / (seconds * (os.cpu_count() or 1))


def job_counts(dry_run: str) -> dict[str, int]:
    """Jobs per rule of a Snakemake dry run's "Job stats" table."""
    table = dry_run[dry_run.index("Job stats:") :] if "Job stats:" in dry_run else ""
    return {m[1]: int(m[2]) for m in re.finditer(r"^(\w+)\s+(\d+)$", table, re.M) if m[1] != "total"}


def planned_jobs(configfile: str | None, cwd: Path = ROOT) -> dict[str, int]:
    """Jobs per rule that a dry run of the workflow in ``cwd`` schedules."""
    extra = ["--configfile", configfile] if configfile else []
    out = subprocess.run(
        [SNAKEMAKE, "-n", "--cores", "2", *extra], cwd=cwd, capture_output=True, text=True, check=True
    ).stdout
    return job_counts(out)


def alternating(names: list[str], repeats: int, one: Callable[[str], float]) -> dict[str, list[float]]:
    """``one(name)`` for every name in turn, ``repeats`` rounds (so that a slow spell of a
    shared machine hits every setting alike); the seconds of each name."""
    times: dict[str, list[float]] = {n: [] for n in names}
    for _ in range(repeats):
        for n in names:
            times[n].append(one(n))
    return times


def median(values: list[float]) -> float:
    """The median of ``values``."""
    return statistics.median(values)
