"""docs/mutations.md is made from mutmut's own records (tests/mutmut_report.py), and CI's
narrowed run (tests/mutmut_fast.py) mutates only the kernels against their unit tests."""

from __future__ import annotations

import gzip
import json
import sys
import tomllib
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import mutmut_fast  # noqa: E402
import mutmut_report as mr  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def write_meta(mutants: Path, module: str, codes: dict) -> None:
    meta = mutants / "src" / "forcechains" / f"{module}.meta"
    meta.parent.mkdir(parents=True, exist_ok=True)
    record = {"exit_code_by_key": codes, "durations_by_key": {}, "estimated_durations_by_key": {}}
    meta.write_text(json.dumps(record))


def test_the_report_counts_each_modules_mutants_by_mutmuts_exit_codes(tmp_path):
    """mutmut's exit codes (1 killed, 0 survived, 36 timeout, 33 no tests, None not run: a run
    stopped before it) fold into the columns; the totals are the modules' sums; the share not
    killed is of the mutants judged; every survivor is listed by name."""
    write_meta(tmp_path, "analyse/chains.py", {"a__mutmut_1": 1, "a__mutmut_2": 0, "a__mutmut_3": 36})
    write_meta(tmp_path, "model/contact.py", {"b__mutmut_1": 1, "b__mutmut_2": 33, "b__mutmut_3": None})
    res = mr.results(tmp_path)
    assert sorted(res) == ["analyse/chains.py", "model/contact.py"]
    c = mr.counts(res["analyse/chains.py"])
    assert (c["mutants"], c["killed"], c["survived"], c["timeout"]) == (3, 1, 1, 1)
    text = mr.report(res, [], "abc1234")
    assert "| `analyse/chains.py` | 3 | 1 | 1 | 1 | 0 | 0 | 0 |" in text
    assert "| `model/contact.py` | 3 | 1 | 0 | 0 | 1 | 1 | 0 |" in text
    assert "| **all** | 6 | 2 | 1 | 1 | 1 | 1 | 0 |" in text
    assert "- `a__mutmut_2` (survived)" in text and "- `b__mutmut_2` (no tests)" in text
    assert "a__mutmut_1" not in text and "commit abc1234" in text
    assert (
        "6 mutants: 2 killed, 1 timed out, 1 survived, 1 reached by no test (40.0 % of the 5 judged not"
        " killed), 1 not run" in text
    )


def test_a_scope_subtotals_only_the_modules_its_patterns_match(tmp_path):
    """A named scope's line sums the modules its fnmatch patterns match (here one of two), with
    its own share not killed, and only its survivors are listed by name; the package's line
    still sums all."""
    write_meta(
        tmp_path,
        "analyse/chains.py",
        {"a__mutmut_1": 1, "a__mutmut_2": 0, "a__mutmut_3": 1, "a__mutmut_4": 1},
    )
    write_meta(tmp_path, "cli/run.py", {"b__mutmut_1": 0, "b__mutmut_2": 0})
    text = mr.report(mr.results(tmp_path), [], "abc", mr.WHOLE, {"the kernels": ("analyse/*", "model/*")})
    assert (
        "6 mutants: 3 killed, 0 timed out, 3 survived, 0 reached by no test (50.0 % of the 6 judged not"
        " killed), 0 not run" in text
    )
    assert (
        "Of these, the kernels: 4 mutants: 3 killed, 0 timed out, 1 survived, 0 reached by no test"
        " (25.0 % of the 4 judged not killed), 0 not run yet." in text
    )
    assert "- `a__mutmut_2` (survived)" in text and "b__mutmut_1" not in text
    whole = mr.report(mr.results(tmp_path), [], "abc")
    assert "Of these" not in whole and "- `b__mutmut_1` (survived)" in whole


def test_a_pragma_needs_its_reason(tmp_path):
    """A line left to mutmut's pragma carries its reason, which the report quotes; a bare
    pragma is refused, naming its file and line."""
    pkg = tmp_path / "forcechains"
    pkg.mkdir()
    (pkg / "a.py").write_text("x = 1  # pragma: no mutate: float input only\ny = 2\n")
    assert mr.pragmas(pkg) == [("a.py", 1, "float input only")]
    (pkg / "c.py").write_text(
        "# pragma: no mutate start, dtype\nx = (\n    1\n)\n# pragma: no mutate end\n"
        "w = 0  # pragma: no mutate: strict\n"
    )
    assert mr.pragmas(pkg) == [("a.py", 1, "float input only"), ("c.py", 1, "dtype"), ("c.py", 6, "strict")]
    page = mr.report({}, mr.pragmas(pkg), "abc")
    assert f"| `c.py:1` | {mr.REASONS['dtype']} |" in page and "| `a.py:1` | float input only |" in page
    (pkg / "b.py").write_text("y = 2\nz = 3  # pragma: no mutate\n")
    with pytest.raises(ValueError, match=r"b\.py:2"):
        mr.pragmas(pkg)


def test_the_packages_pragmas_all_give_a_reason():
    """Every ``# pragma: no mutate`` in src/forcechains says why (docs/mutations.md lists them):
    in words, or by a tag REASONS explains."""
    for module, line, reason in mr.pragmas():
        assert reason in mr.REASONS or " " in reason, f"{module}:{line}: {reason!r}"


def test_ci_mutates_only_the_kernels_against_their_unit_tests():
    """The copy's [tool.mutmut] (tests/mutmut_fast.py) keeps the package's source path, mutates
    only the three kernels and selects only their unit test files; nothing else of pyproject.toml
    changes."""
    text = (ROOT / "pyproject.toml").read_text()
    narrowed = tomllib.loads(mutmut_fast.narrowed(text))
    full = tomllib.loads(text)
    table = narrowed["tool"]["mutmut"]
    assert table["only_mutate"] == [f"src/forcechains/{k}" for k in mutmut_fast.KERNELS]
    assert table["source_paths"] == full["tool"]["mutmut"]["source_paths"]
    selection = table["pytest_add_cli_args_test_selection"]
    assert [a for a in selection if a.startswith("tests/")] == list(mutmut_fast.TESTS)
    assert all((ROOT / t).exists() for t in mutmut_fast.TESTS)
    for key in full:
        if key != "tool":
            assert narrowed[key] == full[key]
    assert {k: v for k, v in narrowed["tool"].items() if k != "mutmut"} == {
        k: v for k, v in full["tool"].items() if k != "mutmut"
    }


def test_a_pragma_change_forgets_the_results_of_its_function_and_only_its(tmp_path):
    """mutmut keys results by a function's syntax tree, blind to comments; so the results of a
    function whose pragma lines (or a region's lines) changed are forgotten before the next
    run, those of the module's other functions and of unchanged modules kept; a change
    outside any function, or a record of the old per-module form, forgets the whole module."""
    from mutmut_report import forget_changed_pragmas

    package, work = tmp_path / "forcechains", tmp_path / "work"
    package.mkdir()
    a = "def f():\n    return 1  # pragma: no mutate: dtype\n\n\ndef g():\n    return 2\n"
    (package / "a.py").write_text(a)
    (package / "b.py").write_text("# pragma: no mutate start, order\ny = 2\n# pragma: no mutate end\n")
    metas = work / "mutants" / "src" / "forcechains"
    metas.mkdir(parents=True)
    keys = {f"forcechains.a.x_{f}__mutmut_{n}": 1 for f in "fg" for n in (1, 2)}

    def touch():
        (metas / "a.py.meta").write_text(json.dumps({"exit_code_by_key": keys}))
        (metas / "b.py.meta").write_text("{}")

    touch()
    assert forget_changed_pragmas(work, package) == ["a.py", "b.py"]  # no record yet: all unknown
    touch()
    assert forget_changed_pragmas(work, package) == [] and (metas / "a.py.meta").exists()
    (package / "a.py").write_text(a.replace("return 2", "return 2  # pragma: no mutate: dtype"))
    assert forget_changed_pragmas(work, package) == ["a.py::x_g"]
    kept = json.loads((metas / "a.py.meta").read_text())["exit_code_by_key"]
    assert sorted(kept) == ["forcechains.a.x_f__mutmut_1", "forcechains.a.x_f__mutmut_2"]
    (package / "b.py").write_text("# pragma: no mutate start, order\ny = 3\n# pragma: no mutate end\n")
    assert forget_changed_pragmas(work, package) == ["b.py"] and not (metas / "b.py.meta").exists()
    touch()
    same = {"a.py": ["return 1  # pragma: no mutate: dtype", "return 2  # pragma: no mutate: dtype"]}
    (work / "pragma_lines.json").write_text(json.dumps(same | {"b.py": ["y = 3"]}))
    assert forget_changed_pragmas(work, package) == ["b.py"]  # the old form, a.py unchanged in it


def test_a_kept_run_rejudges_only_what_no_test_killed_and_a_new_test_reaches(tmp_path, monkeypatch):
    """mutmut_fast.rejudge hands mutmut the unkilled mutants (survived, no tests, not run) of a
    kept run; given the kept run's tests, only those whose function a new test reaches (mutmut's
    stats); killed and timed-out mutants never; nothing to re-judge runs nothing."""
    calls = []
    monkeypatch.setattr(mutmut_fast, "run_for", lambda args, cwd, timeout: calls.append(args[2:]) or True)
    stats = {"tests_by_mangled_function_name": {"m.x_f": ["t1"], "m.x_g": ["t1", "t2"]}}
    (tmp_path / "mutants").mkdir()
    (tmp_path / "mutants" / "mutmut-stats.json").write_text(json.dumps(stats))
    assert mutmut_fast.tests_by_function(tmp_path) == {"m.x_f": {"t1"}, "m.x_g": {"t1", "t2"}}
    codes = {"m.x_f__mutmut_1": 0, "m.x_f__mutmut_2": 1, "m.x_g__mutmut_1": 0, "m.x_g__mutmut_2": 33}
    res = {"m.py": codes | {"m.x_g__mutmut_3": 36, "m.x_g__mutmut_4": None, "m.x_g__mutmut_5": 1}}
    assert mutmut_fast.rejudge(tmp_path, res)
    assert mutmut_fast.rejudge(tmp_path, res, known={"t1"})
    assert mutmut_fast.rejudge(tmp_path, res, known={"t1", "t2"})  # nothing to do: done
    assert calls == [
        ["m.x_f__mutmut_1", "m.x_g__mutmut_1", "m.x_g__mutmut_2", "m.x_g__mutmut_4"],
        ["m.x_g__mutmut_1", "m.x_g__mutmut_2", "m.x_g__mutmut_4"],
    ]
    assert mutmut_fast.tests_by_function(tmp_path / "none") == {}


def test_a_run_past_its_timeout_is_stopped_with_the_processes_it_forked(tmp_path):
    """mutmut_fast.run_for: a command that ends in time reports True; one past its timeout is
    stopped with its whole process group (a child it forked too, as mutmut forks its workers),
    and reports False; one that fails raises with its status."""
    import os
    import time

    assert mutmut_fast.run_for([sys.executable, "-c", "pass"], tmp_path, timeout=60)
    with pytest.raises(RuntimeError, match="exited with status 3"):  # a failed run is no result
        mutmut_fast.run_for([sys.executable, "-c", "raise SystemExit(3)"], tmp_path, timeout=60)
    sleeper = "import time; time.sleep(60)"
    script = f"import subprocess, sys, time; p = subprocess.Popen([sys.executable, '-c', {sleeper!r}])"
    script += "; open('child', 'w').write(str(p.pid)); time.sleep(60)"
    started = time.monotonic()
    assert not mutmut_fast.run_for([sys.executable, "-c", script], tmp_path, timeout=5)
    assert time.monotonic() - started < 30
    child = int((tmp_path / "child").read_text())
    for _ in range(100):
        try:
            os.kill(child, 0)
        except ProcessLookupError:
            break
        time.sleep(0.1)
    else:
        pytest.fail(f"the forked child {child} outlived its group's timeout")


def test_the_report_of_a_kept_run_names_its_commit_and_the_pragmas_of_its_copy(tmp_path, monkeypatch):
    """mutmut_full --report-only: docs/mutations.md from the kept run alone, naming the commit
    its copy was made from (made_at) and the pragmas of that copy, not of the tree; the science's,
    the benchmarks' and the rest's subtotals beside the package's; the science's survivors named."""
    import mutmut_full

    work, root = tmp_path / "work", tmp_path / "root"
    write_meta(work / "mutants", "analyse/chains.py", {"a__mutmut_1": 1, "a__mutmut_2": 0})
    write_meta(work / "mutants", "cli.py", {"b__mutmut_1": 33})
    (work / "src" / "forcechains").mkdir(parents=True)
    (work / "src" / "forcechains" / "a.py").write_text("x = 1  # pragma: no mutate: dtype\n")
    (work / "made_at").write_text("abc1234\n")
    (root / "docs").mkdir(parents=True)
    monkeypatch.setattr(mutmut_full, "WORK", work)
    monkeypatch.setattr(mutmut_full, "LANE", tmp_path / "no-lammps-run")
    monkeypatch.setattr(mutmut_full, "ROOT", root)
    assert mutmut_full.main(["--report-only"]) == 0
    page = (root / "docs" / "mutations.md").read_text()
    assert "at commit abc1234:" in page and f"| `a.py:1` | {mr.REASONS['dtype']} |" in page
    assert (
        "3 mutants: 1 killed, 0 timed out, 1 survived, 1 reached by no test (66.7 % of the 3 judged" in page
    )
    assert f"Of these, {mutmut_full.SCIENCE_NAME}: 2 mutants: 1 killed" in page
    assert f"Of these, {mutmut_full.REST_NAME}: 3 mutants: 1 killed" in page
    assert f"Of these, {mutmut_full.BENCH_NAME}: 0 mutants: 0 killed" in page
    # survivors by name for the science only; the others by count
    assert "- `a__mutmut_2` (survived)" in page and "b__mutmut_1" not in page
    assert "`make mutations-lammps` has not judged the LAMMPS modules" in page
    assert f"Of these, {mutmut_full.LAMMPS_NAME}: 0 mutants" in page


def kept_run(work: Path) -> None:
    """A kept run: two modules' results and the stats of the tests t1 (1 s) and t2 (5 s)."""
    write_meta(work / "mutants", "analyse/chains.py", {"forcechains.analyse.chains.x_f__mutmut_1": 1})
    write_meta(
        work / "mutants",
        "bench/gone.py",
        {"forcechains.bench.gone.x_g__mutmut_1": 1, "forcechains.bench.gone.x_g__mutmut_2": 0},
    )
    (work / "mutants" / "src" / "forcechains" / "bench" / "gone.py").write_text("mutated\n")
    reach = {"forcechains.analyse.chains.x_f": ["t2"], "forcechains.bench.gone.x_g": ["t1"]}
    stats = {"tests_by_mangled_function_name": reach, "duration_by_test": {"t1": 1.0, "t2": 5.0}}
    (work / "mutants" / "mutmut-stats.json").write_text(json.dumps(stats))


def test_a_module_the_package_lost_leaves_the_kept_run(tmp_path):
    """mutmut_full.forget_removed: the mutated copy and the results of a module the package no
    longer has are removed (mutmut would keep counting them); a module it has stays."""
    import mutmut_full

    work, package = tmp_path / "work", tmp_path / "package"
    kept_run(work)
    (package / "analyse").mkdir(parents=True)
    (package / "analyse" / "chains.py").write_text("x = 1\n")
    assert mutmut_full.forget_removed(work, package) == ["bench/gone.py"]
    assert list(mr.results(work / "mutants")) == ["analyse/chains.py"]
    assert not (work / "mutants" / "src" / "forcechains" / "bench" / "gone.py").exists()
    assert mutmut_full.forget_removed(work, package) == []


def test_a_kept_run_judges_the_new_tests_first_then_the_mutants_not_yet_run(tmp_path, monkeypatch):
    """mutmut_full.main on a kept run: first mutmut on its cheapest killed mutant (by its tests'
    seconds: it traces the new tests), then the re-judging of what they reach, then the whole
    run; each within what is left of --timeout; a step stopped by it ends the run there, and the
    report is written either way."""
    import mutmut_full

    work = tmp_path / "work"
    kept_run(work)
    assert mutmut_full.cheapest_killed(work) == "forcechains.bench.gone.x_g__mutmut_1"
    assert mutmut_full.cheapest_killed(tmp_path / "none") is None
    calls = []
    monkeypatch.setattr(mutmut_full, "WORK", work)
    monkeypatch.setattr(mutmut_full, "KEPT", tmp_path / "kept")
    monkeypatch.setattr(mutmut_full, "sync", lambda w: calls.append("sync"))
    monkeypatch.setattr(mutmut_full, "describe", lambda: "abc1234")
    monkeypatch.setattr(mutmut_full, "write_report", lambda: calls.append("report") or 0)
    monkeypatch.setattr(
        mutmut_full,
        "rejudge",
        lambda w, res, known, timeout: calls.append(("rejudge", sorted(known), timeout <= 100)) or True,
    )
    outcome = {}
    monkeypatch.setattr(
        mutmut_full,
        "run_for",
        lambda cmd, cwd, timeout: calls.append(cmd[2:]) or outcome.get(len(calls), True),
    )
    assert mutmut_full.main(["--timeout", "100"]) == 0
    assert calls == [
        "sync",
        ["forcechains.bench.gone.x_g__mutmut_1"],
        ("rejudge", ["t1", "t2"], True),
        [],
        "report",
    ]
    assert (work / "made_at").read_text() == "abc1234"
    record = tmp_path / "kept" / "work.json.gz"
    assert json.loads(gzip.decompress(record.read_bytes()))["made_at"] == "abc1234"
    record.unlink()
    calls.clear()
    outcome[2] = False  # the first step stopped by the timeout: nothing more runs
    assert mutmut_full.main(["--timeout", "100"]) == 0
    assert calls == ["sync", ["forcechains.bench.gone.x_g__mutmut_1"], "report"]
    assert record.is_file()  # a stopped run's results are kept too


def test_the_lammps_run_judges_the_modules_only_lammps_tests_reach_and_the_report_takes_them(
    tmp_path, monkeypatch
):
    """mutmut_full --lammps: its copy mutates only the LAMMPS modules, against every test but
    Snakemake's, SLURM's and the source-text ones (LAMMPS tests included), the longest LAMMPS test
    left out; the report takes those modules' results from it (the main run's "no tests" become
    judged), names its commit, and subtotals them."""
    import tomllib

    import mutmut_full

    work, lane, root = tmp_path / "work", tmp_path / "lane", tmp_path / "root"
    write_meta(work / "mutants", "simulate/runner.py", {"r__mutmut_1": 33, "r__mutmut_2": 33})
    write_meta(work / "mutants", "cli.py", {"c__mutmut_1": 1})
    write_meta(lane / "mutants", "simulate/runner.py", {"r__mutmut_1": 1, "r__mutmut_2": 0})
    write_meta(lane / "mutants", "cli.py", {"c__mutmut_1": 33})  # not a LAMMPS module: ignored
    (work / "src" / "forcechains").mkdir(parents=True)
    (work / "made_at").write_text("abc1234\n")
    (lane / "made_at").write_text("def5678\n")
    (root / "docs").mkdir(parents=True)
    for name, value in (("WORK", work), ("LANE", lane), ("ROOT", root)):
        monkeypatch.setattr(mutmut_full, name, value)
    assert mutmut_full.main(["--report-only"]) == 0
    page = (root / "docs" / "mutations.md").read_text()
    assert "by `make mutations-lammps` at commit def5678" in page and "has not judged" not in page
    assert "| `simulate/runner.py` | 2 | 1 | 0 | 1 | 0 | 0 | 0 |" in page
    assert "| `cli.py` | 1 | 1 | 0 | 0 | 0 | 0 | 0 |" in page
    assert f"Of these, {mutmut_full.LAMMPS_NAME}: 2 mutants: 1 killed" in page

    calls = []
    monkeypatch.setattr(mutmut_full, "ROOT", Path(mutmut_full.__file__).resolve().parents[1])
    monkeypatch.setattr(mutmut_full, "sync", lambda w: w.mkdir(parents=True, exist_ok=True))
    monkeypatch.setattr(mutmut_full, "describe", lambda: "def5678")
    monkeypatch.setattr(
        mutmut_full, "run_for", lambda cmd, cwd, timeout: calls.append((cmd[2:], cwd)) or True
    )
    fresh = tmp_path / "fresh"
    monkeypatch.setattr(mutmut_full, "KEPT", tmp_path / "kept")
    assert mutmut_full.judge(fresh, None, mutmut_full.LAMMPS)
    assert calls == [([], fresh)]  # no kept run: the whole run only
    table = tomllib.loads((fresh / "pyproject.toml").read_text())["tool"]["mutmut"]
    assert table["only_mutate"] == [f"src/forcechains/{m}" for m in mutmut_full.LAMMPS]
    selection = table["pytest_add_cli_args_test_selection"]
    assert selection[-2:] == ["-m", "not pipeline and not slurm and not source"]
    assert "--deselect" in selection and "tests" in selection


def test_a_kept_run_is_committed_and_a_fresh_clone_resumes_it(tmp_path, monkeypatch):
    """mutmut_full.keep and restore: a run's record (every module's results and function hashes,
    mutmut's stats, the commit, the copy's pragmas and their lines) in one file, the same bytes
    each time; restored into an empty folder it gives back each file mutmut and the report read,
    the copy's pragmas included; a folder with a run of its own or no record is left alone."""
    import mutmut_full

    work = tmp_path / ".mutmut"
    kept_run(work)
    meta = work / "mutants" / "src" / "forcechains" / "analyse" / "chains.py.meta"
    meta.write_text(json.dumps(json.loads(meta.read_text()) | {"hash_by_function_name": {"x_f": "h1"}}))
    (work / "src" / "forcechains").mkdir(parents=True)
    (work / "src" / "forcechains" / "a.py").write_text("x = 1  # pragma: no mutate: dtype\n")
    (work / "made_at").write_text("abc1234\n")
    (work / "pragma_lines.json").write_text(json.dumps({"a.py": {"": ["x = 1  # pragma: no mutate: dtype"]}}))
    monkeypatch.setattr(mutmut_full, "KEPT", tmp_path / "docs" / "mutations")
    path = mutmut_full.keep(work)
    assert path == tmp_path / "docs" / "mutations" / "mutmut.json.gz"
    first = path.read_bytes()
    assert mutmut_full.keep(work).read_bytes() == first

    fresh = tmp_path / "clone" / ".mutmut"
    assert mutmut_full.restore(fresh)
    for name in ("analyse/chains.py.meta", "bench/gone.py.meta"):
        mine = work / "mutants" / "src" / "forcechains" / name
        theirs = fresh / "mutants" / "src" / "forcechains" / name
        assert json.loads(theirs.read_text()) == json.loads(mine.read_text())
    assert mr.results(fresh / "mutants") == mr.results(work / "mutants")
    stats = "mutants/mutmut-stats.json"
    assert json.loads((fresh / stats).read_text()) == json.loads((work / stats).read_text())
    assert (fresh / "made_at").read_text() == "abc1234\n"
    assert json.loads((fresh / "pragma_lines.json").read_text()) == json.loads(
        (work / "pragma_lines.json").read_text()
    )
    assert mutmut_full.copy_pragmas(fresh) == mutmut_full.copy_pragmas(work) == [("a.py", 1, "dtype")]
    assert not mutmut_full.restore(fresh)  # it has a run now
    assert not mutmut_full.restore(tmp_path / "other")  # no record of it
    assert not (tmp_path / "other").exists()


def test_every_module_is_in_the_benchmarks_the_lammps_modules_or_the_rest():
    """The report's subtotals (the benchmarks, the LAMMPS modules, the package less both) cover
    the package: a module in none would be counted in no subtotal; only a benchmark that runs
    LAMMPS in its tests is in two."""
    import mutmut_full

    package = ROOT / "src" / "forcechains"
    modules = [p.relative_to(package).as_posix() for p in sorted(package.rglob("*.py"))]
    rest = set(mutmut_full.rest(modules))
    bench = {m for m in modules if any(mr.fnmatch(m, p) for p in mutmut_full.BENCH)}
    assert set(mutmut_full.LAMMPS) <= set(modules)
    assert rest | bench | set(mutmut_full.LAMMPS) == set(modules)
    assert not rest & (bench | set(mutmut_full.LAMMPS))
    assert {m for m in mutmut_full.LAMMPS if m in bench} == {
        m for m in mutmut_full.LAMMPS if m.startswith("bench/")
    }
    assert "cli.py" in rest and "simulate/runner.py" not in rest and "simulate/readers.py" in rest
