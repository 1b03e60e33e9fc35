"""The packing-order rows (``forcechains.study.order_claims``) in full: a seed spread's text, the
reference each D_size is judged against, the rows and their messages when a reference, a
measure or a case is missing, the transition's interpolation and its absence, one seed."""

import numpy as np
import pytest

from forcechains.study import order_claims as oc
from forcechains.study.verdicts import MEASURED, ONE_SEED, UNCHECKED, Sweep
from tests.test_claims import PAPER, check, dataset


def rows(ds):
    return {c.name: c for c in check(ds)}


def test_a_spread_is_the_mean_and_sample_sd_of_the_finite_seeds():
    assert oc.spread(np.array([])) == "—" and oc.spread(np.array([np.nan])) == "—"
    assert oc.spread(np.array([0.5, np.nan])) == "0.500 (n=1)"
    assert oc.spread(np.array([0.4, np.nan, 0.6])) == "0.500 ± 0.141 (n=2)"
    assert oc.spread(np.array([0.4, 0.6]), count=False) == "0.500 ± 0.141"
    assert oc.spread(np.array([0.4]), count=False) == "0.400"


def test_each_d_size_is_judged_against_the_reference_at_its_size_else_the_largest():
    ds = dataset(**PAPER)
    two = ds.drop_dims(["ref_D_size"]).assign_coords(ref_D_size=[0.1, 1.0], ref_seed=[1, 2, 3])
    two["ref_converged"] = (("ref_D_size", "ref_seed"), np.array([[1, 1, 1], [1, 0, 1]]))
    two["ref_psi6"] = (("ref_D_size", "ref_seed"), np.array([[0.7, 0.71, 0.72], [0.6, 0.9, 0.62]]))
    ref = oc.AmorphousReference(two)
    assert ref.present and ref.n_seeds == 3 and ref.sizes == [0.1, 1.0]
    assert ref.size_for(0.1) == 0.1 and ref.size_for(0.05) == 1.0 and ref.size_for(1.0) == 1.0
    assert ref.seeds("psi6", 1.0)[[0, 2]].tolist() == [0.6, 0.62] and np.isnan(ref.seeds("psi6", 1.0)[1])
    empty = ds.isel(ref_D_size=[])
    assert not oc.AmorphousReference(empty).present and oc.AmorphousReference(empty).n_seeds == 0


def test_without_a_reference_or_a_measure_or_a_case_each_row_says_so():
    why = "no amorphous reference (order_reference) in the dataset"
    for ds in (
        dataset(**PAPER, ref=None),
        dataset(**PAPER).drop_vars(["ref_psi6", "ref_psi6_global", "ref_g_first_min"]),
    ):
        got = rows(ds)
        names = ("order", "disorder", "transition")
        assert [(got[n].statement, got[n].verdict, got[n].numbers) for n in names] == [
            (oc.NEAR, UNCHECKED, why), (oc.DISORDERED, UNCHECKED, why), (oc.TRANSITION, UNCHECKED, why)
        ]  # fmt: skip
    no_one = rows(dataset(**PAPER).sel(D_size=[0.0, 0.005, 0.05, 0.1]))["disorder"]
    assert (no_one.verdict, no_one.numbers, no_one.tests) == (UNCHECKED, "cases missing", 0)
    only = dataset(**PAPER).drop_vars(["psi6_global", "g_first_min"])
    assert rows(only)["disorder"].tests == 1 and rows(only)["order"].tests == 4
    way = "of the way from the amorphous reference to the lattice"
    assert oc.NEAR == f"near-hexagonal up to D_size 0.1 (beyond 90% {way})"
    assert oc.DISORDERED == f"disordered at D_size 1 (short of 50% {way})"


def test_the_transition_row_in_full_and_without_a_crossing():
    hi = 0.64 + 0.9 * (1 - 0.64)
    t = rows(dataset(**PAPER))["transition"]
    assert t.verdict == MEASURED
    assert t.numbers == (
        f"D_size ≈ {0.1 + (0.98 - hi) / (0.98 - 0.66) * 0.9:.2f} (linear between 0.1: 0.980 and 1: 0.660; "
        f"line {hi:.3f}: 90% of the way from the amorphous reference (D_size 1, 0.640) to the lattice)"
    )
    flat = dict(PAPER, psi6={0.0: 1.0, 0.005: 1.0, 0.05: 0.99, 0.1: 0.98, 1.0: 0.97})
    assert rows(dataset(**flat))["transition"].numbers == (
        f"no crossing in D_size 0–1 (line {hi:.3f}: 90% of the way from the amorphous reference "
        "(D_size 1, 0.640) to the lattice)"
    )
    at_line = dict(PAPER, psi6={0.0: 1.0, 0.005: 1.0, 0.05: 0.99, 0.1: hi, 1.0: 0.66})
    assert rows(dataset(**at_line))["transition"].numbers.startswith("D_size ≈ 0.10 (linear between 0.1:")


def test_one_seed_of_the_sweep_or_the_reference_is_not_testable():
    assert rows(dataset(**PAPER, seeds=(1,)))["disorder"].verdict == ONE_SEED
    assert rows(dataset(**PAPER, ref_seeds=(1,)))["disorder"].verdict == ONE_SEED


@pytest.mark.parametrize("name", ["order", "disorder"])
def test_a_rows_text_names_every_measure_with_its_fraction_and_p(name):
    c = rows(dataset(**PAPER))[name]
    parts = c.numbers.split(" — ")
    assert [p.split(":")[0] for p in parts] == ["local |psi6|", "global |<psi6>|", "g(r) first minimum"]
    assert all("of the way, " in p and ", lattice " in p for p in parts)
    assert all((", largest p " in p) == (name == "order") for p in parts)
    assert all(p.endswith(": holds") for p in parts)


def sweep(seeds=(1, 2, 3)) -> Sweep:
    """A sweep of the PAPER dataset with ``seeds``, at alpha 0.05."""
    return Sweep(dataset(**PAPER, seeds=seeds), 0.05, 0.02)


def test_two_seeds_each_are_enough_for_a_placement_and_fewer_are_one_seed_or_unresolved():
    """With two finite cases and two reference seeds the placement is tested (here it holds:
    the cases sit at the lattice, far beyond 90 % of the way); one case among three seeds is not
    resolved; one seed in the sweep or in the reference is "one seed"."""
    from forcechains.study.claim_statistics import between
    from forcechains.study.verdicts import HOLDS, UNRESOLVED

    ref = oc.AmorphousReference(dataset(**PAPER))
    placed = between([0.999, 1.0], [0.64, 0.65], 1.0)
    assert placed.n_cases == 2 and placed.n_reference == 2
    assert oc._placed(sweep(), ref, placed, 0.9, True, 1) == HOLDS
    lone = between([1.0, np.nan], [0.64, 0.65, 0.66], 1.0)
    assert oc._placed(sweep(), ref, lone, 0.9, True, 1) == UNRESOLVED
    assert oc._placed(sweep(seeds=(1,)), ref, lone, 0.9, True, 1) == ONE_SEED


def test_the_opposite_fails_a_placement_only_below_alpha_over_the_number_of_tests():
    """Cases clearly short of 90 % fail "beyond 90 %" as one test; as one of m tests they fail
    only if the opposite's p is below alpha / m (Bonferroni), else the row is not resolved."""
    from forcechains.study.claim_statistics import between
    from forcechains.study.verdicts import FAILS, UNRESOLVED

    ref = oc.AmorphousReference(dataset(**PAPER))
    short = between([0.90, 0.93, 0.87], [0.64, 0.65, 0.63], 1.0)  # 0.9 is 72 % of the way
    p = short.p_short(0.9)
    assert 0.0 < p < 0.05
    assert oc._placed(sweep(), ref, short, 0.9, True, 1) == FAILS
    m = int(0.05 / p) + 1  # alpha / m < p < alpha
    assert oc._placed(sweep(), ref, short, 0.9, True, m) == UNRESOLVED


def test_the_transition_needs_the_local_order_of_the_cases_and_of_the_reference():
    """Without the cases' local |psi6|, or with no finite local |psi6| of the reference, the
    transition row is unchecked, saying which is missing; the placement rows still read the
    other measures."""
    why = "no local |psi6| of the reference"
    blank = dataset(**PAPER)
    blank["ref_psi6"] = blank["ref_psi6"] * np.nan
    no_cases = dataset(**PAPER).drop_vars("psi6")
    for ds in (blank, no_cases):
        t = rows(ds)["transition"]
        assert (t.name, t.statement, t.verdict, t.numbers) == ("transition", oc.TRANSITION, UNCHECKED, why)
    assert rows(no_cases)["order"].verdict != UNCHECKED
