"""Small-sample statistics over seeds: paired one-sided t-tests, equivalence (TOST), the
equivalence bound and t-intervals; and the unpaired (Welch) test of where a set of cases lies
on the line from a reference set to an exact value. The t distribution and the tests are
``scipy.stats`` (``stats.t``, ``stats.ttest_1samp`` on the paired differences,
``stats.ttest_ind`` for Welch); ``t_sf`` and ``t_ppf`` are thin wrappers, tested against
tabulated values."""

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
    d = np.asarray(a, float) - np.asarray(b, float)  # pragma: no mutate: dtype
    d = d[np.isfinite(d)]
    sd = float(d.std(ddof=1)) if d.size > 1 else math.nan
    if d.size > 1 and _constant(d):
        sd = 0.0
    return Paired(d, float(d.mean()) if d.size else math.nan, sd, int(d.size))


def t_interval(values, level: float = 0.95) -> tuple[float, float]:
    """Two-sided t-interval of the mean of ``values`` (finite ones); the value itself
    for a single one."""
    v = np.asarray(values, float)  # pragma: no mutate: dtype
    v = v[np.isfinite(v)]
    if v.size == 0:
        return math.nan, math.nan
    m = float(v.mean())
    if v.size == 1:
        return m, m
    half = t_ppf(0.5 + level / 2, v.size - 1) * float(v.std(ddof=1)) / math.sqrt(v.size)
    return m - half, m + half


def _finite(values) -> np.ndarray:
    v = np.asarray(values, float).ravel()  # pragma: no mutate: dtype
    return v[np.isfinite(v)]


def _constant(v: np.ndarray) -> bool:
    """Equal values up to round-off (spread below 1e-12 of their size)."""
    return bool(np.ptp(v) <= 1e-12 * max(float(np.abs(v).max()), 1e-300))  # pragma: no mutate: tie


@dataclass(frozen=True)
class Between:
    """Where the cases (seed values ``cases``) lie on the line from a reference (seed values
    ``reference``, independent of the cases: unpaired) to an exact value ``exact`` (known
    without spread, e.g. the perfect lattice's): the fraction of the way
    (mean cases - mean reference) / (exact - mean reference), 0 at the reference, 1 at the
    exact value, and one-sided Welch tests of it against a given fraction ``phi``.

    "fraction > phi" is "mean cases lies beyond reference + phi (exact - reference) on the
    exact value's side": a Welch test of the cases against the reference's seeds mapped onto
    that point, (1 - phi) r_k + phi exact, whose mean is the point and whose variance is
    (1 - phi)^2 that of the reference (``scipy.stats.ttest_ind``, ``equal_var=False``)."""

    cases: np.ndarray = field(repr=False, compare=False)
    reference: np.ndarray = field(repr=False, compare=False)
    exact: float

    @property
    def n_cases(self) -> int:
        return int(self.cases.size)

    @property
    def n_reference(self) -> int:
        return int(self.reference.size)

    @staticmethod
    def _sd(v: np.ndarray) -> float:
        return float(v.std(ddof=1)) if v.size > 1 else math.nan

    @staticmethod
    def _mean(v: np.ndarray) -> float:
        return float(v.mean()) if v.size else math.nan

    @property
    def mean_cases(self) -> float:
        return self._mean(self.cases)

    @property
    def sd_cases(self) -> float:
        return self._sd(self.cases)

    @property
    def mean_reference(self) -> float:
        return self._mean(self.reference)

    @property
    def sd_reference(self) -> float:
        return self._sd(self.reference)

    @property
    def fraction(self) -> float:
        """(mean cases - mean reference) / (exact - mean reference); NaN where undefined."""
        span = self.exact - self.mean_reference
        if not (math.isfinite(span) and span != 0.0 and math.isfinite(self.mean_cases)):
            return math.nan
        return (self.mean_cases - self.mean_reference) / span

    def _p(self, phi: float, beyond: bool) -> float:
        """One-sided Welch p of H0: fraction <= phi (``beyond``) or fraction >= phi; NaN with
        fewer than two seeds on either side or a reference at the exact value."""
        if self.n_cases < 2 or self.n_reference < 2:
            return math.nan
        side = math.copysign(1.0, self.exact - self.mean_reference)  # pragma: no mutate: unit
        if self.exact == self.mean_reference:
            return math.nan
        line = (1.0 - phi) * self.reference + phi * self.exact
        # beyond the line on the exact value's side: the cases' mean above it (side +1) or below
        greater = beyond == (side > 0)  # pragma: no mutate: unit
        alternative = "greater" if greater else "less"
        fixed_cases, fixed_line = _constant(self.cases), _constant(line)
        if fixed_cases and fixed_line:  # no spread on either side: exact
            d = self.mean_cases - float(line.mean())
            return 0.0 if (d > 0 if greater else d < 0) else 1.0
        # one side without spread (e.g. the perfect lattice's cases): Welch's limit, the
        # one-sample t-test of the other side against it
        if fixed_cases:
            flipped = "less" if greater else "greater"
            return float(stats.ttest_1samp(line, self.mean_cases, alternative=flipped).pvalue)
        if fixed_line:
            return float(stats.ttest_1samp(self.cases, float(line.mean()), alternative=alternative).pvalue)
        # pragma: no mutate start, falsy
        return float(stats.ttest_ind(self.cases, line, equal_var=False, alternative=alternative).pvalue)
        # pragma: no mutate end

    def p_beyond(self, phi: float) -> float:
        """p of H0: fraction <= phi (small when the cases lie significantly beyond phi)."""
        return self._p(phi, True)

    def p_short(self, phi: float) -> float:
        """p of H0: fraction >= phi (small when the cases lie significantly short of phi)."""
        return self._p(phi, False)


def between(cases, reference, exact: float) -> Between:
    """:class:`Between` of the finite values of ``cases`` and ``reference``."""
    return Between(_finite(cases), _finite(reference), float(exact))
