"""What a study's rerun gained over a former run of it: wall time from nothing, jobs, steal,
and per case group (D_size, D_cohesion) the steps and LAMMPS seconds, from the study's
committed case table and wall-time record (``docs.run_time``) at a former revision and in
the work tree.

    .venv/bin/python benchmarks/study_gain.py --old c3003e7 \
        --dir docs/results/paper --stem paper_run --out docs/benchmarks/paper_study_gain.md

Steps are deterministic for a given code; seconds are this shared machine's, so the two
runs' seconds compare only as well as the machine's load on their two days did (their
steal is listed).
"""

from __future__ import annotations

import argparse
import io
import json
import subprocess
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
GROUP = ["D_size", "D_cohesion"]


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
    out["seconds_ratio"] = out["wall_seconds_new"] / out["wall_seconds_old"]
    return out


def ratio(x: float) -> str:
    """A ratio to 3 decimals, or "–" where it is undefined (a group of no steps)."""
    return "–" if pd.isna(x) else f"{x:.3f}"


def totals(old: pd.DataFrame, new: pd.DataFrame) -> dict[str, float]:
    """Summed steps and LAMMPS seconds of each run, their ratios and the ratio per step."""
    s0, s1 = old["steps"].sum(), new["steps"].sum()
    t0, t1 = old["wall_seconds"].sum(), new["wall_seconds"].sum()
    return dict(
        steps_old=s0,
        steps_new=s1,
        seconds_old=t0,
        seconds_new=t1,
        steps_ratio=s1 / s0,
        seconds_ratio=t1 / t0,
        per_step_ratio=(t1 / s1) / (t0 / s0),
    )


def report(old_rev: str, directory: str, stem: str, out: str) -> str:
    """The markdown report of the work tree's run of a study against its run at ``old_rev``."""
    cases = f"{directory}/{stem}_cases.csv"
    time_file = f"{directory}/{stem}_time.json"
    old = pd.read_csv(io.StringIO(at_revision(old_rev, cases)))
    new = pd.read_csv(ROOT / cases)
    t_old = json.loads(at_revision(old_rev, time_file))
    t_new = json.loads((ROOT / time_file).read_text())
    tot = totals(old, new)
    lines = [
        "# The study's rerun against its former run",
        "",
        f"Made by `benchmarks/study_gain.py --old {old_rev} --dir {directory} --stem {stem} "
        f"--out {out}` from `{cases}` and `{time_file}` at {old_rev} and in the work tree.",
        "The case table holds the study's cases (not its amorphous references); `wall_seconds`",
        "is a case's LAMMPS time on one core.",
        "",
        "| run | project | date | wall time from nothing | jobs | CPU steal |",
        "|---|---|---|---|---|---|",
    ]
    for name, t in (("former", t_old), ("rerun", t_new)):
        lines.append(
            f"| {name} | {t['project_version']} | {t['date']} | {t['wall_seconds']:,.0f} s "
            f"({t['wall_seconds'] / 60:.1f} min) | {t['jobs']} | {100 * t['cpu_steal_fraction']:.1f} % |"
        )
    lines += [
        "",
        f"Wall time: rerun / former = {t_new['wall_seconds'] / t_old['wall_seconds']:.3f}.",
        f"Over the {len(new)} cases: steps {tot['steps_old']:,.0f} → {tot['steps_new']:,.0f} "
        f"({tot['steps_ratio']:.3f}x), LAMMPS seconds {tot['seconds_old']:,.0f} → "
        f"{tot['seconds_new']:,.0f} ({tot['seconds_ratio']:.3f}x), per step {tot['per_step_ratio']:.3f}x.",
        "",
        "| D_size | D_cohesion | cases | steps former | steps rerun | steps ratio | LAMMPS s former "
        "| LAMMPS s rerun | seconds ratio |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in by_group(old, new).itertuples():
        lines.append(
            f"| {r.D_size:g} | {r.D_cohesion:g} | {r.seed_new:.0f} | {r.steps_old:,.0f} | "
            f"{r.steps_new:,.0f} | {ratio(r.steps_ratio)} | {r.wall_seconds_old:,.0f} | "
            f"{r.wall_seconds_new:,.0f} | {ratio(r.seconds_ratio)} |"
        )
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--old", required=True, help="the git revision of the former run's docs")
    ap.add_argument("--dir", default="docs/results/paper")
    ap.add_argument("--stem", default="paper_run")
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    text = report(args.old, args.dir, args.stem, args.out)
    Path(args.out).write_text(text)
    print(text)


if __name__ == "__main__":
    main()
