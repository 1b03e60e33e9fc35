"""What a study's rerun gained over a former run: wall time, jobs, steal, steps and LAMMPS seconds.

Reads the study's committed case table (``STEM_cases.csv`` beside its wall-time record, the
config's ``docs.stem`` and ``docs.run_time``) at a former revision and in the work tree:

    .venv/bin/python -m forcechains.bench study_gain --old 7dbe637 \\
        --configfile config/studies/paper.yaml --out docs/benchmarks/paper_study_gain.md

Steps are deterministic for a given code; seconds are this shared machine's, so the two runs'
seconds compare only as well as the machine's load on their two days did (their steal is
listed). ``wall_seconds`` in a case table is that case's LAMMPS time on one core.
"""

from __future__ import annotations

import argparse
import io
import json
import subprocess
from pathlib import Path

import pandas as pd

from ..config.build import load
from .suite import Report
from .timing import ROOT

GROUP = ["D_size", "D_cohesion"]


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--old", required=True, help="the git revision of the former run's docs")
    p.add_argument("--configfile", required=True, help="the study's config (its docs.stem, docs.run_time)")


def docs_files(configfile: str) -> tuple[str, str]:
    """The study's case table and wall-time record, relative to the repository, from its config."""
    docs = load(ROOT / configfile)["docs"]
    if not docs.get("run_time"):
        raise SystemExit(f"study_gain: {configfile} names no docs.run_time (the wall-time record)")
    run_time = docs["run_time"]
    return str(Path(run_time).parent / f"{docs['stem']}_cases.csv"), run_time


def at_revision(rev: str, path: str) -> str:
    """A committed file's text at ``rev``."""
    return subprocess.run(
        ["git", "show", f"{rev}:{path}"], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout


def by_group(old: pd.DataFrame, new: pd.DataFrame) -> pd.DataFrame:
    """Per group: cases, summed steps and LAMMPS seconds of each run, and new / old."""
    cols = {"steps": "sum", "wall_seconds": "sum", "seed": "count"}
    a = old.groupby(GROUP).agg(cols).reset_index()
    b = new.groupby(GROUP).agg(cols).reset_index()
    out = a.merge(b, on=GROUP, suffixes=("_old", "_new"), how="outer")
    out["steps_ratio"] = out["steps_new"] / out["steps_old"].where(out["steps_old"] > 0)
    out["seconds_ratio"] = out["wall_seconds_new"] / out["wall_seconds_old"].where(
        out["wall_seconds_old"] > 0
    )
    return out


def ratio(x: float) -> str:
    """A ratio to 3 decimals, or "–" where it is undefined (a group of no steps)."""
    return "–" if pd.isna(x) else f"{x:.3f}"


def steal(record: dict) -> str:
    """A wall-time record's CPU steal in percent, or "not recorded" (older records)."""
    value = record.get("cpu_steal_fraction")
    return "not recorded" if value is None else f"{100 * value:.1f} %"


def run_rows(t_old: dict, t_new: dict) -> list[str]:
    """The table of the two runs' wall times, jobs and steal."""
    rows = [
        "| run | project | date | wall time from nothing | jobs | CPU steal |",
        "|---|---|---|---|---|---|",
    ]
    for name, t in (("former", t_old), ("rerun", t_new)):
        rows.append(
            f"| {name} | {t['project_version']} | {t['date']} | {t['wall_seconds']:,.0f} s "
            f"({t['wall_seconds'] / 60:.1f} min) | {t['jobs']} | {steal(t)} |"
        )
    return rows


def run(args: argparse.Namespace) -> Report:
    cases, time_file = docs_files(args.configfile)
    old = pd.read_csv(io.StringIO(at_revision(args.old, cases)))
    new = pd.read_csv(ROOT / cases)
    t_old = json.loads(at_revision(args.old, time_file))
    t_new = json.loads((ROOT / time_file).read_text())
    s0, s1 = old["steps"].sum(), new["steps"].sum()
    w0, w1 = old["wall_seconds"].sum(), new["wall_seconds"].sum()
    lines = [
        f"From `{cases}` and `{time_file}` at {args.old} (former) and in the work tree (rerun).",
        "The case table holds the study's cases, not its amorphous references.",
        "",
        *run_rows(t_old, t_new),
        "",
        f"Wall time: rerun / former = {t_new['wall_seconds'] / t_old['wall_seconds']:.3f}.",
        f"Over the {len(old)} former and {len(new)} rerun cases: steps {s0:,.0f} → {s1:,.0f}"
        f" ({s1 / s0:.3f}x), LAMMPS seconds {w0:,.0f} → {w1:,.0f} ({w1 / w0:.3f}x),"
        f" per step {(w1 / s1) / (w0 / s0):.3f}x.",
        "",
        "| D_size | D_cohesion | cases former | cases rerun | steps former | steps rerun | steps ratio"
        " | LAMMPS s former | LAMMPS s rerun | seconds ratio |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    groups = by_group(old, new)
    for r in groups.itertuples():
        lines.append(
            f"| {r.D_size:g} | {r.D_cohesion:g} | {r.seed_old:.0f} | {r.seed_new:.0f} | {r.steps_old:,.0f} | "
            f"{r.steps_new:,.0f} | {ratio(r.steps_ratio)} | {r.wall_seconds_old:,.0f} | "
            f"{r.wall_seconds_new:,.0f} | {ratio(r.seconds_ratio)} |"
        )
    return Report("The study's rerun against its former run", lines, groups.to_dict("records"))
