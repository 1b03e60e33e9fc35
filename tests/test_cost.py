"""The expected-cost model that orders a sweep's jobs (forcechains.cost), against the steps
real LAMMPS runs measured (the committed default run at 40 x 40 and paper study at 100 x 100)."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from forcechains import build, cost

ROOT = Path(__file__).resolve().parents[1]
RUNS = [
    (ROOT / "docs/results/default_run_cases.csv", ROOT / "config/config.yaml"),
    (ROOT / "docs/results/paper/paper_run_cases.csv", ROOT / "config/paper.yaml"),
]


@pytest.mark.parametrize("cases, configfile", RUNS, ids=["40x40", "100x100"])
def test_expected_steps_rank_the_measured_cases(cases, configfile):
    """Law: the model's simulated time to equilibrium orders the case groups as measured
    (Spearman rank correlation >= 0.9 over group means) and is within 40 % of each group's
    mean steps; the perfect lattices (no LAMMPS run) are left out."""
    runs = pd.read_csv(cases)
    runs = runs[runs.D_size > 0]
    cfg = build.load(configfile)
    system, protocol = build.system(cfg), build.protocol(cfg)
    measured = runs.groupby(["D_size", "D_cohesion"]).steps.mean()
    expected = np.array(
        [cost.expected_time(system, protocol, ds, dc) / protocol.timestep for ds, dc in measured.index]
    )
    rank = pd.Series(expected).rank().corr(pd.Series(measured.to_numpy()).rank())
    assert rank >= 0.9, rank
    assert np.max(np.abs(expected / measured.to_numpy() - 1)) <= 0.4


def test_cost_scales_with_particles_and_timestep():
    """Law: cost = steps x particles, steps = time / timestep: halving the step doubles the
    cost, the point row adds its particles, and cohesion or a smaller D_size costs less."""
    cfg = build.default_config()
    system, protocol = build.system(cfg), build.protocol(cfg)
    base = cost.expected_cost(system, protocol, 1.0, 0.0)
    half = build.protocol(build.default_config(protocol={"preset": "fast", "timestep": 5e-4}))
    assert cost.expected_cost(system, half, 1.0, 0.0) == pytest.approx(2 * base)
    points = build.system(build.default_config(system={"indenter": "points", "indenter_spacing": 0.1}))
    steps = base / (system.n_grains + 1)
    assert cost.expected_cost(points, protocol, 1.0, 0.0) == pytest.approx(steps * (system.n_grains + 400))
    assert cost.expected_cost(system, protocol, 1.0, 0.1) < base
    assert cost.expected_cost(system, protocol, 0.1, 0.0) < base
