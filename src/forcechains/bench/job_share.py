"""The CPU of a sweep from nothing: the LAMMPS engine's against the rest (issue 26, item 3).

`snakemake --cores 2` on a config in a fresh copy of this checkout's workflow (a temporary
directory: the repository's results/ are untouched), with

- its wall time and CPU time (user + system of the whole process tree: getrusage of the
  children, which counts every job Snakemake waited for);
- the engine's CPU: the loop times of every LAMMPS log times its MPI ranks;
- the rest (Snakemake's scheduling, each job's Python start-up and imports, the packings,
  extraction, force chains, g(r), aggregation, claims, figures), as a share of the CPU;
- the jobs per rule, and the CPU time the host stole meanwhile.

    .venv/bin/python -m forcechains.bench job_share --label before

Each run adds (or replaces) its label's record in the JSON file beside the Markdown
(``job_share.json``), so the records of two checkouts (before and after a change) sit side by side.
"""

from __future__ import annotations

import argparse
import json
import re
import resource
import shutil
import subprocess
import tempfile
import time
from datetime import date
from pathlib import Path

from ..infra.provenance import project_version
from .suite import Report
from .timing import ROOT, SNAKEMAKE, cpu_jiffies, job_counts, steal_fraction

LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps", re.M)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--configfile", default=None, help="the sweep's config (default: config/config.yaml)")
    p.add_argument("--cores", type=int, default=2, help="snakemake --cores of the sweep")
    p.add_argument("--label", required=True, help="the record's name, e.g. before / after")


def engine_cpu(text: str) -> tuple[float, int]:
    """CPU seconds and steps of the LAMMPS runs of one log: each run's loop time times its
    MPI ranks, summed (a run of 0 steps counts its loop time too, which is ~0)."""
    cpu, steps = 0.0, 0
    for m in LOOP.finditer(text):
        cpu += float(m[1]) * int(m[2])
        steps += int(m[3])
    return cpu, steps


def copy_workflow(dest: Path, configfile: str | None) -> list[str]:
    """The workflow (Snakefile, workflow/, config/, the profiles link) in ``dest``; the
    arguments that select ``configfile`` there."""
    for item in ("Snakefile", "workflow", "config"):
        src = ROOT / item
        (shutil.copytree if src.is_dir() else shutil.copy)(src, dest / item)
    (dest / "profiles").symlink_to("workflow/profiles")
    return ["--configfile", configfile] if configfile else []


def analysis_work(wd: Path, configfile: str | None) -> tuple[float, int]:
    """CPU seconds of every case's analysis (extract, force chains, g(r)) run in this one
    process on the run's dumps, into a scratch directory: the work the analysis jobs do
    without any job's start-up; and the number of cases."""
    from ..config import axes, build
    from ..config import variants as fcv
    from ..steps import chains, extract, radial_distribution

    c = build.load(wd / (configfile or "config/config.yaml"))  # the default config, a study layered on it
    a = c["analysis"]
    cpu, n = 0.0, 0
    with tempfile.TemporaryDirectory(prefix="job-share-work-") as scratch:
        for case in fcv.cases(c):
            d, o = wd / "results" / "cases" / case.name, Path(scratch) / case.name
            o.mkdir()
            attrs = build.case_attrs(axes.case_config(c, case), case)
            t0 = time.process_time()
            extract(d / "atoms.dump", d / "pairs.dump", d / "run.json", d / "packing.json", o / "state.nc",
                    attrs, stress_tol=a["stress_tol"])  # fmt: skip
            chains(o / "state.nc", o / "chains.json", o / "chains.graphml",
                   min_size=a["min_chain_size"], tie_tol=a["tie_tol"], edge_mean=a["edge_mean"],
                   peters_tolerance=a["peters_tolerance"],
                   peters_min_length=a["peters_min_length"])  # fmt: skip
            radial_distribution(o / "state.nc", o / "rdf.nc", r_max=a["rdf_r_max"], dr=a["rdf_dr"])
            cpu += time.process_time() - t0
            n += 1
    return cpu, n


def to_markdown(table: dict) -> list[str]:
    """The records side by side."""
    rows = [
        ("checkout", "project_version"),
        ("wall time (s)", "wall_seconds"),
        ("CPU time (s)", "cpu_seconds"),
        ("LAMMPS engine CPU (s)", "lammps_cpu_seconds"),
        ("the rest (s)", "other_cpu_seconds"),
        ("the rest, share of the CPU", "other_share"),
        ("jobs", "jobs_total"),
        ("CPU steal", "cpu_steal_fraction"),
    ]
    labels = list(table)
    out = [
        "One run per label, from nothing in a fresh copy of the workflow. The rest is Snakemake's",
        "scheduling, each job's Python start-up and imports, the packings, the analysis,",
        "aggregation, claims and figures.",
        "",
        "| | " + " | ".join(labels) + " |",
        "|---|" + "---|" * len(labels),
    ]
    for name, key in rows:
        out.append(f"| {name} | " + " | ".join(str(table[k].get(key, "")) for k in labels) + " |")
    rules = sorted({r for k in labels for r in table[k]["jobs"]})
    for r in rules:
        out.append(f"| jobs: {r} | " + " | ".join(str(table[k]["jobs"].get(r, 0)) for k in labels) + " |")
    for k in labels:
        rec = table[k]
        if "analysis_in_one_process_cpu_seconds" in rec:
            out += [
                "",
                f"{k}: the analysis of all {rec['analysis_cases']} cases (extract, force chains, g(r)) "
                f"in one process takes {rec['analysis_in_one_process_cpu_seconds']} s CPU: the work the "
                "per-case analysis jobs do, without their start-up.",
            ]
    return out


def measure(configfile: str | None, cores: int) -> dict:
    """One run from nothing in a temporary copy: the record described in the module."""
    with tempfile.TemporaryDirectory(prefix="job-share-") as tmp:
        wd = Path(tmp)
        extra = copy_workflow(wd, configfile)
        dry = subprocess.run(
            [SNAKEMAKE, "-n", "--cores", str(cores), *extra],
            cwd=wd,
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        jobs = job_counts(dry)
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        j0, t0 = cpu_jiffies(), time.perf_counter()
        proc = subprocess.run(
            [SNAKEMAKE, "--cores", str(cores), "-q", *extra], cwd=wd, capture_output=True, text=True
        )
        wall = time.perf_counter() - t0
        j1, after = cpu_jiffies(), resource.getrusage(resource.RUSAGE_CHILDREN)
        if proc.returncode:
            raise SystemExit(f"job_share: snakemake failed (exit {proc.returncode}):\n{proc.stderr[-3000:]}")
        logs = sorted(wd.glob("logs/simulate/**/*.lammps.log"))
        engine = [engine_cpu(p.read_text(errors="replace")) for p in logs]
        work = analysis_work(wd, configfile)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    lammps = sum(c for c, _ in engine)
    return {
        "command": f"snakemake --cores {cores}" + (f" --configfile {configfile}" if configfile else ""),
        "wall_seconds": round(wall, 1),
        "cpu_seconds": round(cpu, 1),
        "lammps_cpu_seconds": round(lammps, 1),
        "lammps_steps": sum(s for _, s in engine),
        "lammps_logs": len(logs),
        "other_cpu_seconds": round(cpu - lammps, 1),
        "other_share": round((cpu - lammps) / cpu, 3),
        "analysis_in_one_process_cpu_seconds": round(work[0], 1),
        "analysis_cases": work[1],
        "jobs": jobs,
        "jobs_total": sum(jobs.values()),
        "cpu_steal_fraction": round(steal_fraction(j0, j1), 3) if j0 and j1 else None,
    }


def run(args: argparse.Namespace) -> Report:
    record = measure(args.configfile, args.cores)
    record.update(date=date.today().isoformat(), project_version=project_version())
    store = args.out.with_suffix(".json")
    table = json.loads(store.read_text()) if store.exists() else {}
    table[args.label] = record
    print(json.dumps(record, indent=1))
    return Report(
        "CPU of the default run: the LAMMPS engine against the rest",
        to_markdown(table),
        files={".json": json.dumps(table, indent=1) + "\n"},
    )
