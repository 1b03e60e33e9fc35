"""Scalar packing order: the hexatic bond-orientational order psi_6, local and global.

psi_6,i = (1/6) sum over the 6 nearest neighbours j of exp(6 i theta_ij), theta_ij the
angle of the bond i -> j (minimum image in x). Two readings (docs/model.md, "Packing order"):

- local |psi_6| = mean over grains of |psi_6,i|: how triangular each grain's neighbourhood
  is. 1 for every grain of a perfect triangular lattice, whatever its spacing; about 0.37 for
  uniform random points, about 0.67 for an amorphous packing of the two radii at D_size 1.
- global |<psi_6>| = |mean over grains of psi_6,i|: whether the neighbourhoods share one
  orientation, the orientational order of the whole packing. 1 for a perfect lattice; near 0
  for a packing of randomly oriented crystallites or an amorphous one (of order
  1/sqrt(grains) from the finite sample alone), even where each neighbourhood is triangular.

Both measure positional (bond-angle) order and ignore size disorder that keeps the lattice:
the paper's size- vs positional-disorder distinction. Grains within ``wall_gap`` of the wall
or the indenter (fewer than 6 neighbours below/above) are excluded.

psi_6,i is freud's ``order.Hexatic(k=6)`` over the 6 nearest neighbours that an AABB tree
(``locality.AABBQuery``) finds, in single precision (float32 positions, complex64 psi_6).
freud's queries refuse a box that is not periodic in every direction, so the box is periodic
in y too but taller than twice the packing plus Lx: every grain is then nearer than any
image across y, and the neighbours are those of the slab, periodic in x only.
"""

from __future__ import annotations

import freud
import numpy as np

#: Neighbours of a grain in psi_6.
NEIGHBOURS = 6


def slab_box(x: np.ndarray, y: np.ndarray, Lx: float) -> tuple[freud.box.Box, np.ndarray]:
    """freud's box and points for grains at (x, y) in a slab periodic in x (width ``Lx``) and
    bounded in y: x wrapped and centred, y centred, the box periodic in y but of height
    2 (y_max - y_min) + Lx, so that no bond reaches an image across y."""
    lo, hi = float(y.min()), float(y.max())
    box = freud.box.Box(Lx, 2 * (hi - lo) + Lx, is2D=True)  # pragma: no mutate: freudbox
    # pragma: no mutate start, wrap
    points = np.column_stack([x - Lx * np.floor(x / Lx) - Lx / 2, y - (lo + hi) / 2, np.zeros_like(x)])
    # pragma: no mutate end
    return box, points


def bond_order(x: np.ndarray, y: np.ndarray, Lx: float, H: float, wall_gap: float = 1.5) -> np.ndarray:
    """Complex psi_6,i of every grain at least ``wall_gap`` from the wall and the indenter."""
    x = np.asarray(x, float)  # pragma: no mutate: dtype
    y = np.asarray(y, float)  # pragma: no mutate: dtype
    inner = (y > wall_gap) & (y < H - wall_gap)
    if not inner.any():
        return np.empty(0, complex)
    if x.size <= NEIGHBOURS:
        raise ValueError(f"psi_6 needs more than {NEIGHBOURS} grains, got {x.size}")
    box, points = slab_box(x, y, Lx)
    hexatic = freud.order.Hexatic(k=NEIGHBOURS)
    query = freud.locality.AABBQuery(box, points)
    nlist = query.query(points, {"num_neighbors": NEIGHBOURS, "exclude_ii": True}).toNeighborList()
    hexatic.compute(query, neighbors=nlist)  # pragma: no mutate: freudnn
    farthest = float(nlist.distances.max())
    if farthest >= Lx / 2:
        raise ValueError(
            f"Lx = {Lx}: a grain's {NEIGHBOURS}th neighbour is {farthest:.3g} away, at least Lx / 2, "
            "so one neighbour could count twice (through the periodic boundary); allowed is Lx "
            f"above {2 * farthest:.3g}"
        )
    return hexatic.particle_order[inner].astype(complex)


def hexatic(x: np.ndarray, y: np.ndarray, Lx: float, H: float, wall_gap: float = 1.5) -> np.ndarray:
    """|psi_6,i| of every grain at least ``wall_gap`` from the wall and the indenter."""
    return np.abs(bond_order(x, y, Lx, H, wall_gap))


def mean_hexatic(x: np.ndarray, y: np.ndarray, Lx: float, H: float) -> float:
    """Local order: mean |psi_6,i| over the interior grains (NaN if there are none)."""
    v = hexatic(x, y, Lx, H)
    return float(v.mean()) if v.size else float("nan")  # pragma: no mutate: nan


def order_parameters(x: np.ndarray, y: np.ndarray, Lx: float, H: float) -> tuple[float, float]:
    """(local mean |psi_6,i|, global |mean psi_6,i|) over the interior grains (NaN, NaN if
    there are none). The local value is ``mean_hexatic``'s, bit for bit."""
    psi = bond_order(x, y, Lx, H)
    if not psi.size:
        return float("nan"), float("nan")  # pragma: no mutate: nan
    return float(np.abs(psi).mean()), float(np.abs(psi.mean()))
