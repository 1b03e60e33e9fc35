"""Where a run's steps went: per sweep and case group, the steps of each phase.

Per sweep (a paired check's protocols, a study's amorphous references) and case group: the
median steps of the unloaded stage, the compaction (to the first thermo line with the bottom
wall loaded within 1 %, ``readers.front_step``), the approach to the stop, and in all; the mean
indenter height and the group's LAMMPS seconds. From the run records (``run.json``) of a
finished run of a config, at the paths ``config.layout`` gives its sweeps' cases (none globbed).

    .venv/bin/python -m forcechains.bench phases config/studies/paper.yaml runs/paper \
        --out docs/benchmarks/paper_study_phases.md

The script before the suite also wrote docs/benchmarks/archive/compaction_check/phases.md and
approach_check/phases.md, the paired checks of two rejected candidates (36508d1 holds them).
"""

from __future__ import annotations

import argparse
import math
import statistics
from pathlib import Path

from ..config import build, layout
from ..config import variants as fcv
from ..simulate.record import RunRecord
from .suite import Report


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("configfile", type=Path, help="the config that was run")
    p.add_argument("run_dir", type=Path, help="the directory it ran in")


def sweep_name(vdir: str) -> str:
    """A results sub-directory as a table's name: ``sweep``, ``reference``, ``<variant>`` or
    ``<variant> reference``."""
    name = vdir.removeprefix("variants/").rstrip("/").replace("/reference", " reference")
    return name or "sweep"


def phase_rows(configfile: Path, run_dir: Path) -> list[dict]:
    """One row per case of every sweep of ``configfile`` (its variants, or itself, and their
    amorphous references) whose run record is under ``run_dir``: its phases' steps and its
    LAMMPS seconds (a case not yet run is left out)."""
    rows = []
    for vdir, cfg in fcv.sweep_configs(build.load(configfile), build.SCHEMA).items():
        for case in fcv.cases(cfg):
            path = run_dir / layout.case_file(vdir, case.name, "run.json")
            if not path.exists():
                continue
            r = RunRecord.read(path)
            rows.append(
                dict(
                    protocol=sweep_name(vdir),
                    D_size=case.D_size,
                    D_cohesion=case.D_cohesion,
                    seed=case.seed,
                    steps=r.steps,
                    settle=r.settle_steps,
                    compaction=r.front_steps - r.settle_steps,
                    approach=r.steps - r.front_steps,
                    y_indenter=r.y_indenter,
                    seconds=r.wall_seconds,
                    done=r.done,
                )
            )
    return rows


def median(values: list[float]) -> float:
    """The median of the values that are not NaN (NaN if none is)."""
    finite = [v for v in values if not math.isnan(v)]
    return statistics.median(finite) if finite else math.nan


def steps(x: float) -> str:
    """A step count with thousands separators, "–" where it is undefined (NaN: no front)."""
    return "–" if math.isnan(x) else f"{x:,.0f}"


def table(rows: list[dict]) -> list[str]:
    """Per sweep and case group: the medians of the phases' steps, the mean height, the seconds."""
    names = ["protocol", "D_size", "D_cohesion", "cases", "steps", "unloaded stage", "compaction"]
    names += ["approach", "mean y_indenter", "LAMMPS s (sum)"]
    out = ["| " + " | ".join(names) + " |", "|" + "---|" * len(names)]
    groups = sorted({(r["protocol"], r["D_size"], r["D_cohesion"]) for r in rows})
    for p, D, c in groups:
        g = [r for r in rows if (r["protocol"], r["D_size"], r["D_cohesion"]) == (p, D, c)]
        med = {k: median([r[k] for r in g]) for k in ("steps", "settle", "compaction", "approach")}
        y = statistics.fmean(r["y_indenter"] for r in g)
        seconds = sum(r["seconds"] for r in g)
        out.append(
            f"| {p} | {D:g} | {c:g} | {len(g)} | {med['steps']:,.0f} | {med['settle']:,.0f} | "
            f"{steps(med['compaction'])} | {steps(med['approach'])} | {y:.4f} | {seconds:,.0f} |"
        )
    total = sum(r["seconds"] for r in rows)
    return [*out, "", f"LAMMPS seconds in all: {total:,.0f} over {len(rows)} cases."]


def run(args: argparse.Namespace) -> Report:
    rows = phase_rows(args.configfile, args.run_dir)
    if not rows:
        raise SystemExit(f"phases: no run record of a case of {args.configfile} under {args.run_dir}")
    text = [
        "From the run records of the run: per sweep (protocol, or amorphous reference) and case",
        "group, medians over the seeds of the steps of the unloaded stage, of the compaction (to the",
        "first thermo line, every 1,000 steps, with the bottom wall loaded within 1 %) and of the",
        "approach to the stop (– where no step was taken); the mean indenter height; the LAMMPS",
        "seconds of the group's cases (one core each) summed. Every case: the CSV beside this file.",
        "",
        *table(rows),
    ]
    return Report("Steps by phase", text, records=rows)
