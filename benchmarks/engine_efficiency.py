"""Engine efficiency: particle-steps per second of the project's compression input
against bare LAMMPS runs, side by side on this machine:

- "bare dynamics": the same input without what the project adds (stop and blow-up checks,
  thermo output; ``render(checks=False)``): same pair interactions, walls, damping and
  indenter, so the same work;
- "bare NVE": only the pair interactions and walls under fix nve. Not the same work: with
  nothing holding the indenter a cohesionless packing springs apart and loses contacts.

All runs start from the same loaded configuration (an equilibrium of the case) and run
the same number of steps; the timing is LAMMPS' own "Loop time" of the main run. Runs
alternate, median of 3.

    .venv/bin/python benchmarks/engine_efficiency.py
"""

from __future__ import annotations

import tempfile
from dataclasses import replace
from functools import partial
from pathlib import Path

from _bench import FILES, alternating, median, run_input

from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.lattice import Packing, build_packing, write_data_file
from forcechains.model.params import Case
from forcechains.simulate.lammps_input import render, render_probe
from forcechains.simulate.readers import read_atoms
from forcechains.simulate.runner import simulate_in

STEPS = 20_000
SYSTEM = system_of(50, 50)


def loaded_packing(case: Case, work: Path) -> Packing:
    """The case's packing at its equilibrium under the default protocol."""
    simulate_in(work / "eq", SYSTEM, physics_of(), protocol_of("fast"), case)
    _, atoms = read_atoms(work / "eq" / "atoms.dump")
    p = build_packing(SYSTEM, case.D_size, case.seed)
    return replace(
        p,
        x=atoms["x"].to_numpy(),
        y=atoms["y"].to_numpy(),
        type=atoms["type"].to_numpy(),
        radius=atoms["radius"].to_numpy(),
        y_indenter=float(atoms["y"].max()),
    )


def main() -> None:
    physics = physics_of()
    # the default protocol, run for exactly STEPS steps (its stop criterion out of reach)
    protocol = replace(
        protocol_of("fast"), force_tol=1e-300, ke_threshold=1e-300, max_steps=STEPS, checkpoint_every=0
    )
    for case in (Case(1.0, 0.0, 1), Case(1.0, 1.0, 1)):
        with tempfile.TemporaryDirectory() as tmp:
            work = Path(tmp)
            packing = loaded_packing(case, work)
            write_data_file(packing, work / "in.data")
            inputs = {
                "project": render(case, packing, physics, protocol, **FILES),
                "bare dynamics": render(case, packing, physics, protocol, checks=False, **FILES),
                "bare NVE": render_probe(
                    packing.R_A,
                    packing.R_B,
                    physics,
                    case.D_cohesion,
                    data_file="in.data",
                    forces_dump="f.dump",
                    timestep=protocol.timestep,
                    nve_steps=STEPS,
                    thermo_every=STEPS,
                    skin=protocol.skin,
                    indenter=packing.indenter,
                    indenter_id=packing.n_grains + 1,
                ),
            }
            times = alternating(
                list(inputs), 3, partial(lambda w, t, name: run_input(w, t[name]), work, inputs)
            )
            n = packing.x.size
            rate = {k: n * STEPS / median(v) / 1e6 for k, v in times.items()}
            print(
                f"{case.name}: {n} atoms x {STEPS} steps, M particle-steps/s: "
                + ", ".join(f"{k} {v:.2f}" for k, v in rate.items())
                + f"; project / bare dynamics = {rate['project'] / rate['bare dynamics']:.3f}"
            )


if __name__ == "__main__":
    main()
