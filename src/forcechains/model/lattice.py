"""Initial packing: bi-disperse discs on a triangular (hex) lattice (docs/model.md), or the
same discs at random non-overlapping positions (the amorphous reference, ``system.start``).

Geometry. The nearest-neighbour distance is the largest diameter, a = 2 max(R_A, R_B),
so no two discs overlap at the start. Row j sits at y = R_max + j a sqrt(3)/2 and odd
rows are shifted by a/2; the box is periodic in x with width L_x = sites_per_row * a.
The bottom wall is the line y = 0 (the lowest row touches it). The indenter sits at
y = y_top + R_max, touching the top row: either the flat plate, one atom (type 3) that
carries its height (its contact with the grains is a LAMMPS wall at that height, so the
atom's x is irrelevant; it sits at L_x / 2), or a row of point particles (radius 0).

Amorphous start (``system.start: amorphous``, the disorder reference of docs/model.md,
"Packing order"). The same grains as the lattice case of that seed (the same N, radii and
A/B counts, types drawn by ``assign_types``), the same box width L_x, wall, indenter model
and mass; only the positions differ. They come from random sequential addition (RSA):
candidate centres drawn uniformly, each kept only if it overlaps no grain placed before,
the larger grains first, in a slab of height H = (total grain area) / (AMORPHOUS_FILL L_x)
(every grain inside it: R_i <= y_i <= H - R_i). The fill fraction 0.5 lies below RSA's
saturation (about 0.547 for equal discs): placement takes under a second at 10,000 discs
(0.53 takes 2 s); the load compacts the slab to the jammed fraction (~0.84). The indenter touches the
highest grain, as it touches the top row of the lattice. Zero velocities, as every start.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..infra.atomic import write_text_atomic
from .params import System, radii

#: LAMMPS atom types: grains A and B, and the indenter's point particles.
TYPE_A, TYPE_B, TYPE_INDENTER = 1, 2, 3

#: Packing fraction of the slab the amorphous start fills (grain area / (L_x H)).
AMORPHOUS_FILL = 0.5
#: Second entropy word of the amorphous positions' random stream (the first is the seed):
#: the A/B assignment keeps the lattice's stream, the positions draw from their own.
POSITION_STREAM = 1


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
    indenter: str
    #: "lattice" (the paper's start) or "amorphous" (random positions, the order reference);
    #: None for a hand-built geometry that is neither (a probe's)
    start: str | None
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
    types = np.full(n_sites, TYPE_B, dtype=np.int32)  # pragma: no mutate: dtype
    rng = np.random.default_rng(seed)
    types[rng.permutation(n_sites)[:n_A]] = TYPE_A
    return types


def hex_lattice(sites_per_row: int, rows: int, a: float, y0: float) -> tuple[np.ndarray, np.ndarray]:
    """Site positions of a triangular lattice with spacing ``a``, first row at ``y0``."""
    i, j = np.meshgrid(np.arange(sites_per_row), np.arange(rows), indexing="xy")  # pragma: no mutate: default
    x = (i + 0.25 + 0.5 * (j % 2)) * a
    y = y0 + j * a * math.sqrt(3.0) / 2.0
    return x.ravel().astype(float), y.ravel().astype(float)  # pragma: no mutate: dtype


def random_sequential_addition(radius: np.ndarray, Lx: float, H: float, seed: int,
    batch: int = 2048, max_batches: int = 20_000  # pragma: no mutate: budget
) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Centres (x, y) of discs of ``radius`` placed by random sequential addition in the slab
    0 <= x < Lx (periodic) by 0 <= y <= H, every disc inside it and overlapping none placed
    before (touching counts as overlap, so every gap is positive); larger discs first (then
    by index). Reproducible from ``seed``.

    Candidates are drawn in batches: each is tested against the discs placed so far (k-d
    trees, periodic in x) and against the batch's earlier accepted candidates, in the order
    drawn, so the result is that of placing one candidate at a time."""
    from scipy.spatial import cKDTree

    radius = np.asarray(radius, float)  # pragma: no mutate: dtype
    n = radius.size
    x, y = np.full(n, np.nan), np.full(n, np.nan)
    if n == 0:
        return x, y
    if 2.0 * radius.max() > H or 2.0 * radius.max() >= Lx / 2:
        raise ValueError(f"slab {Lx} x {H} is too small for discs of radius {radius.max()}")
    rng = np.random.default_rng([seed, POSITION_STREAM])
    box = [Lx, 3.0 * H + 1.0]  # pragma: no mutate: box; periodic in x only: no disc sees an image in y
    batches = 0  # pragma: no mutate: budget
    for R in sorted(set(radius.tolist()), reverse=True):
        todo = np.flatnonzero(radius == R)  # this radius' discs, by index
        done = 0
        while done < todo.size:
            batches += 1  # pragma: no mutate: budget
            if batches > max_batches:  # pragma: no mutate: budget
                raise RuntimeError(
                    f"random sequential addition: {int(np.isfinite(x).sum())} of {n} discs placed after "
                    f"{max_batches} batches of {batch}; lower the fill fraction"
                )
            c = np.c_[rng.uniform(0.0, Lx, batch), rng.uniform(R, H - R, batch)]
            free = np.ones(batch, bool)
            placed = np.isfinite(x)
            for Rp in set(radius[placed].tolist()):  # overlap with each placed radius class
                sel = placed & (radius == Rp)
                tree = cKDTree(np.c_[x[sel], y[sel]], boxsize=box)
                free &= tree.query_ball_point(c, R + Rp, return_length=True) == 0
            c = c[free]
            # the batch's own conflicts: a candidate is kept unless an earlier kept one overlaps it
            # pragma: no mutate start, pairs
            pairs = cKDTree(c, boxsize=box).query_pairs(2.0 * R, output_type="ndarray")
            # pragma: no mutate end
            earlier: dict[int, list[int]] = {}
            for i, j in pairs:
                earlier.setdefault(int(max(i, j)), []).append(int(min(i, j)))
            kept: list[int] = []
            is_kept = np.zeros(len(c), bool)  # pragma: no mutate: dtype
            for j in range(len(c)):
                if done + len(kept) == todo.size:
                    break
                if not any(is_kept[i] for i in earlier.get(j, ())):
                    kept.append(j)
                    is_kept[j] = True
            idx = todo[done : done + len(kept)]
            x[idx], y[idx] = c[kept, 0], c[kept, 1]
            done += len(kept)
    return x, y


def _indenter(system: System, Lx: float, y_ind: float) -> tuple[np.ndarray, np.ndarray, float]:
    """Indenter atoms (x, y) at height ``y_ind`` and their mass: the plate's single atom at
    L_x / 2 with mass sites_per_row, or point particles at (k + 1/2) L_x / n of unit mass."""
    if system.indenter == "plate":
        n_ind, mass = 1, float(system.sites_per_row)
    else:
        n_ind, mass = math.ceil(Lx / system.indenter_spacing - 1e-9), 1.0
    return (np.arange(n_ind) + 0.5) * (Lx / n_ind), np.full(n_ind, y_ind), mass


def build_packing(system: System, D_size: float, seed: int) -> Packing:
    """The docs/model.md initial packing for one case (zero velocities implied): the lattice,
    or with ``system.start = "amorphous"`` the same grains at random positions."""
    if system.sites_per_row < 2 or system.rows < 1:
        raise ValueError(
            f"system = {system.sites_per_row} x {system.rows}: allowed are >= 2 sites per row and >= 1 row"
        )
    start = system.start
    R_A, R_B = radii(D_size)
    R_max = max(R_A, R_B)
    a = 2.0 * R_max
    Lx = system.sites_per_row * a
    tg = assign_types(system.n_grains, system.fraction_A, seed)
    rg = np.where(tg == TYPE_A, R_A, R_B)
    if start == "lattice":
        xg, yg = hex_lattice(system.sites_per_row, system.rows, a, R_max)
        y_ind = float(yg.max()) + R_max
    else:
        H = float(np.sum(np.pi * rg**2)) / (AMORPHOUS_FILL * Lx)
        xg, yg = random_sequential_addition(rg, Lx, H, seed)
        y_ind = float(np.max(yg + rg))
    xi, yi, mass = _indenter(system, Lx, y_ind)
    return Packing(
        x=np.concatenate([xg, xi]),
        y=np.concatenate([yg, yi]),
        type=np.concatenate(
            [tg, np.full(xi.size, TYPE_INDENTER, dtype=np.int32)]  # pragma: no mutate: dtype
        ),
        radius=np.concatenate([rg, np.zeros(xi.size)]),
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
        start=start,
    )


def write_data_file(packing: Packing, path: str | Path) -> None:
    """Write a LAMMPS ``atom_style atomic`` data file (2D, unit grain masses; the
    indenter atoms' mass is ``packing.indenter_mass``).

    Positions are written with 17 significant digits so that the lattice is exact. The
    atoms are listed by type (A, B, indenter; by id within a type), each with its id
    (``k + 1`` for ``packing`` index ``k``): LAMMPS keeps this order (the compression turns
    its spatial sort off), so a fix that acts on one grain class loops over a contiguous
    run of atoms instead of branching at random (issue 26: 0.64-0.69x the cohesionless loop
    time at 10,000 discs, docs/benchmarks/archive/atom_order.md).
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
    order = np.argsort(packing.type, kind="stable")  # pragma: no mutate: case
    lines += [f"{k + 1} {packing.type[k]} {packing.x[k]:.17g} {packing.y[k]:.17g} 0.0" for k in order]
    write_text_atomic("\n".join(lines) + "\n", path)


def read_packing(data_file: str | Path, meta_file: str | Path) -> Packing:
    """The packing ``make_packing`` wrote (its data file and geometry JSON)."""
    import json

    meta = json.loads(Path(meta_file).read_text())
    lines = Path(data_file).read_text().splitlines()
    masses = lines[lines.index("Masses") + 2 : lines.index("Masses") + 5]  # pragma: no mutate: slice
    body = lines[lines.index("Atoms # atomic") + 2 :]
    rows = np.array([ln.split() for ln in body if ln.strip()], dtype=float)
    # pragma: no mutate start, order
    rows = rows[np.argsort(rows[:, 0], kind="stable")]  # by id: the file lists them by type
    # pragma: no mutate end
    kind = rows[:, 1].astype(int)
    y_box_hi = float(next(ln for ln in lines if ln.endswith("ylo yhi")).split()[1])
    # pragma: no mutate start, default
    radius = np.select([kind == TYPE_A, kind == TYPE_B], [meta["R_A"], meta["R_B"]], 0.0)
    # pragma: no mutate end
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
        start=meta["start"],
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
        "start": packing.start,
    }
    write_text_atomic(json.dumps(meta, indent=1), meta_file)  # pragma: no mutate: format
