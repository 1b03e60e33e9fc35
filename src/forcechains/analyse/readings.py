"""The analysis-only readings of N_F: each reading is one value of every choice the paper
leaves open that changes only the analysis of an equilibrium state (``matrix`` module
docstring lists them), and ``nf_under`` computes N_F of a state under one. The chains step
evaluates every reading per case (``observables``: ``N_F_reading``), so the claims matrix
reads them from the dataset and never recomputes.
"""

from __future__ import annotations

import itertools

import numpy as np
import xarray as xr

from .chains import EDGE_MEANS, ChainResult, force_chains
from .periodic import minimum_image
from .peters import PetersResult, peters_chains
from .stress import resplit_sigma_yy

BOUNDARY = ("included", "excluded")
STRESS = ("sigma", "virial")
#: PAIR_ROWS: the pair rows of the edge population; the first is the model's.
PAIR_ROWS = ("nonzero", "prototype")
#: The prototype's component cut (components of <= 25 nodes removed).
PROTOTYPE_MIN_SIZE = 26
#: The prototype's pair table ends at 1.1 r_rep; its pair dump lists every pair within it.
PROTOTYPE_CUTOFF = 1.1
#: The model's value of every choice (min_size None: the sweep's own ``analysis.min_chain_size``,
#: 4 by default; tolerance: only the Peters chains have one).
MODEL = {
    "edge_mean": "magnitude",
    "boundary_rows": "included",
    "stress": "sigma",
    "split": "half",
    "node_threshold": "mean",
    "min_size": None,
    "pair_rows": "nonzero",
    "definition": "paper",
    "tolerance": None,
}
#: The authors' prototype reading of the chains: its node threshold and its component cut.
PROTOTYPE_CHAINS = {"node_threshold": "percentile60", "min_size": PROTOTYPE_MIN_SIZE}
#: The Peters et al. chains (``peters``) at their tolerance angle, 45 degrees, and two others.
PETERS_TOLERANCES = (30.0, 45.0, 60.0)
#: More readings, each on the model's reading (module docstring).
MORE_READINGS = (
    {"split": "branch"},
    {"node_threshold": "percentile60"},
    {"min_size": PROTOTYPE_MIN_SIZE},
    {"pair_rows": "prototype"},
    PROTOTYPE_CHAINS,
    {"stress": "virial", **PROTOTYPE_CHAINS, "pair_rows": "prototype"},
    *({"definition": "peters", "tolerance": t} for t in PETERS_TOLERANCES),
)
#: The chain definitions a user chooses between (``forcechains chains --definition``), each
#: as a reading on the model's: the paper's stated one, the authors' prototype, Peters et al.
DEFINITIONS = {
    "paper": {},
    "prototype": PROTOTYPE_CHAINS,
    "peters": {"definition": "peters"},
}


def compared_definitions() -> dict[str, dict]:
    """Name -> reading of each chain definition the results compare: the paper's stated
    reading (the model's), the authors' prototype, Peters et al. at each of PETERS_TOLERANCES."""
    out = {"paper (stated reading)": dict(MODEL), "authors' prototype": MODEL | DEFINITIONS["prototype"]}
    for t in PETERS_TOLERANCES:
        out[f"Peters et al., {t:g} deg"] = MODEL | {"definition": "peters", "tolerance": t}
    return out


def boundary_rows(state: xr.Dataset) -> np.ndarray:
    """Ids of the grains touching the bottom wall or the indenter (y < R or y_I - y < R)."""
    y, R = state["y"].values, state["radius"].values
    touching = (y < R) | (float(state.attrs["y_indenter"]) - y < R)
    return state["id"].values[touching]


def readings() -> list[dict]:
    """Every combination of the first three analysis-only choices (edge criterion, boundary
    rows, node stress), the model's reading first."""
    return [
        {"edge_mean": e, "boundary_rows": b, "stress": s}
        for e, b, s in itertools.product(EDGE_MEANS, BOUNDARY, STRESS)
    ]


def all_readings() -> list[dict]:
    """The readings of the matrix: ``readings`` (the model's first), then MORE_READINGS, each
    on the model's reading."""
    first = readings()
    return first + [first[0] | more for more in MORE_READINGS]


def label(reading: dict) -> str:
    """The reading's name in the dataset and the claims matrix."""
    # pragma: no mutate start, fallback
    if reading.get("definition", "paper") == "peters":
        return f"Peters et al. (2005) chains, tolerance {reading['tolerance']:g} deg"
    # pragma: no mutate end
    text = f"{reading['edge_mean']}, boundary {reading['boundary_rows']}, {reading['stress']}"
    more = []
    if reading.get("split", "half") != "half":
        more.append(f"{reading['split']} split")
    if reading.get("node_threshold", "mean") != "mean":
        more.append("nodes at or above the 60th percentile")
    if reading.get("min_size") is not None:
        more.append(f"components of <= {reading['min_size'] - 1} removed")
    if reading.get("pair_rows", "nonzero") != "nonzero":
        more.append(f"pair rows within {PROTOTYPE_CUTOFF:g} r_rep")
    return ", ".join([text, *more])


def pairs_within(x: np.ndarray, y: np.ndarray, radius: np.ndarray, Lx: float, factor: float):
    """Row indices (a, b), each pair once, of the grains whose centre distance (minimum image
    in x) is below factor (R_a + R_b)."""
    x, y, radius = (np.asarray(v, dtype=float) for v in (x, y, radius))  # pragma: no mutate: dtype
    order = np.argsort(y, kind="stable")  # pragma: no mutate: order
    ys = y[order]
    n = len(ys)
    reach = factor * 2 * (radius.max() if n else 0.0)  # pragma: no mutate: window
    counts = np.searchsorted(ys, ys + reach, side="right") - np.arange(1, n + 1)  # pragma: no mutate: window
    first = np.repeat(np.arange(n), counts)
    start = np.repeat(np.cumsum(counts) - counts, counts)
    a, b = order[first], order[first + 1 + np.arange(counts.sum()) - start]
    r = np.hypot(minimum_image(x[a] - x[b], Lx), y[a] - y[b])
    close = r < factor * (radius[a] + radius[b])
    return a[close], b[close]


def prototype_rows(state: xr.Dataset, cutoff: float = PROTOTYPE_CUTOFF):
    """(pair_i, pair_j, force): the state's pairs, then every other grain pair within
    ``cutoff`` r_rep with force 0, the rows of the prototype's pair dump (its table reaches
    1.1 r_rep and ``compute pair/local`` lists every pair within a style's cutoff)."""
    ids = state["id"].values
    pi, pj, force = (state[v].values for v in ("pair_i", "pair_j", "force"))
    a, b = pairs_within(
        state["x"].values, state["y"].values, state["radius"].values, float(state.attrs["Lx"]), cutoff
    )
    base = int(ids.max()) + 1 if ids.size else 1  # pragma: no mutate: injective

    def key(p, q):
        return np.minimum(p, q).astype(np.int64) * base + np.maximum(p, q)  # pragma: no mutate: injective

    new = ~np.isin(key(ids[a], ids[b]), key(pi, pj))
    zeros = np.zeros(int(new.sum()))
    return np.r_[pi, ids[a][new]], np.r_[pj, ids[b][new]], np.r_[force, zeros]


def peters_of(state: xr.Dataset, *, tolerance: float, min_length: int, tie_tol: float) -> PetersResult:
    """The Peters et al. chains of one equilibrium state (``peters.peters_chains``)."""
    return peters_chains(
        *(state[v].values for v in ("id", "x", "y", "sigma_xx", "sigma_yy", "sigma_xy")),
        *(state[v].values for v in ("pair_i", "pair_j", "force")),
        float(state.attrs["Lx"]),
        Ly=state.attrs.get("Ly"),
        tolerance=tolerance,
        min_length=min_length,
        tie_tol=tie_tol,
    )


def chains_under(
    state: xr.Dataset, reading: dict, *, min_size: int, tie_tol: float, min_length: int
) -> ChainResult | PetersResult:
    """The force chains of one equilibrium state under ``reading`` (choices it does not name:
    MODEL's; ``min_size`` unless the reading names its own; ``min_length`` for Peters')."""
    r = MODEL | reading
    if r["definition"] == "peters":
        return peters_of(state, tolerance=r["tolerance"], min_length=min_length, tie_tol=tie_tol)
    stress = state["sigma_yy"].values
    if r["split"] != "half":  # pragma: no mutate: half
        stress = resplit_sigma_yy(
            *(state[v].values for v in ("id", "radius", "x", "y", "sigma_yy", "pair_i", "pair_j", "force")),
            float(state.attrs["Lx"]),
            r["split"],
        )
    if reading["stress"] == "virial":
        stress = stress * np.pi * state["radius"].values ** 2
    exclude = boundary_rows(state) if reading["boundary_rows"] == "excluded" else ()
    if r["pair_rows"] == "prototype":
        pair_i, pair_j, force = prototype_rows(state)
    else:
        pair_i, pair_j, force = (state[v].values for v in ("pair_i", "pair_j", "force"))
    return force_chains(
        state["id"].values,
        stress,
        pair_i,
        pair_j,
        force,
        min_size=min_size if r["min_size"] is None else r["min_size"],
        tie_tol=tie_tol,
        edge_mean=reading["edge_mean"],
        exclude=exclude,
        node_threshold=r["node_threshold"],
        pair_rows="all" if r["pair_rows"] == "prototype" else "nonzero",
    )


def nf_under(state: xr.Dataset, reading: dict, *, min_size: int, tie_tol: float, min_length: int) -> float:
    """N_F of one equilibrium state under ``reading`` (:func:`chains_under`)."""
    return chains_under(state, reading, min_size=min_size, tie_tol=tie_tol, min_length=min_length).N_F
