"""Initial packing: bi-disperse discs on a triangular (hex) lattice (docs/model.md).

Geometry. The nearest-neighbour distance is the largest diameter, a = 2 max(R_A, R_B),
so no two discs overlap at the start. Row j sits at y = R_max + j a sqrt(3)/2 and odd
rows are shifted by a/2; the box is periodic in x with width L_x = sites_per_row * a.
The bottom wall is the line y = 0 (the lowest row touches it). The indenter sits at
y = y_top + R_max, touching the top row: either the flat plate, one atom (type 3) that
carries its height (its contact with the grains is a LAMMPS wall at that height, so the
atom's x is irrelevant; it sits at L_x / 2), or a row of point particles (radius 0).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .atomic import write_text_atomic
from .params import System, radii

#: LAMMPS atom types: grains A and B, and the indenter's point particles.
TYPE_A, TYPE_B, TYPE_INDENTER = 1, 2, 3


@dataclass(frozen=True)
class Packing:
    """Initial configuration. Arrays are over grains, then indenter particles."""

    x: np.ndarray
    y: np.ndarray
    type: np.ndarray
    radius: np.ndarray
    Lx: float
    y_indenter: float
    y_box_hi: float
    a: float
    R_A: float
    R_B: float
    #: "plate" (one atom carries the plate's height) or "points" (a row of point particles)
    indenter: str = "points"
    #: mass of each indenter atom: the plate's is the number of sites per row (docs/model.md)
    indenter_mass: float = 1.0

    @property
    def n_grains(self) -> int:
        return int(np.count_nonzero(self.type != TYPE_INDENTER))

    @property
    def n_indenter(self) -> int:
        return int(np.count_nonzero(self.type == TYPE_INDENTER))


def assign_types(n_sites: int, fraction_A: float, seed: int) -> np.ndarray:
    """Types (1 = A, 2 = B) for n_sites sites, exactly round(fraction_A n) of them A,
    placed at random positions drawn from ``seed`` (numpy PCG64, reproducible)."""
    if not 0.0 <= fraction_A <= 1.0:
        raise ValueError(f"fraction_A = {fraction_A!r}: allowed is a number in [0, 1]")
    n_A = int(round(fraction_A * n_sites))
    types = np.full(n_sites, TYPE_B, dtype=np.int32)
    rng = np.random.default_rng(seed)
    types[rng.permutation(n_sites)[:n_A]] = TYPE_A
    return types


def hex_lattice(sites_per_row: int, rows: int, a: float, y0: float) -> tuple[np.ndarray, np.ndarray]:
    """Site positions of a triangular lattice with spacing ``a``, first row at ``y0``."""
    i, j = np.meshgrid(np.arange(sites_per_row), np.arange(rows), indexing="xy")
    x = (i + 0.25 + 0.5 * (j % 2)) * a
    y = y0 + j * a * math.sqrt(3.0) / 2.0
    return x.ravel().astype(float), y.ravel().astype(float)


def build_packing(system: System, D_size: float, seed: int) -> Packing:
    """The docs/model.md initial packing for one case (zero velocities implied)."""
    if system.sites_per_row < 2 or system.rows < 1:
        raise ValueError(
            f"system = {system.sites_per_row} x {system.rows}: allowed are >= 2 sites per row and >= 1 row"
        )
    R_A, R_B = radii(D_size)
    R_max = max(R_A, R_B)
    a = 2.0 * R_max
    xg, yg = hex_lattice(system.sites_per_row, system.rows, a, R_max)
    tg = assign_types(xg.size, system.fraction_A, seed)
    rg = np.where(tg == TYPE_A, R_A, R_B)
    Lx = system.sites_per_row * a
    y_ind = float(yg.max()) + R_max
    if system.indenter == "plate":
        n_ind, mass = 1, float(system.sites_per_row)
    else:
        n_ind, mass = math.ceil(Lx / system.indenter_spacing - 1e-9), 1.0
    # indenter atoms at (k + 1/2) L_x / n: the plate's single atom at L_x / 2
    xi = (np.arange(n_ind) + 0.5) * (Lx / n_ind)
    return Packing(
        x=np.concatenate([xg, xi]),
        y=np.concatenate([yg, np.full(n_ind, y_ind)]),
        type=np.concatenate([tg, np.full(n_ind, TYPE_INDENTER, dtype=np.int32)]),
        radius=np.concatenate([rg, np.zeros(n_ind)]),
        Lx=Lx,
        y_indenter=y_ind,
        # room above the indenter: a weakly damped cohesive packing releases enough energy
        # to throw the indenter up by several d before the load brings it back
        y_box_hi=y_ind + max(2.0 * a, y_ind),
        a=a,
        R_A=R_A,
        R_B=R_B,
        indenter=system.indenter,
        indenter_mass=mass,
    )


def write_data_file(packing: Packing, path: str | Path) -> None:
    """Write a LAMMPS ``atom_style atomic`` data file (2D, unit grain masses; the
    indenter atoms' mass is ``packing.indenter_mass``).

    Positions are written with 17 significant digits so that the lattice is exact.
    """
    n = packing.x.size
    lines = [
        "LAMMPS data file: forcechains initial packing (types 1 = A, 2 = B, 3 = indenter)",
        "",
        f"{n} atoms",
        "3 atom types",
        "",
        f"0.0 {float(packing.Lx)!r} xlo xhi",
        f"0.0 {float(packing.y_box_hi)!r} ylo yhi",
        "-0.5 0.5 zlo zhi",
        "",
        "Masses",
        "",
        "1 1.0",
        "2 1.0",
        f"3 {float(packing.indenter_mass)!r}",
        "",
        "Atoms # atomic",
        "",
    ]
    lines += [f"{k + 1} {packing.type[k]} {packing.x[k]:.17g} {packing.y[k]:.17g} 0.0" for k in range(n)]
    write_text_atomic("\n".join(lines) + "\n", path)


def read_packing(data_file: str | Path, meta_file: str | Path) -> Packing:
    """The packing ``make_packing`` wrote (its data file and geometry JSON)."""
    import json

    meta = json.loads(Path(meta_file).read_text())
    lines = Path(data_file).read_text().splitlines()
    masses = lines[lines.index("Masses") + 2 : lines.index("Masses") + 5]
    body = lines[lines.index("Atoms # atomic") + 2 :]
    rows = np.array([ln.split() for ln in body if ln.strip()], dtype=float)
    kind = rows[:, 1].astype(int)
    y_box_hi = float(next(ln for ln in lines if ln.endswith("ylo yhi")).split()[1])
    radius = np.select([kind == TYPE_A, kind == TYPE_B], [meta["R_A"], meta["R_B"]], 0.0)
    return Packing(
        x=rows[:, 2],
        y=rows[:, 3],
        type=kind,
        radius=radius,
        Lx=meta["Lx"],
        y_indenter=meta["y_indenter"],
        y_box_hi=y_box_hi,
        a=meta["a"],
        R_A=meta["R_A"],
        R_B=meta["R_B"],
        indenter=meta["indenter"],
        indenter_mass=float(masses[2].split()[1]),
    )


def make_packing(system: System, case, data_file: str | Path, meta_file: str | Path) -> None:
    """Write the initial LAMMPS data file and a JSON of its geometry for ``case``
    (its D_size and seed; a :class:`params.Case`)."""
    import json

    packing = build_packing(system, case.D_size, case.seed)
    write_data_file(packing, data_file)
    meta = {
        "Lx": packing.Lx,
        "a": packing.a,
        "R_A": packing.R_A,
        "R_B": packing.R_B,
        "y_indenter": packing.y_indenter,
        "n_grains": packing.n_grains,
        "n_indenter": packing.n_indenter,
        "indenter": packing.indenter,
    }
    write_text_atomic(json.dumps(meta, indent=1), meta_file)
