"""Per-particle stress recomputed from forces, and the stress balance of a packing.

Convention (LAMMPS ``compute stress/atom ... virial``): the per-atom virial of a pair
is split equally, W_i = 1/2 sum_j r_ij (x) f_ij with r_ij = x_i - x_j (minimum image in
x) and f_ij the force on i from j; a bottom-wall contact adds F_wall y_i to W_yy,i (the
wall at y = 0 takes no share), and a contact with the flat plate at height y_p adds
F_plate (y_p - y_i) in full (the plate's atom takes no share either), so both boundary rows
count their contacts in full. A point-row indenter is a pair like any other (half each).
The stress is S_i = -W_i, **tension positive**, and sigma_i = S_i / (pi R_i^2).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .periodic import minimum_image


def virial_stress(
    atoms: pd.DataFrame, pairs: pd.DataFrame, Lx: float, K_rep: float, plate_y: float | None = None
) -> dict[str, np.ndarray]:
    """S_xx, S_yy, S_xy (stress x area, tension positive) of every atom, in ``atoms`` order.

    ``atoms`` has id, type, radius, x, y; ``pairs`` has i, j (ids) and force (signed
    normal force, repulsion positive) for every interacting pair (``readers.read_pairs``),
    indenter pairs included. ``plate_y``: height of the flat plate, if the indenter is one
    (its contacts K_rep (R - (y_p - y))_+ count in full).
    """
    index = pd.Series(np.arange(len(atoms)), index=atoms["id"].to_numpy())
    i = index.loc[pairs["i"].astype(int)].to_numpy()
    j = index.loc[pairs["j"].astype(int)].to_numpy()
    x = atoms["x"].to_numpy()
    y = atoms["y"].to_numpy()
    dx = minimum_image(x[i] - x[j], Lx)
    dy = y[i] - y[j]
    r = np.hypot(dx, dy)
    F = pairs["force"].to_numpy()
    fx, fy = F * dx / r, F * dy / r  # force on i from j (repulsion pushes i away from j)
    S = {k: np.zeros(len(atoms)) for k in ("xx", "yy", "xy")}
    for k, w in (("xx", 0.5 * dx * fx), ("yy", 0.5 * dy * fy), ("xy", 0.5 * dx * fy)):
        np.add.at(S[k], i, -w)
        np.add.at(S[k], j, -w)
    R = atoms["radius"].to_numpy()
    grain = atoms["type"].to_numpy() != 3
    F_wall = np.where(grain, K_rep * np.clip(R - y, 0.0, None), 0.0)
    S["yy"] -= F_wall * y
    if plate_y is not None:
        gap = plate_y - y
        F_plate = np.where(grain, K_rep * np.clip(R - gap, 0.0, None), 0.0)
        S["yy"] -= F_plate * gap
    return S


def stress_balance_residual(S_yy_total: float, pressure: float, Lx: float, height: float) -> float:
    """|sum S_yy / (L_x h) + P| / P over all atoms (grains and indenter points).

    For a static packing between the wall (y = 0) and an indenter at height h that
    pushes with P L_x, the virial theorem gives sum_i S_yy,i = -P L_x h: the mean
    stress over the slab equals minus the applied pressure.
    """
    return abs(S_yy_total / (Lx * height) + pressure) / pressure
