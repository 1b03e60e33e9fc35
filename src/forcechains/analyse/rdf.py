"""Radial distribution function g(r) of grain centres in the 2D slab.

The packing is periodic in x (width L_x) and bounded by the wall (y = 0) and the
indenter (y = H). Walls are handled by restricting the *reference* grains to the
interior band r_max <= y <= H - r_max: every circle of radius <= r_max around a
reference then lies inside the slab, so the 2D shell normalisation 2 pi r dr needs no
edge correction. Neighbours are all grains (minimum image in x). The density is that
of the interior band, so g(r) -> 1 at large r.

The feature the order claims read (docs/model.md, "Packing order"): the height of g(r) at
its first minimum, the mean of g over FIRST_MIN = 1.2 <= r <= 1.45 (d = 1, the mean diameter
R_A + R_B at every D_size). The window lies between the first shell (contacts at
2 R_B ... 2 R_A <= 1.1) and the nearest second neighbours of any triangulated packing of
the two radii (two triangles sharing an edge: sqrt(3) 2 R_B >= 1.56), so it is empty in
every triangular lattice at every D_size in [0, 1] (the lattice's value is exactly 0) and
collects the pairs of non-triangular arrangements: the diagonal sqrt(2) d of a square
(4-ring), open gaps. It is a local measure, like |psi_6|, read on g(r) as the paper reads
packing order (its RDF figure).
"""

from __future__ import annotations

import numpy as np

from .periodic import minimum_image


def bin_edges(r_max: float, dr: float) -> np.ndarray:
    """Edges of the g(r) histogram: 0, dr, 2 dr, ... up to r_max."""
    return np.arange(0.0, r_max + 0.5 * dr, dr)


def bin_centres(r_max: float, dr: float) -> np.ndarray:
    """Centres of the g(r) bins (the ``r`` coordinate)."""
    e = bin_edges(r_max, dr)
    return 0.5 * (e[1:] + e[:-1])


def rdf(
    x: np.ndarray, y: np.ndarray, Lx: float, H: float, *, r_max: float, dr: float
) -> tuple[np.ndarray, np.ndarray]:
    """g(r) at bin centres r = dr/2, 3dr/2, ... < r_max.

    Raises ``ValueError`` if the slab is too thin for any interior reference or the
    box too narrow (r_max must be below L_x/2 and (H - 2 r_max) > 0).
    """
    x = np.asarray(x, dtype=float)  # pragma: no mutate: dtype
    y = np.asarray(y, dtype=float)  # pragma: no mutate: dtype
    if r_max >= Lx / 2:
        raise ValueError(f"rdf r_max = {r_max}: allowed is below half the box width {Lx / 2}")
    ref = (y >= r_max) & (y <= H - r_max)
    if not ref.any():
        raise ValueError(
            f"rdf r_max = {r_max}: no grain is farther than r_max from wall and indenter (H = {H})"
        )
    edges = bin_edges(r_max, dr)
    counts = np.zeros(edges.size - 1)
    for k in np.flatnonzero(ref):
        d = np.hypot(minimum_image(x - x[k], Lx), y - y[k])
        d = d[(d > 0) & (d < edges[-1])]
        counts += np.histogram(d, bins=edges)[0]
    band_area = Lx * (H - 2 * r_max)
    density = np.count_nonzero(ref) / band_area
    shell = np.pi * (edges[1:] ** 2 - edges[:-1] ** 2)
    g = counts / (np.count_nonzero(ref) * density * shell)
    return 0.5 * (edges[1:] + edges[:-1]), g


#: The window (d) of g(r)'s first minimum: between contacts (<= 1.1) and sqrt(3) x 0.9 = 1.56.
FIRST_MIN = (1.2, 1.45)


def first_minimum(r: np.ndarray, g: np.ndarray, window: tuple[float, float] = FIRST_MIN) -> float:
    """Mean g over the bins whose centres lie in ``window`` (the height of g(r)'s first
    minimum; 0 for a triangular lattice; NaN if no bin lies there)."""
    r = np.asarray(r, float)  # pragma: no mutate: dtype
    inside = (r >= window[0]) & (r <= window[1])
    # pragma: no mutate start, nan
    return float(np.asarray(g, float)[inside].mean()) if inside.any() else float("nan")
    # pragma: no mutate end
