"""Langevin at T = 0 against viscous drag: the same trajectory, case by case.

LAMMPS' ``fix langevin 0.0 0.0 damp`` adds the drag -m v / damp and a random force whose
amplitude is proportional to sqrt(T), i.e. zero; ``fix viscous 1/damp`` adds -v / damp.
With unit masses the two are the same force, so the runs must agree bit for bit. This
script compares the final dumps (atoms.dump, pairs.dump) of every case that a sweep ran
both ways, and their steps and wall seconds (run side by side in the same sweep), and writes
a Markdown table. Exit status 1 if any pair of dumps differs. The cases are those of the
Langevin variant's dataset (its grid points that were run), their files where
``forcechains.config.layout`` puts them; nothing is globbed.

    .venv/bin/python benchmarks/thermostat_identity.py --directory RUN \
        --langevin reference_langevin --viscous reference --out docs/benchmarks/thermostat_identity.md
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from forcechains.config import layout
from forcechains.model.params import case_name

DUMPS = ("atoms.dump", "pairs.dump")


def run_cases(dataset: Path) -> list[str]:
    """The names of the cases a variant's dataset holds (converged 1 or 0; -1 where its grid
    has no case), at every extra axis' default."""
    import xarray as xr

    from forcechains.study.axis_select import at_default

    with xr.open_dataset(dataset) as ds:
        run = at_default(ds)["converged"].to_dataframe().reset_index()
    run = run[run["converged"] >= 0]
    return sorted(case_name(r.D_size, r.D_cohesion, r.seed) for r in run.itertuples())


def compare(directory: Path, langevin: str, viscous: str) -> list[dict]:
    """One row per case of the Langevin variant's dataset finished (run.json with done = 1)
    under both variants of the run in ``directory``."""
    rows = []
    dirs = [layout.variant_dir(v) for v in (langevin, viscous)]
    for case in run_cases(directory / layout.dataset(dirs[0])):
        a, b = (directory / layout.case_dir(d, case) for d in dirs)
        runs = [d / "run.json" for d in (a, b)]
        if not all(r.exists() for r in runs):
            continue
        ja, jb = (json.loads(r.read_text()) for r in runs)
        if not (ja.get("done") == 1 and jb.get("done") == 1):
            continue
        same = all((a / f).read_bytes() == (b / f).read_bytes() for f in DUMPS)
        rows.append(
            {
                "case": case,
                "identical": same,
                "steps_langevin": ja["steps"],
                "steps_viscous": jb["steps"],
                "seconds_ratio": ja["wall_seconds"] / jb["wall_seconds"],
            }
        )
    return rows


def markdown(rows: list[dict], langevin: str, viscous: str) -> str:
    """The table and one summary line."""
    lines = [
        "# Langevin at T = 0 against viscous drag (`benchmarks/thermostat_identity.py`)",
        "",
        f"Cases run both ways: `{langevin}` (Langevin) and `{viscous}` (viscous), "
        "same lattice, seed and every other setting; final atoms.dump and pairs.dump compared "
        "byte for byte. Seconds: both runs in the same sweep on a shared 2-core machine.",
        "",
        "| case | dumps identical | steps (Langevin) | steps (viscous) | seconds Langevin / viscous |",
        "|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['case']} | {'yes' if r['identical'] else 'NO'} | {r['steps_langevin']} | "
            f"{r['steps_viscous']} | {r['seconds_ratio']:.2f} |"
        )
    same = sum(r["identical"] for r in rows)
    ratios = [r["seconds_ratio"] for r in rows]
    lines += [
        "",
        f"{same} of {len(rows)} cases identical; Langevin took {min(ratios):.2f}-{max(ratios):.2f}x "
        "the seconds of viscous drag."
        if rows
        else "No case was run both ways.",
    ]
    return "\n".join(lines) + "\n"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--directory", type=Path, default=Path("."), help="the run's working directory")
    ap.add_argument("--langevin", required=True, help="the name of a variant run with Langevin")
    ap.add_argument("--viscous", required=True, help="the name of the same variant with viscous drag")
    ap.add_argument("--out", type=Path, default=Path("docs/benchmarks/thermostat_identity.md"))
    args = ap.parse_args()
    rows = compare(args.directory, args.langevin, args.viscous)
    text = markdown(rows, args.langevin, args.viscous)
    args.out.write_text(text)
    print(text, end="")
    return 0 if rows and all(r["identical"] for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
