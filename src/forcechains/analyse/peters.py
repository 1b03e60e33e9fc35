"""Force chains as Peters, Muthuswamy, Wibowo and Tordesillas define them (Phys. Rev. E 72,
041307, 2005): the principal-stress route (docs/model.md, "Peters chains").

1. Each grain's 2D stress tensor (sigma_xx, sigma_yy, sigma_xy; any unit, **tension
   positive** as LAMMPS prints it) has principal stresses lambda_min <= lambda_max. Its most
   compressive one is lambda_min; its magnitude as a compression is

       c_i = max(-lambda_min, 0)      (0 for a grain with no compressive principal stress)

   and its direction n_i (a unit axis, sign-free) is the eigenvector of lambda_min.
2. A grain is *highly stressed* when c_i exceeds the mean of c over all grains, by more than
   the relative tie margin ``tie_tol`` (as in ``chains.exceeds``): the grains of a uniform
   lattice all tie and none is. A grain in tension (c = 0) is never one.
3. Two highly stressed grains in contact are linked when the branch vector b between their
   centres (minimum image in x) lies within ``tolerance`` degrees of *both* principal axes:
   |n_i . b| >= cos(tolerance) |b| and |n_j . b| >= cos(tolerance) |b|. An isotropic grain
   (lambda_min = lambda_max within ``tie_tol``) has every direction principal: it is aligned
   with any branch.
4. A chain is a connected component of these links with at least ``min_length`` grains
   (Peters et al.: 3). Branches are kept, as Force-Chain Finder (Ejtehadi et al., Comput.
   Phys. Commun. 297, 109070, 2024) keeps them; a branched component is one chain. With
   ``min_length`` 3 this equals "every grain on a path of at least 3 linked grains": a
   connected component of 3 grains or more puts each of its grains on such a path.

A contact is a grain pair that touches, r < R_i + R_j: in this model exactly the pairs with a
repulsive normal force (F > 0 beyond ``chains.ZERO_FORCE`` round-off). Pairs held only by
cohesion (attractive, not touching) carry no compression and are not contacts here.

N_F = grains in chains / number of grains. A chain's orientation is the angle in degrees,
0-90, between the load axis y and the long axis of its grain centres (the principal axis
of their gyration tensor, the centres unwrapped across the periodic boundaries along links).
x is periodic; y is bounded (the pipeline's wall and indenter) unless a period ``Ly`` is given.
"""

from __future__ import annotations

from dataclasses import dataclass

import networkx as nx
import numpy as np

from .chains import ZERO_FORCE, exceeds
from .periodic import minimum_image


@dataclass(frozen=True)
class PetersResult:
    """The Peters chains of one packing (module docstring)."""

    N_F: float
    n_chains: int
    chain_sizes: list[int]
    orientations: list[float]
    graph: nx.Graph
    compression: np.ndarray
    direction: np.ndarray


def principal_compression(
    sigma_xx: np.ndarray, sigma_yy: np.ndarray, sigma_xy: np.ndarray, tie_tol: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(c, n, isotropic) per grain: the most compressive principal stress as a compression
    c = max(-lambda_min, 0), its unit axis n (shape (N, 2)), and whether the tensor is
    isotropic within ``tie_tol`` of its largest principal magnitude (tension positive in)."""
    # pragma: no mutate start, dtype
    sxx, syy, sxy = (np.asarray(v, dtype=float) for v in (sigma_xx, sigma_yy, sigma_xy))
    # pragma: no mutate end
    centre = 0.5 * (sxx + syy)
    radius = np.hypot(0.5 * (sxx - syy), sxy)
    lam_min = centre - radius
    # the axis of lambda_max is at theta = atan2(2 sxy, sxx - syy) / 2; lambda_min's is normal to it
    theta = 0.5 * np.arctan2(2.0 * sxy, sxx - syy)
    n = np.column_stack([-np.sin(theta), np.cos(theta)])
    isotropic = radius <= tie_tol * (np.abs(centre) + radius)
    return np.maximum(-lam_min, 0.0), n, isotropic


def highly_stressed(compression: np.ndarray, tie_tol: float) -> np.ndarray:
    """Mask of the grains whose compression exceeds the mean over all grains (tie margin);
    raises if no grain is compressed (an unloaded packing)."""
    c = np.asarray(compression, dtype=float)  # pragma: no mutate: dtype
    mean = float(c.mean()) if c.size else 0.0
    if not np.isfinite(mean) or mean <= 0.0:
        raise ValueError(
            f"mean compressive principal stress = {mean!r}: no grain is compressed (is the packing loaded?)"
        )
    return exceeds(c, mean, tie_tol)


def aligned(axis: np.ndarray, branch: np.ndarray, tolerance: float) -> np.ndarray:
    """|axis . branch| >= cos(tolerance) |branch| row by row (axis a unit vector, degrees)."""
    dot = np.abs(np.einsum("ij,ij->i", axis, branch))  # pragma: no mutate: einsum
    return dot >= np.cos(np.radians(tolerance)) * np.hypot(branch[:, 0], branch[:, 1])


def branches(dx: np.ndarray, dy: np.ndarray, Lx: float, Ly: float | None) -> np.ndarray:
    """Branch vectors (N, 2) from centre separations: minimum image in x, and in y where the
    box is periodic in y too (``Ly``; None: bounded in y)."""
    dy = np.asarray(dy, dtype=float) if Ly is None else minimum_image(dy, Ly)  # pragma: no mutate: dtype
    return np.column_stack([minimum_image(dx, Lx), dy])


def chain_orientation(graph: nx.Graph, nodes: set, xy: dict, Lx: float, Ly: float | None = None) -> float:
    """Angle (degrees, 0-90) between the load axis y and the long axis of one chain's
    centres, unwrapped across the periodic boundaries along its links."""
    root = min(nodes)
    at = {root: np.asarray(xy[root], dtype=float)}  # pragma: no mutate: dtype
    # pragma: no mutate start, component
    for a, b in nx.bfs_edges(graph.subgraph(nodes), root):
        d = np.asarray(xy[b], dtype=float) - np.asarray(xy[a], dtype=float)  # pragma: no mutate: dtype
        at[b] = at[a] + branches(d[:1], d[1:], Lx, Ly)[0]  # pragma: no mutate: reflection
    # pragma: no mutate end
    p = np.array(list(at.values()))
    p -= p.mean(axis=0)
    _, vectors = np.linalg.eigh(p.T @ p)
    long_axis = vectors[:, -1]  # pragma: no mutate: eigen
    return float(np.degrees(np.arccos(min(abs(long_axis[1]), 1.0))))  # pragma: no mutate: clamp


def check_parameters(tolerance: float, min_length: int) -> None:
    """Refuse a tolerance outside 0-90 degrees and a length below 1, by name."""
    if not 0.0 <= tolerance <= 90.0:
        raise ValueError(f"tolerance = {tolerance!r}: allowed is an angle in degrees from 0 to 90")
    if min_length < 1:
        raise ValueError(f"min_length = {min_length!r}: allowed is an integer >= 1")


def touching_pairs(
    ids: np.ndarray, strong: np.ndarray, pair_i: np.ndarray, pair_j: np.ndarray, force: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(rows a, rows b, force) of the pairs in contact (a repulsive force beyond round-off)
    whose two grains are both highly stressed (``strong``, by row)."""
    row = {int(i): k for k, i in enumerate(ids)}
    force = np.asarray(force, dtype=float)  # pragma: no mutate: dtype
    touching = force > ZERO_FORCE * (np.abs(force).max() if force.size else 0.0)  # pragma: no mutate: empty
    a = np.array([row[int(i)] for i in np.asarray(pair_i)[touching]], dtype=int)
    b = np.array([row[int(j)] for j in np.asarray(pair_j)[touching]], dtype=int)
    both = strong[a] & strong[b]
    return a[both], b[both], force[touching][both]


def peters_chains(
    ids: np.ndarray,
    x: np.ndarray,
    y: np.ndarray,
    sigma_xx: np.ndarray,
    sigma_yy: np.ndarray,
    sigma_xy: np.ndarray,
    pair_i: np.ndarray,
    pair_j: np.ndarray,
    force: np.ndarray,
    Lx: float,
    *,
    Ly: float | None = None,
    tolerance: float,
    min_length: int,
    tie_tol: float,
) -> PetersResult:
    """The Peters chains of one packing (module docstring).

    Parameters
    ----------
    ids, x, y
        Grain ids and centres (d); x is periodic with length ``Lx``, y with ``Ly`` where given
        (None: bounded in y, as the pipeline's packings are).
    sigma_xx, sigma_yy, sigma_xy
        Per-grain stress, tension positive (any unit: only ratios and directions count).
    pair_i, pair_j, force
        Grain-grain pairs and their signed normal force (repulsion positive).
    tolerance
        Largest angle between a principal axis and a branch vector (degrees, 0-90; Peters et
        al.: 45, the schema's ``analysis.peters_tolerance``).
    min_length
        Fewest grains in a chain (Peters et al.: 3, ``analysis.peters_min_length``).
    """
    check_parameters(tolerance, min_length)
    ids = np.asarray(ids)
    c, n, isotropic = principal_compression(sigma_xx, sigma_yy, sigma_xy, tie_tol)
    strong = highly_stressed(c, tie_tol)
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)  # pragma: no mutate: dtype
    a, b, f = touching_pairs(ids, strong, pair_i, pair_j, force)
    branch = branches(x[b] - x[a], y[b] - y[a], Lx, Ly)
    link = (isotropic[a] | aligned(n[a], branch, tolerance)) & (
        isotropic[b] | aligned(n[b], branch, tolerance)
    )
    g = nx.Graph()
    g.add_nodes_from((int(ids[k]), {"c": float(c[k])}) for k in np.flatnonzero(strong))
    g.add_edges_from(
        (int(ids[p]), int(ids[q]), {"force": float(fl)})
        for p, q, fl in zip(a[link], b[link], f[link], strict=True)  # pragma: no mutate: strict
    )
    chains = [comp for comp in nx.connected_components(g) if len(comp) >= min_length]
    chains.sort(key=lambda comp: (-len(comp), min(comp)))
    kept = g.subgraph(set().union(*chains)).copy() if chains else nx.Graph()  # pragma: no mutate: empty
    xy = {int(i): (x[k], y[k]) for k, i in enumerate(ids)}
    angles = [chain_orientation(kept, comp, xy, Lx, Ly) for comp in chains]
    sizes = [len(comp) for comp in chains]
    return PetersResult(kept.number_of_nodes() / ids.size, len(chains), sizes, angles, kept, c, n)
