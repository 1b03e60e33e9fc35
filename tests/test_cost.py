"""The expected-cost model that orders a sweep's jobs (forcechains.bench.cost), against the steps
real LAMMPS runs measured (the committed default run at 40 x 40 and paper study at 100 x 100)."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from forcechains.bench import cost
from forcechains.config import build

ROOT = Path(__file__).resolve().parents[1]
#: The committed runs, with the protocol settings they ran under where those differ from the
#: config's now (none: both ran on the final model, with the unloaded stage and the held stop).
RUNS = [
    (ROOT / "docs/results/default_run_cases.csv", ROOT / "config/config.yaml", {}),
    (ROOT / "docs/results/paper/paper_run_cases.csv", ROOT / "config/studies/paper.yaml", {}),
]


@pytest.mark.parametrize("cases, configfile, ran_under", RUNS, ids=["40x40", "100x100"])
def test_expected_steps_rank_the_measured_cases(cases, configfile, ran_under):
    """Law: the model's simulated time to equilibrium orders the case groups as measured
    (Spearman rank correlation >= 0.85 over group means) and is within 40 % of each group's
    median steps, under the protocol each run had; the perfect lattices (no LAMMPS run) are
    left out. The median for the distance: at 40 x 40 one cohesive near-lattice case (D_size 0.1,
    D_cohesion 0.01, seed 1, since the atoms are in type order) spends 240,000 steps in the
    unloaded stage, its kinetic energy decaying from 3e-9 to 1.4e-9 per particle at a contact
    residual of 2e-5 P a (a slow oscillation the KE test waits out), six times its group's
    other seeds; the model has no term for that. (0.85, not 0.9 as before the unloaded
    stage: at 40 x 40 the nine cohesive groups lie within 36,000-47,000 steps (medians),
    ordered by an unloaded stage whose length does not follow D_cohesion; the model gives
    them one cost.)"""
    from dataclasses import replace

    runs = pd.read_csv(cases)
    runs = runs[runs.D_size > 0]
    cfg = build.load(configfile)
    system, protocol = build.system(cfg), replace(build.protocol(cfg), **ran_under)
    groups = runs.groupby(["D_size", "D_cohesion"]).steps
    mean, median = groups.mean(), groups.median()
    expected = np.array(
        [cost.expected_time(system, protocol, ds, dc) / protocol.timestep for ds, dc in mean.index]
    )
    rank = pd.Series(expected).rank().corr(pd.Series(mean.to_numpy()).rank())
    assert rank >= 0.85, rank
    assert np.max(np.abs(expected / median.to_numpy() - 1)) <= 0.4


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


def test_list_makespan_of_equal_jobs_is_the_number_of_rounds():
    """Law: n equal jobs of length t on c cores end after ceil(n / c) rounds of t; one job
    longer than all the others together on the other cores sets the wall time alone."""
    for n, c in ((1, 2), (4, 2), (5, 2), (7, 3)):
        assert cost.list_makespan([3.0] * n, c) == pytest.approx(3.0 * -(-n // c))
    assert cost.list_makespan([10.0, 1.0, 1.0, 1.0], 2) == 10.0


#: Steps of amorphous starts at D_size 1 under the default protocol (unloaded stage and held
#: stop; seeds 1-3, 60 x 60 seed 1), measured for the order reference (docs/model.md, "Packing
#: order").
AMORPHOUS_STEPS = {20: (57_000, 78_600, 54_600), 40: (173_700, 168_800, 169_200), 60: (299_200,)}


def test_an_amorphous_start_adds_its_compaction():
    """The amorphous start first compacts its half-filled slab: the model adds 0.0625 rows^2 /
    damping to the lattice's time and lies within 20 % of the measured mean steps at 20, 40
    and 60 rows (the lattice's term alone would miss them by up to 2.4x)."""
    for rows, steps in AMORPHOUS_STEPS.items():
        cfg = build.default_config(system={"sites_per_row": rows, "rows": rows, "start": "amorphous"})
        lattice = build.default_config(system={"sites_per_row": rows, "rows": rows})
        system, protocol = build.system(cfg), build.protocol(cfg)
        t = cost.expected_time(system, protocol, 1.0, 0.0)
        assert t - cost.expected_time(build.system(lattice), protocol, 1.0, 0.0) == pytest.approx(
            0.0625 * rows**2
        )
        assert t / protocol.timestep == pytest.approx(np.mean(steps), rel=0.2), rows
