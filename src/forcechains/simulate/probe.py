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
from .lammps_input import interaction_law, render_probe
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
    pair_library: str | None = None,
) -> tuple[pd.DataFrame, pd.DataFrame | None]:
    """Per-atom table (id, type, x, y, vx, vy, fx, fy) at the end, and the thermo
    trace (step, ke, pe, etotal; totals, not per atom) when ``nve_steps`` > 0.

    ``indenter = "plate"``: the one type-3 atom carries the plate's height (its own
    force is not set here: only the grains' side of the contact is probed). ``pair_library``:
    the ``linear/cohesive`` plugin for cohesive laws (``lammps_input.interaction_context``)."""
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
            pair_library=pair_library,
        )
        (work / "probe.lmp").write_text(text)
        engine.run("probe.lmp", "log.lammps", cwd=work, label="probe")
        _, atoms = read_atoms_dump(work / "forces.dump")
        thermo = read_thermo(work / "log.lammps") if nve_steps else None
    return atoms, thermo


def pair_law(
    pairs: list[tuple[int, int, float]],
    *,
    R_A: float,
    R_B: float,
    physics: Physics,
    D_cohesion: float,
    pair_library: str | None = None,
) -> pd.DataFrame:
    """The law as LAMMPS evaluates it on isolated pairs: for each (type i, type j, r) a pair
    of grains at distance r along x, far from every other pair (``run 0``).

    Returns one row per pair within its cutoff, in the order given: i, j, distance (LAMMPS'
    own, from the coordinates), force (``compute pair/local``, repulsion positive), energy,
    and fx (the per-atom force on the pair's second grain, along +x: the loop's result)."""
    with tempfile.TemporaryDirectory(prefix="forcechains-pairs-") as tmp:
        work = Path(tmp)
        y = [3.0 * (k + 1) for k in range(len(pairs))]
        lines = [
            f"{2 * k + 1} {i} 5.0 {y[k]!r} 0.0\n{2 * k + 2} {j} {5.0 + r!r} {y[k]!r} 0.0\n"
            for k, (i, j, r) in enumerate(pairs)
        ]
        top = 3.0 * (len(pairs) + 2)
        (work / "pairs.data").write_text(
            f"isolated pairs\n\n{2 * len(pairs)} atoms\n3 atom types\n\n0 20 xlo xhi\n0 {top} ylo yhi\n"
            "-0.5 0.5 zlo zhi\n\nMasses\n\n1 1\n2 1\n3 1\n\nAtoms # atomic\n\n" + "".join(lines)
        )
        law = "\n".join(interaction_law(R_A, R_B, physics, D_cohesion, pair_library))
        (work / "pairs.lmp").write_text(
            "units lj\ndimension 2\nboundary p p p\natom_style atomic\natom_modify map array\n"
            f"read_data pairs.data\n{law}\nneighbor 0.3 bin\n"
            "compute pl all pair/local dist eng force\ncompute pa all property/local patom1 patom2\n"
            "run 0\nwrite_dump all local pairs.dump c_pa[1] c_pa[2] c_pl[1] c_pl[2] c_pl[3] "
            "modify format float %.17g\n"
            "write_dump all custom atoms.dump id type fx modify format float %.17g sort id\n"
        )
        engine.run("pairs.lmp", "log.lammps", cwd=work, label="pair law")
        local = pd.read_csv(
            work / "pairs.dump",
            sep=r"\s+",
            skiprows=9,
            header=None,
            names=["a", "b", "distance", "energy", "force"],
        )
        _, atoms = read_atoms_dump(work / "atoms.dump")
    fx = atoms.set_index("id")["fx"]
    local["k"] = (np.minimum(local["a"], local["b"]) - 1) // 2
    local = local.sort_values("k")
    types = np.asarray(pairs, dtype=object)[local["k"].to_numpy()]
    return pd.DataFrame(
        {
            "i": types[:, 0].astype(int),
            "j": types[:, 1].astype(int),
            "distance": local["distance"].to_numpy(),
            "force": local["force"].to_numpy(),
            "energy": local["energy"].to_numpy(),
            "fx": fx.loc[2 * local["k"].to_numpy() + 2].to_numpy(),
        }
    )
