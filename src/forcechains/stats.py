"""Small-sample statistics over seeds: Student's t distribution, paired one-sided tests,
equivalence (TOST) and t-intervals. No scipy: the t tail comes from the regularized
incomplete beta function (Lentz's continued fraction), tested against tabulated values."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


def _betacf(a: float, b: float, x: float) -> float:
    tiny, eps = 1e-300, 1e-15
    c, d = 1.0, 1.0 - (a + b) * x / (a + 1.0)
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 500):
        for num in (
            m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m)),
            -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1)),
        ):
            d = 1.0 + num * d
            d = 1.0 / (d if abs(d) > tiny else tiny)
            c = 1.0 + num / c
            c = c if abs(c) > tiny else tiny
            h *= d * c
        if abs(d * c - 1.0) < eps:
            break
    return h


def betainc(a: float, b: float, x: float) -> float:
    """Regularized incomplete beta I_x(a, b), 0 <= x <= 1."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    ln = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x)
    if x < (a + 1.0) / (a + b + 2.0):
        return math.exp(ln) * _betacf(a, b, x) / a
    return 1.0 - math.exp(ln) * _betacf(b, a, 1.0 - x) / b


def t_sf(t: float, df: int) -> float:
    """P(T > t) for Student's t with ``df`` degrees of freedom."""
    tail = 0.5 * betainc(0.5 * df, 0.5, df / (df + t * t))
    return tail if t >= 0 else 1.0 - tail


def t_ppf(q: float, df: int) -> float:
    """The q-quantile of Student's t (bisection on t_sf; 0 < q < 1)."""
    lo, hi = -1e3, 1e3
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if 1.0 - t_sf(mid, df) < q:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


@dataclass(frozen=True)
class Paired:
    """Paired differences a - b over the seeds where both are finite."""

    mean: float
    sd: float
    n: int

    @property
    def se(self) -> float:
        return self.sd / math.sqrt(self.n) if self.n > 0 else math.nan

    def p_greater(self) -> float:
        """One-sided p of H0: mean <= 0 (a not greater than b)."""
        return _p(self.mean, self.se, self.n)

    def p_less(self) -> float:
        """One-sided p of H0: mean >= 0."""
        return _p(-self.mean, self.se, self.n)

    def p_equivalent(self, margin: float) -> float:
        """TOST p of H0: |mean| >= margin (equivalence within the margin when small)."""
        return max(_p(self.mean + margin, self.se, self.n), _p(margin - self.mean, self.se, self.n))

    def seeds_to_resolve(self, alpha: float, limit: int = 1000) -> int | None:
        """Smallest seed count at which this mean difference, with this spread, would be
        significant one-sided at ``alpha``; None if the mean is 0 or the spread unknown."""
        if self.n < 2 or self.mean == 0.0 or not math.isfinite(self.sd):
            return None
        if self.sd == 0.0:
            return 2
        for n in range(2, limit + 1):
            if abs(self.mean) / (self.sd / math.sqrt(n)) > t_ppf(1.0 - alpha, n - 1):
                return n
        return None


def _p(shift: float, se: float, n: int) -> float:
    if n < 2:
        return math.nan
    if se == 0.0:  # identical differences in every seed: exact
        return 0.0 if shift > 0 else 1.0
    return t_sf(shift / se, n - 1)


def paired(a: np.ndarray, b: np.ndarray) -> Paired:
    """The paired differences a - b (same seeds; NaN where either is missing)."""
    d = np.asarray(a, float) - np.asarray(b, float)
    d = d[np.isfinite(d)]
    sd = float(d.std(ddof=1)) if d.size > 1 else math.nan
    return Paired(float(d.mean()) if d.size else math.nan, sd, int(d.size))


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
