"""The verdict rules of a claim (``study.verdicts``; ``study.claims`` states them): a direction
holds when significant at alpha, does not hold when the opposite is significant or TOST puts it
inside the margin (each at alpha / m), else is not resolved; equivalence likewise; several
tests combine by intersection-union; the equivalence bound rounds up."""

import math

import numpy as np
import pytest
import xarray as xr

from forcechains.study.claim_statistics import paired
from forcechains.study.verdicts import (
    FAILS,
    HOLDS,
    ONE_SEED,
    UNCHECKED,
    UNRESOLVED,
    Sweep,
    claim_bound,
    combine,
    paired_text,
    seeds_to_resolve_all,
)

ALPHA, MARGIN = 0.05, 0.02


def sweep(n_seeds: int = 4) -> Sweep:
    ds = xr.Dataset(coords={"seed": np.arange(1, n_seeds + 1)})
    return Sweep(ds, ALPHA, MARGIN)


def d(*values):
    return paired(np.array(values), np.zeros(len(values)))


RISE = d(0.10, 0.12, 0.09, 0.11)
FALL = d(-0.10, -0.12, -0.09, -0.11)
FLAT = d(0.001, -0.001, 0.0005, -0.0005)  # well inside +-0.02
NOISE = d(0.5, -0.4, 0.3, -0.35)
WEAK = d(0.05, -0.01, 0.04, 0.02, 0.03)  # a rise significant at alpha, not at alpha / 3


def test_a_direction_holds_fails_or_is_not_resolved_by_its_tests():
    s = sweep()
    assert s.direction(RISE, +1) == HOLDS and s.direction(FALL, -1) == HOLDS
    assert s.direction(FALL, +1) == FAILS and s.direction(RISE, -1) == FAILS
    assert s.direction(FLAT, +1) == FAILS, "a change inside the margin is no rise"
    assert s.direction(NOISE, +1) == UNRESOLVED and s.direction(NOISE, -1) == UNRESOLVED


def test_only_the_refutations_are_corrected_for_the_number_of_tests():
    """The claim's own test stays at alpha; the tests that refute it are at alpha / m."""
    s = sweep()
    assert ALPHA / 3 < WEAK.p_greater() < ALPHA
    assert s.direction(WEAK, +1, m=3) == HOLDS
    assert s.direction(WEAK, -1, m=1) == FAILS
    assert s.direction(WEAK, -1, m=3) == UNRESOLVED


def test_equivalence_holds_by_tost_and_fails_outside_the_margin():
    s = sweep()
    assert s.equivalence(FLAT) == HOLDS
    assert s.equivalence(RISE) == FAILS and s.equivalence(FALL) == FAILS
    assert s.equivalence(NOISE) == UNRESOLVED
    just_out = d(0.03, 0.021, 0.027, 0.02, 0.025)
    assert ALPHA / 3 < just_out.p_outside(MARGIN) < ALPHA
    assert s.equivalence(just_out, m=1) == FAILS and s.equivalence(just_out, m=3) == UNRESOLVED


def test_one_seed_is_not_testable_and_one_pair_of_many_is_not_resolved():
    one = d(0.2)
    assert sweep(1).direction(one, +1) == ONE_SEED and sweep(1).equivalence(one) == ONE_SEED
    assert sweep(4).direction(one, +1) == UNRESOLVED and sweep(4).equivalence(one) == UNRESOLVED


def test_tests_combine_by_intersection_union():
    assert combine([]) == UNCHECKED
    assert combine([HOLDS, HOLDS]) == HOLDS
    assert combine([HOLDS, FAILS, UNRESOLVED]) == FAILS
    assert combine([HOLDS, UNRESOLVED]) == UNRESOLVED
    assert combine([FAILS, ONE_SEED]) == ONE_SEED


def test_the_equivalence_bound_rounds_up_to_the_next_thousandth():
    assert claim_bound([0.0123, 0.004]) == 0.013
    assert claim_bound([0.012]) == 0.013, "strictly above, so TOST passes at it"
    assert claim_bound([]) is None and claim_bound([0.01, math.nan]) is None


def test_seed_counts_and_the_paired_text():
    assert seeds_to_resolve_all([], ALPHA) is None
    assert seeds_to_resolve_all([RISE, d(0.0, 0.0)], ALPHA) is None
    assert seeds_to_resolve_all([RISE, WEAK], ALPHA) == max(
        RISE.seeds_to_resolve(ALPHA), WEAK.seeds_to_resolve(ALPHA)
    )
    assert paired_text(RISE) == f"+0.105 ± {RISE.se:.3f} (n=4)"
    assert paired_text(d(-0.2)) == "-0.200 (n=1)"


def test_a_sweep_reads_the_converged_seeds_only():
    ds = xr.Dataset(
        {"N_F": ("seed", [0.1, 0.2, 0.9]), "converged": ("seed", [1, 1, 0])}, coords={"seed": [1, 2, 3]}
    )
    s = Sweep(ds, ALPHA, MARGIN)
    assert s.n_seeds == 3
    assert np.isnan(s.seeds("N_F")[2]) and s.mean("N_F") == pytest.approx(0.15)
    none = Sweep(ds.assign(converged=("seed", [0, 0, 0])), ALPHA, MARGIN)
    assert math.isnan(none.mean("N_F"))


def test_significant_means_p_strictly_below_alpha():
    """Each verdict's test passes only with p < alpha (or alpha / m), never at p = alpha: the
    sweep's alpha set to the very p of a test leaves that test unpassed."""
    p = RISE.p_greater()
    assert Sweep(sweep().ds, p, MARGIN).direction(RISE, +1) == UNRESOLVED
    assert Sweep(sweep().ds, FALL.p_less(), MARGIN).direction(FALL, -1) == UNRESOLVED
    assert Sweep(sweep().ds, p, MARGIN).direction(RISE, -1) == UNRESOLVED, "the opposite at p = alpha"
    assert Sweep(sweep().ds, FLAT.p_equivalent(MARGIN), MARGIN).direction(FLAT, +1) != FAILS
    assert Sweep(sweep().ds, FLAT.p_equivalent(MARGIN), MARGIN).equivalence(FLAT) != HOLDS
    assert Sweep(sweep().ds, RISE.p_outside(MARGIN), MARGIN).equivalence(RISE) != FAILS


def test_refutation_by_equivalence_is_corrected_for_the_number_of_tests():
    """A change inside the margin refutes a direction by TOST at alpha / m, and m is 1 unless
    given, for directions and for equivalences alike."""
    s = sweep()
    near = d(0.012, -0.006, -0.012, 0.007, 0.018)
    assert ALPHA / 3 < near.p_equivalent(MARGIN) < ALPHA and min(near.p_greater(), near.p_less()) > ALPHA
    assert s.direction(near, +1) == FAILS and s.direction(near, +1, m=3) == UNRESOLVED
    weak = d(0.05, -0.01, 0.04, 0.02, 0.03)
    assert ALPHA / 2 < weak.p_greater() < ALPHA
    assert s.direction(weak, -1) == FAILS, "m = 1 by default"
    just_out = d(0.03, 0.021, 0.027, 0.02, 0.025)
    assert ALPHA / 2 < just_out.p_outside(MARGIN) < ALPHA and s.equivalence(just_out) == FAILS


def test_two_seeds_get_a_verdict_and_a_spread():
    """Two converged seeds are a paired test (not one seed): verdicts and the text's ± se."""
    two = d(0.10, 0.11)
    assert sweep(2).direction(two, +1) == HOLDS and sweep(2).equivalence(two) == FAILS
    assert paired_text(two) == f"+0.105 ± {two.se:.3f} (n=2)"


def test_a_dataset_without_seeds_has_none_and_no_values():
    """No seed dimension: n_seeds 0, so one difference is not resolved (not "1 seed"); a
    coordinate absent from the dataset has no value."""
    from forcechains.study.verdicts import has_value

    s = Sweep(xr.Dataset({"N_F": ("D_size", [0.1, 0.2])}, coords={"D_size": [0.0, 1.0]}), ALPHA, MARGIN)
    assert s.n_seeds == 0 and s.direction(d(0.2), +1) == UNRESOLVED
    assert has_value(s.ds, "D_size", 1.0) and not has_value(s.ds, "D_size", 0.5)
    assert not has_value(s.ds, "D_cohesion", 0.0)


def test_a_mean_of_no_converged_seed_is_nan_without_a_warning():
    """A sweep's mean over seeds none of which converged is NaN, by its own guard."""
    import warnings

    ds = xr.Dataset({"N_F": ("seed", [0.1, 0.2]), "converged": ("seed", [0, 0])}, coords={"seed": [1, 2]})
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert math.isnan(Sweep(ds, ALPHA, MARGIN).mean("N_F"))
