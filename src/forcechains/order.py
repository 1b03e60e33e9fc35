"""Scalar packing order: the mean hexatic bond-orientational order |psi_6|.

psi_6,i = (1/6) sum over the 6 nearest neighbours j of exp(6 i theta_ij), theta_ij the
angle of the bond i -> j (minimum image in x). |psi_6| = 1 for every grain of a
perfect triangular lattice, whatever its spacing, and averages to ~0.3-0.5 in a
disordered 2D packing. It measures positional (bond-angle) order and ignores size
disorder that keeps the lattice: the paper's size- vs positional-disorder distinction.
Grains in the first and last row (fewer than 6 neighbours below/above) are excluded.
"""

from __future__ import annotations

import numpy as np

from .periodic import minimum_image


def hexatic(x: np.ndarray, y: np.ndarray, Lx: float, H: float, margin: float = 1.5) -> np.ndarray:
    """|psi_6| of every grain at least ``margin`` from the wall and the indenter."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    inner = np.flatnonzero((y > margin) & (y < H - margin))
    out = np.empty(inner.size)
    for start in range(0, inner.size, 512):
        rows = inner[start : start + 512]
        dx = minimum_image(x[None, :] - x[rows, None], Lx)
        dy = y[None, :] - y[rows, None]
        d2 = dx * dx + dy * dy
        d2[np.arange(rows.size), rows] = np.inf
        nn = np.argpartition(d2, 6, axis=1)[:, :6]
        theta = np.arctan2(np.take_along_axis(dy, nn, 1), np.take_along_axis(dx, nn, 1))
        out[start : start + rows.size] = np.abs(np.exp(6j * theta).mean(axis=1))
    return out


def mean_hexatic(x: np.ndarray, y: np.ndarray, Lx: float, H: float) -> float:
    """Mean |psi_6| over the interior grains (NaN if there are none)."""
    v = hexatic(x, y, Lx, H)
    return float(v.mean()) if v.size else float("nan")
