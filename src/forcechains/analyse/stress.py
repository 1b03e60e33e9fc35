"""Per-particle stress recomputed from forces, and the stress balance of a packing.

Convention (LAMMPS ``compute stress/atom ... virial``): the per-atom virial of a pair
is split equally, W_i = 1/2 sum_j r_ij (x) f_ij with r_ij = x_i - x_j (minimum image in
x) and f_ij the force on i from j; a bottom-wall contact adds F_wall y_i to W_yy,i (the
wall at y = 0 takes no share), and a contact with the flat plate at height y_p adds
F_plate (y_p - y_i) in full (the plate's atom takes no share either), so both boundary rows
count their contacts in full. A point-row indenter is a pair like any other (half each).
The stress is S_i = -W_i, **tension positive**, and sigma_i = S_i / (pi R_i^2).

Split (``split``, docs/model.md). ``half`` is the model: the ½–½ split of the per-atom
virial, what LAMMPS' ``stress/atom`` gives. ``branch`` is the Love–Weber reading beside it:
grain i's branch vector runs from its centre to the contact point, a fraction
R_i / (R_i + R_j) of r_ij, so i takes that share of the pair's r_ij (x) f_ij and j the rest
(a point of the indenter row, radius 0, leaves its grain the whole contact). Wall and plate
contacts count in full for the grain under both. The split moves stress between the two
grains of a pair and never changes a sum over all atoms (the total virial).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .periodic import minimum_image

#: SPLITS: how a pair's r (x) f is shared between its two atoms; the first is the model's.
SPLITS = ("half", "branch")


def branch_shares(R_i: np.ndarray, R_j: np.ndarray) -> np.ndarray:
    """Share R_i / (R_i + R_j) of each pair's r (x) f that atom i takes under the branch split
    (exactly ½ for equal radii)."""
    R_i, R_j = np.asarray(R_i), np.asarray(R_j)
    return R_i / (R_i + R_j)


def add_branch_shift(S: np.ndarray, i: np.ndarray, j: np.ndarray, share_i: np.ndarray, w: np.ndarray) -> None:
    """Turn the ½–½ split of the pair terms ``w`` (one component of r_ij (x) f_ij per pair,
    i and j row indices into ``S``) into the shares share_i, 1 - share_i: in place, on a
    stress x area S (tension positive, S = -W). The shifts of a pair cancel."""
    shift = (np.asarray(share_i) - 0.5) * np.asarray(w)
    np.add.at(S, i, -shift)
    np.add.at(S, j, shift)


def virial_stress(
    atoms: pd.DataFrame,
    pairs: pd.DataFrame,
    Lx: float,
    K_rep: float,
    plate_y: float | None = None,
    split: str = "half",
) -> dict[str, np.ndarray]:
    """S_xx, S_yy, S_xy (stress x area, tension positive) of every atom, in ``atoms`` order.

    ``atoms`` has id, type, radius, x, y; ``pairs`` has i, j (ids) and force (signed
    normal force, repulsion positive) for every interacting pair (``readers.read_pairs``),
    indenter pairs included. ``plate_y``: height of the flat plate, if the indenter is one
    (its contacts K_rep (R - (y_p - y))_+ count in full). ``split``: one of SPLITS (module
    docstring).
    """
    if split not in SPLITS:
        raise ValueError(f"split = {split!r}: allowed are {list(SPLITS)}")
    index = pd.Series(np.arange(len(atoms)), index=atoms["id"].to_numpy())
    i = index.loc[pairs["i"]].to_numpy()
    j = index.loc[pairs["j"]].to_numpy()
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
    if split == "branch":
        share = branch_shares(R[i], R[j])
        for k, w in (("xx", dx * fx), ("yy", dy * fy), ("xy", dx * fy)):
            add_branch_shift(S[k], i, j, share, w)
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


def resplit_sigma_yy(
    ids: np.ndarray,
    radius: np.ndarray,
    x: np.ndarray,
    y: np.ndarray,
    sigma_yy: np.ndarray,
    pair_i: np.ndarray,
    pair_j: np.ndarray,
    force: np.ndarray,
    Lx: float,
    split: str,
) -> np.ndarray:
    """sigma_yy of every grain of a state (``state.nc``: LAMMPS sign, the model's ½–½ split)
    under ``split``, from the state's own positions and grain-grain pair forces.

    Only grain-grain pairs change between the splits (wall and plate contacts count in full
    under both), and the state holds all of them, so the state's sigma_yy plus each pair's
    shift is the other split exactly. Under a point-row indenter, whose pairs the state does
    not hold, the grain-point contacts keep the ½–½ split.
    """
    if split not in SPLITS:
        raise ValueError(f"split = {split!r}: allowed are {list(SPLITS)}")
    sigma_yy = np.asarray(sigma_yy)
    if split == "half":
        return sigma_yy
    index = pd.Series(np.arange(len(ids)), index=np.asarray(ids))
    i = index.loc[np.asarray(pair_i)].to_numpy()
    j = index.loc[np.asarray(pair_j)].to_numpy()
    x, y, R = (np.asarray(a) for a in (x, y, radius))
    dx = minimum_image(x[i] - x[j], Lx)
    dy = y[i] - y[j]
    fy = np.asarray(force) * dy / np.hypot(dx, dy)
    area = np.pi * R**2
    S = sigma_yy * area
    add_branch_shift(S, i, j, branch_shares(R[i], R[j]), dy * fy)
    return S / area
