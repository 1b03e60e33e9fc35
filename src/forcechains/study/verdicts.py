"""A claim and its verdicts (``forcechains.study.claims``, whose docstring states the rules): the
verdict names, the default equivalence margin and its source, a sweep's converged seed vectors
with the paired direction and equivalence tests, and how several tests combine.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import xarray as xr

from .claim_statistics import Paired

HOLDS, FAILS, UNRESOLVED, UNCHECKED, MEASURED = (
    "holds",
    "does not hold",
    "not resolved",
    "not checked",
    "measured",
)
ONE_SEED = "not testable (1 seed)"
#: The direction a claim tests (``Sweep.direction`` reads only its sign).
RISES, FALLS = +1, -1

#: Where the default equivalence margin in N_F (the schema's ``analysis.claim_margin``)
#: comes from.
MARGIN_SOURCE = (
    "the default protocol's N_F error: at 50 x 50 `fast` differs from the paper's protocol by "
    "0.0015-0.023 in mean absolute N_F difference per group (D_size 0.05, 0.1, 1 x D_cohesion 0, "
    "0.01, 1; seeds 1-3 and 4-6; `docs/benchmarks/speed_vs_error/speed_vs_error.csv`, column "
    "e_N_F), so N_F differences below about 0.02 are within the protocol's error"
)


@dataclass
class Claim:
    name: str
    statement: str
    verdict: str
    numbers: str
    tests: int = 0
    #: smallest seed count that would resolve the claim's weakest test (None: not estimable)
    seeds_needed: int | None = None
    #: "constant" claims: the smallest margin the data establish at alpha, rounded up
    bound: float | None = None


def has_value(ds: xr.Dataset, dim: str, value: float) -> bool:
    return dim in ds.coords and bool(np.isclose(ds[dim].values, value).any())


class Sweep:
    """Seed vectors of a dataset's converged cases."""

    def __init__(self, ds: xr.Dataset, alpha: float, margin: float) -> None:
        self.ds, self.alpha, self.margin = ds, alpha, margin
        self.n_seeds = int(ds.sizes.get("seed", 0))

    def seeds(self, var: str, **sel) -> np.ndarray:
        v = self.ds[var].sel(**sel).where(self.ds["converged"].sel(**sel) == 1)
        return v.values.astype(float).ravel()  # pragma: no mutate: dtype

    def mean(self, var: str, **sel) -> float:
        v = self.seeds(var, **sel)
        return float(np.nanmean(v)) if np.isfinite(v).any() else math.nan

    def direction(self, d: Paired, sign: int, m: int = 1) -> str:
        """Verdict of "a - b has sign ``sign``" from the paired differences ``d``, as one of
        ``m`` tests: holds when significant at alpha (tested first, so a significant change
        smaller than the margin holds); does not hold when the opposite sign is significant,
        or TOST shows the change within ±margin (smaller than the protocol's error: not the
        paper's rise or fall), each at alpha / m; else not resolved."""
        if d.n < 2:
            return ONE_SEED if self.n_seeds == 1 else UNRESOLVED
        p_claim = d.p_greater() if sign > 0 else d.p_less()  # pragma: no mutate: sign
        p_opposite = d.p_less() if sign > 0 else d.p_greater()  # pragma: no mutate: sign
        if p_claim < self.alpha:
            return HOLDS
        if p_opposite < self.alpha / m or d.p_equivalent(self.margin) < self.alpha / m:
            return FAILS
        return UNRESOLVED

    def equivalence(self, d: Paired, m: int = 1) -> str:
        """Verdict of "a - b within ±margin": TOST at alpha holds; a one-sided test at
        alpha / m placing the difference below -margin or above +margin does not hold."""
        if d.n < 2:
            return ONE_SEED if self.n_seeds == 1 else UNRESOLVED
        if d.p_equivalent(self.margin) < self.alpha:
            return HOLDS
        if d.p_outside(self.margin) < self.alpha / m:
            return FAILS
        return UNRESOLVED


def combine(verdicts: list[str]) -> str:
    """All of several tests (intersection-union): holds if each holds."""
    if not verdicts:
        return UNCHECKED
    if ONE_SEED in verdicts:
        return ONE_SEED
    if all(v == HOLDS for v in verdicts):
        return HOLDS
    if FAILS in verdicts:
        return FAILS
    return UNRESOLVED


def paired_text(d: Paired) -> str:
    return f"{d.mean:+.3f} ± {d.se:.3f} (n={d.n})" if d.n > 1 else f"{d.mean:+.3f} (n={d.n})"


def seeds_to_resolve_all(ds: list[Paired], alpha: float) -> int | None:
    counts = [d.seeds_to_resolve(alpha) for d in ds]
    return None if not counts or None in counts else max(counts)


def claim_bound(bounds: list[float]) -> float | None:
    """The claim's equivalence bound: the largest of its pairs', rounded up to the next 0.001
    (so TOST passes at it); None if a pair has fewer than two seeds."""
    if not bounds or not all(math.isfinite(b) for b in bounds):
        return None
    return (math.floor(max(bounds) * 1000) + 1) / 1000
