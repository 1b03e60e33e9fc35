"""The benchmark suite (``python -m forcechains.bench``): every benchmark behind one entry point
with one output convention (a Markdown file whose header names the regenerating command and the
commit, the CSV of its rows beside it, further files by suffix); the makespan and study_gain
benchmarks, which need no LAMMPS, end to end on the committed tables; the round-off test's and
the suite timing's kernels."""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from forcechains.bench import suite
from tests.conftest import ROOT


@pytest.mark.parametrize("name", list(suite.BENCHMARKS))
def test_every_benchmark_has_the_suites_signature(name):
    """Each benchmark module states what it measures in its docstring's first line, takes its
    options through ``add_arguments`` and runs as ``run(args) -> Report``; the suite gives it
    ``--out``, by default docs/benchmarks/<name>.md unless the module names another."""
    m = suite.module(name)
    assert m.__doc__ and m.__doc__.splitlines()[0].endswith(".")
    assert callable(m.add_arguments) and callable(m.run)
    sub = next(a for a in suite.parser()._actions if isinstance(a, argparse._SubParsersAction))
    out = sub.choices[name]._option_string_actions["--out"].default
    assert str(out) == getattr(m, "OUT", f"docs/benchmarks/{name}.md")


def test_a_report_is_written_by_the_convention(tmp_path):
    """A report with rows and a further file: the Markdown opens with its title and the line
    "Made by `<command>` at commit <commit> on <date>.", then its text; the rows go to the CSV
    beside it in the given column order; the further file takes the Markdown's stem."""
    report = suite.Report(
        "A title", ["body line"], records=[{"b": 1, "a": 2}], columns=("a", "b"), files={".json": "{}\n"}
    )
    out = tmp_path / "sub" / "x.md"
    written = suite.write(report, out, "python -m forcechains.bench x --out sub/x.md", "abc1234")
    assert written == [out, out.with_suffix(".csv"), out.with_suffix(".json")]
    lines = out.read_text().splitlines()
    assert lines[0] == "# A title" and lines[-1] == "body line"
    assert lines[2].startswith("Made by `python -m forcechains.bench x --out sub/x.md` at commit abc1234 on ")
    assert out.with_suffix(".csv").read_text().splitlines() == ["a,b", "2,1"]
    assert out.with_suffix(".json").read_text() == "{}\n"
    assert suite.read_csv(out.with_suffix(".csv")) == [{"a": "2", "b": "1"}]
    assert suite.read_csv(tmp_path / "none.csv") == []


def test_the_makespan_benchmark_regenerates_its_table(tmp_path):
    """``python -m forcechains.bench makespan`` on the committed case tables writes the
    Markdown and CSV, the command in the header. For each run, list scheduling in any order
    takes at least max(sum / cores, longest) and at most sum / cores + (1 - 1 / cores) longest
    (Graham's bound); the worst of the random orders takes at least their mean."""
    import pandas as pd

    out = tmp_path / "makespan.md"
    proc = subprocess.run(
        [sys.executable, "-m", "forcechains.bench", "makespan", "--out", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr
    assert f"Made by `python -m forcechains.bench makespan --out {out}`" in out.read_text()
    rows = suite.read_csv(out.with_suffix(".csv"))
    assert len({r["cases"] for r in rows}) == 2
    for cases in {r["cases"] for r in rows}:
        t = pd.read_csv(ROOT / cases)["wall_seconds"]
        span = {r["order"]: float(r["makespan_seconds"]) for r in rows if r["cases"] == cases}
        bound = span.pop("lower bound max(sum / cores, longest)")
        assert bound == pytest.approx(max(t.sum() / 2, t.max()), abs=0.05)
        graham = t.sum() / 2 + t.max() / 2
        assert all(bound - 0.05 <= v <= graham + 0.05 for v in span.values())
        assert span["arbitrary (worst of 1,000)"] >= span["arbitrary (mean of 1,000 random orders)"]


def test_the_list_names_every_benchmark():
    """``--list`` prints one line per benchmark, its name first."""
    proc = subprocess.run(
        [sys.executable, "-m", "forcechains.bench", "--list"], cwd=ROOT, capture_output=True, text=True
    )
    assert proc.returncode == 0
    assert [line.split()[0] for line in proc.stdout.splitlines()] == list(suite.BENCHMARKS)


def test_study_gain_pairs_the_groups_of_two_runs():
    """``study_gain`` sums each (D_size, D_cohesion) group's steps and LAMMPS seconds in both
    runs and divides new by old; a group without steps has no steps ratio ("–"), and a group
    only one run has keeps its row with the other side missing."""
    import pandas as pd

    from forcechains.bench import study_gain

    def table(rows):
        return pd.DataFrame(rows, columns=["D_size", "D_cohesion", "seed", "steps", "wall_seconds"])

    old = table([(0.0, 0.0, 1, 0, 1.0), (1.0, 0.0, 1, 100, 10.0), (1.0, 0.0, 2, 300, 30.0)])
    new = table(
        [(0.0, 0.0, 1, 0, 2.0), (1.0, 0.0, 1, 200, 10.0), (1.0, 0.0, 2, 200, 10.0), (1.0, 1.0, 1, 5, 1.0)]
    )
    g = study_gain.by_group(old, new).set_index(["D_size", "D_cohesion"])
    assert g.loc[(1.0, 0.0), "steps_ratio"] == 1.0 and g.loc[(1.0, 0.0), "seconds_ratio"] == 0.5
    assert g.loc[(1.0, 0.0), "seed_new"] == 2
    assert study_gain.ratio(g.loc[(0.0, 0.0), "steps_ratio"]) == "–"
    assert g.loc[(0.0, 0.0), "seconds_ratio"] == 2.0
    assert pd.isna(g.loc[(1.0, 1.0), "steps_old"]) and g.loc[(1.0, 1.0), "steps_new"] == 5


def test_study_gain_of_a_run_against_itself_is_one(tmp_path):
    """The committed paper study against its own commit (HEAD): the wall time, the steps and the
    LAMMPS seconds of every group are unchanged, ratio 1."""
    from forcechains.bench import study_gain

    out = tmp_path / "gain.md"
    files = study_gain.docs_files("config/studies/paper.yaml")
    if [(ROOT / f).read_text() for f in files] != [study_gain.at_revision("HEAD", f) for f in files]:
        pytest.skip("the work tree's paper study differs from HEAD's (a rerun not yet committed)")
    proc = subprocess.run(
        [sys.executable, "-m", "forcechains.bench", "study_gain", "--old", "HEAD", "--out", str(out)]
        + ["--configfile", "config/studies/paper.yaml"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr
    text = out.read_text()
    assert "Wall time: rerun / former = 1.000." in text and "per step 1.000x" in text
    rows = suite.read_csv(out.with_suffix(".csv"))
    assert rows and all(r["seconds_ratio"] in ("1.0", "nan") for r in rows)
    assert all(r["steps_ratio"] in ("1.0", "nan") for r in rows)  # nan where a group took no steps


def test_roundoff_tells_round_off_from_larger_errors():
    """``roundoff``: on one set of cases, the one-sided 95 % bounds of mean (e - f) are Student
    t's (for e - f = (1, 2, 3): 2 -+ t(0.95, 2) / sqrt(3)). A protocol with errors of the twin's
    size, or none at all (equal to the reference), is inside the floor (lower bound <= 0); one
    with three times the floor's errors is not, and the largest factor not excluded is at least
    that; cases where e or f is missing (NaN) are left out, and fewer than 2 pairs are not judged."""
    import numpy as np
    import pandas as pd
    from scipy import stats

    from forcechains.bench import roundoff
    from forcechains.bench.distance import METRICS

    f = np.array([0.010, 0.002, 0.007, 0.004, 0.012, 0.001])
    r = roundoff.row(np.array([2.0, 4.0, 6.0]), np.array([1.0, 2.0, 3.0]))
    half = stats.t.ppf(0.95, 2) / np.sqrt(3)
    assert r["lo"] == pytest.approx(2 - half) and r["hi"] == pytest.approx(2 + half) and r["ratio"] == 2.0
    same = roundoff.row(np.array([0.009, 0.003, 0.006, 0.005, 0.011, 0.002]), f)
    assert same["holds"] and same["largest_factor"] > 1.0
    assert roundoff.row(np.zeros(6), f)["holds"]  # equal to the reference
    worse = roundoff.row(3 * f, f)
    assert worse["holds"] is False and worse["largest_factor"] >= 3.0 and worse["ratio"] == pytest.approx(3.0)
    gaps = roundoff.row(np.array([np.nan, 0.002, 0.007]), np.array([0.01, np.nan, 0.007]))
    assert gaps["cases"] == 1 and gaps["holds"] is None
    rows = []
    for name, e in (("twin", f[[3, 0, 5, 1, 2, 4]]), ("worse", 3 * f)):
        for k, (ek, fk) in enumerate(zip(e, f, strict=True)):
            rec = {"protocol": name, "seed": k, "converged": True}
            rows.append(rec | {f"e_{m}": ek for m in METRICS} | {f"f_{m}": fk for m in METRICS})
    cases = pd.DataFrame(rows)
    assert all(r["holds"] for r in roundoff.rows(cases, "twin", {"all": list(range(6))}))
    assert not any(r["holds"] for r in roundoff.rows(cases, "worse", {"all": list(range(6))}))
    assert all(r["holds"] is None for r in roundoff.rows(cases, "twin", {"none": [99]}))
    with pytest.raises(SystemExit, match="no converged case of protocol 'none'"):
        roundoff.rows(cases, "none", {"all": [0]})


def test_suite_time_reads_pytests_result_and_slowest_tests():
    """``suite_time`` takes pytest's last result line and its seconds, and the slowest
    durations in descending order, from output as pytest prints it (lines copied from a run)."""
    from forcechains.bench import suite_time

    out = "\n".join(
        [
            "============================= slowest 40 durations =============================",
            "152.60s call     tests/test_pipeline.py::test_speed_vs_error_benchmark_runs_from_its_config",
            "238.04s call     tests/test_pipeline.py::test_slurm_profile_reproduces_the_local_dataset",
            "59.98s setup    tests/test_pipeline.py::test_dataset",
            "FAILED tests/test_config.py::test_the_config_list_names_every_config_from_its_header",
            "4 failed, 505 passed in 497.91s (0:08:17)",
        ]
    )
    line, seconds, slow = suite_time.parse(out, 2)
    assert line == "4 failed, 505 passed" and seconds == 497.91
    assert slow == [
        (238.04, "call", "tests/test_pipeline.py::test_slurm_profile_reproduces_the_local_dataset"),
        (152.6, "call", "tests/test_pipeline.py::test_speed_vs_error_benchmark_runs_from_its_config"),
    ]
    assert suite_time.parse("no result here", 3) == ("no result line", None, [])
    assert suite_time.parse("======= 1 error in 3.10s =======", 3)[:2] == ("1 error", 3.1)


def test_pair_plugin_groups_choose_among_its_cases():
    """``pair_plugin --groups``: every case by default, the named "D_size:D_cohesion" groups
    otherwise, and a group it does not run is refused, naming what it runs."""
    from forcechains.bench import pair_plugin

    assert pair_plugin.chosen(None) == pair_plugin.CASES
    assert [(c.D_size, c.D_cohesion) for c in pair_plugin.chosen(["1.0:0.0", "0.1:0.1"])] == [
        (1.0, 0.0),
        (0.1, 0.1),
    ]
    with pytest.raises(
        SystemExit, match=r"\['2:0'\] not among \['0.1:0.0', '0.1:0.1', '1.0:0.0', '1.0:0.1'\]"
    ):
        pair_plugin.chosen(["2:0"])


@pytest.mark.parametrize(
    ("argv", "committed"),
    [
        (["makespan"], "docs/benchmarks/makespan.md"),
        (
            [
                "roundoff",
                "--protocol",
                "plugin",
                "--cases",
                "docs/benchmarks/plugin_check/speed_vs_error_cases.csv",
            ]
            + ["--choose", "51", "52", "--confirm", "53", "54"],
            "docs/benchmarks/plugin_check/roundoff.md",
        ),
        (["cost_growth", "--sizes", "--protocols"], "docs/benchmarks/cost_growth.md"),
        (["start_order", "--rounds", "0"], "docs/benchmarks/start_order.md"),
        (
            ["start_order", "--configfile", "config/studies/paper.yaml", "--rounds", "0"],
            "docs/benchmarks/start_order_paper.md",
        ),
    ],
    ids=["makespan", "roundoff", "cost_growth", "start_order", "start_order_paper"],
)
def test_a_committed_table_is_what_its_command_makes_of_its_committed_inputs(
    argv, committed, tmp_path, monkeypatch
):
    """The benchmarks whose inputs are committed (case tables, a paired-cases table, the kept
    rows of the cost growth's and the start order's runs, rewritten without a new run): their
    committed Markdown, below its header, and their CSV are what the suite makes of those
    inputs now, byte for byte; the header names the command."""
    monkeypatch.chdir(ROOT)
    out = tmp_path / Path(committed).name
    if argv[0] in ("cost_growth", "start_order"):  # they keep the rows of the CSV beside their output
        shutil.copy(ROOT / committed.replace(".md", ".csv"), out.with_suffix(".csv"))
    assert suite.main([*argv, "--out", str(out)]) == 0
    made, kept = out.read_text().split("\n", 3), (ROOT / committed).read_text().split("\n", 3)
    assert made[2].startswith(
        f"Made by `python -m forcechains.bench {' '.join(argv)} --out {out}` at commit "
    )
    assert made[3] == kept[3]
    csv = (ROOT / committed).with_suffix(".csv")
    if csv.exists():
        assert out.with_suffix(".csv").read_text() == csv.read_text()


def test_the_plugins_probe_separations_cover_every_branch_and_each_breakpoint_closely():
    """41 points from 0.985 r_rep to 1.002 r_cut, then each breakpoint itself and 1e-6, 1e-5
    (relative) to either side of it: 41 + 3 x 5 separations, all floats."""
    from forcechains.bench import pair_plugin

    rs = pair_plugin.separations(1.0, 1.005, 1.01)
    assert len(rs) == 41 + 15 and all(type(r) is float for r in rs)
    assert rs[0] == pytest.approx(0.985, rel=1e-15) and rs[40] == pytest.approx(1.01 * 1.002, rel=1e-15)
    assert np.diff(rs[:41]) == pytest.approx(np.full(40, (1.01 * 1.002 - 0.985) / 40), rel=1e-9)
    for k, b in enumerate((1.0, 1.005, 1.01)):
        near = rs[41 + 5 * k : 46 + 5 * k]
        assert near == pytest.approx(
            [b, b * (1 - 1e-6), b * (1 - 1e-5), b * (1 + 1e-6), b * (1 + 1e-5)], rel=1e-15
        )


def test_the_largest_moves_are_taken_across_the_x_period():
    """|Δx| is the nearer image's (a grain that crossed the periodic edge moved a little, not
    Lx), |Δy| is plain; each the largest over the grains."""
    import pandas as pd

    from forcechains.bench import pair_plugin

    a = pd.DataFrame({"x": [0.1, 5.0, 9.95], "y": [1.0, 2.0, 3.0]})
    b = pd.DataFrame({"x": [0.1 + 2e-3, 5.0, 0.05], "y": [1.0, 2.0 - 5e-3, 3.0]})
    dx, dy = pair_plugin.largest_moves(a, b, Lx=10.0)
    assert dx == pytest.approx(0.1, rel=1e-9) and dy == pytest.approx(5e-3, rel=1e-9)
    assert pair_plugin.largest_moves(a, a, Lx=10.0) == (0.0, 0.0)


def test_the_list_in_process_is_each_name_padded_then_its_first_line_and_no_name_lists_too(
    capsys, monkeypatch
):
    """``--list`` (or no benchmark at all, as typed on the command line: sys.argv) prints each
    benchmark's name in 12 columns, then the first line of its module's docstring, and exits 0."""
    expected = "".join(f"{n:12s} {suite.module(n).__doc__.splitlines()[0]}\n" for n in suite.BENCHMARKS)
    assert suite.main(["--list"]) == 0
    assert capsys.readouterr().out == expected
    monkeypatch.setattr(sys, "argv", ["python -m forcechains.bench"])
    assert suite.main() == 0
    assert capsys.readouterr().out == expected


def test_the_page_has_a_blank_line_under_its_title_and_rows_keep_their_own_order(tmp_path):
    """The title, a blank line, the "Made by" line with today's date, a blank line, the text;
    rows without a column order keep the first row's keys; a folder two levels down is made."""
    from datetime import date

    report = suite.Report("T", ["text"], records=[{"z": 1, "a": 2}, {"z": 3, "a": 4}])
    out = tmp_path / "a" / "b" / "t.md"
    suite.write(report, out, "cmd", "c0")
    assert out.read_text().splitlines() == [
        "# T",
        "",
        f"Made by `cmd` at commit c0 on {date.today().isoformat()}.",
        "",
        "text",
    ]
    assert out.with_suffix(".csv").read_text().splitlines() == ["z,a", "1,2", "3,4"]
