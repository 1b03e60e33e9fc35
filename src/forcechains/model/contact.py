"""The piecewise-linear contact law of the paper, eq. (2.1), as docs/model.md reads it.

F(r) is the normal force between two discs at centre distance r, **positive =
repulsive**. r_rep = R_i + R_j, r_cut = r_rep (1 + delta), r_mid = (r_rep + r_cut)/2,
K_att = D_cohesion K_rep:

    r <= r_rep          F = K_rep (r_rep - r)
    r_rep < r <= r_mid  F = -K_att (r - r_rep)
    r_mid < r <= r_cut  F = -K_att (r_cut - r)
    r > r_cut           F = 0

Walls and indenter: R_i = 0 (so r_rep = R_j) and K_att = 0.

The same law is an exact sum of three ramps c (r0 - r)_+ (docs/model.md), which is how the
LAMMPS input builds it from ``harmonic/cut`` terms (E = k (rc - r)^2, so k = c/2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike


@dataclass(frozen=True)
class Ramp:
    """One term c (r0 - r)_+ of the force; energy c/2 (r0 - r)_+^2."""

    coefficient: float
    r0: float


def distances(R_i: float, R_j: float, delta: float) -> tuple[float, float, float]:
    """(r_rep, r_mid, r_cut) for a pair of radii and cohesive range delta."""
    r_rep = R_i + R_j
    r_cut = r_rep * (1.0 + delta)
    return r_rep, 0.5 * (r_rep + r_cut), r_cut


def force(r: ArrayLike, R_i: float, R_j: float, K_rep: float, K_att: float, delta: float) -> np.ndarray:
    """Normal force F(r), repulsion positive (paper eq. 2.1, docs/model.md reading)."""
    r = np.asarray(r, dtype=float)  # pragma: no mutate: dtype
    r_rep, r_mid, r_cut = distances(R_i, R_j, delta)
    return np.select(
        [r <= r_rep, r <= r_mid, r <= r_cut],  # pragma: no mutate: continuous
        [K_rep * (r_rep - r), -K_att * (r - r_rep), -K_att * (r_cut - r)],
        default=0.0,  # pragma: no mutate: default
    )


def ramps(R_i: float, R_j: float, K_rep: float, K_att: float, delta: float) -> list[Ramp]:
    """Ramp decomposition of the law; only the terms the case needs.

    Without cohesion (K_att = 0) this is the single repulsive ramp. Terms with a zero
    coefficient are dropped.
    """
    r_rep, r_mid, r_cut = distances(R_i, R_j, delta)
    if K_att == 0.0:
        return [Ramp(K_rep, r_rep)]
    terms = [Ramp(K_rep - K_att, r_rep), Ramp(2.0 * K_att, r_mid), Ramp(-K_att, r_cut)]
    return [t for t in terms if t.coefficient != 0.0]


def force_from_ramps(r: ArrayLike, terms: list[Ramp]) -> np.ndarray:
    """Sum of ramps c (r0 - r)_+ at r."""
    r = np.asarray(r, dtype=float)  # pragma: no mutate: dtype
    return sum((t.coefficient * np.clip(t.r0 - r, 0.0, None) for t in terms), np.zeros_like(r))


def energy(r: ArrayLike, R_i: float, R_j: float, K_rep: float, K_att: float, delta: float) -> np.ndarray:
    """Pair potential U(r) with U(r_cut) = 0 and F = -dU/dr."""
    r = np.asarray(r, dtype=float)  # pragma: no mutate: dtype
    terms = ramps(R_i, R_j, K_rep, K_att, delta)
    # pragma: no mutate start, nonempty
    return sum((0.5 * t.coefficient * np.clip(t.r0 - r, 0.0, None) ** 2 for t in terms), np.zeros_like(r))
    # pragma: no mutate end
