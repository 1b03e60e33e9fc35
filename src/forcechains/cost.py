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
largest case's steps at damping 0.1 and 1 in FACTS.md; above 1 it is not measured and left 1).
Expected cost = T / timestep x particles, in LAMMPS particle-steps.
"""

from __future__ import annotations

from .params import System
from .protocol import Protocol


def expected_time(system: System, protocol: Protocol, D_size: float, D_cohesion: float) -> float:
    """Simulated time (paper time units) a case is expected to need to reach equilibrium."""
    creep = 60.0 * D_size * (system.rows / 40.0) ** 1.5
    if D_cohesion > 0:
        creep *= 0.45
    if protocol.damping < 1.0:
        creep *= protocol.damping**-0.55
    return 16.0 + creep


def expected_cost(system: System, protocol: Protocol, D_size: float, D_cohesion: float) -> float:
    """Expected LAMMPS particle-steps of a case (grains + indenter particles x steps; the
    point row has about one particle per ``indenter_spacing`` of the width, rows of unit width)."""
    steps = expected_time(system, protocol, D_size, D_cohesion) / protocol.timestep
    indenter = 1.0 if system.indenter == "plate" else system.sites_per_row / system.indenter_spacing
    return steps * (system.n_grains + indenter)
