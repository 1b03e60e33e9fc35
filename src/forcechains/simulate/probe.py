"""Run the production interactions of LAMMPS on hand-placed configurations.

Used by the physics tests: forces at chosen separations (``run 0``) and undamped NVE
trajectories for energy conservation. Positions are 2D; type 3 is an indenter point.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from ..model.lattice import Packing, write_data_file
from ..model.params import Physics
from . import engine
from .lammps_input import render_probe
from .readers import read_atoms_dump, read_thermo


def _packing(x, y, types, Lx: float, y_hi: float, R_A: float, R_B: float, indenter: str) -> Packing:
    types = np.asarray(types, dtype=np.int32)
    radius = np.select([types == 1, types == 2], [R_A, R_B], 0.0)
    return Packing(
        x=np.asarray(x, float),
        y=np.asarray(y, float),
        type=types,
        radius=radius,
        Lx=Lx,
        y_indenter=y_hi,
        y_box_hi=y_hi,
        a=2 * max(R_A, R_B),
        R_A=R_A,
        R_B=R_B,
        indenter=indenter,
        start=None,
    )


def run_probe(
    x,
    y,
    types,
    *,
    Lx: float,
    y_hi: float,
    R_A: float,
    R_B: float,
    physics: Physics,
    D_cohesion: float,
    nve_steps: int = 0,
    velocities: list[str] | None = None,
    timestep: float,
    thermo_every: int,
    skin: float,
    indenter: str,
) -> tuple[pd.DataFrame, pd.DataFrame | None]:
    """Per-atom table (id, type, x, y, vx, vy, fx, fy) at the end, and the thermo
    trace (step, ke, pe, etotal; totals, not per atom) when ``nve_steps`` > 0.

    ``indenter = "plate"``: the one type-3 atom carries the plate's height (its own
    force is not set here: only the grains' side of the contact is probed)."""
    types = np.asarray(types, dtype=np.int32)
    if indenter == "plate" and np.count_nonzero(types == 3) != 1:
        raise ValueError("run_probe: a plate indenter is exactly one atom of type 3")
    plate_id = int(np.flatnonzero(types == 3)[0]) + 1 if indenter == "plate" else 0
    with tempfile.TemporaryDirectory(prefix="forcechains-probe-") as tmp:
        work = Path(tmp)
        write_data_file(_packing(x, y, types, Lx, y_hi, R_A, R_B, indenter), work / "probe.data")
        text = render_probe(
            R_A,
            R_B,
            physics,
            D_cohesion,
            indenter=indenter,
            indenter_id=plate_id,
            data_file="probe.data",
            forces_dump="forces.dump",
            timestep=timestep,
            nve_steps=nve_steps,
            velocities=velocities,
            thermo_every=thermo_every,
            skin=skin,
        )
        (work / "probe.lmp").write_text(text)
        engine.run("probe.lmp", "log.lammps", cwd=work, label="probe")
        _, atoms = read_atoms_dump(work / "forces.dump")
        thermo = read_thermo(work / "log.lammps") if nve_steps else None
    return atoms, thermo
