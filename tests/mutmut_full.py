"""`make mutations`: mutmut over the whole package in a copy of the tree, then
docs/mutations.md from its results.

    .venv/bin/python tests/mutmut_full.py [--timeout SECONDS]

mutmut re-copies sources that change while it runs, so it works in ``.mutmut/`` (git ignores
it), not in the tree: edit freely meanwhile. The copy persists, so a later call re-tests only
the functions that changed (mutmut keeps its results beside the mutated files), and every
function whose pragmas changed (mutmut itself does not see comments). A kept run first
re-judges each mutant no test killed whose function a test new since that run reaches, then
runs the mutants not yet judged, slowest last; ``--timeout`` bounds the whole. The report
names the commit the copy was made from (``git describe --always --dirty``, kept in
``.mutmut/made_at``); ``--report-only`` writes it again from the kept run, running nothing."""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from mutmut_fast import COPY, IGNORE, SCIENCE, describe, rejudge, run_for, tests_by_function  # noqa: E402
from mutmut_report import WHOLE, forget_changed_pragmas, pragmas, report, results, status  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
WORK = ROOT / ".mutmut"
#: The subtotal the report gives beside the package's: the science scope of issue 38.
SCIENCE_NAME = "the science modules (SCIENCE in tests/mutmut_fast.py)"


def sync(work: Path) -> None:
    """The tree's files into ``work`` (over an earlier copy; mutmut's own folder stays, less the
    results of functions whose pragmas changed: ``mutmut_report.forget_changed_pragmas``, and
    of modules the tree no longer has)."""
    work.mkdir(exist_ok=True)
    forget_changed_pragmas(work)
    forget_removed(work)
    for item in COPY:
        src = ROOT / item
        if src.is_dir():
            shutil.rmtree(work / item, ignore_errors=True)
            shutil.copytree(src, work / item, ignore=IGNORE)
        else:
            shutil.copy2(src, work / item)


def forget_removed(work: Path, package: Path = ROOT / "src" / "forcechains") -> list[str]:
    """Remove mutmut's mutated copy and results of each module the package no longer has (mutmut
    keeps them, and the report would count them); returns the modules removed."""
    base = work / "mutants" / "src" / "forcechains"
    gone = [
        m
        for m in sorted(base.rglob("*.py.meta"))
        if not (package / m.relative_to(base)).with_suffix("").exists()
    ]
    for meta in gone:
        meta.unlink()
        meta.with_suffix("").unlink(missing_ok=True)
    return [m.relative_to(base).as_posix().removesuffix(".meta") for m in gone]


def cheapest_killed(work: Path) -> str | None:
    """The killed mutant whose tests take least time by mutmut's stats (None without one)."""
    stats = work / "mutants" / "mutmut-stats.json"
    if not stats.is_file():
        return None
    data = json.loads(stats.read_text())
    reach, seconds = data["tests_by_mangled_function_name"], data["duration_by_test"]
    killed = [
        n for codes in results(work / "mutants").values() for n, v in codes.items() if status(v) == "killed"
    ]
    cost = {n: sum(seconds.get(t, 0.0) for t in reach.get(n.rsplit("__mutmut_", 1)[0], ())) for n in killed}
    return min(cost, key=lambda n: (cost[n], n)) if cost else None


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--timeout", type=float, default=None, help="stop mutmut after this long (it resumes)")
    ap.add_argument("--report-only", action="store_true", help="the report of the kept run, running nothing")
    args = ap.parse_args(argv)
    if args.report_only:
        return write_report()
    end = None if args.timeout is None else time.monotonic() + args.timeout
    known = {t for ts in tests_by_function(WORK).values() for t in ts}
    sync(WORK)
    (WORK / "made_at").write_text(describe())
    mutmut = str(Path(sys.executable).with_name("mutmut"))
    done = True
    if known and (first := cheapest_killed(WORK)):
        # the new tests first: one cheap mutant makes mutmut trace them (its stats), then what
        # they reach that no test killed is judged again, before the mutants not yet run
        done = run_for([mutmut, "run", first], WORK, left(end)) and rejudge(
            WORK, results(WORK / "mutants"), known, timeout=left(end)
        )
    done = done and run_for([mutmut, "run"], WORK, left(end))
    if not done:
        print(f"mutmut stopped after {args.timeout} s; the report counts the mutants not yet run")
    return write_report()


def left(end: float | None) -> float | None:
    """Seconds until ``end`` (``time.monotonic``), at least 1; None without an end."""
    return None if end is None else max(end - time.monotonic(), 1.0)


def write_report() -> int:
    """docs/mutations.md from the kept run's results, with the pragmas of the copy it ran on
    and the commit that copy was made from (``made_at``)."""
    res = results(WORK / "mutants")
    if not res:
        print("mutmut wrote no results", file=sys.stderr)
        return 2
    made_at = (WORK / "made_at").read_text().strip()
    text = report(res, pragmas(WORK / "src" / "forcechains"), made_at, WHOLE, {SCIENCE_NAME: SCIENCE})
    out = ROOT / "docs" / "mutations.md"
    out.with_suffix(".md.new").write_text(text)
    out.with_suffix(".md.new").replace(out)
    print(text.split("\n\n")[2])
    return 0


if __name__ == "__main__":
    sys.exit(main())
