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

Ties. "Exceeds" means by more than a relative ``tie_tol`` (*assumption*, default
1e-3): a value equal to its mean within the precision of the equilibrium is not above
it. In the perfect lattice every force equals the column load to ~1e-5, and without
this tolerance round-off alone would pick the edges.

Nonzero. A pair whose |F| is at most ``ZERO_FORCE`` times the largest |F| counts as zero:
the law is 0 exactly at r_rep (and r_cut), where LAMMPS' sum of ramps leaves round-off
(~1e-13 of a cohesive coefficient), e.g. the horizontal pairs of the loaded perfect lattice.
"""

from __future__ import annotations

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
    sigma_yy = np.asarray(sigma_yy, dtype=float)
    mean = sigma_yy.mean()
    if not np.isfinite(mean) or mean == 0.0:
        raise ValueError(f"mean sigma_yy = {mean!r}: cannot normalize stresses (is the packing loaded?)")
    return sigma_yy / mean


#: EDGE_MEANS: the readings of the edge criterion; the first is the default.
EDGE_MEANS = ("magnitude", "signed", "repulsive")
#: |F| at most this fraction of the largest |F| counts as a zero force (round-off).
ZERO_FORCE = 1e-9


def nonzero_pairs(force: np.ndarray) -> np.ndarray:
    """Mask of the pairs with a nonzero force (beyond round-off, see ZERO_FORCE)."""
    force = np.abs(np.asarray(force, dtype=float))
    return force > ZERO_FORCE * (force.max() if force.size else 0.0)


def edge_threshold(force: np.ndarray, edge_mean: str) -> tuple[np.ndarray, float]:
    """(edge weights, mean) of the pair population ``force`` under a reading of EDGE_MEANS:
    |F| and mean |F| (magnitude), F and mean F (signed), F and the mean of F > 0 (repulsive)."""
    if edge_mean not in EDGE_MEANS:
        raise ValueError(f"edge_mean = {edge_mean!r}: allowed are {list(EDGE_MEANS)}")
    force = np.asarray(force, dtype=float)
    weight = np.abs(force) if edge_mean == "magnitude" else force
    reference = force[force > 0] if edge_mean == "repulsive" else weight
    return weight, float(reference.mean()) if reference.size else np.inf


def exceeds(values: np.ndarray, threshold: float, tie_tol: float) -> np.ndarray:
    """values > threshold by more than tie_tol * |threshold|."""
    return np.asarray(values) > threshold + tie_tol * abs(threshold)


def force_chains(
    ids: np.ndarray,
    sigma_yy: np.ndarray,
    pair_i: np.ndarray,
    pair_j: np.ndarray,
    force: np.ndarray,
    *,
    min_size: int = 4,
    tie_tol: float = 1e-3,
    edge_mean: str = "magnitude",
    exclude: np.ndarray | None = None,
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
        Ids of grains that may not be nodes (e.g. the boundary rows, to show what they do
        to N_F); they still count in the mean stress and in the number of grains.
    """
    if edge_mean not in EDGE_MEANS:
        raise ValueError(f"edge_mean = {edge_mean!r}: allowed are {list(EDGE_MEANS)}")
    ids = np.asarray(ids)
    s = normalized_stress(sigma_yy)
    node_mask = exceeds(s, 1.0, tie_tol)
    if exclude is not None:
        node_mask &= ~np.isin(ids, exclude)
    g0 = nx.Graph()
    for i, si in zip(ids[node_mask], s[node_mask], strict=True):
        g0.add_node(int(i), s=float(si))
    keep = nonzero_pairs(force)
    force = np.asarray(force, dtype=float)[keep]
    pair_i, pair_j = np.asarray(pair_i)[keep], np.asarray(pair_j)[keep]
    if force.size:
        weight, mean = edge_threshold(force, edge_mean)
        strong = exceeds(weight, mean, tie_tol)
        for i, j, f in zip(pair_i[strong], pair_j[strong], force[strong], strict=True):
            if int(i) in g0 and int(j) in g0:
                g0.add_edge(int(i), int(j), force=float(f))
    g = g0.copy()
    for comp in list(nx.connected_components(g0)):
        if len(comp) < min_size:
            g.remove_nodes_from(comp)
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
