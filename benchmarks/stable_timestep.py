"""Largest stable timestep of the compression, by bisection, for the hard cases.

A timestep is stable when a compression of ``steps`` steps (20 x 20 grains, damping
time 1) ends without LAMMPS failing (lost atoms, or kinetic energy beyond the energy
bound of ``lammps_input.ke_blowup_bound``). Writes results/benchmarks/stable_timestep.csv.

    .venv/bin/python benchmarks/stable_timestep.py
"""

from __future__ import annotations

import csv
import math
import tempfile
from pathlib import Path

from forcechains.engine import SimulationError
from forcechains.params import Case, Physics, Protocol, System
from forcechains.pipeline import simulate_in

CASES = [
    # label, D_size, D_cohesion, delta_cohesion
    ("repulsive K_rep, D_size 1", 1.0, 0.0, 0.01),
    ("cohesive well D_coh 1, delta 0.01", 1.0, 1.0, 0.01),
    ("cohesive well D_coh 1, delta 0.001 (schema minimum)", 1.0, 1.0, 0.001),
    ("perfect lattice", 0.0, 0.0, 0.01),
]


def stable(D_size: float, D_cohesion: float, delta: float, dt: float, steps: int) -> bool:
    protocol = Protocol(timestep=dt, damping=1.0, max_steps=steps, thermostat="viscous")
    with tempfile.TemporaryDirectory() as tmp:
        try:
            simulate_in(
                tmp, System(20, 20), Physics(delta_cohesion=delta), protocol, Case(D_size, D_cohesion, 1)
            )
        except SimulationError:
            return False
    return True


def largest_stable(D_size, D_cohesion, delta, lo=5e-4, hi=2e-2, steps=20_000, rel=0.02):
    assert stable(D_size, D_cohesion, delta, lo, steps), "lower bracket unstable"
    while hi / lo > 1 + rel:
        mid = math.sqrt(lo * hi)
        if stable(D_size, D_cohesion, delta, mid, steps):
            lo = mid
        else:
            hi = mid
    return lo, hi


def main() -> None:
    out = Path("results/benchmarks/stable_timestep.csv")
    out.parent.mkdir(parents=True, exist_ok=True)
    single_contact = 2 / math.sqrt(2 * 1e5)  # Verlet limit of one contact, reduced mass 1/2
    rows = []
    for label, ds, dc, delta in CASES:
        lo, hi = largest_stable(ds, dc, delta)
        rows.append(
            {
                "case": label,
                "D_size": ds,
                "D_cohesion": dc,
                "delta_cohesion": delta,
                "largest_stable_dt": f"{lo:.3e}",
                "first_unstable_dt": f"{hi:.3e}",
                "single_contact_limit": f"{single_contact:.3e}",
            }
        )
        print(rows[-1])
    with out.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    main()
