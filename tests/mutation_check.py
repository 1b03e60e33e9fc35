"""Hand-written mutants of what mutmut cannot reach: the LAMMPS input templates and the
config schema's defaults. Each deliberate bug is applied alone to a copy of the repository; the
test suite (without the Snakemake pipeline tests, real LAMMPS included) must fail on each.
Writes docs/template_mutations.md: which tests catch which bug. The package's Python is judged
by mutmut instead (`make mutations`, docs/mutations.md).

    .venv/bin/python tests/mutation_check.py            # every mutation (~2 min each)
    .venv/bin/python tests/mutation_check.py --list     # what they are
    .venv/bin/python tests/mutation_check.py --fast     # the schema's mutants only (seconds, CI)

A mutation that no test can catch because it does not change what the code computes (an
equivalent mutant) is reported as such, with the reason, not counted as caught.

Kernel mutants (``kernel=True``) are bugs that tests without LAMMPS catch (the schema's
defaults); each names those test files (``kernel_tests``). ``--fast`` applies each kernel mutant
in turn to one copy of the code and runs only its kernel test files (``-m "not lammps"``), after
checking that they pass unmutated; it writes nothing and exits non-zero if a non-equivalent
kernel mutant survives.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from datetime import date
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "template_mutations.md"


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
    #: a bug in the Python analysis that tests without LAMMPS catch (the ``--fast`` subset)
    kernel: bool = False
    #: those tests: files (or pytest node ids) under tests/, run by ``--fast``
    kernel_tests: tuple[str, ...] = ()
    #: tests the full check runs first (a kernel mutant's are its kernel tests): if one fails
    #: the mutant is caught and the rest of the suite is not run for it
    first: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if self.kernel != bool(self.kernel_tests):
            raise ValueError(f"{self.name}: a kernel mutant names its kernel tests, and only it does")


#: The schema: the one source of the defaults (tests/test_defaults.py)
SCHEMA = "workflow/schemas/config.schema.yaml"
COMPRESS = "src/forcechains/simulate/templates/compress.lmp.j2"
T_CHAINS, T_CLAUSES = "tests/test_chains.py", "tests/test_clauses.py"


def kernel(name: str, file: str, old: str, new: str, *tests: str, **kw) -> Mutation:
    """A kernel mutant: caught by ``tests`` without LAMMPS."""
    return Mutation(name, file, old, new, kernel=True, kernel_tests=tests, **kw)


MUTATIONS = [
    Mutation(
        "the bottom wall's stiffness halved",
        "src/forcechains/simulate/templates/interactions.lmp.j2",
        "wall/harmonic ylo 0.0 {{ K_rep / 2 }}",
        "wall/harmonic ylo 0.0 {{ K_rep / 4 }}",
        count=4,  # the walls of both grain classes, under either indenter
        first=("tests/test_engine.py",),
    ),
    kernel(
        "the default minimum chain size 5",
        SCHEMA,
        "min_chain_size: {type: integer, minimum: 1, default: 4,",
        "min_chain_size: {type: integer, minimum: 1, default: 5,",
        T_CLAUSES,
    ),
    kernel(
        "the default tie margin 0",
        SCHEMA,
        "tie_tol: {type: number, minimum: 0, maximum: 0.1, default: 1.0e-3,",
        "tie_tol: {type: number, minimum: 0, maximum: 0.1, default: 0.0,",
        T_CLAUSES,
        T_CHAINS,
    ),
    kernel(
        "the default tie margin loosened to 1e-2",
        SCHEMA,
        "tie_tol: {type: number, minimum: 0, maximum: 0.1, default: 1.0e-3,",
        "tie_tol: {type: number, minimum: 0, maximum: 0.1, default: 1.0e-2,",
        T_CLAUSES,
    ),
    # ---- the unloaded stage and the stop that holds (tests/test_stages.py, real LAMMPS)
    Mutation(
        "the stop on a snapshot (a hold window of one check)",
        COMPRESS,
        "v_done ave window {{ hold_checks }}",
        "v_done ave window 1",
        first=("tests/test_stages.py",),
    ),
    Mutation(
        "the unloaded stage ends at its first check (no hold window)",
        COMPRESS,
        "variable        settle_held equal (f_settle_window>=1)&&(step>=v_settle_from)",
        "variable        settle_held equal v_settled",
        first=("tests/test_stages.py",),
    ),
    Mutation(
        "the indenter pushes with the load during the unloaded stage",
        COMPRESS,
        "fix             settle_hold indenter setforce 0.0 0.0 0.0\n",
        "fix             settle_hold indenter setforce 0.0 NULL 0.0\n",
        first=("tests/test_stages.py",),
    ),
    # ---- LAMMPS: the load, the stop, the plate (the full suite)
    Mutation(
        "the balance clause dropped from the stop",
        COMPRESS,
        "&&v_balanced",
        "",
        count=3,  # the ke, force and velocity stops
        first=("tests/test_engine.py",),
    ),
    Mutation(
        "the balance clause dropped from the KE stop only",
        COMPRESS,
        "variable        done equal (v_ke_pp<{{ protocol.ke_threshold }})&&v_balanced",
        "variable        done equal (v_ke_pp<{{ protocol.ke_threshold }})",
        first=("tests/test_physics.py",),
    ),
    Mutation(
        "the force stop on LAMMPS' fmax after the drag (m a) instead of the contact forces",
        COMPRESS,
        "variable        done equal (v_fmax_rel<",
        "variable        done equal (v_fnet_rel<",
        first=("tests/test_plate.py",),
    ),
    Mutation(
        "the recorded grain speed squared (sqrt dropped)",
        COMPRESS,
        "variable        speed atom sqrt(vx^2+vy^2)",
        "variable        speed atom vx^2+vy^2",
        first=("tests/test_plate.py",),
    ),
    Mutation(
        "the plate's and the bottom wall's contacts left out of LAMMPS' stress/atom",
        "src/forcechains/simulate/templates/interactions.lmp.j2",
        "fix_modify      wallA virial yes\nfix_modify      wallB virial yes\n{% else -%}",
        "{% else -%}",
    ),
    Mutation(
        "the plate's face of the walls lost (the plate pushes on nothing)",
        "src/forcechains/simulate/templates/interactions.lmp.j2",
        "{{ R_A }} yhi v_y_plate {{ K_rep / 2 }} 1.0 {{ R_A }} units box",
        "{{ R_A }} units box",
    ),
    Mutation(
        "the force stop on the contact force without the drag (LAMMPS' net force)",
        COMPRESS,
        "variable        fc_x atom fx+(vx-{{ 0.5 * protocol.timestep }}*fx)*{{ 1.0 / protocol.damping }}\n"
        "variable        fc_y atom fy+(vy-{{ 0.5 * protocol.timestep }}*fy)*{{ 1.0 / protocol.damping }}\n",
        "variable        fc_x atom fx\nvariable        fc_y atom fy\n",
        first=("tests/test_plate.py",),
    ),
    Mutation(
        "the point-row indenter free in x (its setforce dropped)",
        COMPRESS,
        "# plus its share of the load, so the row translates rigidly and stays horizontal.\n"
        "fix             ind_x indenter setforce 0.0 NULL 0.0\n",
        "# plus its share of the load, so the row translates rigidly and stays horizontal.\n",
        first=("tests/test_engine.py::test_the_point_row_stays_pinned_in_x",),
    ),
]

COPY = (
    "src",
    "tests",
    "workflow",
    "config",
    "docs",
    "Snakefile",
    "Makefile",
    "pyproject.toml",
    "README.md",
)
#: What the kernel tests need (no docs, no Snakefile).
FAST_COPY = ("src", "tests", "workflow", "config", "pyproject.toml")
#: The kernel tests: no LAMMPS, no Snakemake, no SLURM.
FAST_MARKERS = "not lammps and not pipeline and not slurm"
#: Compiled files are not copied (a stale .pyc of the same size and second would hide a mutant).
IGNORE = shutil.ignore_patterns("__pycache__", "*.pyc", ".pytest_cache")
#: The suite stops after this many failures: enough to say which tests catch a bug, and a
#: caught mutation costs less than a whole suite.
MAXFAIL = 3


def check_targets(mutations: list[Mutation]) -> None:
    """Every mutation's ``old`` occurs exactly ``count`` times in its file; else exit naming each."""
    wrong = []
    for m in mutations:
        n = (ROOT / m.file).read_text().count(m.old)
        if n != m.count:
            wrong.append(f"{m.name} ({m.file}): the text to mutate occurs {n} times, not {m.count}")
    if wrong:
        raise SystemExit("\n".join(wrong))


def _pytest(args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-rf", "-p", "no:cacheprovider", *args],
        cwd=cwd,
        env={**_env(), "PYTHONPATH": str(cwd / "src"), "PYTHONDONTWRITEBYTECODE": "1"},
        capture_output=True,
        text=True,
    )


def _failed(proc: subprocess.CompletedProcess) -> list[str]:
    failed = sorted(set(re.findall(r"^FAILED (\S+)", proc.stdout, re.M)))
    if proc.returncode not in (0, 1):
        failed.append(f"(pytest exit {proc.returncode}: {proc.stdout[-300:]})")
    return failed


#: Mutants checked side by side (each in its own copy): CI and this machine have 2 cores.
WORKERS = 2


def _copy(items: tuple[str, ...]) -> Path:
    tmp = Path(tempfile.mkdtemp(prefix="mutation-"))
    for item in items:
        src = ROOT / item
        if src.is_dir():
            shutil.copytree(src, tmp / item, ignore=IGNORE)
        else:
            shutil.copy(src, tmp / item)
    return tmp


def _mutated(m: Mutation, items: tuple[str, ...], runs: list[list[str]]) -> tuple[list[str], float]:
    """Failed test ids of the first of ``runs`` (pytest argument lists) that fails on a copy
    with ``m`` applied; seconds."""
    tmp = _copy(items)
    try:
        target = tmp / m.file
        target.write_text(target.read_text().replace(m.old, m.new))
        t0 = time.perf_counter()
        failed: list[str] = []
        for args in runs:
            failed = _failed(_pytest([f"--maxfail={MAXFAIL}", *args], tmp))
            if failed:
                break
        return failed, time.perf_counter() - t0
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _side_by_side(task, mutations: list[Mutation]) -> list[tuple[Mutation, list[str], float]]:
    with ThreadPoolExecutor(max_workers=WORKERS) as pool:
        return [(m, *r) for m, r in zip(mutations, pool.map(task, mutations), strict=True)]


def run_fast(mutations: list[Mutation]) -> list[tuple[Mutation, list[str], float]]:
    """Each kernel mutant in its own copy of the code, its kernel tests run without LAMMPS
    (WORKERS at a time). The kernel tests must pass unmutated."""
    files = sorted({t for m in mutations for t in m.kernel_tests})
    tmp = _copy(FAST_COPY)
    try:
        base = _pytest(["-m", FAST_MARKERS, *files], tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if base.returncode != 0:
        raise SystemExit(f"the kernel tests fail without a mutation:\n{base.stdout[-2000:]}")
    return _side_by_side(lambda m: _mutated(m, FAST_COPY, [["-m", FAST_MARKERS, *m.kernel_tests]]), mutations)


def run_suite(mutations: list[Mutation]) -> list[tuple[Mutation, list[str], float]]:
    """Each mutant in its own copy of the repository against the suite without the pipeline
    and SLURM tests (LAMMPS included), WORKERS at a time: its ``first`` tests (or kernel
    tests) before the whole suite, which runs only if they all pass."""
    suite = ["-m", "not pipeline and not slurm"]

    def task(m: Mutation) -> tuple[list[str], float]:
        first = m.first or m.kernel_tests
        return _mutated(m, COPY, ([[*suite, *first]] if first else []) + [suite])

    return _side_by_side(task, mutations)


def _env() -> dict:
    import os

    return {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}


def report(results: list[tuple[Mutation, list[str], float]]) -> str:
    caught = sum(1 for m, f, _ in results if f and not m.equivalent)
    real = sum(1 for m, _, _ in results if not m.equivalent)
    lines = [
        "# Hand-written mutants of the templates and the schema",
        "",
        "mutmut mutates the package's Python ([`mutations.md`](mutations.md)); it cannot reach the",
        "LAMMPS input templates or the schema's defaults, so these mutants are written by hand.",
        "",
        "Generated by `.venv/bin/python tests/mutation_check.py` (`make template-mutations`) on",
        f"{date.today()}:",
        "each deliberate bug applied alone to a copy of the repository (two side by side), then",
        "first the tests it names (a kernel mutant's kernel tests, or a LAMMPS mutant's first",
        "tests) and, only if those all pass, the whole suite without the Snakemake pipeline tests",
        f"(`pytest -m 'not pipeline and not slurm' --maxfail={MAXFAIL}`, real LAMMPS included): a",
        f"caught bug lists the first {MAXFAIL} tests that fail on it. Kernel mutants (the",
        "schema's defaults) are also the `--fast` subset CI runs (`make mutations-fast`).",
        "",
        f"**{caught} of {real} mutations caught**"
        + (
            f"; {len(results) - real} equivalent (cannot be caught, reason given)."
            if real < len(results)
            else "."
        ),
        "",
        "| mutation | caught by | kernel tests (`--fast`) | seconds |",
        "|---|---|---|---|",
    ]
    for m, failed, seconds in results:
        if m.equivalent:
            who = f"equivalent mutant: {m.equivalent}" + (f" (failed: {', '.join(failed)})" if failed else "")
        else:
            who = "<br>".join(f"`{f}`" for f in failed) if failed else "**NOT CAUGHT**"
        fast = "<br>".join(f"`{f}`" for f in m.kernel_tests) or "(needs LAMMPS)"
        lines.append(f"| {m.name} (`{m.file}`) | {who} | {fast} | {seconds:.0f} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--list", action="store_true", help="print the mutations and stop")
    parser.add_argument("--only", type=int, nargs="*", help="indices of the mutations to run")
    parser.add_argument(
        "--fast",
        action="store_true",
        help="the kernel mutants only, each against its kernel tests (no LAMMPS); writes nothing",
    )
    args = parser.parse_args()
    if args.list:
        for k, m in enumerate(MUTATIONS):
            tag = f" [kernel: {', '.join(m.kernel_tests)}]" if m.kernel else ""
            print(k, m.name, f"({m.file}){tag}")
        return
    chosen = [MUTATIONS[k] for k in args.only] if args.only else MUTATIONS
    check_targets(chosen)
    if args.fast:
        t0 = time.perf_counter()
        results = run_fast([m for m in chosen if m.kernel])
        for m, failed, seconds in results:
            verdict = "equivalent" if m.equivalent else (f"{len(failed)} failing" if failed else "SURVIVED")
            print(f"{seconds:5.1f} s  {verdict:12s} {m.name}", flush=True)
        missed = [m.name for m, f, _ in results if not f and not m.equivalent]
        caught = sum(1 for m, f, _ in results if f and not m.equivalent)
        real = sum(1 for m, _, _ in results if not m.equivalent)
        print(f"{caught} of {real} kernel mutants caught in {time.perf_counter() - t0:.0f} s")
        if missed:
            raise SystemExit(f"not caught: {missed}")
        return
    t0 = time.perf_counter()
    results = run_suite(chosen)
    for m, failed, seconds in results:
        print(f"{m.name}: {len(failed)} failing tests in {seconds:.0f} s", flush=True)
    print(f"{len(results)} mutations in {time.perf_counter() - t0:.0f} s")
    text = report(results)
    if not args.only:
        OUT.write_text(text)
    print(text)
    missed = [m.name for m, f, _ in results if not f and not m.equivalent]
    if missed:
        raise SystemExit(f"not caught: {missed}")


if __name__ == "__main__":
    main()
