"""Force-chain networks (paper section 2.4, docs/model.md "Force chains").

1. Nodes: grains whose normalized stress s_i = sigma_yy,i / mean_j sigma_yy,j exceeds 1.
   Both stresses carry the same sign, so s is sign-free: compression everywhere gives
   s ≈ 1 on average, a grain in tension under cohesion gives s < 0.
2. Edges: pairs of two nodes whose force exceeds the mean force of the pair population,
   every grain-grain pair with a nonzero normal force (the same population at every
   D_cohesion). ``edge_mean`` says which force (docs/model.md):

   - ``magnitude`` (default): |F| against mean |F|, the paper's "magnitude of the
     inter-particle forces" and the authors' script (|F| / mean |F| >= 1);
   - ``signed``: F (repulsion positive) against the signed mean, attractive pairs negative;
   - ``repulsive``: F against the mean over repulsive pairs only.
3. Connected components with fewer than ``min_size`` (4) nodes are removed.

N_F = nodes left / number of grains.

Node threshold (``node_threshold``; analysis-only readings, docs/model.md):

- ``mean`` (default, the paper): s_i > 1, with the tie margin below;
- ``percentile60`` (the authors' 2021 prototype, ``graph_analysis.py``): grains whose
  compressive stress is at or above its 60th percentile (``np.percentile``, linear), a tie
  within the margin counting as at. The prototype reads -sigma >= P60(-sigma) with LAMMPS'
  sign; here the percentile is taken of s = sigma / mean sigma, which is compression
  positive whatever the sign convention as long as the mean stress is compressive (a loaded
  packing), and gives the same set: about 40 % of the grains (more with ties). The prototype
  judged the per-atom virial S_yy (LAMMPS' ``stress/atom``, its dump column ``c_3[2]``), not
  S_yy / (pi R^2): the caller chooses the stress (``matrix``: ``stress = virial``).

The prototype's other choices are existing options: its component cut (components of
<= 25 nodes removed) is ``min_size = 26``; its notebook's (<= 3 removed) is ``min_size = 4``,
the paper's own. Its edge mean is "over every row of the pair dump": its dump lists every
grain-grain pair within its table's cutoff, 1.1 r_rep, zero forces included, about 1.6 times
the pairs in contact. ``pair_rows = "all"`` keeps every pair given, zero forces included, in
the population (the default ``nonzero`` drops them, see Nonzero below); the caller supplies
the rows (``readings.prototype_rows``). With the signed mean a zero force can pass a negative
mean, so ``all`` is meant for the magnitude reading, the prototype's. Its edge test is
|F| / mean |F| >= 1, the model's |F| > mean |F| with the tie margin: the same edges except
at ties (the perfect lattice, where all inclined pairs carry the same force).

Ties. "Exceeds" means by more than a relative ``tie_tol`` (*assumption*, default
1e-3): a value equal to its mean within the precision of the equilibrium is not above
it. In the perfect lattice every force equals the column load to ~1e-5, and without
this tolerance round-off alone would pick the edges.

Nonzero. A pair whose |F| is at most ``ZERO_FORCE`` times the largest |F| counts as zero:
the law is 0 exactly at r_rep (and r_cut), where LAMMPS' sum of ramps leaves round-off
(~1e-13 of a cohesive coefficient), e.g. the horizontal pairs of the loaded perfect lattice.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import networkx as nx
import numpy as np


@dataclass(frozen=True)
class ChainResult:
    """Outcome of the force-chain analysis of one packing."""

    N_F: float
    n_chains: int
    chain_sizes: list[int]
    n_nodes_before: int
    graph_before: nx.Graph
    graph: nx.Graph
    normalized_stress: np.ndarray


def normalized_stress(sigma_yy: np.ndarray) -> np.ndarray:
    """s_i = sigma_yy,i / mean(sigma_yy); raises if the mean stress vanishes."""
    sigma_yy = np.asarray(sigma_yy)
    mean = sigma_yy.mean()
    if not np.isfinite(mean) or mean == 0.0:
        raise ValueError(
            f"mean sigma_yy = {float(mean)!r}: cannot normalize stresses (is the packing loaded?)"
        )
    return sigma_yy / mean


#: EDGE_MEANS: the readings of the edge criterion; the first is the default.
EDGE_MEANS = ("magnitude", "signed", "repulsive")
#: |F| at most this fraction of the largest |F| counts as a zero force (round-off).
ZERO_FORCE = 1e-9


#: PAIR_ROWS: which of the given pairs form the edge population; the first is the default.
PAIR_ROWS = ("nonzero", "all")


def nonzero_pairs(force: np.ndarray) -> np.ndarray:
    """Mask of the pairs with a nonzero force (beyond round-off, see ZERO_FORCE)."""
    force = np.abs(np.asarray(force))
    return force > ZERO_FORCE * force.max(initial=0.0)


def edge_threshold(force: np.ndarray, edge_mean: str) -> tuple[np.ndarray, float]:
    """(edge weights, mean) of the pair population ``force`` under a reading of EDGE_MEANS:
    |F| and mean |F| (magnitude), F and mean F (signed), F and the mean of F > 0 (repulsive)."""
    if edge_mean not in EDGE_MEANS:
        raise ValueError(f"edge_mean = {edge_mean!r}: allowed are {list(EDGE_MEANS)}")
    force = np.asarray(force)
    weight = np.abs(force) if edge_mean == "magnitude" else force
    reference = force[force > 0] if edge_mean == "repulsive" else weight
    return weight, float(reference.mean()) if reference.size else np.inf


def exceeds(values: np.ndarray, threshold: float, tie_tol: float) -> np.ndarray:
    """values > threshold by more than tie_tol * |threshold|."""
    return np.asarray(values) > threshold + tie_tol * abs(threshold)


def at_or_above(values: np.ndarray, threshold: float, tie_tol: float) -> np.ndarray:
    """values >= threshold, or below it by at most tie_tol * |threshold| (a tie is at it)."""
    return np.asarray(values) >= threshold - tie_tol * abs(threshold)


#: NODE_THRESHOLDS: the readings of the node criterion; the first is the default.
NODE_THRESHOLDS = ("mean", "percentile60")
#: The prototype's node percentile (of the compressive stress).
NODE_PERCENTILE = 60.0


def node_set(s: np.ndarray, node_threshold: str, tie_tol: float) -> np.ndarray:
    """Mask of the node candidates among normalized stresses ``s`` under a reading of
    NODE_THRESHOLDS (module docstring)."""
    if node_threshold not in NODE_THRESHOLDS:
        raise ValueError(f"node_threshold = {node_threshold!r}: allowed are {list(NODE_THRESHOLDS)}")
    if node_threshold == "mean":
        return exceeds(s, 1.0, tie_tol)
    return at_or_above(s, float(np.percentile(s, NODE_PERCENTILE)), tie_tol)


def force_chains(
    ids: np.ndarray,
    sigma_yy: np.ndarray,
    pair_i: np.ndarray,
    pair_j: np.ndarray,
    force: np.ndarray,
    *,
    min_size: int,
    tie_tol: float,
    edge_mean: str,
    exclude: Sequence[int] | np.ndarray = (),
    node_threshold: str = "mean",
    pair_rows: str = "nonzero",
) -> ChainResult:
    """Build the force-chain network of one packing.

    Parameters
    ----------
    ids, sigma_yy
        Grain ids and their sigma_yy (any consistent sign convention).
    pair_i, pair_j, force
        Interacting grain-grain pairs and their signed normal force (repulsion positive);
        pairs with a zero force are left out of the population (see ``nonzero_pairs``).
    edge_mean
        The reading of the edge criterion, one of EDGE_MEANS (module docstring).
    exclude
        Ids of grains that may not be nodes (none by default; e.g. the boundary rows): they
        still count in the mean stress and in the number of grains.
    node_threshold
        The reading of the node criterion, one of NODE_THRESHOLDS (module docstring).
    pair_rows
        ``nonzero`` (default): the pairs with a nonzero force form the population; ``all``:
        every pair given, zero forces included (the prototype's rows, module docstring).
    """
    _check_reading(pair_rows=pair_rows, edge_mean=edge_mean)
    ids = np.asarray(ids)
    s = normalized_stress(sigma_yy)
    node_mask = node_set(s, node_threshold, tie_tol) & ~np.isin(ids, exclude)
    g0 = nx.Graph()
    g0.add_nodes_from((int(ids[k]), {"s": float(s[k])}) for k in np.flatnonzero(node_mask))
    keep = population_rows(force, pair_rows)
    add_strong_edges(
        g0,
        np.asarray(pair_i)[keep],
        np.asarray(pair_j)[keep],
        np.asarray(force)[keep],
        edge_mean=edge_mean,
        tie_tol=tie_tol,
    )
    g = without_small_components(g0, min_size)
    sizes = sorted((len(c) for c in nx.connected_components(g)), reverse=True)
    return ChainResult(
        N_F=g.number_of_nodes() / ids.size,
        n_chains=len(sizes),
        chain_sizes=sizes,
        n_nodes_before=g0.number_of_nodes(),
        graph_before=g0,
        graph=g,
        normalized_stress=s,
    )


def _check_reading(**reading: str) -> None:
    """Refuse a value of ``pair_rows`` or ``edge_mean`` outside PAIR_ROWS or EDGE_MEANS."""
    for key, allowed in (("pair_rows", PAIR_ROWS), ("edge_mean", EDGE_MEANS)):
        if reading[key] not in allowed:
            raise ValueError(f"{key} = {reading[key]!r}: allowed are {list(allowed)}")


def population_rows(force: np.ndarray, pair_rows: str) -> np.ndarray:
    """Mask of the pairs whose forces form the population of the edge mean (``pair_rows``)."""
    if pair_rows == "all":
        return np.ones(np.shape(force), dtype=bool)
    return nonzero_pairs(force)


def add_strong_edges(
    g0: nx.Graph, pair_i: np.ndarray, pair_j: np.ndarray, force: np.ndarray, *, edge_mean: str, tie_tol: float
) -> None:
    """Join two nodes of ``g0`` where their pair's force exceeds the population's mean (under
    the reading ``edge_mean``, ties within ``tie_tol``): the edge criterion."""
    if not force.size:
        return
    weight, mean = edge_threshold(force, edge_mean)
    for k in np.flatnonzero(exceeds(weight, mean, tie_tol)):
        i, j = int(pair_i[k]), int(pair_j[k])
        if i in g0 and j in g0:
            g0.add_edge(i, j, force=float(force[k]))


def without_small_components(g0: nx.Graph, min_size: int) -> nx.Graph:
    """A copy of ``g0`` without its connected components of fewer than ``min_size`` nodes."""
    g = g0.copy()
    for comp in list(nx.connected_components(g0)):
        if len(comp) < min_size:
            g.remove_nodes_from(comp)
    return g
