"""Contact number of the mechanically stable grains (observable ``contact_number``).

A contact is a grain pair whose normal force is nonzero beyond round-off
(|F| > ``chains.ZERO_FORCE`` times the largest |F|, the pair population of the chains):
without cohesion the pairs that overlap (F > 0 exactly when r < r_rep = R_i + R_j), with
it also the pairs held by the attractive branch (r_rep < r < r_cut), which constrain a grain
as a contact does. A grain touching a boundary, the bottom wall (y < R) or the indenter's
plane (y_I - y < R), has one contact with each.

Rattlers: a frictionless disc in 2D needs at least d + 1 = 3 contacts to be held in place.
Grains with fewer are removed, their contacts leave their partners' counts, and the removal
is repeated until every grain left has 3 or more (the boundaries are never removed).

    z_i = grain-grain contacts of i among the grains left + boundary contacts of i
    Z   = mean z_i over the grains left   (NaN if none is left)

Maxwell counting: a packing held by the load has at least as many contacts as degrees of
freedom, C_gg + C_b >= 2 N_left, so Z = (2 C_gg + C_b) / N_left >= 4 - C_b / N_left (the
isostatic value of frictionless discs, 2d = 4, less the boundary's share).
"""

from __future__ import annotations

import numpy as np

from .chains import ZERO_FORCE

#: Fewest contacts that hold a frictionless disc in 2D (d + 1).
MIN_CONTACTS = 3


def contacts(
    ids: np.ndarray,
    radius: np.ndarray,
    y: np.ndarray,
    y_indenter: float,
    pair_i: np.ndarray,
    pair_j: np.ndarray,
    force: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(a, b, boundary): row indices of the grains of each contact pair, and each grain's
    number of boundary contacts (0, 1 or 2)."""
    ids = np.asarray(ids)
    force = np.abs(np.asarray(force))
    row = {int(i): k for k, i in enumerate(ids)}
    touching = force > ZERO_FORCE * force.max(initial=0.0)
    a = np.array([row[int(i)] for i in np.asarray(pair_i)[touching]], dtype=int)
    b = np.array([row[int(j)] for j in np.asarray(pair_j)[touching]], dtype=int)
    y, radius = np.asarray(y), np.asarray(radius)
    boundary = (y < radius).astype(int) + (y_indenter - y < radius).astype(int)
    return a, b, boundary


def contact_number(
    ids: np.ndarray,
    radius: np.ndarray,
    y: np.ndarray,
    y_indenter: float,
    pair_i: np.ndarray,
    pair_j: np.ndarray,
    force: np.ndarray,
) -> tuple[float, float]:
    """(Z, rattler fraction): the mean contact number of the grains left once rattlers are
    removed iteratively (module docstring), and the fraction of grains removed."""
    n = len(ids)
    a, b, boundary = contacts(ids, radius, y, y_indenter, pair_i, pair_j, force)
    left = np.ones(n, dtype=bool)
    while True:
        both = left[a] & left[b]
        z = boundary + np.bincount(a[both], minlength=n) + np.bincount(b[both], minlength=n)
        rattlers = left & (z < MIN_CONTACTS)
        if not rattlers.any():
            break
        left &= ~rattlers
    kept = int(left.sum())
    Z = float(z[left].mean()) if kept else np.nan
    return Z, (n - kept) / n if n else np.nan
