"""`make mutations`: mutmut over the whole package in a copy of the tree, then
docs/mutations.md from its results.

    .venv/bin/python tests/mutmut_full.py [--timeout SECONDS]

mutmut re-copies sources that change while it runs, so it works in ``.mutmut/`` (git ignores
it), not in the tree: edit freely meanwhile. The copy persists, so a later call re-tests only
the functions that changed (mutmut keeps its results beside the mutated files), and every
function whose pragmas changed (mutmut itself does not see comments); a kept run then
re-judges each mutant no test killed whose function a test new since that run reaches. The report
names the commit the copy was made from (``git describe --always --dirty``, kept in
``.mutmut/made_at``); ``--report-only`` writes it again from the kept run, running nothing."""

from __future__ import annotations

import argparse
import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from mutmut_fast import COPY, IGNORE, SCIENCE, describe, rejudge, tests_by_function  # noqa: E402
from mutmut_report import WHOLE, forget_changed_pragmas, pragmas, report, results  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
WORK = ROOT / ".mutmut"
#: The subtotal the report gives beside the package's: the science scope of issue 38.
SCIENCE_NAME = "the science modules (SCIENCE in tests/mutmut_fast.py)"


def sync(work: Path) -> None:
    """The tree's files into ``work`` (over an earlier copy; mutmut's own folder stays, less the
    results of functions whose pragmas changed: ``mutmut_report.forget_changed_pragmas``)."""
    work.mkdir(exist_ok=True)
    forget_changed_pragmas(work)
    for item in COPY:
        src = ROOT / item
        if src.is_dir():
            shutil.rmtree(work / item, ignore_errors=True)
            shutil.copytree(src, work / item, ignore=IGNORE)
        else:
            shutil.copy2(src, work / item)


def run_for(cmd: list[str], cwd: Path, timeout: float | None) -> bool:
    """``cmd`` in its own process group; True if it ended within ``timeout`` s, else the whole
    group (mutmut and the workers it forked) is stopped and False."""
    proc = subprocess.Popen(cmd, cwd=cwd, start_new_session=True)
    try:
        proc.wait(timeout=timeout)
        return True
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait()
        return False


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--timeout", type=float, default=None, help="stop mutmut after this long (it resumes)")
    ap.add_argument("--report-only", action="store_true", help="the report of the kept run, running nothing")
    args = ap.parse_args(argv)
    if args.report_only:
        return write_report()
    known = {t for ts in tests_by_function(WORK).values() for t in ts}
    sync(WORK)
    (WORK / "made_at").write_text(describe())
    mutmut = Path(sys.executable).with_name("mutmut")
    if run_for([str(mutmut), "run"], WORK, args.timeout):
        if known:
            rejudge(WORK, results(WORK / "mutants"), known)
    else:
        print(f"mutmut stopped after {args.timeout} s; the report counts the mutants not yet run")
    return write_report()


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
