"""Small-sample statistics against tabulated values and their definitions."""

import math

import numpy as np
import pytest
from scipy import stats

from forcechains.study.claim_statistics import paired, t_interval, t_ppf, t_sf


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


def test_between_places_cases_on_the_line_from_a_reference_to_an_exact_value():
    """Between: the fraction of the way from the reference's mean to the exact value, and
    one-sided Welch tests of it against phi, equal to scipy's ttest_ind of the cases against
    the reference's seeds mapped onto the point phi of the way (whose spread is (1 - phi)
    times the reference's); the same when the exact value lies below the reference (g(r) at
    its first minimum: lattice 0); a side without spread falls back to the one-sample test;
    no spread anywhere decides exactly; one seed on either side gives NaN."""
    from forcechains.study.claim_statistics import between

    cases, ref = np.array([0.45, 0.48, 0.52]), np.array([0.05, 0.06, 0.07])
    b = between(cases, ref, 1.0)
    assert b.fraction == pytest.approx((cases.mean() - 0.06) / 0.94)
    line = 0.5 * ref + 0.5
    assert b.p_short(0.5) == pytest.approx(
        stats.ttest_ind(cases, line, equal_var=False, alternative="less").pvalue
    )
    assert b.p_beyond(0.5) == pytest.approx(1 - b.p_short(0.5))
    down = between(1 - cases, 1 - ref, 0.0)  # mirrored: exact value below the reference
    assert down.fraction == pytest.approx(b.fraction)
    assert down.p_short(0.5) == pytest.approx(b.p_short(0.5))
    lattice = between([1.0, 1.0, 1.0], ref + 0.6, 1.0)
    p = stats.ttest_1samp(0.1 * (ref + 0.6) + 0.9, 1.0, alternative="less").pvalue
    assert lattice.p_beyond(0.9) == pytest.approx(p)
    assert between([1.0, 1.0], [0.6, 0.6], 1.0).p_beyond(0.9) == 0.0
    assert math.isnan(between([0.5], ref, 1.0).p_short(0.5))
    assert math.isnan(between(cases, [0.06], 1.0).p_short(0.5))
    assert math.isnan(between(cases, [0.06, np.nan], 1.0).p_short(0.5))


def test_between_reports_each_sides_mean_and_sample_spread():
    """Between's summaries are the sample mean and the sample standard deviation (ddof 1) of
    each side; one seed has no spread (NaN) and no seed no mean (NaN)."""
    from forcechains.study.claim_statistics import Between

    b = Between(cases=np.array([0.2, 0.4, 0.9]), reference=np.array([0.1]), exact=1.0)
    assert b.mean_cases == pytest.approx(0.5) and b.sd_cases == pytest.approx(np.std([0.2, 0.4, 0.9], ddof=1))
    assert b.mean_reference == 0.1 and math.isnan(b.sd_reference)
    assert b.n_cases == 3 and b.n_reference == 1
    none = Between(cases=np.array([]), reference=np.array([0.1, 0.3]), exact=1.0)
    assert math.isnan(none.mean_cases) and none.sd_reference == pytest.approx(np.std([0.1, 0.3], ddof=1))
