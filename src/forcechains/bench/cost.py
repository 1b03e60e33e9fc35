"""Expected cost of a compression run, to start the expensive cases of a sweep first.

A sweep on a few cores ends when its slowest case ends: started last, one long case can
leave every other core idle for most of the sweep's tail. Snakemake starts ready jobs in
order of their ``priority``; the packing and simulate rules take it from
:func:`expected_cost`, so the longest runs start first (longest-processing-time-first
list scheduling, within 4/3 of the optimal makespan on identical cores).

The model only ranks cases; it is fitted to the steps that the default protocol measured
(docs/results/default_run_cases.csv at 40 x 40 discs, docs/results/paper/paper_run_cases.csv
at 100 x 100, 3 and 5 seeds), not a prediction to quote. Simulated time to equilibrium,
in the paper's time units::

    T = 16 + 60 D_size (rows / 40)^1.5 x (0.45 if D_cohesion > 0 else 1) x damping^-0.55 (damping < 1)

(fits every group mean of both runs within 36 %; the damping factor is the ratio of the
largest case's steps at damping 0.1 and 1 in the damping study, docs/results/robustness/;
above 1 it is not measured and left 1).
An amorphous start (``system.start``, the order reference) first compacts its half-filled
slab: the plate pushes a growing layer against the drag, so that phase takes a time growing
as rows^2, ``+ 0.0625 rows^2 / damping`` (measured at D_size 1 under the default protocol,
unloaded stage and held stop included: 54,600-78,600 steps at 20 x 20, 168,800-173,700 at
40 x 40, 299,200 at 60 x 60, against 62,000, 176,000 and 351,000 modelled; the wall carries
no load for the first ~100,000 steps at 40 x 40).
Expected cost = T / timestep x particles, in LAMMPS particle-steps.
"""

from __future__ import annotations

import heapq
from collections.abc import Sequence

from ..model.params import System
from ..model.protocol import Protocol


def expected_time(system: System, protocol: Protocol, D_size: float, D_cohesion: float) -> float:
    """Simulated time (paper time units) a case is expected to need to reach equilibrium."""
    creep = 60.0 * D_size * (system.rows / 40.0) ** 1.5
    if D_cohesion > 0:
        creep *= 0.35
    if protocol.damping < 1.0:
        creep *= protocol.damping**-0.55
    compaction = 0.0625 * system.rows**2 / protocol.damping if system.start == "amorphous" else 0.0
    # the held stop waits out its window and the criterion's wobbles: about 6 damping times
    # more (measured on the default run, 40 x 40: +5 to +8); the unloaded stage lasts one hold
    # window, except where cohesion pulls the near-lattice (D_size <= 0.1) together first:
    # about 22 damping times (19,000-38,000 steps at dt 1e-3, damping 1)
    hold = 6.0 * protocol.hold * protocol.damping
    settle = 0.0
    if protocol.settle:
        pulled = D_cohesion > 0 and D_size <= 0.1
        settle = 22.0 * protocol.damping if pulled else protocol.hold * protocol.damping
    return 16.0 + creep + compaction + hold + settle


def expected_cost(system: System, protocol: Protocol, D_size: float, D_cohesion: float) -> float:
    """Expected LAMMPS particle-steps of a case (grains + indenter particles x steps; the
    point row has about one particle per ``indenter_spacing`` of the width, rows of unit width)."""
    steps = expected_time(system, protocol, D_size, D_cohesion) / protocol.timestep
    indenter = 1.0 if system.indenter == "plate" else system.sites_per_row / system.indenter_spacing
    return steps * (system.n_grains + indenter)


def list_makespan(costs: Sequence[float], cores: int) -> float:
    """Wall time of running ``costs`` in this order on ``cores`` identical cores, each core
    taking the next job as soon as it is free (list scheduling; the unit is the costs')."""
    free = [0.0] * cores
    for c in costs:
        heapq.heappush(free, heapq.heappop(free) + c)
    return max(free)


def longest_first(costs: Sequence[float]) -> list[int]:
    """Indices of ``costs``, largest first (ties by index): the rules' start order."""
    return sorted(range(len(costs)), key=lambda i: (-costs[i], i))
