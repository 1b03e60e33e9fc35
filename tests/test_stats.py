"""Small-sample statistics against tabulated values and their definitions."""

import math

import numpy as np
import pytest

from forcechains.stats import betainc, paired, t_interval, t_ppf, t_sf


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


def test_incomplete_beta_limits_and_symmetry():
    """I_x(a, b) = 1 - I_{1-x}(b, a); I_x(1, 1) = x; t_sf(0) = 1/2."""
    for a, b, x in ((0.5, 2.0, 0.3), (3.0, 0.5, 0.8), (1.5, 1.5, 0.5)):
        assert betainc(a, b, x) == pytest.approx(1 - betainc(b, a, 1 - x), abs=1e-12)
    assert betainc(1.0, 1.0, 0.37) == pytest.approx(0.37, abs=1e-12)
    assert t_sf(0.0, 7) == pytest.approx(0.5, abs=1e-12)


def test_paired_tests_and_equivalence():
    """Differences 0.10, 0.11, 0.12: mean 0.11, sd 0.01; greater is significant, less not;
    equivalent within 0.2 but not within 0.05; the seeds to resolve a 0.11 shift are 2."""
    d = paired(np.array([1.10, 1.11, 1.12, np.nan]), np.array([1.0, 1.0, 1.0, 1.0]))
    assert (d.n, d.mean, d.sd) == (3, pytest.approx(0.11), pytest.approx(0.01))
    assert d.p_greater() == pytest.approx(t_sf(0.11 / (0.01 / math.sqrt(3)), 2))
    assert d.p_greater() < 0.01 < 0.99 < d.p_less()
    assert d.p_equivalent(0.2) < 0.05 < d.p_equivalent(0.05)
    assert d.seeds_to_resolve(0.05) == 2


def test_t_interval_covers_the_mean_with_the_t_quantile():
    """95 % t-interval of 1, 2, 3: 2 ± t(0.975, 2) / sqrt(3); one value: the value."""
    lo, hi = t_interval([1.0, 2.0, 3.0])
    assert (lo + hi) / 2 == pytest.approx(2.0)
    assert (hi - lo) / 2 == pytest.approx(4.302653 / math.sqrt(3), rel=1e-6)
    assert t_interval([5.0]) == (5.0, 5.0)
