"""Claims checker: verdicts follow the numbers, both ways, with the seed spread."""

import math

import numpy as np
import pytest
import xarray as xr
from scipy import stats

from forcechains.study import claims, claims_markdown
from forcechains.study.claim_statistics import paired
from forcechains.study.verdicts import FAILS, HOLDS, ONE_SEED, UNCHECKED, UNRESOLVED, Sweep
from tests.conftest import analysis


def levels(**kw) -> dict:
    """The claims' test level and margin of the default config, ``kw`` on top."""
    a = analysis()
    return {"alpha": a["claim_alpha"], "margin": a["claim_margin"], **kw}


def check(ds, **kw):
    return claims.check(ds, **levels(**kw))


def to_markdown(found, ds, **kw):
    return claims_markdown.to_markdown(found, ds, **levels(**kw))


#: The amorphous reference at D_size 1: (mean, sd over its seeds) of each order measure.
REF = {"psi6": (0.64, 0.01), "psi6_global": (0.06, 0.01), "g_first_min": (0.36, 0.015)}


def spread(n, sd):
    """n values of mean 0 and sample standard deviation exactly ``sd`` (0 for one)."""
    z = np.arange(n) - (n - 1) / 2
    return sd * z / z.std(ddof=1) if n > 1 else np.zeros(n)


def dataset(
    nf_dis,
    nf_coh,
    tension,
    psi6,
    noise=0.005,
    seeds=(1, 2, 3),
    order=None,
    ref=REF,
    ref_seeds=(1, 2, 3),
    order_noise=0.003,
):
    """Synthetic sweep, 3 seeds: N_F per D_size at D_cohesion 0 (``nf_dis``), and at
    D_size 0.1 and 1 for D_cohesion 0.5 and 1 (``nf_coh[s][1:]``; index 0 is unused, the
    cohesionless value comes from ``nf_dis``), tension per D_cohesion. Order measures per
    D_size: local ``psi6`` and ``order`` = {psi6_global: {...}, g_first_min: {...}} (the same
    spread ``order_noise`` over seeds for D_size > 0); the amorphous reference at D_size 1
    from ``ref`` (mean, sd) on ``ref_seeds`` (None: no reference)."""
    sizes = [0.0, 0.005, 0.05, 0.1, 1.0]
    coh = [0.0, 0.5, 1.0]
    seeds = list(seeds)
    n = len(seeds)
    rng = np.random.default_rng(0)
    shape = (len(sizes), len(coh), len(seeds))
    measures = {"psi6": psi6, **(order or {})}
    NF = np.full(shape, np.nan)
    T = np.full(shape, np.nan)
    orders = {k: np.full(shape, np.nan) for k in measures}
    conv = np.full(shape, -1)
    for i, s in enumerate(sizes):
        NF[i, 0] = nf_dis[s] + noise * rng.standard_normal(n) * (s > 0)
        T[i, 0] = 0.0
        conv[i, 0] = 1
        for k, values in measures.items():
            orders[k][i, :] = values[s] + spread(n, order_noise) * (s > 0)
    for i, s in enumerate(sizes):
        if s in (0.1, 1.0):
            for k in (1, 2):
                NF[i, k] = nf_coh[s][k] + noise * rng.standard_normal(n)
                T[i, k] = tension[k]
                conv[i, k] = 1
    dims = ("D_size", "D_cohesion", "seed")
    out = xr.Dataset(
        {"N_F": (dims, NF), "fraction_tension": (dims, T), "converged": (dims, conv)}
        | {k: (dims, v) for k, v in orders.items()},
        coords={"D_size": sizes, "D_cohesion": coh, "seed": seeds},
    )
    if ref is not None:
        rdims = ("ref_D_size", "ref_seed")
        m = len(ref_seeds)
        out = out.assign_coords(ref_D_size=[1.0], ref_seed=list(ref_seeds))
        out["ref_converged"] = (rdims, np.ones((1, m), int))
        for k, (mean, sd) in ref.items():
            out[f"ref_{k}"] = (rdims, (mean + spread(m, sd))[None, :])
    return out


PAPER = dict(
    nf_dis={0.0: 0.0, 0.005: 0.4, 0.05: 0.4, 0.1: 0.4, 1.0: 0.25},
    nf_coh={0.1: [0.4, 0.3, 0.2], 1.0: [0.25, 0.2, 0.1]},
    tension=[0.0, 0.3, 0.5],
    psi6={0.0: 1.0, 0.005: 1.0, 0.05: 0.99, 0.1: 0.98, 1.0: 0.66},
    order={
        "psi6_global": {0.0: 1.0, 0.005: 1.0, 0.05: 0.99, 0.1: 0.98, 1.0: 0.1},
        "g_first_min": {0.0: 0.0, 0.005: 0.0, 0.05: 0.0, 0.1: 0.0, 1.0: 0.33},
    },
)


def verdicts(ds):
    return {c.name: c.verdict for c in check(ds)}


def test_paper_like_data_satisfies_every_claim():
    """Data shaped as the paper describes it, 3 seeds, small noise: every claim holds."""
    v = verdicts(dataset(**PAPER))
    assert v.pop("transition") == "measured"
    assert set(v.values()) == {HOLDS}


def test_transition_is_interpolated_where_psi6_crosses():
    """Local psi6 0.98 at D_size 0.1 and 0.66 at 1: the crossing of the near-hexagonal line
    (90 % of the way from the amorphous reference's 0.64 to the lattice, 0.964) by linear
    interpolation."""
    hi = 0.64 + 0.9 * (1 - 0.64)
    (c,) = [c for c in check(dataset(**PAPER)) if c.name == "transition"]
    assert f"D_size ≈ {0.1 + (0.98 - hi) / (0.98 - 0.66) * 0.9:.2f}" in c.numbers
    assert f"line {hi:.3f}" in c.numbers


def test_order_is_judged_against_the_amorphous_reference_and_the_lattice_only():
    """No Poisson gas anywhere: the order rows name the amorphous reference's local and
    global |psi6| (and g(r) first minimum) with their seed spread, the lattice's exact
    values, the cases' values and where they lie; the header states the rule."""
    import forcechains.study.claims as claims

    assert not hasattr(claims, "psi6_random") and not hasattr(claims, "order_thresholds")
    ds = dataset(**PAPER)
    rows = {c.name: c for c in check(ds)}
    dis = rows["disorder"]
    assert "local |psi6|: amorphous (D_size 1) 0.640 ± 0.010 (n=3), lattice 1" in dis.numbers
    assert "global |<psi6>|: amorphous (D_size 1) 0.060 ± 0.010 (n=3), lattice 1" in dis.numbers
    assert "g(r) first minimum: amorphous (D_size 1) 0.360 ± 0.015 (n=3), lattice 0" in dis.numbers
    assert "D_size 1: 0.660 ± 0.003 (n=3); 6% of the way" in dis.numbers
    assert dis.tests == 3 and rows["order"].tests == 3 * 4
    md = to_markdown(check(ds), ds)
    assert "poisson" not in md.lower() and "random point" not in md.lower() and "random 0." not in md
    assert "amorphous reference" in md and "Welch" in md


def test_the_order_verdict_is_a_welch_test_of_where_the_cases_lie():
    """The claim "disordered" at D_size 1: the cases short of half way from the reference to the lattice,
    by a one-sided Welch test of the cases' seeds against the reference's mapped onto the
    midpoint (scipy.stats.ttest_ind, unequal variances). Global |<psi6>| 0.48 ± 0.037 against
    the reference's 0.06 ± 0.01 (45 % of the way): p = 0.07, not resolved; 0.75 ± 0.01 (73 %)
    significantly beyond: does not hold (at alpha / 3); 0.2: holds."""
    from forcechains.study.claim_statistics import between

    def disorder(global_at_1, sd):
        ds = dataset(**PAPER)
        ds["psi6_global"].loc[dict(D_size=1.0)] = global_at_1 + spread(3, sd)
        return next(c for c in check(ds) if c.name == "disorder"), ds

    c, ds = disorder(0.48, 0.037)
    cases = ds["psi6_global"].sel(D_size=1.0, D_cohesion=0.0).values
    refs = ds["ref_psi6_global"].values.ravel()
    p = stats.ttest_ind(cases, 0.5 * refs + 0.5, equal_var=False, alternative="less").pvalue
    assert between(cases, refs, 1.0).p_short(0.5) == pytest.approx(p)
    assert 0.05 < p < 0.1
    assert c.verdict == UNRESOLVED and "global |<psi6>|" in c.numbers and "not resolved" in c.numbers
    assert disorder(0.75, 0.01)[0].verdict == FAILS
    assert disorder(0.2, 0.01)[0].verdict == HOLDS


def test_each_claim_can_fail():
    """Data against every claim: each comparative claim does not hold (the opposite is
    significant, or equal within the margin); the order claims fail on local |psi6| (0.8 at
    D_size 0.05, short of 90 % of the way to the lattice; 0.95 at D_size 1, beyond half way)."""
    bad = dict(PAPER)
    bad["nf_dis"] = {0.0: 0.0, 0.005: 0.1, 0.05: 0.3, 0.1: 0.4, 1.0: 0.5}  # no sharp rise, rising
    bad["nf_coh"] = {0.1: [0.4, 0.45, 0.5], 1.0: [0.5, 0.6, 0.7]}
    bad["tension"] = [0.0, 0.0, 0.0]
    bad["psi6"] = {0.0: 1.0, 0.005: 1.0, 0.05: 0.8, 0.1: 0.7, 1.0: 0.95}
    v = verdicts(dataset(**bad))
    for name in ("rise", "plateau", "decrease", "cohesion", "tension", "order", "disorder"):
        assert v[name] == FAILS, name
    assert v["zero"] == HOLDS
    bad["psi6"] = {0.0: 1.0, 0.005: 1.0, 0.05: 0.8, 0.1: 0.7, 1.0: 0.6}
    assert "0.05" in next(c.numbers for c in check(dataset(**bad)) if c.name == "transition")


def test_without_a_reference_the_order_claims_are_not_checked():
    """No ref_* variables (order_reference off): the order rows say so, no verdict."""
    v = verdicts(dataset(**PAPER, ref=None))
    assert v["order"] == v["disorder"] == v["transition"] == UNCHECKED


def test_noise_larger_than_the_difference_is_not_resolved():
    """A decrease of 0.01 under seed noise 0.05: neither a decrease nor equivalence within
    the margin can be shown with 3 seeds: not resolved (absence of evidence is no verdict)."""
    noisy = dict(PAPER)
    noisy["nf_dis"] = {**PAPER["nf_dis"], 1.0: 0.39}
    (c,) = [c for c in check(dataset(**noisy, noise=0.05)) if c.name == "decrease"]
    assert c.verdict == UNRESOLVED
    assert c.seeds_needed is None or c.seeds_needed > 3


def test_one_seed_gives_no_comparative_verdict():
    """With one seed every comparative claim is "not testable (1 seed)", the order claims too
    (one seed of the sweep, or of the amorphous reference); the exact N_F = 0 of the lattice
    is still checked."""
    v = verdicts(dataset(**PAPER, seeds=(1,)))
    assert v.pop("zero") == HOLDS
    v.pop("transition")
    assert set(v.values()) == {ONE_SEED}, v
    v = verdicts(dataset(**PAPER, ref_seeds=(1,)))
    assert v["order"] == v["disorder"] == ONE_SEED


def test_constant_needs_equivalence_not_just_no_difference():
    """A plateau point 0.06 above the others (0.04 beyond the margin 0.02, seed noise 0.005)
    does not hold; 0.03 above (significant, but not significantly outside ±0.02 with 3 seeds)
    is not resolved; with a margin of 0.08 declared the first holds."""
    far, near = dict(PAPER), dict(PAPER)
    far["nf_dis"] = {**PAPER["nf_dis"], 0.05: 0.46}
    near["nf_dis"] = {**PAPER["nf_dis"], 0.05: 0.43}
    assert verdicts(dataset(**far))["plateau"] == FAILS
    assert verdicts(dataset(**near))["plateau"] == UNRESOLVED
    assert {c.name: c.verdict for c in check(dataset(**far), margin=0.08)}["plateau"] == HOLDS


def hand_built(mean, se, n=5):
    """Paired differences with exactly this mean and standard error (n seeds, evenly spread)."""
    z = np.arange(n) - (n - 1) / 2
    return paired(mean + se * math.sqrt(n) * z / z.std(ddof=1), np.zeros(n))


def plateau_verdict(d, m=6):
    """The equivalence verdict at alpha 0.05 and margin 0.02 as one of m pairs."""
    return Sweep(xr.Dataset(coords={"seed": np.arange(d.n)}), 0.05, 0.02).equivalence(d, m)


def test_a_difference_just_beyond_the_margin_follows_the_one_sided_test():
    """-0.026 ± 0.0015 (n = 5) against ±0.02 as one of 6 pairs: the verdict is the one-sided
    test of mean < -0.02, t = -4 with 4 degrees of freedom, p = 0.0081 < alpha/6 = 0.0083:
    does not hold. Its equivalence bound is 0.026 + t(0.95, 4) 0.0015 = 0.0292."""
    d = hand_built(-0.026, 0.0015)
    assert (d.n, d.mean, d.se) == (5, pytest.approx(-0.026), pytest.approx(0.0015))
    p = d.p_outside(0.02)
    assert p == pytest.approx(stats.t.cdf(-4.0, 4)) and p == pytest.approx(0.00807, abs=1e-5)
    assert p < 0.05 / 6
    assert plateau_verdict(d) == FAILS
    assert d.equivalence_bound(0.05) == pytest.approx(0.026 + 2.131847 * 0.0015, rel=1e-6)


def test_a_significant_difference_inside_the_margin_is_not_a_failure():
    """-0.019 ± 0.0015 (n = 5): significantly below 0 (p = 1.1e-4, below the alpha/12 of a
    two-sided test against 0, which said "does not hold" before) but inside ±0.02, and TOST
    does not confirm it (p = 0.27 from below): not resolved."""
    d = hand_built(-0.019, 0.0015)
    assert d.p_less() == pytest.approx(1.1e-4, abs=1e-5) and d.p_less() < 0.05 / 12
    assert d.p_equivalent(0.02) == pytest.approx(stats.t.sf(1 / 1.5, 4)) and d.p_equivalent(0.02) > 0.05
    assert d.p_outside(0.02) > 0.05 / 6
    assert plateau_verdict(d) == UNRESOLVED


def test_a_difference_well_outside_the_margin_does_not_hold_and_one_inside_holds():
    """-0.045 ± 0.002 (n = 5): the one-sided test of mean < -0.02 gives p far below
    alpha/6: does not hold. -0.005 ± 0.0015 passes TOST at alpha: holds; +0.045 ± 0.002
    fails from above as -0.045 does from below."""
    d = hand_built(-0.045, 0.002)
    assert d.p_outside(0.02) == pytest.approx(stats.t.cdf(-12.5, 4)) and d.p_outside(0.02) < 1e-3
    assert plateau_verdict(d) == FAILS
    assert plateau_verdict(hand_built(0.045, 0.002)) == FAILS
    assert plateau_verdict(hand_built(-0.005, 0.0015)) == HOLDS


def test_the_plateau_row_reports_its_equivalence_bound():
    """The plateau's bound is the largest over its pairs of |mean| + t(0.95, n-1) se, rounded
    up to the next 0.001; the table shows "constant within ±bound: holds", and declaring
    the bound as the margin makes the claim hold."""
    from forcechains.study.claims_markdown import shown

    shifted = dict(PAPER)
    shifted["nf_dis"] = {**PAPER["nf_dis"], 0.05: 0.43}
    ds = dataset(**shifted)
    (c,) = [c for c in check(ds) if c.name == "plateau"]
    sizes = [0.005, 0.05, 0.1]
    nf = {s: ds["N_F"].sel(D_size=s, D_cohesion=0.0).values for s in sizes}
    largest = max(
        paired(nf[b], nf[a]).equivalence_bound(0.05) for k, a in enumerate(sizes) for b in sizes[k + 1 :]
    )
    assert largest < c.bound <= largest + 0.001
    assert f"equivalence bound ±{c.bound:.3f}" in c.numbers
    assert f"constant within ±{c.bound:.3f}: holds" in shown(c)
    assert f"constant within ±{c.bound:.3f}: holds" in to_markdown(check(ds), ds)
    assert {c.name: c.verdict for c in check(ds, margin=c.bound)}["plateau"] == HOLDS


def test_the_default_margin_says_where_it_comes_from():
    """The default margin is the schema's default of analysis.claim_margin; the schema's
    description and the claims header name its source, the default protocol's N_F error,
    and the quoted range 0.0015-0.023 is that of the committed benchmark file."""
    import pandas as pd
    import yaml

    from forcechains.study.claims_markdown import header
    from forcechains.study.verdicts import MARGIN_SOURCE
    from tests.conftest import ROOT, SCHEMA

    spec = yaml.safe_load(SCHEMA.read_text())["properties"]["analysis"]["properties"]["claim_margin"]
    margin = analysis()["claim_margin"]
    assert spec["default"] == margin
    source = "docs/benchmarks/speed_vs_error/speed_vs_error.csv"
    assert source in spec["description"] and source in MARGIN_SOURCE
    table = pd.read_csv(ROOT / source)
    e = table.loc[table["protocol"] == "fast", "e_N_F"]
    assert len(e) == 18
    assert f"{e.min():.2g}-{e.max():.2g}" == "0.0015-0.023"
    assert "0.0015-0.023" in MARGIN_SOURCE and "0.0015-0.023" in spec["description"]
    text = " ".join(header(dataset(**PAPER), 0.05, margin))
    assert MARGIN_SOURCE in text and f"its default {margin:g} is" in text


def test_missing_cases_are_unchecked_and_markdown_lists_all():
    """Claims whose cases are absent are "not checked"; the table has one row per claim."""
    ds = dataset(**PAPER).sel(D_size=[0.1, 1.0])
    v = verdicts(ds)
    assert v["zero"] == UNCHECKED and v["rise"] == UNCHECKED
    md = to_markdown(check(ds), ds).split("## Packing order")[0]
    assert md.count("\n| ") == 1 + 9  # header + one row per claim and the transition


def test_figures_mark_unconverged_and_failed_cases():
    """A not-converged case is a red cross at its value; a failed one (NaN) a red
    triangle at N_F = 0; neither enters the mean line."""
    import matplotlib

    from forcechains.study.dataset_figures import nf_vs_disorder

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


def test_a_claim_over_every_d_size_fails_only_at_alpha_over_m():
    """N_F rising with D_cohesion at D_size 0.1 by +0.035 ± 0.01 (3 seeds, one-sided p = 0.036)
    and falling clearly at D_size 1: the rise is significant at alpha = 0.05 but not at
    alpha/2 = 0.025 for the claim's 2 tests, so "N_F decreases with D_cohesion" is not
    resolved, not "does not hold"."""
    ds = dataset(**PAPER, noise=0.0)
    d = hand_built(0.035, 0.01, n=3)
    ds["N_F"].loc[dict(D_size=0.1, D_cohesion=1.0)] = 0.4 + d.values
    assert d.p_greater() == pytest.approx(stats.t.sf(3.5, 2)) and 0.025 < d.p_greater() < 0.05
    (c,) = [c for c in check(ds) if c.name == "cohesion"]
    assert (c.tests, c.verdict) == (2, UNRESOLVED)
    assert "D_size 0.1 (0 -> 1): +0.035 ± 0.010 (n=3) not resolved" in c.numbers
    assert "D_size 1 (0 -> 1): -0.150 ± 0.000 (n=3) holds" in c.numbers


def test_the_claims_page_tables_the_order_of_every_group_the_lattice_and_the_reference():
    """Below the claims: local |psi6|, global |<psi6>| and g(r) first minimum (mean ± sd over
    converged seeds) of every group of cases, the perfect lattice's exact values beside them
    and the amorphous reference's."""
    ds = dataset(**PAPER)
    table = to_markdown(check(ds), ds).split("## Packing order")[1]
    assert "| local \\|psi6\\| | global \\|<psi6>\\| | g(r) first minimum |" in table
    assert "| perfect lattice (exact) | — | 1 | 1 | 0 |" in table
    assert "| D_size 1, D_cohesion 0 | 3 | 0.660 ± 0.003 | 0.100 ± 0.003 | 0.330 ± 0.003 |" in table
    assert "| amorphous reference, D_size 1 | 3 | 0.640 ± 0.010 | 0.060 ± 0.010 | 0.360 ± 0.015 |" in table
    assert table.count("\n| D_size ") == 5 + 2 * 2  # cohesionless D_size, and 0.1, 1 at two cohesions


def test_the_claims_page_names_the_extra_axes_it_read_at_and_a_measure_the_reference_lacks():
    """A dataset read at its extra axes' defaults says so on the page's third line, below the
    title and above the rules; a dataset without extra axes has no such line. A reference
    without one order measure shows "—" for it, the others as mean ± sd."""
    ds = dataset(**PAPER)
    plain = to_markdown(check(ds), ds).splitlines()
    assert plain[2].startswith("3 seed(s) per point.") and not any("extra axes" in ln for ln in plain)
    ds.attrs["axes_selected"] = "pressure = 4 (the default)"
    lines = to_markdown(check(ds), ds).splitlines()
    assert lines[:2] == plain[:2] and lines[4:] == plain[2:]
    assert lines[2:4] == ["Read at the extra axes' defaults: pressure = 4 (the default).", ""]
    partial = dataset(**PAPER).drop_vars("ref_g_first_min")
    (row,) = [ln for ln in to_markdown(check(partial), partial).splitlines() if ln.startswith("| amorphous")]
    assert row == "| amorphous reference, D_size 1 | 3 | 0.640 ± 0.010 | 0.060 ± 0.010 | — |"
