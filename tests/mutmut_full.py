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
``.mutmut/made_at``); ``--report-only`` writes it again from the kept run, running nothing.
Each run's record is committed (``keep``: docs/mutations/mutmut.json.gz, mutmut-lammps.json.gz);
a fresh clone resumes from it (``restore``), re-judging only the functions that changed.
``--lammps`` (``make mutations-lammps``) judges the modules only LAMMPS tests reach (``LAMMPS``)
in ``.mutmut-lammps/`` against those tests too; the report takes their results from there."""

from __future__ import annotations

import argparse
import gzip
import json
import shutil
import sys
import time
from fnmatch import fnmatch
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from mutmut_fast import COPY, IGNORE, SCIENCE, describe, narrowed, rejudge, run_for, tests_by_function  # noqa: E402
from mutmut_report import WHOLE, forget_changed_pragmas, pragmas, report, results, status  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
WORK = ROOT / ".mutmut"
#: The subtotal the report gives beside the package's: the science scope of issue 38.
SCIENCE_NAME = "the science modules (SCIENCE in tests/mutmut_fast.py)"
#: The modules only tests that run LAMMPS reach (the simulation runner, its probe, the engine's
#: command, the pair plugin's build, and the benchmarks that run LAMMPS at a tiny size in their
#: tests): ``--lammps`` judges them in LANE against those tests too.
LAMMPS = (
    "simulate/runner.py", "simulate/probe.py", "simulate/engine.py", "simulate/pair_plugin.py",
    "bench/throughput.py", "bench/throughput_sections.py", "bench/throughput_runs.py",
    "bench/pair_plugin.py", "bench/cost_growth.py", "bench/ranks.py",
)  # fmt: skip
LAMMPS_NAME = "LAMMPS in tests/mutmut_full.py"
#: The benchmarks apart: several run whole Snakemake sweeps, which only the pipeline tests that
#: mutmut leaves out reach (their cost per mutant is minutes).
BENCH_NAME = "the benchmarks (bench/)"
BENCH = ("bench/*",)
REST_NAME = "the package less the benchmarks and the LAMMPS modules"


def rest(modules) -> tuple[str, ...]:
    """The modules neither in the benchmarks (BENCH) nor among the LAMMPS modules (LAMMPS)."""
    return tuple(m for m in modules if m not in LAMMPS and not any(fnmatch(m, p) for p in BENCH))


LANE = ROOT / ".mutmut-lammps"
#: Every test but Snakemake's, SLURM's and the source-text ones; left out: the longest LAMMPS test
#: (37 s, a timestep study whose engine paths the others run) and the kill-and-resume test, whose
#: kill lands by wall time (under mutmut's tracing it came before the first checkpoint).
LAMMPS_TESTS = (
    "tests",
    "--deselect",
    "tests/test_plate.py::test_default_timestep_quenches_a_case_that_locks_at_a_larger_one",
    "--deselect",
    "tests/test_faults.py::test_killed_run_leaves_no_result_and_resumes",
)
LAMMPS_MARKERS = "not pipeline and not slurm and not source"


#: Where a run's record is kept in the repository (``keep``), so that a fresh clone resumes it
#: (``restore``) and writes its report again (``--report-only``): mutmut's copy is not committed.
KEPT = ROOT / "docs" / "mutations"


def kept_file(work: Path) -> Path:
    """The committed record of the run in ``work`` (``.mutmut`` or ``.mutmut-lammps``)."""
    return KEPT / f"{work.name.lstrip('.')}.json.gz"


def keep(work: Path, path: Path | None = None) -> Path:
    """mutmut's record of the run in ``work`` as one gzip'd JSON file: every module's results and
    function hashes (``*.py.meta``), its stats (which tests reach which function), the commit
    the copy was made from, its pragmas and their lines. Returns the file written."""
    path = path or kept_file(work)
    base = work / "mutants" / "src" / "forcechains"
    stats = work / "mutants" / "mutmut-stats.json"
    record = {
        "made_at": (work / "made_at").read_text().strip(),
        "pragma_lines": json.loads(lines.read_text())
        if (lines := work / "pragma_lines.json").is_file()
        else {},
        "pragmas": copy_pragmas(work),
        "stats": json.loads(stats.read_text()) if stats.is_file() else None,
        "meta": {
            m.relative_to(base).as_posix(): json.loads(m.read_text()) for m in sorted(base.rglob("*.meta"))
        },
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    # mtime=0: the same record makes the same bytes
    path.write_bytes(gzip.compress(json.dumps(record, sort_keys=True).encode(), mtime=0))
    return path


def restore(work: Path, path: Path | None = None) -> bool:
    """A committed record (``keep``) into ``work`` when it holds no run of its own: mutmut then
    re-makes its mutants and keeps the results of every function whose code is unchanged.
    False (nothing done) if ``work`` has a run or there is no record."""
    path = path or kept_file(work)
    if (work / "mutants").is_dir() or not path.is_file():
        return False
    record = json.loads(gzip.decompress(path.read_bytes()))
    base = work / "mutants" / "src" / "forcechains"
    for module, meta in record["meta"].items():
        (base / module).parent.mkdir(parents=True, exist_ok=True)
        (base / module).write_text(json.dumps(meta))
    if record["stats"] is not None:
        (work / "mutants" / "mutmut-stats.json").write_text(json.dumps(record["stats"]))
    (work / "made_at").write_text(record["made_at"] + "\n")
    (work / "pragma_lines.json").write_text(json.dumps(record["pragma_lines"], indent=1))
    (work / "pragmas.json").write_text(json.dumps(record["pragmas"]))
    return True


def copy_pragmas(work: Path) -> list:
    """The pragmas of the copy the run in ``work`` judged: its sources, or the record's where a
    restored run has no copy yet (none without either)."""
    if (work / "src" / "forcechains").is_dir():
        return pragmas(work / "src" / "forcechains")
    record = work / "pragmas.json"
    return [tuple(p) for p in json.loads(record.read_text())] if record.is_file() else []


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
    ap.add_argument(
        "--lammps",
        action="store_true",
        help="the modules only LAMMPS tests reach (LAMMPS), against every test but Snakemake's and"
        " SLURM's, in .mutmut-lammps/; the report takes their results from it",
    )
    args = ap.parse_args(argv)
    if args.report_only:
        restore(WORK)
        restore(LANE)
    else:
        end = None if args.timeout is None else time.monotonic() + args.timeout
        if not judge(LANE if args.lammps else WORK, end, LAMMPS if args.lammps else None):
            print(f"mutmut stopped after {args.timeout} s; the report counts the mutants not yet run")
    return write_report()


def judge(work: Path, end: float | None, only: tuple[str, ...] | None = None) -> bool:
    """mutmut in ``work`` until ``end`` (``time.monotonic``): the tree synced into it (with
    ``only``, a pyproject mutating only those modules against the LAMMPS tests too); on a kept
    run the tests new since it first, then every mutant not yet judged. False if stopped."""
    restore(work)
    known = {t for ts in tests_by_function(work).values() for t in ts}
    sync(work)
    if only:
        text = narrowed((ROOT / "pyproject.toml").read_text(), only, LAMMPS_TESTS, LAMMPS_MARKERS)
        (work / "pyproject.toml").write_text(text)
    (work / "made_at").write_text(describe())
    mutmut = str(Path(sys.executable).with_name("mutmut"))
    done = True
    try:
        if known and (first := cheapest_killed(work)):
            # the new tests first: one cheap mutant makes mutmut trace them (its stats), then what
            # they reach that no test killed is judged again, before the mutants not yet run
            done = run_for([mutmut, "run", first], work, left(end)) and rejudge(
                work, results(work / "mutants"), known, timeout=left(end)
            )
        return done and run_for([mutmut, "run"], work, left(end))
    finally:
        if results(work / "mutants"):
            keep(work)


def left(end: float | None) -> float | None:
    """Seconds until ``end`` (``time.monotonic``), at least 1; None without an end."""
    return None if end is None else max(end - time.monotonic(), 1.0)


def write_report() -> int:
    """docs/mutations.md from the kept run's results, with the pragmas of the copy it ran on
    and the commit that copy was made from (``made_at``); the LAMMPS modules' from the LAMMPS
    run (``--lammps``) where it has them, and said so where it has not."""
    res = results(WORK / "mutants")
    if not res:
        print("mutmut wrote no results", file=sys.stderr)
        return 2
    made, scopes = WHOLE, {SCIENCE_NAME: SCIENCE, BENCH_NAME: BENCH, REST_NAME: rest(res)}
    lane = {m: codes for m, codes in results(LANE / "mutants").items() if m in LAMMPS}
    if lane:
        res |= lane
        lane_at = (LANE / "made_at").read_text().strip()
        made = (
            made[0],
            f"{made[1]}; the LAMMPS modules ({LAMMPS_NAME}) by `make mutations-lammps` at commit {lane_at},"
            " against those tests and the LAMMPS tests too",
        )
    else:
        made = (
            made[0],
            f"{made[1]}; `make mutations-lammps` has not judged the LAMMPS modules ({LAMMPS_NAME}) at"
            " this commit, so their rows count the tests without LAMMPS only",
        )
    scopes[LAMMPS_NAME] = LAMMPS
    made_at = (WORK / "made_at").read_text().strip()
    named = (SCIENCE_NAME,)  # the page lists the science's survivors by name, the others by count
    text = report(res, copy_pragmas(WORK), made_at, made, scopes, named)
    out = ROOT / "docs" / "mutations.md"
    out.with_suffix(".md.new").write_text(text)
    out.with_suffix(".md.new").replace(out)
    print(text.split("\n\n")[2])
    return 0


if __name__ == "__main__":
    sys.exit(main())
