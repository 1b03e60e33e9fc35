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
"""

from __future__ import annotations

import numpy as np

from .periodic import minimum_image


def bond_order(x: np.ndarray, y: np.ndarray, Lx: float, H: float, wall_gap: float = 1.5) -> np.ndarray:
    """Complex psi_6,i of every grain at least ``wall_gap`` from the wall and the indenter."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    inner = np.flatnonzero((y > wall_gap) & (y < H - wall_gap))
    out = np.empty(inner.size, complex)
    for start in range(0, inner.size, 512):
        rows = inner[start : start + 512]
        dx = minimum_image(x[None, :] - x[rows, None], Lx)
        dy = y[None, :] - y[rows, None]
        d2 = dx * dx + dy * dy
        d2[np.arange(rows.size), rows] = np.inf
        nn = np.argpartition(d2, 6, axis=1)[:, :6]
        theta = np.arctan2(np.take_along_axis(dy, nn, 1), np.take_along_axis(dx, nn, 1))
        out[start : start + rows.size] = np.exp(6j * theta).mean(axis=1)
    return out


def hexatic(x: np.ndarray, y: np.ndarray, Lx: float, H: float, wall_gap: float = 1.5) -> np.ndarray:
    """|psi_6,i| of every grain at least ``wall_gap`` from the wall and the indenter."""
    return np.abs(bond_order(x, y, Lx, H, wall_gap))


def mean_hexatic(x: np.ndarray, y: np.ndarray, Lx: float, H: float) -> float:
    """Local order: mean |psi_6,i| over the interior grains (NaN if there are none)."""
    v = hexatic(x, y, Lx, H)
    return float(v.mean()) if v.size else float("nan")


def order_parameters(x: np.ndarray, y: np.ndarray, Lx: float, H: float) -> tuple[float, float]:
    """(local mean |psi_6,i|, global |mean psi_6,i|) over the interior grains (NaN, NaN if
    there are none). The local value is ``mean_hexatic``'s, bit for bit."""
    psi = bond_order(x, y, Lx, H)
    if not psi.size:
        return float("nan"), float("nan")
    return float(np.abs(psi).mean()), float(np.abs(psi.mean()))
