"""The helpers of the phases benchmark (``forcechains.bench.phases``; no LAMMPS): a case's steps
split into the unloaded stage, the compaction and the approach, which add up to its steps, and
the group medians."""

from __future__ import annotations

import math

import pytest

from forcechains.bench import phases, suite
from forcechains.config import build, layout
from forcechains.config import variants as fcv
from forcechains.simulate.record import RunRecord
from tests.conftest import ROOT


def record(steps: int, settle: int, front: float, y: float) -> RunRecord:
    return RunRecord(failed=0, reason="", done=1, steps=steps, wall_seconds=1.0, max_steps=10**6, tasks=1,
                     lammps_version="x", project_version="y", omp_threads=1, indenter="plate",
                     settle_steps=settle, front_steps=front, y_indenter=y)  # fmt: skip


def test_phases_add_up_to_the_steps_and_group_by_protocol(tmp_path):
    """The three phases add up to a case's steps; medians per protocol and group; the records
    are read at the paths config.layout gives the config's cases, a stray directory is not."""
    configfile = ROOT / "config" / "benchmarks" / "hold_check.yaml"
    variants = fcv.variant_configs(build.load(configfile), build.SCHEMA)
    by_name = {(v, c.D_size, c.D_cohesion, c.seed): (v, c) for v in variants for c in fcv.cases(variants[v])}
    records = {
        ("variants/fast/", 1.0, 0.0, 11): record(300, 10, 110.0, 2.0),
        ("variants/fast/", 1.0, 0.0, 12): record(500, 10, 210.0, 4.0),
        ("variants/fast/", 1.0, 0.0, 13): record(400, 10, 160.0, 3.0),
        ("variants/fast_snapshot/", 1.0, 0.0, 11): record(100, 10, 40.0, 1.0),
    }
    for key, r in records.items():
        vdir, case = by_name[key]
        path = tmp_path / layout.case_file(vdir, case.name, "run.json")
        path.parent.mkdir(parents=True)
        path.write_text(r.to_json())
    stray = tmp_path / layout.case_file("variants/fast/", "Dsize1.0_Dcoh0.0_seed99", "run.json")
    stray.parent.mkdir(parents=True)
    stray.write_text(record(9, 1, 5.0, 9.0).to_json())
    rows = phases.phase_rows(configfile, tmp_path)
    assert len(rows) == 4
    assert {r["protocol"] for r in rows} == {"fast", "fast_snapshot"}
    assert [phases.sweep_name(v) for v in ("", "reference/", "variants/a/", "variants/a/reference/")] == [
        "sweep", "reference", "a", "a reference"
    ]  # fmt: skip
    for r in rows:
        assert r["settle"] + r["compaction"] + r["approach"] == r["steps"]
    fast = next(line for line in phases.table(rows) if line.startswith("| fast |"))
    # medians over seeds 11-13: steps 400, stage 10, compaction 150, approach 240; mean y 3;
    # 1 LAMMPS second per case, 3 in the group and 4 in all
    assert fast == "| fast | 1 | 0 | 3 | 400 | 10 | 150 | 240 | 3.0000 | 3 |"
    assert phases.table(rows)[-1] == "LAMMPS seconds in all: 4 over 4 cases."
    with pytest.raises(SystemExit, match="no run record"):
        suite.main(["phases", str(configfile), str(tmp_path / "empty"), "--out", str(tmp_path / "p.md")])


def test_each_case_row_carries_its_case_its_phases_and_how_its_run_ended(tmp_path):
    """A row per case run: the sweep's name, the case (D_size, D_cohesion, seed), steps by phase,
    the indenter's height, the seconds and the stop flag, as the page's CSV keeps them; a run
    whose front never reached the wall (NaN) shows "–" for its compaction and approach; the
    page names its title, and a run with no record is refused naming the config and the folder."""
    configfile = ROOT / "config" / "benchmarks" / "hold_check.yaml"
    variants = fcv.variant_configs(build.load(configfile), build.SCHEMA)
    case = fcv.cases(variants["variants/fast/"])[0]
    path = tmp_path / layout.case_file("variants/fast/", case.name, "run.json")
    path.parent.mkdir(parents=True)
    rec = RunRecord(**{**record(1234, 10, float("nan"), 2.5).__dict__, "done": 0, "wall_seconds": 1500.0})
    path.write_text(rec.to_json())
    (row,) = phases.phase_rows(configfile, tmp_path)
    assert {k: row[k] for k in ("protocol", "D_size", "D_cohesion", "seed", "steps", "settle")} == {
        "protocol": "fast", "D_size": case.D_size, "D_cohesion": case.D_cohesion, "seed": case.seed,
        "steps": 1234, "settle": 10,
    }  # fmt: skip
    assert (row["y_indenter"], row["seconds"], row["done"]) == (2.5, 1500.0, 0)
    line = phases.table([row])[2]
    assert (
        line == f"| fast | {case.D_size:g} | {case.D_cohesion:g} | 1 | 1,234 | 10 | – | – | 2.5000 | 1,500 |"
    )
    out = tmp_path / "p.md"
    assert suite.main(["phases", str(configfile), str(tmp_path), "--out", str(out)]) == 0
    assert out.read_text().startswith("# Steps by phase\n") and line in out.read_text()
    assert suite.read_csv(out.with_suffix(".csv"))[0]["seed"] == str(case.seed)
    empty = tmp_path / "empty"
    with pytest.raises(SystemExit) as err:
        suite.main(["phases", str(configfile), str(empty), "--out", str(tmp_path / "q.md")])
    assert str(err.value) == f"phases: no run record of a case of {configfile} under {empty}"


def test_a_median_leaves_out_what_is_undefined():
    """The median of the defined values (NaN: no front), NaN if none is; steps shown with
    thousands separators, "–" where undefined."""
    nan = float("nan")
    assert phases.median([nan, 1.0, 3.0]) == 2.0 and phases.median([5.0]) == 5.0
    assert math.isnan(phases.median([nan, nan])) and math.isnan(phases.median([]))
    assert (phases.steps(1234567.4), phases.steps(nan), phases.steps(0.0)) == ("1,234,567", "–", "0")
