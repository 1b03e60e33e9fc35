"""The helpers of benchmarks/phases.py (no LAMMPS): a case's steps split into the unloaded
stage, the compaction and the approach, which add up to its steps, and the group medians."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
import phases  # noqa: E402

from forcechains.simulate.record import RunRecord  # noqa: E402


def record(steps: int, settle: int, front: float, y: float) -> RunRecord:
    return RunRecord(failed=0, reason="", done=1, steps=steps, wall_seconds=1.0, max_steps=10**6, tasks=1,
                     lammps_version="x", project_version="y", omp_threads=1, indenter="plate",
                     settle_steps=settle, front_steps=front, y_indenter=y)  # fmt: skip


def test_phases_add_up_to_the_steps_and_group_by_protocol(tmp_path):
    cases = {
        ("fast", "Dsize1.0_Dcoh0.0_seed1"): record(300, 10, 110.0, 2.0),
        ("fast", "Dsize1.0_Dcoh0.0_seed2"): record(500, 10, 210.0, 4.0),
        ("fast", "Dsize1.0_Dcoh0.0_seed3"): record(400, 10, 160.0, 3.0),
        ("cand", "Dsize1.0_Dcoh0.0_seed1"): record(100, 10, 40.0, 1.0),
    }
    for (variant, name), r in cases.items():
        d = tmp_path / "results" / "variants" / variant / "cases" / name
        d.mkdir(parents=True)
        (d / "run.json").write_text(r.to_json())
    (tmp_path / "results" / "variants" / "fast" / "cases" / "not_a_case").mkdir()
    rows = phases.phase_rows(tmp_path)
    assert len(rows) == 4
    for r in rows:
        assert r["settle"] + r["compaction"] + r["approach"] == r["steps"]
    fast = next(line for line in phases.table(rows) if line.startswith("| fast |"))
    # medians over seeds 1-3: steps 400, stage 10, compaction 150, approach 240; mean y 3
    assert fast == "| fast | 1 | 0 | 3 | 400 | 10 | 150 | 240 | 3.0000 |"
    with pytest.raises(SystemExit, match="no run records"):
        phases.main([str(tmp_path / "empty"), "--out", str(tmp_path / "p.md")])
