"""Whether two runs of a config reached the same states, case by case.

For every case of the config (and its amorphous references) that both runs simulated: the
steps each run took, and whether its final ``atoms.dump`` and ``pairs.dump`` are identical byte
for byte. A change that should alter nothing the simulation computes (a cut to the fixes, an
input rendered as before) keeps every state; one that alters only the force summation order
keeps the law but moves the steps. Exit status 0 when every common case is identical.

    .venv/bin/forcechains same states config/studies/paper.yaml /work/old /work/new --out FILE.md
"""

from __future__ import annotations

import argparse
import filecmp
import json
from pathlib import Path

from ..config import layout
from ..config.build import SCHEMA, load
from ..config.variants import cases, sweep_configs

DUMPS = ("atoms.dump", "pairs.dump")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("configfile", type=Path, help="the config both runs ran")
    p.add_argument("before", type=Path, help="the first run's directory (holding results/)")
    p.add_argument("after", type=Path, help="the second run's directory")
    p.add_argument("--out", type=Path, help="also write the table (Markdown) here")


def compare(config_file: str | Path, before: Path, after: Path) -> list[tuple[str, int, int, bool]]:
    """(case, steps before, steps after, both dumps byte-identical) of every case both runs
    finished (a run record beside its dumps), in the config's order."""
    rows = []
    for vdir, cfg in sweep_configs(load(config_file), SCHEMA).items():  # variants and references
        for case in cases(cfg):
            a, b = (run / layout.case_dir(vdir, case.name) for run in (before, after))
            if not ((a / "run.json").exists() and (b / "run.json").exists()):
                continue
            steps = [int(json.loads((d / "run.json").read_text())["steps"]) for d in (a, b)]
            same = all(filecmp.cmp(a / n, b / n, shallow=False) for n in DUMPS)
            rows.append((f"{vdir}{case.name}", *steps, same))
    return rows


def table(rows: list[tuple[str, int, int, bool]], config: Path, before: Path, after: Path) -> str:
    """The comparison as Markdown: the command, a summary line, then one row per case."""
    same = sum(r[3] for r in rows)
    lines = [
        f"Made by `forcechains same states {config} {before} {after}`.",
        "",
        f"{same} of {len(rows)} cases reached byte-identical states ({before} against {after}).",
        "",
        "| case | steps before | steps after | dumps identical |",
        "|---|---|---|---|",
        *(f"| {c} | {s0:,} | {s1:,} | {'yes' if ok else 'no'} |" for c, s0, s1, ok in rows),
    ]
    return "\n".join(lines) + "\n"


def main(args: argparse.Namespace) -> int:
    rows = compare(args.configfile, args.before, args.after)
    if not rows:
        raise ValueError(f"no case of {args.configfile} finished in both {args.before} and {args.after}")
    text = table(rows, args.configfile, args.before, args.after)
    print(text, end="")
    if args.out:
        args.out.write_text(text)
    return 0 if all(r[3] for r in rows) else 1
