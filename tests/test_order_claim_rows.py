"""The packing-order rows (``forcechains.study.order_claims``) in full: a seed spread's text, the
reference each D_size is judged against, the rows and their messages when a reference, a
measure or a case is missing, the transition's interpolation and its absence, one seed."""

import numpy as np
import pytest

from forcechains.study import order_claims as oc
from forcechains.study.verdicts import MEASURED, ONE_SEED, UNCHECKED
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
