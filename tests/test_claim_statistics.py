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


def test_two_seeds_are_enough_for_every_paired_test():
    """Two seeds give a sample spread (ddof 1), a finite p, an equivalence bound and a seed
    count; only one seed is too few."""
    d = paired(np.array([0.10, 0.14]), np.zeros(2))
    assert d.n == 2 and d.sd == pytest.approx(np.std([0.10, 0.14], ddof=1))
    assert d.p_greater() == pytest.approx(stats.ttest_1samp([0.10, 0.14], 0.0, alternative="greater").pvalue)
    assert d.equivalence_bound(0.05) == pytest.approx(0.12 + t_ppf(0.95, 1) * d.sd / math.sqrt(2))
    assert d.seeds_to_resolve(0.05) is not None
    one = paired(np.array([0.1]), np.array([0.0]))
    assert math.isnan(one.p_greater()) and one.seeds_to_resolve(0.05) is None


def test_one_or_no_seed_gives_nan_without_a_numpy_warning():
    """The guards of one seed (no spread) and no seed (no mean) give NaN themselves: numpy's
    degrees-of-freedom and empty-slice warnings never fire."""
    import warnings

    from forcechains.study.claim_statistics import Between

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        one = paired(np.array([0.3]), np.array([0.1]))
        none = paired(np.array([np.nan, 0.2]), np.array([0.1, np.nan]))
        b = Between(cases=np.array([]), reference=np.array([0.4]), exact=1.0)
        summaries = (b.mean_cases, b.sd_reference)
    assert (one.n, one.mean) == (1, pytest.approx(0.2)) and math.isnan(one.sd)
    assert none.n == 0 and math.isnan(none.mean) and math.isnan(none.sd)
    assert all(math.isnan(v) for v in summaries)


def test_two_differences_equal_up_to_round_off_are_exact():
    """With two seeds too, differences a last bit apart have sd 0 (exact tests)."""
    d = paired(np.array([0.3, 0.1 + 0.2]), np.zeros(2))
    assert np.ptp(d.values) > 0 and d.sd == 0.0 and d.p_greater() == 0.0


def test_spreads_above_round_off_are_not_constant_at_any_scale():
    """_constant: a spread of 1e-12 of the values' size or less is round-off, at every size;
    a larger one is not, also for values far below 1 (no absolute floor of the bound)."""
    from forcechains.study.claim_statistics import _constant

    for size in (1e-13, 1e-6, 1.0, 1e6):
        assert _constant(np.array([size, size * (1 + 5e-13)]))
        assert not _constant(np.array([size, size * (1 + 1e-9)]))
    assert _constant(np.zeros(3))


def test_identical_differences_test_exactly_with_ties_not_significant():
    """sd 0: p 0 when the mean lies strictly beyond the shift, 1 otherwise, on the shift too."""
    d = paired(np.full(3, 0.02), np.zeros(3))
    assert (d.p_greater(0.01), d.p_greater(0.02), d.p_greater(0.03)) == (0.0, 1.0, 1.0)
    assert (d.p_less(0.03), d.p_less(0.02), d.p_less(0.01)) == (0.0, 1.0, 1.0)


def test_seeds_to_resolve_is_the_first_count_strictly_past_the_critical_t():
    """The smallest n with |mean| / (sd / sqrt n) > t(1 - alpha, n - 1): strictly, as p < alpha
    (at n = 4 the statistic equals the quantile, so 5); sd 0 needs 2 seeds; a shift that needs
    more than ``limit`` (1000 by default) seeds gives None, and exactly ``limit`` its count."""
    import warnings

    from forcechains.study.claim_statistics import Paired

    q = stats.t.ppf(0.95, 3)
    tie = Paired(np.zeros(3), mean=q, sd=2.0, n=3)
    assert tie.seeds_to_resolve(0.05) == 5
    assert Paired(np.zeros(3), mean=0.01, sd=0.0, n=3).seeds_to_resolve(0.05) == 2
    one = Paired(np.zeros(3), mean=0.5, sd=1.0, n=3)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # counts below 2 (no t quantile) are never tried
        n = one.seeds_to_resolve(0.05)
    assert 0.5 * math.sqrt(n) > stats.t.ppf(0.95, n - 1) >= 0.5 * math.sqrt(n - 1) * (1 - 1e-9)
    need = 1001
    far = Paired(np.zeros(3), mean=stats.t.ppf(0.95, need - 1) / math.sqrt(need) * (1 + 1e-7), sd=1.0, n=3)
    assert far.seeds_to_resolve(0.05, limit=need) == need
    assert far.seeds_to_resolve(0.05) is None and far.seeds_to_resolve(0.05, limit=need - 1) is None


def test_between_without_spread_decides_exactly_in_both_directions():
    """No spread on either side: p 0 when the cases lie strictly beyond (or short of) the
    point phi of the way, 1 otherwise; on the point itself neither is significant."""
    from forcechains.study.claim_statistics import between

    ref = [0.0, 0.0, 0.0]
    at, short, past = between([0.5] * 3, ref, 1.0), between([0.2] * 3, ref, 1.0), between([0.8] * 3, ref, 1.0)
    assert (at.p_beyond(0.5), at.p_short(0.5)) == (1.0, 1.0)
    assert (short.p_beyond(0.5), short.p_short(0.5)) == (1.0, 0.0)
    assert (past.p_beyond(0.5), past.p_short(0.5)) == (0.0, 1.0)


def test_between_against_a_reference_without_spread_is_the_one_sample_test():
    """A reference without spread maps to one point: the cases' one-sample t-test against it,
    one-sided in the direction asked."""
    from forcechains.study.claim_statistics import between

    cases = np.array([0.4, 0.6, 0.7])
    b = between(cases, [0.0, 0.0, 0.0], 1.0)
    assert b.p_beyond(0.3) == pytest.approx(stats.ttest_1samp(cases, 0.3, alternative="greater").pvalue)
    assert b.p_short(0.3) == pytest.approx(stats.ttest_1samp(cases, 0.3, alternative="less").pvalue)
