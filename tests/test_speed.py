"""Kernels of the speed-against-error benchmark: distances, errors, noise floors, costs."""

import numpy as np
import pytest

from forcechains import speed
from forcechains.speed import CaseResult, compare, errors, ks_distance, l2_distance


def brute_ks(a, b):
    """sup |F_a - F_b| by counting, at every sample point (the sup of two step functions
    is attained at a jump)."""
    xs = np.concatenate([a, b])
    return max(abs(np.mean(a <= x) - np.mean(b <= x)) for x in xs)


def test_ks_distance_is_the_sup_of_the_ecdf_difference():
    rng = np.random.default_rng(0)
    for n, m, shift in ((50, 70, 0.0), (30, 30, 0.3), (200, 10, 1.0)):
        a, b = rng.normal(size=n), rng.normal(size=m) + shift
        assert ks_distance(a, b) == pytest.approx(brute_ks(a, b), abs=1e-12)
        assert ks_distance(a, b) == pytest.approx(ks_distance(b, a), abs=1e-12)


def test_ks_distance_limits():
    a = np.array([0.0, 1.0, 2.0, 3.0])
    assert ks_distance(a, a) == 0.0
    assert ks_distance(a, a + 10.0) == 1.0  # disjoint supports
    assert ks_distance(a, np.array([1.5])) == 0.5
    with pytest.raises(ValueError, match="non-empty"):
        ks_distance(a, np.array([]))


def test_l2_distance_of_a_constant_offset_is_c_sqrt_length():
    dr = 0.02
    r = (np.arange(250) + 0.5) * dr  # bins covering [0, 5)
    g = np.sin(r)
    assert l2_distance(r, g, g + 0.3) == pytest.approx(0.3 * np.sqrt(5.0), rel=1e-12)
    assert l2_distance(r, g, g) == 0.0
    with pytest.raises(ValueError, match="same length"):
        l2_distance(r, g, g[:-1])


def case(N_F, y=10.0, shift=0.0, steps=1000, seconds=1.0, converged=True, seed=0):
    rng = np.random.default_rng(seed)
    r = (np.arange(100) + 0.5) * 0.05
    return CaseResult(
        N_F=N_F,
        y_indenter=y,
        s=rng.exponential(size=400) + shift,
        r=r,
        g_r=1.0 + np.sin(3 * r + seed) * np.exp(-r) + shift,
        steps=steps,
        particles=600,
        wall_seconds=seconds,
        converged=converged,
    )


def reference_cases():
    nf = {1: 0.40, 2: 0.42, 3: 0.44}
    return {(0.1, 0.0, s): case(nf[s], y=10.0 + 0.01 * s, seed=s, steps=100_000, seconds=10.0) for s in nf}


def test_reference_against_itself_has_zero_error_and_unit_speedup():
    ref = reference_cases()
    table, summary = compare({"ref": ref, "same": dict(ref)}, "ref")
    row = table[table.protocol == "same"].iloc[0]
    for m in speed.METRICS:
        assert row[f"error_{m}"] == 0.0
    assert row["floor_N_F"] == pytest.approx(np.std([0.40, 0.42, 0.44], ddof=1))
    assert row["floor_y_indenter"] == pytest.approx(np.std([10.01, 10.02, 10.03], ddof=1))
    assert row["speedup"] == 1.0 and row["within_floor"]
    assert bool(summary.set_index("protocol").loc["same", "as_accurate"])


def test_errors_are_differences_of_seed_means_and_pooled_distributions():
    ref = reference_cases()
    shifted = {
        k: case(c.N_F + 0.04, y=c.y_indenter, seed=k[2], steps=5_000, seconds=0.5) for k, c in ref.items()
    }
    table, summary = compare({"ref": ref, "fast": shifted}, "ref")
    row = table[table.protocol == "fast"].iloc[0]
    assert row["error_N_F"] == pytest.approx(0.04)
    assert row["ratio_N_F"] == pytest.approx(0.04 / 0.02)  # floor = std of 0.40, 0.42, 0.44
    assert row["speedup"] == pytest.approx(20.0) and row["speedup_seconds"] == pytest.approx(20.0)
    assert not row["within_floor"]
    s = summary.set_index("protocol").loc["fast"]
    assert s["worst_ratio"] == pytest.approx(2.0) and not s["as_accurate"]


def test_distribution_floor_is_the_mean_distance_between_reference_seeds():
    ref = list(reference_cases().values())
    out = errors(ref, ref)
    pairs = [(0, 1), (0, 2), (1, 2)]
    assert out["floor_stress_ks"] == pytest.approx(
        np.mean([ks_distance(ref[i].s, ref[j].s) for i, j in pairs])
    )
    assert out["floor_g_r_l2"] == pytest.approx(
        np.mean([l2_distance(ref[0].r, ref[i].g_r, ref[j].g_r) for i, j in pairs])
    )


def test_a_protocol_with_an_unconverged_case_is_not_as_accurate():
    ref = reference_cases()
    bad = dict(ref)
    bad[(0.1, 0.0, 2)] = case(0.42, converged=False, seed=2)
    table, summary = compare({"ref": ref, "bad": bad}, "ref")
    row = table[table.protocol == "bad"].iloc[0]
    assert row["converged"] == 2 and not row["within_floor"]


def test_compare_refuses_mismatched_cases_and_unknown_reference():
    ref = reference_cases()
    with pytest.raises(ValueError, match="differ"):
        compare({"ref": ref, "other": {(0.2, 0.0, 1): ref[(0.1, 0.0, 1)]}}, "ref")
    with pytest.raises(ValueError, match="not among"):
        compare({"ref": ref}, "paper")


def test_markdown_summary_has_one_row_per_protocol_with_the_verdict():
    ref = reference_cases()
    shifted = {k: case(c.N_F + 0.04, y=c.y_indenter, seed=k[2]) for k, c in ref.items()}
    _, summary = compare({"ref": ref, "fast": shifted}, "ref")
    lines = speed.markdown(summary).splitlines()
    assert len(lines) == 4
    assert lines[2].startswith("| ref | 1.0 |") and lines[2].endswith("| yes |")
    assert lines[3].startswith("| fast |") and lines[3].endswith("| no |") and "| 2.00 |" in lines[3]


def test_twin_error_raises_the_floor_only_where_it_exceeds_the_seed_spread():
    """floor = max(seed spread, the round-off twin's error); ratio_seed keeps the seed spread."""
    ref = reference_cases()
    twin = {k: case(c.N_F + 0.05, y=c.y_indenter, seed=k[2]) for k, c in ref.items()}  # N_F off by 0.05
    cand = {k: case(c.N_F + 0.04, y=c.y_indenter, seed=k[2]) for k, c in ref.items()}
    table, summary = compare({"ref": ref, "twin": twin, "cand": cand}, "ref", twin="twin")
    row = table[table.protocol == "cand"].iloc[0]
    assert row["floor_seed_N_F"] == pytest.approx(0.02) and row["twin_error_N_F"] == pytest.approx(0.05)
    assert row["floor_N_F"] == pytest.approx(0.05) and row["ratio_N_F"] == pytest.approx(0.8)
    assert row["ratio_seed_N_F"] == pytest.approx(2.0)
    assert row["floor_y_indenter"] == row["floor_seed_y_indenter"]  # twin error 0 there
    assert bool(summary.set_index("protocol").loc["cand", "as_accurate"])
    with pytest.raises(ValueError, match="twin protocol 'nope'"):
        compare({"ref": ref}, "ref", twin="nope")


def test_a_difference_below_two_standard_errors_of_the_means_is_not_detectable():
    """With 3 seeds two seed means of the same statistics differ by sqrt(2/3) x the seed
    spread (one standard deviation): N_F off by 1.5 spreads fails the strict floor but
    is not detectable (< 2 sqrt(2/3) = 1.63); off by 2 spreads it is."""
    from forcechains.speed import resolution

    assert resolution("N_F", 3) == pytest.approx(2 * np.sqrt(2 / 3))
    assert resolution("stress_ks", 3) == 1.0
    ref = reference_cases()
    near = {k: case(c.N_F + 0.03, y=c.y_indenter, seed=k[2]) for k, c in ref.items()}
    far = {k: case(c.N_F + 0.04, y=c.y_indenter, seed=k[2]) for k, c in ref.items()}
    table, summary = compare({"ref": ref, "near": near, "far": far}, "ref")
    s = summary.set_index("protocol")
    assert not s.loc["near", "as_accurate"] and s.loc["near", "indistinguishable"]
    assert not s.loc["far", "indistinguishable"]
