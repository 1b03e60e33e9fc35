"""The helpers of benchmarks/study_gain.py (no LAMMPS): per case group and in all, a rerun's
steps and LAMMPS seconds against a former run's, as sums and their ratios."""

from __future__ import annotations

import sys
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
import study_gain  # noqa: E402


def table(rows: list[tuple]) -> pd.DataFrame:
    return pd.DataFrame(rows, columns=["D_size", "D_cohesion", "seed", "steps", "wall_seconds"])


OLD = table(
    [(0.0, 0.0, 1, 0, 0.5), (1.0, 0.0, 1, 300, 3.0), (1.0, 0.0, 2, 100, 1.0), (1.0, 0.1, 1, 200, 8.0)]
)
NEW = table([(0.0, 0.0, 1, 0, 0.5), (1.0, 0.0, 1, 150, 1.0), (1.0, 0.0, 2, 50, 1.0), (1.0, 0.1, 1, 200, 4.0)])


def test_groups_sum_their_seeds_and_divide_new_by_old():
    g = study_gain.by_group(OLD, NEW).set_index(["D_size", "D_cohesion"])
    assert g.loc[(1.0, 0.0), "steps_old"] == 400 and g.loc[(1.0, 0.0), "steps_new"] == 200
    assert g.loc[(1.0, 0.0), "steps_ratio"] == pytest.approx(0.5)
    assert g.loc[(1.0, 0.0), "seconds_ratio"] == pytest.approx(0.5)
    assert g.loc[(1.0, 0.1), "seconds_ratio"] == pytest.approx(0.5)
    assert g.loc[(1.0, 0.1), "seed_new"] == 1
    # the perfect lattice takes no steps: its ratio is undefined, shown as a dash
    assert pd.isna(g.loc[(0.0, 0.0), "steps_ratio"])
    assert study_gain.ratio(g.loc[(0.0, 0.0), "steps_ratio"]) == "–"


def test_totals_and_the_ratio_per_step():
    t = study_gain.totals(OLD, NEW)
    assert (t["steps_old"], t["steps_new"]) == (600, 400)
    assert t["seconds_ratio"] == pytest.approx(6.5 / 12.5)
    # per step: (6.5 / 400) / (12.5 / 600)
    assert t["per_step_ratio"] == pytest.approx((6.5 / 400) / (12.5 / 600))
