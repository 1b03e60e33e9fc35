"""The periodic box in x (width Lx; y is bounded by the wall and the indenter)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike


def minimum_image(dx: ArrayLike, Lx: float) -> np.ndarray:
    """Separations in x reduced to their nearest periodic image, in [-Lx/2, Lx/2]."""
    dx = np.asarray(dx, dtype=float)  # pragma: no mutate: dtype
    return dx - Lx * np.round(dx / Lx)
