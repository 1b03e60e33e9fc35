"""``forcechains same states``: its table in full, a difference in either dump, and its refusal
(``equivalence.states``)."""

from __future__ import annotations

from forcechains.cli import main
from forcechains.config import layout
from forcechains.config.build import SCHEMA, load
from forcechains.config.variants import cases, sweep_configs
from tests.conftest import ROOT

TINY = ROOT / "tests" / "configs" / "tiny.yaml"


def two_runs(tmp_path, steps_after: int = 0):
    """Two runs of the tiny config whose cases took 1,500 + k steps (the second ``steps_after``
    more) and wrote the same dumps; the runs' folders and the cases' names."""
    (cfg,) = sweep_configs(load(TINY), SCHEMA).values()
    names = [c.name for c in cases(cfg)]
    for run, extra in (("a", 0), ("b", steps_after)):
        for k, name in enumerate(names):
            d = tmp_path / run / layout.case_dir("", name)
            d.mkdir(parents=True)
            (d / "run.json").write_text(f'{{"steps": {1500 + k + extra}}}')
            for dump in ("atoms.dump", "pairs.dump"):
                (d / dump).write_text(f"{name} {dump}\n")
    return tmp_path / "a", tmp_path / "b", names


def test_the_table_names_the_command_counts_the_identical_and_rows_every_case(tmp_path, capsys):
    """Its command, "k of n cases reached byte-identical states (A against B).", then one row per
    case: steps before and after with thousands separators, yes or no. A change to atoms.dump
    alone makes a case differ as a change to pairs.dump does; the steps are each run's own."""
    a, b, names = two_runs(tmp_path, steps_after=10)
    (b / layout.case_dir("", names[1]) / "atoms.dump").write_text("moved\n")
    assert main(["same", "states", str(TINY), str(a), str(b)]) == 1
    assert capsys.readouterr().out.splitlines() == [
        f"Made by `forcechains same states {TINY} {a} {b}`.",
        "",
        f"2 of 3 cases reached byte-identical states ({a} against {b}).",
        "",
        "| case | steps before | steps after | dumps identical |",
        "|---|---|---|---|",
        f"| {names[0]} | 1,500 | 1,510 | yes |",
        f"| {names[1]} | 1,501 | 1,511 | no |",
        f"| {names[2]} | 1,502 | 1,512 | yes |",
    ]


def test_identical_runs_exit_0_and_no_common_case_is_refused_naming_both(tmp_path, capsys):
    """Every common case identical: exit 0, the table written to --out as printed; no case
    finished in both: bad input (exit 2) naming the config and both folders."""
    a, b, _ = two_runs(tmp_path)
    out = tmp_path / "states.md"
    assert main(["same", "states", str(TINY), str(a), str(b), "--out", str(out)]) == 0
    assert out.read_text() == capsys.readouterr().out
    empty = tmp_path / "none"
    assert main(["same", "states", str(TINY), str(a), str(empty)]) == 2
    assert capsys.readouterr().err == (
        f"forcechains same states: error: no case of {TINY} finished in both {a} and {empty}\n"
    )
