"""One protocol's case against the reference's same case (``forcechains.bench.speed``): what
is read of a finished case, and the paired distances e_k per observable (|N_F| and |y_indenter|
differences with their signed ones, the Kolmogorov-Smirnov distance of the normalized sigma_yy,
the L2 distance of g(r)).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from ..model.params import case_name

#: Observables compared (``forcechains.bench.speed``'s docstring); ``SIGNED`` ones also have
#: signed differences d_k.
METRICS = ("N_F", "y_indenter", "stress_ks", "g_r_l2")
SIGNED = ("N_F", "y_indenter")


@dataclass(frozen=True)
class CaseResult:
    """What the comparison needs of one case."""

    N_F: float
    y_indenter: float
    s: np.ndarray  # normalized sigma_yy of every grain (1 = the mean)
    r: np.ndarray
    g_r: np.ndarray
    steps: float  # NaN for a run LAMMPS aborted (unstable); its cost then counts as unknown
    particles: int  # grains + indenter points integrated by LAMMPS
    wall_seconds: float  # NaN for a run resumed from a checkpoint (its seconds are a segment's)
    converged: bool


def ks_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Two-sample Kolmogorov-Smirnov statistic sup_x |F_a(x) - F_b(x)| of the empirical CDFs."""
    a, b = np.sort(np.asarray(a, float)), np.sort(np.asarray(b, float))
    if a.size == 0 or b.size == 0:
        raise ValueError("ks_distance: both samples must be non-empty")
    x = np.concatenate([a, b])
    fa = np.searchsorted(a, x, side="right") / a.size
    fb = np.searchsorted(b, x, side="right") / b.size
    return float(np.max(np.abs(fa - fb)))


def l2_distance(r: np.ndarray, g1: np.ndarray, g2: np.ndarray) -> float:
    """sqrt(integral (g1 - g2)^2 dr) on equally spaced bin centres r (units: sqrt(d))."""
    r = np.asarray(r, float)
    if r.size < 2 or np.asarray(g1).shape != r.shape or np.asarray(g2).shape != r.shape:
        raise ValueError("l2_distance: g1, g2 and r must have the same length >= 2")
    dr = float(r[1] - r[0])
    return float(np.sqrt(np.sum((np.asarray(g1) - np.asarray(g2)) ** 2) * dr))


def resumed_run(run_json: str | Path) -> bool:
    """Whether the simulation a ``run.json`` records resumed from a checkpoint (then its
    ``wall_seconds`` time only the last segment)."""
    return int(json.loads(Path(run_json).read_text()).get("resumed_from_step", 0)) > 0


def load_case(case_dir: str | Path) -> CaseResult:
    """Read one case of a finished sweep (state.nc, chains.json, rdf.nc, packing.json, run.json)."""
    d = Path(case_dir)
    with xr.open_dataset(d / "state.nc") as st:
        st = st.load()
    with xr.open_dataset(d / "rdf.nc") as rd:
        rd = rd.load()
    meta = json.loads((d / "packing.json").read_text())
    chains = json.loads((d / "chains.json").read_text())
    resumed = resumed_run(d / "run.json")
    converged = int(st.attrs.get("converged", 0)) == 1
    sigma = st["sigma_yy"].values if "sigma_yy" in st else np.array([])
    return CaseResult(
        N_F=float(chains["N_F"]),
        y_indenter=float(st.attrs["y_indenter"]),
        s=sigma / sigma.mean() if sigma.size else sigma,
        r=rd["r"].values,
        g_r=rd["g_r"].values,
        steps=float(st.attrs["steps"]),
        particles=int(meta["n_grains"]) + int(meta["n_indenter"]),
        # a resumed run's wall_seconds time only its last segment: its seconds are unknown
        wall_seconds=math.nan if resumed else float(st.attrs["wall_seconds"]),
        converged=converged,
    )


def load_variant(cases_dir: str | Path, cases: list[tuple[float, float, int]]) -> dict:
    """``{(D_size, D_cohesion, seed): CaseResult}`` of the given cases under ``cases_dir``."""
    return {c: load_case(Path(cases_dir) / case_name(*c)) for c in cases}


def distances(case: CaseResult, ref: CaseResult) -> dict[str, float]:
    """Paired distances of ``case`` to the reference's same case, one per ``METRICS``, and
    the signed differences ``d_N_F``, ``d_y_indenter`` (case - reference)."""
    out = {
        "N_F": abs(case.N_F - ref.N_F),
        "y_indenter": abs(case.y_indenter - ref.y_indenter),
        "stress_ks": ks_distance(case.s, ref.s),
        "g_r_l2": l2_distance(ref.r, case.g_r, ref.g_r),
    }
    return out | {f"d_{m}": getattr(case, m) - getattr(ref, m) for m in SIGNED}
