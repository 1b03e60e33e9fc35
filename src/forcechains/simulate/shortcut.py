"""The perfect lattice (D_size = 0) needs no dynamics: its equilibrium follows from symmetry.

With all radii equal (R = a/2) the start is a triangular lattice of touching discs. Under
the load every lattice column carries F = P a (gravity-free), the periodic box keeps the
horizontal neighbours at distance a = r_rep (force 0, the kink of the law, for any
D_cohesion), and by the mirror symmetry of every grain's neighbourhood no grain moves in x.
So the equilibrium is rows at uniform spacing h, found from the vertical balance of one
grain on its two lower neighbours,

    2 f h / d = F,   f = K_rep (a - d),   d = sqrt((a/2)^2 + h^2),

the bottom row at y_0 = R - F / K_rep (wall force K_rep (R - y_0) = F), and the indenter at
the height Delta above the top row where it pushes each top grain with F. For the flat plate
Delta = R - F / K_rep, like the wall. For a point row it solves
sum_k K_rep (R - d_k)_+ Delta / d_k = F, d_k = sqrt(o_k^2 + Delta^2), o_k the x offsets of
the points; that holds when every top grain sees the same offsets (true for spacing 0.1 and
a = 1); otherwise :func:`lattice_equilibrium` returns None and the case runs in full.
LAMMPS then evaluates forces and stresses at these positions (``run 0``); tests prove the
result equal to the full damped run (tests/test_shortcut.py, tests/test_plate.py).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from ..model.lattice import TYPE_INDENTER, Packing
from ..model.params import Physics


def _bisect(f, lo: float, hi: float, iters: int = 200) -> float:
    """Root of a decreasing f on [lo, hi] with f(lo) > 0 > f(hi)."""
    if not (f(lo) > 0.0 > f(hi)):
        raise ValueError("lattice_equilibrium: root not bracketed")
    for _ in range(iters):
        mid = 0.5 * (lo + hi)
        if f(mid) > 0.0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def row_spacing(a: float, K_rep: float, F: float) -> float:
    """Row spacing h of the loaded lattice: 2 K_rep (a - d) h / d = F, d = sqrt(a^2/4 + h^2)."""

    def balance(h: float) -> float:
        d = math.hypot(0.5 * a, h)
        return 2.0 * K_rep * (a - d) * h / d - F

    h0 = a * math.sqrt(3.0) / 2.0
    return _bisect(balance, 0.9 * h0, h0)


def indenter_gap(offsets: np.ndarray, R: float, K_rep: float, F: float) -> float:
    """Height Delta of the indenter row above a grain centre at which the points at x
    offsets ``offsets`` push the grain down with F."""

    def balance(delta: float) -> float:
        d = np.hypot(offsets, delta)
        return float(np.sum(K_rep * np.clip(R - d, 0.0, None) * delta / d)) - F

    return _bisect(balance, 0.5 * R, R)


def lattice_equilibrium(packing: Packing, physics: Physics, tol: float = 1e-9) -> Packing | None:
    """The equilibrium positions of a monodisperse lattice packing, or None when the
    packing lacks the symmetry (bidisperse radii, or top grains seeing different
    indenter points; a plate is the same for every grain), or an amorphous start."""
    if packing.R_A != packing.R_B or packing.start != "lattice":
        return None
    a, R, K = packing.a, packing.R_A, physics.K_rep
    grain = packing.type != TYPE_INDENTER
    xg, yg = packing.x[grain], packing.y[grain]
    h0 = a * math.sqrt(3.0) / 2.0
    row = np.rint((yg - R) / h0).astype(int)
    if not np.allclose(yg, R + row * h0, atol=tol, rtol=0.0) or row.max() < 1:
        return None
    F = physics.pressure * a
    h = row_spacing(a, K, F)
    y0 = R - F / K
    top = row == row.max()
    y_new = packing.y.copy()
    y_new[grain] = y0 + row * h
    y_top = y0 + row.max() * h
    if packing.indenter == "plate":
        y_new[~grain] = y_top + R - F / K
        return replace(packing, y=y_new, y_indenter=float(y_top + R - F / K))
    xi = packing.x[~grain]
    patterns = []
    for x in xg[top]:
        o = (xi - x + 0.5 * packing.Lx) % packing.Lx - 0.5 * packing.Lx
        patterns.append(np.sort(np.round(np.abs(o[np.abs(o) < R]), 9)))
    if any(p.shape != patterns[0].shape or not np.array_equal(p, patterns[0]) for p in patterns):
        return None
    near = xi - xg[top][0]
    near = (near + 0.5 * packing.Lx) % packing.Lx - 0.5 * packing.Lx
    delta = indenter_gap(near[np.abs(near) < R], R, K, F)
    y_new[~grain] = y_top + delta
    return replace(packing, y=y_new, y_indenter=float(y_top + delta))
