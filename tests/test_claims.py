"""Claims checker: verdicts follow the numbers, both ways, with the seed spread."""

import numpy as np
import pytest
import xarray as xr

from forcechains.claims import FAILS, HOLDS, ONE_SEED, UNCHECKED, UNRESOLVED, check, to_markdown


def dataset(nf_dis, nf_coh, tension, psi6, noise=0.005, seeds=(1, 2, 3)):
    """Synthetic sweep, 3 seeds: N_F per D_size at D_cohesion 0 (``nf_dis``), and at
    D_size 0.1 and 1 for D_cohesion 0.5 and 1 (``nf_coh[s][1:]``; index 0 is unused, the
    cohesionless value comes from ``nf_dis``), tension per D_cohesion."""
    sizes = [0.0, 0.005, 0.05, 0.1, 1.0]
    coh = [0.0, 0.5, 1.0]
    seeds = list(seeds)
    n = len(seeds)
    rng = np.random.default_rng(0)
    shape = (len(sizes), len(coh), len(seeds))
    NF = np.full(shape, np.nan)
    T = np.full(shape, np.nan)
    P = np.full(shape, np.nan)
    conv = np.full(shape, -1)
    for i, s in enumerate(sizes):
        NF[i, 0] = nf_dis[s] + noise * rng.standard_normal(n) * (s > 0)
        T[i, 0] = 0.0
        P[i, 0] = psi6[s]
        conv[i, 0] = 1
    for i, s in enumerate(sizes):
        if s in (0.1, 1.0):
            for k in (1, 2):
                NF[i, k] = nf_coh[s][k] + noise * rng.standard_normal(n)
                T[i, k] = tension[k]
                P[i, k] = psi6[s]
                conv[i, k] = 1
    dims = ("D_size", "D_cohesion", "seed")
    return xr.Dataset(
        {"N_F": (dims, NF), "fraction_tension": (dims, T), "psi6": (dims, P), "converged": (dims, conv)},
        coords={"D_size": sizes, "D_cohesion": coh, "seed": seeds},
    )


PAPER = dict(
    nf_dis={0.0: 0.0, 0.005: 0.4, 0.05: 0.4, 0.1: 0.4, 1.0: 0.25},
    nf_coh={0.1: [0.4, 0.3, 0.2], 1.0: [0.25, 0.2, 0.1]},
    tension=[0.0, 0.3, 0.5],
    psi6={0.0: 1.0, 0.005: 1.0, 0.05: 0.99, 0.1: 0.98, 1.0: 0.6},
)


def verdicts(ds):
    return {c.name: c.verdict for c in check(ds)}


def test_paper_like_data_satisfies_every_claim():
    """Data shaped as the paper describes it, 3 seeds, small noise: every claim holds."""
    v = verdicts(dataset(**PAPER))
    assert v.pop("transition") == "measured"
    assert set(v.values()) == {HOLDS}


def test_transition_is_interpolated_where_psi6_crosses():
    """psi6 0.98 at D_size 0.1 and 0.6 at 1: the crossing of the ordered threshold (90 % of
    the way from the random reference to the lattice) by linear interpolation."""
    from forcechains.claims import order_thresholds

    hi, _ = order_thresholds()
    (c,) = [c for c in check(dataset(**PAPER)) if c.name == "transition"]
    assert f"D_size ≈ {0.1 + (0.98 - hi) / 0.38 * 0.9:.2f}" in c.numbers


def test_order_thresholds_come_from_the_references():
    """The random reference is the mean |psi_6| of a Poisson point set (about 0.37, not a
    number of this run); the thresholds sit 90 % and 50 % of the way to the lattice's 1."""
    from forcechains.claims import order_thresholds, psi6_random

    r = psi6_random()
    assert 0.3 < r < 0.45
    assert order_thresholds() == pytest.approx((r + 0.9 * (1 - r), r + 0.5 * (1 - r)))


def test_each_claim_can_fail():
    """Data against every claim: each comparative claim does not hold (the opposite is
    significant, or equal within the margin), the order claim fails on |psi6|."""
    bad = dict(PAPER)
    bad["nf_dis"] = {0.0: 0.0, 0.005: 0.1, 0.05: 0.3, 0.1: 0.4, 1.0: 0.5}  # no sharp rise, rising
    bad["nf_coh"] = {0.1: [0.4, 0.45, 0.5], 1.0: [0.5, 0.6, 0.7]}
    bad["tension"] = [0.0, 0.0, 0.0]
    bad["psi6"] = {0.0: 1.0, 0.005: 1.0, 0.05: 0.8, 0.1: 0.7, 1.0: 0.6}
    v = verdicts(dataset(**bad))
    assert "0.05" in next(c.numbers for c in check(dataset(**bad)) if c.name == "transition")
    for name in ("rise", "plateau", "decrease", "cohesion", "tension", "order"):
        assert v[name] == FAILS, name
    assert v["zero"] == HOLDS


def test_noise_larger_than_the_difference_is_not_resolved():
    """A decrease of 0.01 under seed noise 0.05: neither a decrease nor equivalence within
    the margin can be shown with 3 seeds: not resolved (absence of evidence is no verdict)."""
    noisy = dict(PAPER)
    noisy["nf_dis"] = {**PAPER["nf_dis"], 1.0: 0.39}
    (c,) = [c for c in check(dataset(**noisy, noise=0.05)) if c.name == "decrease"]
    assert c.verdict == UNRESOLVED
    assert c.seeds_needed is None or c.seeds_needed > 3


def test_one_seed_gives_no_comparative_verdict():
    """With one seed every comparative claim is "not testable (1 seed)"; the exact N_F = 0
    of the lattice is still checked."""
    v = verdicts(dataset(**PAPER, seeds=(1,)))
    assert v.pop("zero") == HOLDS
    v.pop("transition")
    v.pop("order")  # thresholds from references: a property of each packing, not a comparison
    assert set(v.values()) == {ONE_SEED}, v


def test_constant_needs_equivalence_not_just_no_difference():
    """A plateau whose points differ by 0.03 > margin 0.02 with small noise does not hold;
    with a margin of 0.05 declared it holds."""
    shifted = dict(PAPER)
    shifted["nf_dis"] = {**PAPER["nf_dis"], 0.05: 0.43}
    assert verdicts(dataset(**shifted))["plateau"] == FAILS
    assert {c.name: c.verdict for c in check(dataset(**shifted), margin=0.05)}["plateau"] == HOLDS


def test_missing_cases_are_unchecked_and_markdown_lists_all():
    """Claims whose cases are absent are "not checked"; the table has one row per claim."""
    ds = dataset(**PAPER).sel(D_size=[0.1, 1.0])
    v = verdicts(ds)
    assert v["zero"] == UNCHECKED and v["rise"] == UNCHECKED
    md = to_markdown(check(ds), ds)
    assert md.count("\n| ") == 1 + 8  # header + one row per claim and the transition


def test_figures_mark_unconverged_and_failed_cases():
    """A not-converged case is a red cross at its value; a failed one (NaN) a red
    triangle at N_F = 0; neither enters the mean line."""
    import matplotlib

    from forcechains.figures import nf_vs_disorder

    matplotlib.use("Agg")
    ds = dataset(**PAPER)
    ds["converged"].loc[dict(D_size=0.05, D_cohesion=0.0, seed=1)] = 0
    ds["converged"].loc[dict(D_size=1.0, D_cohesion=0.0, seed=2)] = 0
    ds["N_F"].loc[dict(D_size=1.0, D_cohesion=0.0, seed=2)] = np.nan
    ax = nf_vs_disorder(ds).axes[0]
    labels = [c.get_label() for c in ax.collections]
    assert "not converged (excluded)" in labels and "failed: no result (see dataset)" in labels
    failed = ax.collections[labels.index("failed: no result (see dataset)")]
    assert failed.get_offsets().tolist() == [[1.0, 0.0]]
