"""Largest stable timestep of each protocol on the hard cases, by bisection, and what
failure looks like past it.

A timestep is stable when ``steps`` steps of the compression (20 x 20 grains) end without
LAMMPS failing: no lost atoms, kinetic energy within the energy bound of
``lammps_input.ke_blowup_bound``. Writes results/benchmarks/stable_timestep.csv. The
committed table (docs/benchmarks/previous-model/stable_timestep.csv) also has FIRE and
hybrid rows, from this script before those methods were retired (36508d1 holds it).

    .venv/bin/python benchmarks/stable_timestep.py
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import replace

from _bench import write_csv

from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.params import Case
from forcechains.simulate.engine import SimulationError
from forcechains.simulate.runner import simulate_in

CASES = [
    # label, D_size, D_cohesion, delta_cohesion
    ("repulsive K_rep, D_size 1", 1.0, 0.0, 0.01),
    ("cohesive well D_coh 1, delta 0.01", 1.0, 1.0, 0.01),
    ("cohesive well D_coh 1, delta 0.001 (schema minimum)", 1.0, 1.0, 0.001),
    ("cohesive near-lattice D_size 0.05, D_coh 1", 0.05, 1.0, 0.01),
    ("cohesive near-lattice D_size 0.1, D_coh 1", 0.1, 1.0, 0.01),
    ("perfect lattice (full dynamics)", 0.0, 0.0, 0.01),
]

PROTOCOLS = {
    # name: protocol settings besides timestep
    "damped, viscous, damping 1": dict(thermostat="viscous", damping=1.0),
    "damped, Langevin T=0, damping 0.1 (paper)": dict(thermostat="langevin", damping=0.1),
}


def attempt(D_size: float, D_cohesion: float, delta: float, dt: float, steps: int, settings: dict) -> str:
    """'' when stable, else the failure message."""
    # the paper's protocol with the settings on top, not validated: dt goes beyond the schema
    protocol = replace(protocol_of("paper"), timestep=dt, max_steps=steps, **settings)
    with tempfile.TemporaryDirectory() as tmp:
        try:
            simulate_in(
                tmp,
                system_of(20, 20),
                physics_of(delta_cohesion=delta),
                protocol,
                Case(D_size, D_cohesion, 1),
            )
        except SimulationError as err:
            return str(err)
    return ""


def largest_stable(case, settings, lo=2.5e-4, hi=2e-2, steps=20_000, rel=0.02):
    _, ds, dc, delta = case
    assert attempt(ds, dc, delta, lo, steps, settings) == "", "lower bracket unstable"
    failure = attempt(ds, dc, delta, hi, steps, settings)
    if not failure:
        return hi, float("nan"), "stable at the bracket's top"
    while hi / lo > 1 + rel:
        mid = math.sqrt(lo * hi)
        message = attempt(ds, dc, delta, mid, steps, settings)
        if message:
            hi, failure = mid, message
        else:
            lo = mid
    return lo, hi, failure


def main() -> None:
    single_contact = 2 / math.sqrt(2 * 1e5)  # Verlet limit of one contact, reduced mass 1/2
    rows = []
    for name, settings in PROTOCOLS.items():
        for case in CASES:
            lo, hi, failure = largest_stable(case, settings)
            rows.append(
                {
                    "protocol": name,
                    "case": case[0],
                    "D_size": case[1],
                    "D_cohesion": case[2],
                    "delta_cohesion": case[3],
                    "largest_stable_timestep": f"{lo:.3e}",
                    "largest_stable_step": f"{lo:.3e}",  # damped dynamics: the timestep
                    "first_unstable_timestep": f"{hi:.3e}",
                    "single_contact_limit": f"{single_contact:.3e}",
                    "failure": failure.split(" (exit")[0].replace("LAMMPS failed for case ", ""),
                }
            )
            print(
                {k: rows[-1][k] for k in ("protocol", "case", "largest_stable_step", "failure")}, flush=True
            )
    write_csv(rows, "results/benchmarks/stable_timestep.csv")


if __name__ == "__main__":
    main()
