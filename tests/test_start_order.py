"""The start-order benchmark's bookkeeping (``bench.start_order``), without its sweeps: the kept
rows of a CSV of either version, the table and its ratios, the pipeline's own verdict read from
a finished run, and the refusals that keep a measurement from nothing honest."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import xarray as xr

from forcechains.bench import start_order as so
from forcechains.bench import suite
from forcechains.config import layout
from forcechains.config.variants import cases
from tests.conftest import ROOT

CONFIG = ROOT / "config" / "config.yaml"


def test_a_first_version_csv_reads_as_the_start_order_with_no_case_widened(tmp_path):
    """A CSV from before ``execution.wide_tail`` (a ``longest_first`` column, no setting, no
    wide cases, no converged): the setting longest_first, the column's value, 0 widened, the
    verdict unrecorded; numbers as floats, rounds as integers."""
    old = tmp_path / "old.csv"
    old.write_text("round,longest_first,seconds,steal,other_load,date\n2,false,300.5,0.01,nan,2026-12-01\n")
    (row,) = so.read_rows(old)
    assert row == {
        "round": 2, "setting": "longest_first", "value": "false", "date": "2026-12-01",
        "seconds": 300.5, "steal": 0.01, "other_load": row["other_load"], "wide_cases": 0, "converged": "",
    }  # fmt: skip
    assert math.isnan(row["other_load"]) and so.read_rows(tmp_path / "absent.csv") == []


def rows(*runs) -> list[dict]:
    """Rows of (round, value, seconds, converged)."""
    return [
        {
            "round": r,
            "setting": "longest_first",
            "value": v,
            "seconds": s,
            "steal": 0.02,
            "other_load": math.nan,
        }
        | {"wide_cases": 0, "converged": c, "date": "2026-12-21"}
        for r, v, s, c in runs
    ]


def test_the_table_lists_every_run_and_each_rounds_ratio_once_both_are_measured():
    """A row per run (its label, seconds to the unit, steal and other load in %, "not recorded"
    where missing); per round without / with to 3 digits, or a note when one of the two is
    missing."""
    lines = so.table(rows((1, "true", 300.0, "51/51"), (1, "false", 330.0, ""), (2, "false", 310.0, "51/51")))
    assert (
        lines[5]
        == "| round | run | wall seconds | CPU steal | other load | cases on 2 ranks | converged | date |"
    )
    assert lines[7:10] == [
        "| 1 | longest first | 300 | 2.0% | not recorded | 0 | 51/51 | 2026-12-21 |",
        "| 1 | Snakemake's own (priority 0) | 330 | 2.0% | not recorded | 0 | not recorded | 2026-12-21 |",
        "| 2 | Snakemake's own (priority 0) | 310 | 2.0% | not recorded | 0 | 51/51 | 2026-12-21 |",
    ]
    assert lines[10:] == [
        "", "| round | wall time without / with longest_first |", "|---|---|",
        "| 1 | 1.100 |", "| 2 | (one of the two measured) |",
    ]  # fmt: skip
    assert so.pct(0.0123) == "1.2%" and so.pct(math.nan) == "not recorded"


def finished_run(workdir, done: dict[str, tuple[int, int]]) -> None:
    """A finished run's datasets: per sweep, ``done`` = (converged, not converged) cases, the
    rest of its grid not run (-1)."""
    for vdir, (ok, bad) in done.items():
        path = workdir / layout.dataset(vdir)
        path.parent.mkdir(parents=True, exist_ok=True)
        xr.Dataset({"converged": ("case", np.array([1] * ok + [0] * bad + [-1] * 2))}).to_netcdf(path)


def test_the_pipelines_verdict_counts_the_converged_cases_of_every_sweep(tmp_path):
    """converged: the cases at 1 over those run (0 or 1) of the sweep and its reference; ""
    where a dataset is gone; case_runs: the run record of each case the config names that
    exists."""
    assert so.converged(tmp_path, CONFIG) == ""
    finished_run(tmp_path, {"": (49, 2), "reference/": (3, 0)})
    assert so.converged(tmp_path, CONFIG) == "52/54"
    first = cases(so.sweeps(CONFIG)[""])[0]
    record = tmp_path / layout.case_file("", first.name, "run.json")
    record.parent.mkdir(parents=True)
    record.write_text(json.dumps({"tasks": 2}))
    assert so.case_runs(tmp_path, CONFIG) == [{"tasks": 2}]


def test_a_run_with_nothing_to_do_or_another_settings_rows_is_refused(tmp_path):
    """--rounds 0 without kept rows has nothing to write; kept rows of another setting would mix
    two measurements in one table. Each refusal names the file; nothing is written."""
    out = tmp_path / "so.md"
    with pytest.raises(SystemExit) as err:
        suite.main(["start_order", "--rounds", "0", "--out", str(out)])
    assert (
        str(err.value) == f"start_order: no rows in {out.with_suffix('.csv')} and nothing to run (--rounds 0)"
    )
    other = rows((1, "true", 300.0, "51/51"))
    other[0]["setting"] = "wide_tail"
    suite.write_csv(other, out.with_suffix(".csv"), so.FIELDS)
    with pytest.raises(SystemExit) as err:
        suite.main(["start_order", "--rounds", "0", "--out", str(out)])
    assert (
        str(err.value)
        == f"start_order: {out.with_suffix('.csv')} holds another setting's rows; choose another --out"
    )
    assert not out.exists()


def test_kept_rows_are_rewritten_in_round_order_and_an_unrecorded_verdict_read_from_its_run(tmp_path):
    """--rounds 0: the kept rows sorted by round into the table and the CSV; a row without a
    verdict takes it from its run's directory when that is still there (runs/start_order/
    <config>_<setting>_<value>_<round>), and stays unrecorded when not."""
    out = tmp_path / "so.md"
    kept = rows((3, "true", 300.0, ""), (1, "true", 310.0, "51/51"), (1, "false", 320.0, "51/51"))
    suite.write_csv(kept, out.with_suffix(".csv"), so.FIELDS)
    wd = so.run_dir(CONFIG, "longest_first", "true", 3)
    assert wd == ROOT / "runs" / "start_order" / "config_longest_first_true_3"
    verdict = so.converged(wd, CONFIG)  # "" unless that run is still on this machine
    assert suite.main(["start_order", "--rounds", "0", "--out", str(out)]) == 0
    written = suite.read_csv(out.with_suffix(".csv"))
    assert [(r["round"], r["value"], r["converged"]) for r in written] == [
        ("1", "true", "51/51"), ("1", "false", "51/51"), ("3", "true", verdict),
    ]  # fmt: skip
    page = out.read_text()
    assert page.startswith("# A sweep's wall time against its start order, measured\n")
    shown = verdict or "not recorded"
    assert f"| 3 | longest first | 300 | 2.0% | not recorded | 0 | {shown} | 2026-12-21 |" in page
