"""Small-sample statistics against tabulated values and their definitions."""

import math

import numpy as np
import pytest
from scipy import stats

from forcechains.stats import paired, t_interval, t_ppf, t_sf


@pytest.mark.parametrize(
    "q, df, t",
    [
        (0.95, 1, 6.313752),
        (0.95, 2, 2.919986),
        (0.975, 4, 2.776445),
        (0.95, 10, 1.812461),
        (0.975, 30, 2.042272),
    ],
)
def test_t_quantiles_equal_the_tables(q, df, t):
    """Student's t quantiles (standard tables, 6 digits)."""
    assert t_ppf(q, df) == pytest.approx(t, abs=2e-6)
    assert t_sf(t, df) == pytest.approx(1 - q, abs=1e-7)


def test_paired_tests_and_equivalence():
    """Differences 0.10, 0.11, 0.12: mean 0.11, sd 0.01; greater is significant, less not;
    equivalent within 0.2 but not within 0.05; the seeds to resolve a 0.11 shift are 2."""
    d = paired(np.array([1.10, 1.11, 1.12, np.nan]), np.array([1.0, 1.0, 1.0, 1.0]))
    assert (d.n, d.mean, d.sd) == (3, pytest.approx(0.11), pytest.approx(0.01))
    assert d.p_greater() == pytest.approx(t_sf(0.11 / (0.01 / math.sqrt(3)), 2))
    assert d.p_greater() < 0.01 < 0.99 < d.p_less()
    assert d.p_equivalent(0.2) < 0.05 < d.p_equivalent(0.05)
    assert d.seeds_to_resolve(0.05) == 2


def test_one_sided_tests_are_the_paired_t_test_against_a_shift():
    """p_greater(c) and p_less(c) are scipy's paired t-test (ttest_rel) of a - b against the
    shift c, one-sided; TOST is the larger of the tests against -margin and +margin, the
    outside test the smaller of those in the other direction."""
    a = np.array([0.41, 0.42, 0.40, 0.43, 0.41])
    b = np.array([0.39, 0.41, 0.40, 0.40, 0.385])
    d = paired(a, b)
    for c in (-0.02, 0.0, 0.01, 0.02):
        assert d.p_greater(c) == pytest.approx(stats.ttest_rel(a - c, b, alternative="greater").pvalue)
        assert d.p_less(c) == pytest.approx(stats.ttest_rel(a - c, b, alternative="less").pvalue)
    assert d.p_equivalent(0.02) == max(d.p_greater(-0.02), d.p_less(0.02))
    assert d.p_outside(0.02) == min(d.p_less(-0.02), d.p_greater(0.02))


def test_equivalence_bound_is_the_smallest_margin_tost_passes_at():
    """The bound |mean| + t(1 - alpha, n - 1) se: TOST at alpha passes just above it and
    not just below it (p = alpha on it); identical differences give |mean|, one seed NaN."""
    d = paired(np.array([-0.030, -0.024, -0.027, -0.022, -0.027]), np.zeros(5))
    bound = d.equivalence_bound(0.05)
    assert bound == pytest.approx(abs(d.mean) + t_ppf(0.95, 4) * d.se)
    assert d.p_equivalent(bound) == pytest.approx(0.05)
    assert d.p_equivalent(bound * 1.001) < 0.05 < d.p_equivalent(bound * 0.999)
    assert paired(np.full(3, 0.01), np.zeros(3)).equivalence_bound(0.05) == pytest.approx(0.01)
    assert math.isnan(paired(np.array([0.1]), np.array([0.0])).equivalence_bound(0.05))


def test_t_interval_covers_the_mean_with_the_t_quantile():
    """95 % t-interval of 1, 2, 3: 2 ± t(0.975, 2) / sqrt(3); one value: the value."""
    lo, hi = t_interval([1.0, 2.0, 3.0])
    assert (lo + hi) / 2 == pytest.approx(2.0)
    assert (hi - lo) / 2 == pytest.approx(4.302653 / math.sqrt(3), rel=1e-6)
    assert t_interval([5.0]) == (5.0, 5.0)


def test_differences_equal_up_to_round_off_are_exact():
    """0.1 - 0.25 in three seeds, one of them a last bit off: sd 0 and exact one-sided p
    (0 for the true direction, 1 for the other), no t-test on round-off."""
    d = paired(np.array([0.1, 0.1, np.nextafter(0.1, 1.0)]), np.full(3, 0.25))
    assert np.ptp(d.values) > 0
    assert d.sd == 0.0 and d.p_less() == 0.0 and d.p_greater() == 1.0
