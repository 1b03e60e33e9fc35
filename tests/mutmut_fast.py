"""CI's mutation check: mutmut on the force-chain kernels against their own unit tests, in a
clean copy of the repository; it fails if any mutant survives.

    .venv/bin/python tests/mutmut_fast.py        # `make mutations-fast`, a few minutes

The kernels are the modules of KERNELS, the tests those of TESTS (no LAMMPS, no Snakemake).
The copy's ``[tool.mutmut]`` is the repository's with ``only_mutate`` and the test selection
narrowed to them; the whole package's run is `make mutations` (docs/mutations.md). A line
the tool must leave alone carries ``# pragma: no mutate: <why>`` in the code itself."""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from mutmut_report import counts, results, status  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
KERNELS = ("analyse/chains.py", "analyse/contacts.py", "analyse/stress.py")
TESTS = (
    "tests/test_chains.py",
    "tests/test_contacts.py",
    "tests/test_stress_split.py",
    "tests/test_chain_readings.py",
    "tests/test_clauses.py",
)
COPY = ("src", "tests", "workflow", "config", "docs", "README.md", "Snakefile", "Makefile", "pyproject.toml")
#: What fails the check: a mutant the tests let live, or one mutmut did not get to judge.
UNKILLED = ("survived", "no tests", "not run", "other")
IGNORE = shutil.ignore_patterns("__pycache__", "*.pyc", ".pytest_cache", "mutants")


#: The science beside the kernels (issue 38, item 2): the analysis, the model, the claims'
#: statistics and verdicts, the config's validation, each against its own unit tests.
SCIENCE = (
    "analyse/*",
    "model/*",
    "study/claim_statistics.py",
    "study/verdicts.py",
    "config/validate.py",
    "config/errors.py",
    "config/lengths.py",
)
SCIENCE_TESTS = TESTS + tuple(
    f"tests/test_{name}.py"
    for name in (
        "claim_statistics", "claims", "contact", "lattice", "lengths", "matrix_readings", "observables",
        "order", "peters", "rdf", "readers", "state", "config", "fuzz_config", "protocol_keys", "axes",
        "equilibrium", "cli_chains", "config_messages", "verdicts",
    )
)  # fmt: skip


def narrowed(
    pyproject: str,
    modules: tuple[str, ...] = KERNELS,
    tests: tuple[str, ...] = TESTS,
    markers: str = "not lammps and not pipeline and not slurm and not source",
) -> str:
    """``pyproject`` with its ``[tool.mutmut]`` table mutating only ``modules`` against ``tests``
    (pytest arguments) of the ``markers`` expression."""
    table = "\n".join(
        [
            "[tool.mutmut]",
            'source_paths = ["src/forcechains"]',
            "only_mutate = [" + ", ".join(f'"src/forcechains/{k}"' for k in modules) + "]",
            'also_copy = ["workflow", "config", "docs", "README.md", "Snakefile", "Makefile"]',
            "pytest_add_cli_args_test_selection = ["
            + ", ".join(f'"{t}"' for t in tests)
            + f', "-m", "{markers}"]',
            'pytest_add_cli_args = ["-q", "-p", "no:cacheprovider"]',
            "",
        ]
    )
    head, sep, rest = pyproject.partition("[tool.mutmut]")
    if not sep:
        return pyproject.rstrip("\n") + "\n\n" + table
    after = re.search(r"^\[", rest, re.M)
    return head + table + (rest[after.start() :] if after else "")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--keep", type=Path, help="run in this folder and keep it (mutmut show/apply there)")
    ap.add_argument(
        "--science",
        type=Path,
        metavar="REPORT",
        help="the science modules (SCIENCE) against their unit tests instead; write the report to"
        " REPORT and exit 0 whatever survives",
    )
    ap.add_argument("--report", type=Path, help="also write the kernels' report (mutmut_report) here")
    args = ap.parse_args(argv)
    if args.science:
        return science(args.science, args.keep)
    tmp = args.keep or Path(tempfile.mkdtemp(prefix="mutmut-fast-"))
    try:
        copy_tree(tmp)
        (tmp / "pyproject.toml").write_text(narrowed((ROOT / "pyproject.toml").read_text()))
        mutmut = Path(sys.executable).with_name("mutmut")
        proc = subprocess.run([str(mutmut), "run"], cwd=tmp, capture_output=True, text=True)
        res = {m: codes for m, codes in results(tmp / "mutants").items() if m in KERNELS}
        if proc.returncode != 0 and not res:
            print(proc.stdout[-3000:], proc.stderr[-3000:], sep="\n")
            return proc.returncode
        survivors = []
        for module, codes in res.items():
            c = counts(codes)
            print(f"{module}: {c['mutants']} mutants, {c['killed']} killed, {c['timeout']} timed out,"
                  f" {c['survived']} survived, {c['no tests']} reached by no test")  # fmt: skip
            survivors += [n for n, v in codes.items() if status(v) in UNKILLED]
        if args.report:
            from mutmut_report import pragmas, report

            made = (
                f"`.venv/bin/python tests/mutmut_fast.py --report {args.report}` (CI's check)",
                "the three chain kernels (KERNELS in tests/mutmut_fast.py) against their five unit-test"
                " files (TESTS); the whole package's run is `make mutations`",
            )
            args.report.write_text(report(res, pragmas(), describe(), made))
        if sorted(res) != sorted(KERNELS):
            print(f"mutmut reported {sorted(res)}, not the kernels {sorted(KERNELS)}")
            return 1
        if survivors:
            print("not killed (kill it with a test of the law it breaks, or mark the line):")
            for name in survivors:
                shown = subprocess.run([str(mutmut), "show", name], cwd=tmp, capture_output=True, text=True)
                print(shown.stdout.strip() or f"# {name}")
            return 1
        return 0
    finally:
        if args.keep is None:
            shutil.rmtree(tmp, ignore_errors=True)


def copy_tree(tmp: Path) -> None:
    """The files the tests need (COPY) into ``tmp``, over an earlier copy if kept (forgetting
    the results of functions whose pragmas changed: ``mutmut_report.forget_changed_pragmas``)."""
    from mutmut_report import forget_changed_pragmas

    forget_changed_pragmas(tmp)
    for item in COPY:
        src = ROOT / item
        if src.is_dir():
            shutil.copytree(src, tmp / item, ignore=IGNORE, dirs_exist_ok=True)
        else:
            shutil.copy(src, tmp / item)


def tests_by_function(work: Path) -> dict[str, set[str]]:
    """mutmut's record of which tests reach each function (``x_name``, by module), empty
    before its first stats pass."""
    stats = work / "mutants" / "mutmut-stats.json"
    if not stats.is_file():
        return {}
    return {f: set(ts) for f, ts in json.loads(stats.read_text())["tests_by_mangled_function_name"].items()}


def run_for(cmd: list[str], cwd: Path, timeout: float | None) -> bool:
    """``cmd`` in its own process group; True if it ended within ``timeout`` s (None: no limit),
    else the whole group (mutmut and the workers it forked) is stopped and False. A command
    that fails (mutmut's clean tests or stats) raises, naming it and its status: no report is
    made of a run that did not judge."""
    proc = subprocess.Popen(cmd, cwd=cwd, start_new_session=True)
    try:
        code = proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait()
        return False
    if code != 0:
        raise RuntimeError(f"{' '.join(cmd[:2])} in {cwd} exited with status {code} (its output says why)")
    return True


def rejudge(
    work: Path,
    res: dict[str, dict[str, int | None]],
    known: set[str] | None = None,
    timeout: float | None = None,
) -> bool:
    """mutmut again on the mutants of a kept run that no test killed: mutmut keeps a result
    until its function changes, so a test added since would not be tried on them otherwise.
    With ``known`` (the tests of the kept run), only those whose function a test outside it
    reaches. False if ``timeout`` s stopped it (``run_for``)."""
    left = [n for codes in res.values() for n, v in codes.items() if status(v) in UNKILLED]
    if known is not None:
        reach = tests_by_function(work)
        left = [n for n in left if reach.get(n.rsplit("__mutmut_", 1)[0], set()) - known]
    if not left:
        return True
    print(f"re-judging {len(left)} mutants that no test killed, for the tests new since the kept run")
    return run_for([str(Path(sys.executable).with_name("mutmut")), "run", *left], work, timeout)


def describe() -> str:
    """The commit the tree is at (``git describe --always --dirty``)."""
    return subprocess.run(
        ["git", "describe", "--always", "--dirty"], cwd=ROOT, capture_output=True, text=True
    ).stdout.strip()


def science(out: Path, keep: Path | None) -> int:
    """mutmut on SCIENCE against SCIENCE_TESTS in a copy; the report (mutmut_report) to ``out``."""
    from mutmut_report import pragmas, report

    tmp = keep or Path(tempfile.mkdtemp(prefix="mutmut-science-"))
    resumed = (tmp / "mutants").is_dir()
    mutmut = str(Path(sys.executable).with_name("mutmut"))
    try:
        copy_tree(tmp)
        text = narrowed((ROOT / "pyproject.toml").read_text(), SCIENCE, SCIENCE_TESTS)
        (tmp / "pyproject.toml").write_text(text)
        run = subprocess.run([mutmut, "run"], cwd=tmp)
        res = results(tmp / "mutants")
        if run.returncode != 0 and not res:
            return run.returncode
        if resumed:
            rejudge(tmp, res)
        commit = describe()
        kept = f" --keep {keep}" if keep else ""
        made = (
            f"`.venv/bin/python tests/mutmut_fast.py --science docs/mutations.md{kept}`",
            "the science modules (SCIENCE in tests/mutmut_fast.py) against their unit tests"
            " (SCIENCE_TESTS); the whole package's run is `make mutations`",
        )
        page = report(results(tmp / "mutants"), pragmas(), commit, made)
        out.write_text(page)
        return 0
    finally:
        if keep is None:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
