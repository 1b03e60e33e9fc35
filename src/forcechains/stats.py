"""Small-sample statistics over seeds: paired one-sided t-tests, equivalence (TOST), the
equivalence bound and t-intervals. The t distribution and the tests are ``scipy.stats``
(``stats.t``, ``stats.ttest_1samp`` on the paired differences); ``t_sf`` and ``t_ppf`` are
thin wrappers, tested against tabulated values."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy import stats


def t_sf(t: float, df: int) -> float:
    """P(T > t) for Student's t with ``df`` degrees of freedom."""
    return float(stats.t.sf(t, df))


def t_ppf(q: float, df: int) -> float:
    """The q-quantile of Student's t (0 < q < 1)."""
    return float(stats.t.ppf(q, df))


@dataclass(frozen=True)
class Paired:
    """Paired differences a - b over the seeds where both are finite (``values``)."""

    values: np.ndarray = field(repr=False, compare=False)
    mean: float
    sd: float
    n: int

    @property
    def se(self) -> float:
        return self.sd / math.sqrt(self.n) if self.n > 0 else math.nan

    def _p(self, popmean: float, alternative: str) -> float:
        """One-sided p of the paired t-test of H0: mean <= popmean ("greater") or
        mean >= popmean ("less")."""
        if self.n < 2:
            return math.nan
        if self.sd == 0.0:  # identical differences in every seed: exact
            beyond = self.mean > popmean if alternative == "greater" else self.mean < popmean
            return 0.0 if beyond else 1.0
        return float(stats.ttest_1samp(self.values, popmean, alternative=alternative).pvalue)

    def p_greater(self, shift: float = 0.0) -> float:
        """One-sided p of H0: mean <= shift (a - b not greater than ``shift``)."""
        return self._p(shift, "greater")

    def p_less(self, shift: float = 0.0) -> float:
        """One-sided p of H0: mean >= shift (a - b not less than ``shift``)."""
        return self._p(shift, "less")

    def p_equivalent(self, margin: float) -> float:
        """TOST p of H0: |mean| >= margin (equivalence within the margin when small): the
        larger of the one-sided p against -margin (from below) and +margin (from above)."""
        return max(self.p_greater(-margin), self.p_less(margin))

    def p_outside(self, margin: float) -> float:
        """p of the difference lying outside ±margin: the smaller of the one-sided p of
        mean < -margin and of mean > +margin (each of H0: the mean on the margin's side)."""
        return min(self.p_less(-margin), self.p_greater(margin))

    def equivalence_bound(self, alpha: float) -> float:
        """The smallest margin the data establish at ``alpha``: TOST passes for every margin
        above |mean| + t(1 - alpha, n - 1) se (NaN with fewer than two seeds)."""
        if self.n < 2:
            return math.nan
        return abs(self.mean) + t_ppf(1.0 - alpha, self.n - 1) * self.se

    def seeds_to_resolve(self, alpha: float, limit: int = 1000) -> int | None:
        """Smallest seed count at which this mean difference, with this spread, would be
        significant one-sided at ``alpha``; None if the mean is 0 or the spread unknown."""
        if self.n < 2 or self.mean == 0.0 or not math.isfinite(self.sd):
            return None
        if self.sd == 0.0:
            return 2
        n = np.arange(2, limit + 1)
        ok = np.flatnonzero(abs(self.mean) / (self.sd / np.sqrt(n)) > stats.t.ppf(1.0 - alpha, n - 1))
        return int(n[ok[0]]) if ok.size else None


def paired(a: np.ndarray, b: np.ndarray) -> Paired:
    """The paired differences a - b (same seeds; NaN where either is missing). Differences
    equal up to round-off (spread below 1e-12 of their size) are identical: sd 0, exact tests."""
    d = np.asarray(a, float) - np.asarray(b, float)
    d = d[np.isfinite(d)]
    sd = float(d.std(ddof=1)) if d.size > 1 else math.nan
    if d.size > 1 and np.ptp(d) <= 1e-12 * np.abs(d).max():
        sd = 0.0
    return Paired(d, float(d.mean()) if d.size else math.nan, sd, int(d.size))


def t_interval(values, level: float = 0.95) -> tuple[float, float]:
    """Two-sided t-interval of the mean of ``values`` (finite ones); the value itself
    for a single one."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return math.nan, math.nan
    m = float(v.mean())
    if v.size == 1:
        return m, m
    half = t_ppf(0.5 + level / 2, v.size - 1) * float(v.std(ddof=1)) / math.sqrt(v.size)
    return m - half, m + half
