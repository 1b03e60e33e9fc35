"""Mutation check: deliberate bugs, one at a time, in a copy of the repository; the test
suite (without the Snakemake pipeline tests) must fail on each. Writes docs/mutations.md:
which tests catch which bug.

    .venv/bin/python tests/mutation_check.py            # every mutation (~2 min each)
    .venv/bin/python tests/mutation_check.py --list     # what they are

A mutation that no test can catch because it does not change what the code computes (an
equivalent mutant) is reported as such, with the reason, not counted as caught.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from datetime import date
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "mutations.md"


@dataclass(frozen=True)
class Mutation:
    name: str
    file: str  # relative to the repository
    old: str
    new: str
    #: why no test can catch it, if it changes nothing the code computes
    equivalent: str = ""
    #: how many times ``old`` occurs (each one is mutated)
    count: int = 1


MUTATIONS = [
    Mutation(
        "the law's middle breakpoint at 0.5 r_cut (instead of (r_rep + r_cut) / 2)",
        "src/forcechains/contact.py",
        "return r_rep, 0.5 * (r_rep + r_cut), r_cut",
        "return r_rep, 0.5 * r_cut, r_cut",
    ),
    Mutation(
        "the bottom wall's stiffness halved",
        "src/forcechains/templates/interactions.lmp.j2",
        "wall/harmonic ylo 0.0 {{ K_rep / 2 }}",
        "wall/harmonic ylo 0.0 {{ K_rep / 4 }}",
        count=2,  # the walls of both grain classes
    ),
    Mutation(
        "chains of 3 grains kept (minimum size 3 instead of 4)",
        "src/forcechains/chains.py",
        "if len(comp) < min_size:",
        "if len(comp) < min_size - 1:",
    ),
    Mutation(
        "the normalized stress without its mean (s = sigma_yy)",
        "src/forcechains/chains.py",
        "    return sigma_yy / mean\n",
        "    return sigma_yy\n",
    ),
    Mutation(
        "the balance clause dropped from the stop",
        "src/forcechains/templates/compress.lmp.j2",
        "&&v_balanced",
        "",
        count=3,  # the ke, force and velocity stops
    ),
    Mutation(
        "the point-row indenter free in x (its setforce dropped)",
        "src/forcechains/templates/compress.lmp.j2",
        "# plus its share of the load, so the row translates rigidly and stays horizontal.\n"
        "fix             ind_x indenter setforce 0.0 NULL 0.0\n",
        "# plus its share of the load, so the row translates rigidly and stays horizontal.\n",
    ),
    Mutation(
        "the plate free in x (its setforce dropped)",
        "src/forcechains/templates/compress.lmp.j2",
        "variable        plate_energy atom {{ load }}*y\n"
        "fix             ind_x indenter setforce 0.0 NULL 0.0\n",
        "variable        plate_energy atom {{ load }}*y\n",
        equivalent="the plate atom has no pair interactions (all excluded) and its walls act in y "
        "only, so its x force is exactly 0 with or without the fix: the grains see the same plate",
    ),
]

COPY = ("src", "tests", "workflow", "config", "docs", "Snakefile", "pyproject.toml")
#: The suite stops after this many failures: enough to say which tests catch a bug, and a
#: caught mutation costs less than a whole suite.
MAXFAIL = 3


def run_suite(mutation: Mutation, keep: bool = False) -> tuple[list[str], float]:
    """Failed test ids of the suite (no pipeline, no SLURM) on a mutated copy; seconds."""
    tmp = Path(tempfile.mkdtemp(prefix="mutation-"))
    try:
        for item in COPY:
            src = ROOT / item
            (shutil.copytree if src.is_dir() else shutil.copy)(src, tmp / item)
        target = tmp / mutation.file
        text = target.read_text()
        if text.count(mutation.old) != mutation.count:
            raise SystemExit(
                f"{mutation.file}: the text to mutate occurs {text.count(mutation.old)} times, "
                f"not {mutation.count}"
            )
        target.write_text(text.replace(mutation.old, mutation.new))
        t0 = time.perf_counter()
        proc = subprocess.run(
            [
                sys.executable,
                "-m",
                "pytest",
                "-q",
                "-rf",
                "-p",
                "no:cacheprovider",
                f"--maxfail={MAXFAIL}",
                "-m",
                "not pipeline and not slurm",
            ],
            cwd=tmp,
            env={**_env(), "PYTHONPATH": str(tmp / "src")},
            capture_output=True,
            text=True,
        )
        seconds = time.perf_counter() - t0
        failed = sorted(set(re.findall(r"^FAILED (\S+)", proc.stdout, re.M)))
        if proc.returncode not in (0, 1):
            failed.append(f"(pytest exit {proc.returncode}: {proc.stdout[-300:]})")
        return failed, seconds
    finally:
        if not keep:
            shutil.rmtree(tmp, ignore_errors=True)


def _env() -> dict:
    import os

    return {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}


def report(results: list[tuple[Mutation, list[str], float]]) -> str:
    caught = sum(1 for m, f, _ in results if f and not m.equivalent)
    real = sum(1 for m, _, _ in results if not m.equivalent)
    lines = [
        "# Mutation check",
        "",
        f"Generated by `.venv/bin/python tests/mutation_check.py` on {date.today()}: each deliberate",
        "bug applied alone to a copy of the repository, then the test suite without the Snakemake",
        f"pipeline tests (`pytest -m 'not pipeline and not slurm' --maxfail={MAXFAIL}`, real LAMMPS",
        f"included): a caught bug lists the first {MAXFAIL} tests that fail on it.",
        "",
        f"**{caught} of {real} mutations caught**"
        + (
            f"; {len(results) - real} equivalent (cannot be caught, reason given)."
            if real < len(results)
            else "."
        ),
        "",
        "| mutation | caught by | suite seconds |",
        "|---|---|---|",
    ]
    for m, failed, seconds in results:
        if m.equivalent:
            who = f"equivalent mutant: {m.equivalent}" + (f" (failed: {', '.join(failed)})" if failed else "")
        else:
            who = "<br>".join(f"`{f}`" for f in failed) if failed else "**NOT CAUGHT**"
        lines.append(f"| {m.name} (`{m.file}`) | {who} | {seconds:.0f} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--list", action="store_true", help="print the mutations and stop")
    parser.add_argument("--only", type=int, nargs="*", help="indices of the mutations to run")
    args = parser.parse_args()
    if args.list:
        for k, m in enumerate(MUTATIONS):
            print(k, m.name, f"({m.file})")
        return
    chosen = [MUTATIONS[k] for k in args.only] if args.only else MUTATIONS
    results = []
    for m in chosen:
        failed, seconds = run_suite(m)
        print(f"{m.name}: {len(failed)} failing tests in {seconds:.0f} s", flush=True)
        results.append((m, failed, seconds))
    text = report(results)
    if not args.only:
        OUT.write_text(text)
    print(text)
    missed = [m.name for m, f, _ in results if not f and not m.equivalent]
    if missed:
        raise SystemExit(f"not caught: {missed}")


if __name__ == "__main__":
    main()
