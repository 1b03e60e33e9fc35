"""Kernels of the speed-against-error benchmark: distances, paired errors against the
reference, the round-off floor of its twin, the acceptance rule, the choice on held-out
seeds, costs."""

import json
import math
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from forcechains.bench import distance, speed, speed_report
from forcechains.bench.distance import CaseResult, ks_distance, l2_distance
from forcechains.bench.speed import compare
from forcechains.study.claim_statistics import t_interval, t_ppf
from tests.conftest import ROOT


def brute_ks(a, b):
    """sup |F_a - F_b| by counting, at every sample point (the sup of two step functions
    is attained at a jump)."""
    xs = np.concatenate([a, b])
    return max(abs(np.mean(a <= x) - np.mean(b <= x)) for x in xs)


def test_ks_distance_is_the_sup_of_the_ecdf_difference():
    """The two-sample KS statistic equals sup |F_a - F_b| counted at every sample point,
    and is symmetric."""
    rng = np.random.default_rng(0)
    for n, m, shift in ((50, 70, 0.0), (30, 30, 0.3), (200, 10, 1.0)):
        a, b = rng.normal(size=n), rng.normal(size=m) + shift
        assert ks_distance(a, b) == pytest.approx(brute_ks(a, b), abs=1e-12)
        assert ks_distance(a, b) == pytest.approx(ks_distance(b, a), abs=1e-12)


def test_ks_distance_limits():
    """KS is 0 for equal samples, 1 for disjoint supports; an empty sample is refused."""
    a = np.array([0.0, 1.0, 2.0, 3.0])
    assert ks_distance(a, a) == 0.0
    assert ks_distance(a, a + 10.0) == 1.0  # disjoint supports
    assert ks_distance(a, np.array([1.5])) == 0.5
    with pytest.raises(ValueError, match="non-empty"):
        ks_distance(a, np.array([]))


def test_l2_distance_of_a_constant_offset_is_c_sqrt_length():
    """The L2 distance of g and g + c on bins covering [0, L) is c sqrt(L)."""
    dr = 0.02
    r = (np.arange(250) + 0.5) * dr  # bins covering [0, 5)
    g = np.sin(r)
    assert l2_distance(r, g, g + 0.3) == pytest.approx(0.3 * np.sqrt(5.0), rel=1e-12)
    assert l2_distance(r, g, g) == 0.0
    with pytest.raises(ValueError, match="same length"):
        l2_distance(r, g, g[:-1])


GROUPS = ((0.1, 0.0), (1.0, 1.0))
SETS = {"choose": [1, 2, 3], "confirm": [4, 5, 6]}
R = (np.arange(100) + 0.5) * 0.05


def reference_case(group: int, seed: int) -> CaseResult:
    rng = np.random.default_rng(100 * group + seed)
    return CaseResult(
        N_F=0.40 + 0.01 * seed + 0.05 * group,
        y_indenter=10.0 + 0.01 * seed,
        s=rng.exponential(size=400),
        r=R,
        g_r=1.0 + np.sin(3 * R + seed) * np.exp(-R),
        steps=100_000,
        particles=600,
        wall_seconds=10.0,
        converged=True,
    )


def reference_cases() -> dict:
    """Two groups x seeds 1-6 of a synthetic reference."""
    return {(*g, s): reference_case(i, s) for i, g in enumerate(GROUPS) for s in range(1, 7)}


def twin_of(ref: dict, steps: float = 100_000) -> dict:
    """The reference's round-off twin: N_F off by exactly 0.01 with alternating sign (floor
    0.01 in every group), the height by 1e-3 (1 + 0.1 seed) alternating, another sample of
    s, g(r) offset by 0.01 (1 + 0.1 seed)."""
    out = {}
    for k, c in ref.items():
        sign, seed = (-1) ** k[2], k[2]
        out[k] = replace(
            c,
            N_F=c.N_F + 0.01 * sign,
            y_indenter=c.y_indenter + 1e-3 * (1 + 0.1 * seed) * sign,
            s=np.random.default_rng(1000 + seed + int(10 * k[0])).exponential(size=400),
            g_r=c.g_r + 0.01 * (1 + 0.1 * seed),
            steps=steps,
        )
    return out


def shifted(ref: dict, dN_F: float, seeds=range(1, 7), steps: float = 100_000) -> dict:
    """The reference with N_F shifted by ``dN_F`` on ``seeds`` and ``steps`` everywhere."""
    return {k: replace(c, N_F=c.N_F + dN_F * (k[2] in seeds), steps=steps) for k, c in ref.items()}


def run(extra: dict, **kw):
    ref = reference_cases()
    variants = {"ref": ref, "twin": twin_of(ref), **extra}
    table, summary = compare(variants, "ref", "twin", kw.pop("seed_sets", SETS), **kw)
    return table, summary.set_index(["protocol", "seed_set"])


def test_a_candidate_identical_to_the_reference_has_zero_error_and_is_accepted():
    """Paired with the reference case by case, an identical protocol has e = 0 for every
    observable and case (ratio 0) and is accepted on both seed sets; so is the reference."""
    ref = reference_cases()
    table, summary = run({"same": dict(ref)})
    rows = table[table.protocol == "same"]
    for m in distance.METRICS:
        assert (
            (rows[f"e_{m}"] == 0).all() and (rows[f"ratio_{m}"] == 0).all() and (rows[f"floor_{m}"] > 0).all()
        )
    assert rows["floor_N_F"].to_numpy() == pytest.approx(0.01)
    for seed_set in SETS:
        assert summary.loc[("same", seed_set), "accepted"] and summary.loc[("ref", seed_set), "accepted"]
        assert summary.loc[("same", seed_set), "speedup"] == 1.0


def test_a_candidate_equal_to_the_twin_is_accepted_with_its_errors_at_the_floor():
    """A protocol that lands where the twin lands has e_k = f_k in every case: ratio 1 on
    every group and observable, the upper bound of mean (e - f) is 0 <= 0.5 mean f, and no
    group is shifted (|mean d| <= mean |d| = floor): accepted."""
    ref = reference_cases()
    table, summary = run({"like_twin": twin_of(ref)})
    rows = table[table.protocol == "like_twin"]
    for m in distance.METRICS:
        assert (rows[f"ratio_{m}"] == 1.0).all()
    assert not rows[["shifted_N_F", "shifted_y_indenter"]].any().any()
    for seed_set in SETS:
        s = summary.loc[("like_twin", seed_set)]
        assert s["accepted"] and s["ucb_N_F"] == 0.0 and s["limit_N_F"] == pytest.approx(0.005)


def test_a_systematic_shift_of_five_floors_is_rejected_by_rules_b_and_c():
    """N_F off by +0.05 = 5 x the floor in every case: every group's t-interval of mean d
    lies above +floor (rule c) and the pooled upper bound of mean (e - f) = 0.04 exceeds
    0.5 x floor = 0.005 (rule b); the other observables, equal to the reference's, pass."""
    ref = reference_cases()
    table, summary = run({"biased": shifted(ref, 0.05)})
    rows = table[table.protocol == "biased"]
    assert rows["d_N_F"].to_numpy() == pytest.approx(0.05) and rows["shifted_N_F"].all()
    assert (rows["d_N_F_lo"] > rows["floor_N_F"]).all() and rows["ratio_N_F"].to_numpy() == pytest.approx(5.0)
    for seed_set in SETS:
        s = summary.loc[("biased", seed_set)]
        assert s["ucb_N_F"] == pytest.approx(0.04) and s["ucb_N_F"] > s["limit_N_F"]
        assert all(s[f"ucb_{m}"] <= s[f"limit_{m}"] for m in ("y_indenter", "stress_ks", "g_r_l2"))
        assert s["shifted_groups"] == len(GROUPS) and not s["accepted"]


def test_an_unconverged_case_rejects_its_seed_set_only():
    """Rule (a): one unconverged case rejects the protocol on the seed set that holds it
    (and leaves that case out of the distances); the other seed set is judged on its own."""
    ref = reference_cases()
    bad = dict(ref)
    bad[(0.1, 0.0, 2)] = replace(ref[(0.1, 0.0, 2)], converged=False)
    table, summary = run({"bad": bad})
    assert summary.loc[("bad", "choose"), "converged"] == 5 and not summary.loc[("bad", "choose"), "accepted"]
    assert summary.loc[("bad", "confirm"), "accepted"]
    frame = speed.paired_cases({"ref": ref, "twin": twin_of(ref), "bad": bad}, "ref", "twin")
    row = frame[(frame.protocol == "bad") & (frame.seed == 2) & (frame.D_size == 0.1)].iloc[0]
    assert np.isnan(row["e_N_F"]) and np.isnan(row["f_N_F"])


def test_errors_and_floors_are_paired_case_by_case():
    """e_k of the stress distribution and of g(r) compare one case with the reference's
    same case (not pooled seeds); the floor is the mean of the twin's per-case distances;
    the shift's interval is the t-interval of the d_k over the group's seeds."""
    ref, rng = reference_cases(), np.random.default_rng(7)
    cand = {k: replace(c, s=rng.exponential(size=300), N_F=c.N_F + 0.003 * k[2]) for k, c in ref.items()}
    twin = twin_of(ref)
    table, _ = run({"cand": cand})
    row = table[(table.protocol == "cand") & (table.seed_set == "choose") & (table.D_size == 0.1)].iloc[0]
    keys = [(0.1, 0.0, s) for s in SETS["choose"]]
    assert row["e_stress_ks"] == pytest.approx(np.mean([ks_distance(cand[k].s, ref[k].s) for k in keys]))
    assert row["floor_stress_ks"] == pytest.approx(np.mean([ks_distance(twin[k].s, ref[k].s) for k in keys]))
    assert row["floor_g_r_l2"] == pytest.approx(
        np.mean([l2_distance(R, twin[k].g_r, ref[k].g_r) for k in keys])
    )
    lo, hi = t_interval([0.003 * s for s in SETS["choose"]], 0.95)
    assert (row["d_N_F_lo"], row["d_N_F_hi"]) == pytest.approx((lo, hi))
    # every observable's mean paired error has its t-interval over the group's seeds too
    lo, hi = t_interval([ks_distance(cand[k].s, ref[k].s) for k in keys], 0.95)
    assert (row["e_stress_ks_lo"], row["e_stress_ks_hi"]) == pytest.approx((lo, hi))
    assert row["e_stress_ks_lo"] < row["e_stress_ks"] < row["e_stress_ks_hi"]
    assert row["d_N_F"] == pytest.approx(0.006) and row["e_N_F"] == pytest.approx(0.006)


def test_the_chosen_protocol_is_the_cheapest_accepted_and_confirmed_on_the_other_seeds():
    """Chosen: the cheapest protocol accepted on the choose seeds, the reference and the
    (cheapest) twin excepted; a rejected cheaper one is passed over; confirmation is the
    verdict on the confirm seeds alone: a protocol exact on seeds 1-3 but shifted by 5
    floors on seeds 4-6 is 'chosen, not confirmed'; without it the next one is confirmed."""
    ref = reference_cases()
    candidates = {
        "cheap_bad": shifted(ref, 0.05, steps=1_000),
        "mid": shifted(ref, 0.05, seeds=SETS["confirm"], steps=5_000),
        "dear": shifted(ref, 0.0, steps=20_000),
    }
    variants = {"ref": ref, "twin": twin_of(ref, steps=500), **candidates}
    _, summary = compare(variants, "ref", "twin", SETS)
    s = summary.set_index(["protocol", "seed_set"])
    assert s.loc[("mid", "choose"), "accepted"] and not s.loc[("mid", "confirm"), "accepted"]
    assert set(summary.loc[summary["chosen"], "protocol"]) == {"mid"}
    assert (summary.loc[summary["chosen"], "confirmed"] == "not confirmed").all()
    assert (summary.loc[~summary["chosen"], "confirmed"] == "").all()
    assert "on the held-out seeds 4 5 6: not confirmed" in speed_report.choice_line(summary)
    del variants["mid"]
    _, summary = compare(variants, "ref", "twin", SETS)
    assert set(summary.loc[summary["chosen"], "protocol"]) == {"dear"}
    assert (summary.loc[summary["chosen"], "confirmed"] == "confirmed").all()
    _, summary = compare(variants, "ref", "twin", {"choose": SETS["choose"]})
    assert list(summary["seed_set"].unique()) == ["choose"] and "held-out" not in speed_report.choice_line(
        summary
    )


def test_with_nothing_accepted_the_choice_says_whether_the_reference_passes_its_own_rule():
    """Nothing chosen: the sentence names no protocol; where the reference itself (zero
    error) fails the rule against its own floor, it says that the floor's spread is why."""
    ref = reference_cases()
    variants = {"ref": ref, "twin": twin_of(ref, steps=500), "bad": shifted(ref, 0.05, steps=1_000)}
    _, summary = compare(variants, "ref", "twin", SETS)
    assert not summary["chosen"].any()
    own = (summary["protocol"] == "ref") & (summary["seed_set"] == "choose")
    assert summary.loc[own, "accepted"].all()
    line = speed_report.choice_line(summary, "ref")
    assert line.startswith("No candidate") and "own spread" not in line
    summary.loc[own, "accepted"] = False
    assert "own spread" in speed_report.choice_line(summary, "ref")


def test_speedups_over_the_reference_and_its_viscous_counterpart_per_seed_set():
    """Cost = steps x particles and wall seconds summed over a seed set's cases; speed-ups
    are the reference's (or the viscous reference's) cost over the protocol's, in both;
    without a viscous reference its speed-ups are NaN."""
    ref = reference_cases()
    cand = {k: replace(c, steps=5_000, wall_seconds=0.5) for k, c in ref.items()}
    visc = {k: replace(c, steps=50_000, wall_seconds=4.0) for k, c in ref.items()}
    _, summary = run({"cand": cand, "visc": visc}, viscous_reference="visc")
    for seed_set in SETS:
        s = summary.loc[("cand", seed_set)]
        assert s["cost"] == 6 * 5_000 * 600 and s["wall_seconds"] == pytest.approx(3.0)
        assert s["speedup"] == pytest.approx(20.0) and s["speedup_seconds"] == pytest.approx(20.0)
        assert s["speedup_viscous"] == pytest.approx(10.0) and s["speedup_viscous_seconds"] == pytest.approx(
            8.0
        )
    _, summary = run({"cand": cand})
    assert summary["speedup_viscous"].isna().all()


def test_a_resumed_runs_unknown_seconds_void_the_seconds_speedup_not_the_cost():
    """A run resumed from a checkpoint times only its last segment (wall_seconds NaN): the
    seconds of its seed set, and every seconds speed-up against it, are unknown (NaN, not a
    sum that skips it), while the steps x particles speed-up stays defined."""
    ref = reference_cases()
    ref[(*GROUPS[0], 1)] = replace(ref[(*GROUPS[0], 1)], wall_seconds=math.nan)
    cand = {k: replace(c, steps=5_000, wall_seconds=0.5) for k, c in ref.items()}
    variants = {"ref": ref, "twin": twin_of(ref), "cand": cand}
    _, summary = compare(variants, "ref", "twin", SETS)
    summary = summary.set_index(["protocol", "seed_set"])
    assert math.isnan(summary.loc[("ref", "choose"), "wall_seconds"])
    assert math.isnan(summary.loc[("cand", "choose"), "speedup_seconds"])
    assert summary.loc[("cand", "choose"), "speedup"] == pytest.approx(20.0)
    assert summary.loc[("cand", "confirm"), "speedup_seconds"] == pytest.approx(20.0)


def _case_files(d, resumed_from_step: int) -> None:
    """The five files of a finished case that ``load_case`` reads, minimal: three grains."""
    d.mkdir()
    attrs = {"y_indenter": 5.0, "steps": 1000, "wall_seconds": 12.5, "converged": 1}
    xr.Dataset({"sigma_yy": ("grain", [-1.0, -2.0, -3.0])}, attrs=attrs).to_netcdf(d / "state.nc")
    xr.Dataset({"g_r": ("r", [0.0, 1.5])}, coords={"r": [0.5, 1.5]}).to_netcdf(d / "rdf.nc")
    (d / "chains.json").write_text(json.dumps({"N_F": 0.4}))
    (d / "packing.json").write_text(json.dumps({"n_grains": 3, "n_indenter": 1}))
    (d / "run.json").write_text(
        json.dumps({"done": 1, "steps": 1000, "resumed_from_step": resumed_from_step})
    )


def test_load_case_reads_a_case_and_leaves_a_resumed_runs_seconds_unknown(tmp_path):
    """load_case: N_F, height, s = sigma_yy / its mean, particles = grains + indenter, and
    wall_seconds as recorded, except for a run resumed from a checkpoint (NaN: it timed only
    its last segment); the choice line then says the seconds are unknown."""
    _case_files(tmp_path / "whole", 0)
    _case_files(tmp_path / "resumed", 100_000)
    whole, resumed = distance.load_case(tmp_path / "whole"), distance.load_case(tmp_path / "resumed")
    assert whole.N_F == 0.4 and whole.y_indenter == 5.0 and whole.particles == 4 and whole.converged
    assert whole.s == pytest.approx([0.5, 1.0, 1.5]) and whole.wall_seconds == 12.5
    assert not distance.resumed_run(tmp_path / "whole" / "run.json")
    assert distance.resumed_run(tmp_path / "resumed" / "run.json") and math.isnan(resumed.wall_seconds)
    ref = reference_cases()
    ref[(*GROUPS[0], 1)] = replace(ref[(*GROUPS[0], 1)], wall_seconds=resumed.wall_seconds)
    cand = {k: replace(c, steps=5_000) for k, c in ref.items()}
    _, summary = compare({"ref": ref, "twin": twin_of(ref), "cand": cand}, "ref", "twin", SETS)
    assert "speed-up 20.0 in steps x particles, seconds unknown" in speed_report.choice_line(summary)


def test_upper_bound_and_ratio_limits():
    """The one-sided upper bound is mean + t_0.95(n - 1) sd / sqrt(n), inf for fewer than
    two values; the ratio is 0 when error and floor are 0, inf when only the floor is."""
    v = np.array([0.1, 0.3, 0.2, 0.6])
    expected = v.mean() + t_ppf(0.95, 3) * v.std(ddof=1) / 2.0
    assert speed.upper_bound(v) == pytest.approx(expected, rel=1e-9)
    assert speed.upper_bound(np.array([0.1, np.nan])) == np.inf
    assert speed.ratio(0.0, 0.0) == 0.0 and speed.ratio(0.1, 0.0) == np.inf and speed.ratio(0.1, 0.2) == 0.5


def test_compare_refuses_mismatched_cases_unknown_protocols_and_seeds():
    """Every protocol must hold the reference's cases; the reference, twin and viscous
    reference must be protocols; a seed set must be a non-empty subset of the cases' seeds."""
    ref = reference_cases()
    with pytest.raises(ValueError, match="differ"):
        compare({"ref": ref, "twin": ref, "other": {(0.2, 0.0, 1): ref[(0.1, 0.0, 1)]}}, "ref", "twin")
    with pytest.raises(ValueError, match="reference protocol 'paper'"):
        compare({"ref": ref}, "paper", "ref")
    with pytest.raises(ValueError, match="twin protocol 'nope'"):
        compare({"ref": ref}, "ref", "nope")
    with pytest.raises(ValueError, match="viscous reference protocol 'v'"):
        compare({"ref": ref, "twin": ref}, "ref", "twin", viscous_reference="v")
    with pytest.raises(ValueError, match=r"seed set 'confirm' = \[7\]"):
        compare({"ref": ref, "twin": ref}, "ref", "twin", {"choose": [1], "confirm": [7]})


def test_markdown_states_the_rule_and_has_one_row_per_protocol_and_seed_set():
    """The Markdown summary opens with the acceptance rule, has one row per protocol and
    seed set with the verdict, and ends with the choice."""
    ref = reference_cases()
    _, summary = compare(
        {"ref": ref, "twin": twin_of(ref), "biased": shifted(ref, 0.05)}, "ref", "twin", SETS
    )
    lines = speed_report.markdown(summary).splitlines()
    assert lines[0] == f"Acceptance rule: {speed.ACCEPTANCE_RULE}"
    rows = [line for line in lines if line.startswith("| ") and "---" not in line][1:]
    assert len(rows) == 3 * 2
    assert rows[0].startswith("| ref | choose 1 2 3 | 1.0 | 1.0 |") and "| yes |" in rows[0]
    biased = [r for r in rows if r.startswith("| biased |")]
    assert len(biased) == 2 and all("| 2 | no |" in r for r in biased)
    assert lines[-1] == (
        "No candidate (a protocol other than the reference and its twin) is accepted on seeds 1 2 3."
    )


def test_per_group_table_shows_where_a_rejected_protocol_errs():
    """With the per-case table the Markdown adds one row per protocol, seed set and group
    (the reference and twin left out): a protocol shifted by 0.05 in N_F in one group only
    shows e / floor above 1 and d N_F = +0.0500 there, and an exact ratio of 0 elsewhere."""
    ref = reference_cases()
    one = {k: (replace(c, N_F=c.N_F + 0.05) if k[:2] == (0.1, 0.0) else c) for k, c in ref.items()}
    table, summary = compare({"ref": ref, "twin": twin_of(ref), "one": one}, "ref", "twin", SETS)
    text = speed_report.markdown(summary, table, ("ref", "twin"))
    lines = text.split("## Per group")[1].splitlines()
    rows = [r for r in lines if r.startswith("| one |")]
    groups = table[table.protocol == "one"][["D_size", "D_cohesion"]].drop_duplicates()
    assert len(rows) == len(groups) * len(SETS)
    assert not any(r.startswith(("| ref |", "| twin |")) for r in lines)
    hit = [r for r in rows if "| 0.1 | 0 |" in r]
    assert len(hit) == len(SETS) and all("+0.0500 [" in r for r in hit)
    assert all(r.split(" | ")[5].startswith("0.00 (") for r in rows if r not in hit)


def test_the_acceptance_rule_is_stated_verbatim_in_the_module_and_the_benchmark_config():
    """The rule the code applies is the one the module docstring and config/benchmarks/benchmark.yaml
    state, word for word; its numbers are the module's constants."""

    def words(text):
        return " ".join(text.replace("#", " ").split())

    rule = words(speed.ACCEPTANCE_RULE)
    assert rule in words(speed.__doc__)
    assert rule in words((ROOT / "config" / "benchmarks" / "benchmark.yaml").read_text())
    assert speed.ERROR_FACTOR == 1.5 and speed.CONFIDENCE == 0.95
    assert f"one-sided {speed.CONFIDENCE * 100:g} % upper" in rule
    assert f"{speed.ERROR_FACTOR - 1:g} x mean_k f_k" in rule and f"{speed.ERROR_FACTOR:g} x the" in rule


def test_pooled_ratio_is_mean_error_over_mean_floor_and_is_the_figures_height():
    """The pooled ratio of an observable is mean_k e_k / mean_k f_k over the seed set's cases
    (a protocol off by 0.05 in N_F against the twin's exact 0.01: 5); the protocol's
    ``pooled_ratio`` is the worst observable's, and each point of the figure sits at it."""
    ref = reference_cases()
    variants = {"ref": ref, "twin": twin_of(ref), "biased": shifted(ref, 0.05)}
    table, summary = compare(variants, "ref", "twin", SETS)
    biased = summary[summary.protocol == "biased"]
    assert biased["pooled_ratio_N_F"].to_numpy() == pytest.approx([5.0, 5.0])
    assert (biased["pooled_ratio"] >= biased["pooled_ratio_N_F"]).all()
    fig = speed_report.pareto_figure(summary, "ref")
    heights = np.concatenate([c.get_offsets()[:, 1] for c in fig.axes[0].collections if len(c.get_offsets())])
    expected = summary["pooled_ratio"].clip(lower=1e-2).to_numpy()
    assert sorted(np.round(heights, 9)) == sorted(np.round(expected, 9))


def test_the_figure_draws_every_protocol_and_seed_set():
    """The Pareto figure has one point per protocol and seed set in each cost panel, plus a
    ring around each point of the chosen protocol."""
    ref = reference_cases()
    variants = {"ref": ref, "twin": twin_of(ref), "fast": shifted(ref, 0.0, steps=5_000)}
    _, summary = compare(variants, "ref", "twin", SETS)
    fig = speed_report.pareto_figure(summary, "ref")
    points = sum(len(c.get_offsets()) for c in fig.axes[0].collections)
    assert points == len(summary) + int(summary["chosen"].sum()) == 6 + 2


def pareto_summary(**changes):
    """A hand-made summary of four protocols on two seed sets: the reference, an accepted and
    chosen one, a rejected one, one with an unconverged case (finite ratio, drawn at the top)."""
    rows = []
    for set_name, seeds in (("choose", "1 2 3"), ("confirm", "4 5 6")):
        for name, ratio, accepted, chosen, converged, cost in (
            ("ref", 0.0, True, False, 6, 1.0),
            ("fast", 0.8, True, True, 6, 30.0),
            ("bad", 4.0, False, False, 6, 50.0),
            ("stuck", 0.3, False, False, 5, 80.0),
        ):
            bump = 1.5 if set_name == "confirm" else 1.0
            rows.append(
                dict(protocol=name, seed_set=set_name, seeds=seeds, cases=6, converged=converged,
                     pooled_ratio=ratio * bump, accepted=accepted, chosen=chosen,
                     speedup=cost * bump, speedup_seconds=cost * bump * 0.7)
            )  # fmt: skip
    frame = pd.DataFrame(rows)
    for key, value in changes.items():
        frame[key] = value
    return frame


def _marker_vertices(marker: str) -> np.ndarray:
    from matplotlib.markers import MarkerStyle

    style = MarkerStyle(marker)
    return style.get_path().transformed(style.get_transform()).vertices


def test_the_pareto_figure_draws_each_point_at_its_cost_and_ratio_in_its_verdicts_colour():
    """Each cost panel (steps x particles; seconds) has each protocol and seed set at (its
    speed-up, its pooled ratio, 0 drawn at 0.01; an unconverged one at 2.5 x the largest
    converged ratio): filled circles for the choose seeds, hollow squares held out, green
    accepted, red rejected, grey unconverged; rings only round the chosen; each point
    numbered by its protocol, the numbers keyed in the third panel; the ratio limit
    ERROR_FACTOR and the target drawn; log axes from 5e-3 to twice the top."""
    from matplotlib.colors import to_rgba

    summary = pareto_summary()
    fig = speed_report.pareto_figure(summary, "ref", target=12.0)
    top = 4.0 * 1.5 * 2.5
    colour = {"ref": "tab:green", "fast": "tab:green", "bad": "tab:red", "stuck": "0.5"}
    number = {"ref": 0, "fast": 1, "bad": 2, "stuck": 3}
    for ax, xkey in zip(fig.axes[:2], ("speedup", "speedup_seconds"), strict=True):
        drawn = [c for c in ax.collections if len(c.get_offsets())]
        rings = [c for c in drawn if np.allclose(c.get_edgecolor(), to_rgba("k"))]
        points = [c for c in drawn if c not in rings]
        assert len(points) == len(summary)
        for (_, row), c in zip(summary.iterrows(), points, strict=True):
            y = top if row["protocol"] == "stuck" else max(row["pooled_ratio"], 1e-2)
            assert np.asarray(c.get_offsets()[0]).tolist() == pytest.approx([row[xkey], y])
            want = to_rgba(colour[row["protocol"]])
            if row["seed_set"] == "choose":
                assert np.allclose(c.get_facecolor(), want)
                assert np.allclose(c.get_paths()[0].vertices, _marker_vertices("o"))
            else:
                assert not np.asarray(c.get_facecolor()).size or np.asarray(c.get_facecolor())[0][3] == 0
                assert np.allclose(c.get_edgecolor(), want)
                assert np.allclose(c.get_paths()[0].vertices, _marker_vertices("s"))
        chosen = summary[summary["chosen"]]
        assert sorted(tuple(np.asarray(c.get_offsets()[0]).tolist()) for c in rings) == sorted(
            zip(chosen[xkey], chosen["pooled_ratio"].clip(lower=1e-2), strict=True)
        )
        assert all(
            not np.asarray(c.get_facecolor()).size or np.asarray(c.get_facecolor())[0][3] == 0 for c in rings
        )
        labels = [(t.get_text(), t.xy) for t in ax.texts]
        assert len(labels) == len(summary)
        for (_, row), (text, xy) in zip(summary.iterrows(), labels, strict=True):
            assert text == str(number[row["protocol"]]) and xy[0] == row[xkey]
        lines = {ln.get_label(): ln for ln in ax.lines}
        limit = lines[f"{speed.ERROR_FACTOR:g} x the round-off floor"]
        assert set(limit.get_ydata()) == {speed.ERROR_FACTOR} and limit.get_linestyle() == "--"
        assert np.allclose(to_rgba(limit.get_color()), to_rgba("k"))
        target = lines["target 12x"]
        assert set(target.get_xdata()) == {12.0} and target.get_linestyle() == ":"
        assert np.allclose(to_rgba(target.get_color()), to_rgba("tab:blue"))
        legend = [t.get_text() for t in ax.get_legend().get_texts()]
        assert sorted(legend) == sorted(["choose seeds 1 2 3", "confirm seeds 4 5 6", *lines])
        assert ax.get_xscale() == ax.get_yscale() == "log"
        assert ax.get_ylim() == pytest.approx((5e-3, 2 * top))
        assert "speed-up over the reference" in ax.get_xlabel()
    assert (
        "LAMMPS steps x particles" in fig.axes[0].get_xlabel() and "wall seconds" in fig.axes[1].get_xlabel()
    )
    assert "round-off floor" in fig.axes[0].get_ylabel()
    assert not fig.axes[2].axison
    assert [t.get_text() for t in fig.axes[2].texts] == ["\n".join(f"{k:2d}  {n}" for n, k in number.items())]
    assert "vs 'ref'" in fig.texts[0].get_text() or "vs 'ref'" in fig._suptitle.get_text()


def test_with_no_converged_ratio_the_pareto_figure_draws_every_point_at_10():
    """Where no seed set of any protocol converged, every point sits at the fallback top, 10."""
    fig = speed_report.pareto_figure(pareto_summary(converged=5), "ref")
    heights = {c.get_offsets()[0][1] for c in fig.axes[0].collections if len(c.get_offsets())}
    assert heights == {10.0} and fig.axes[0].get_ylim() == pytest.approx((5e-3, 20.0))


def test_the_committed_speed_against_error_page_is_its_csvs_markdown():
    """docs/benchmarks/speed_vs_error: the summary page is ``markdown`` of the committed summary
    and per-group CSVs, the reference and its twin left out of the groups, byte for byte."""
    folder = ROOT / "docs" / "benchmarks" / "speed_vs_error"
    summary = pd.read_csv(folder / "speed_vs_error_summary.csv", dtype={"seeds": str, "confirmed": str})
    summary["confirmed"] = summary["confirmed"].astype(object).where(summary["confirmed"].notna(), "")
    table = pd.read_csv(folder / "speed_vs_error.csv")
    text = speed_report.markdown(summary, table, ("reference", "reference_skin0.6"))
    assert text == (folder / "speed_vs_error_summary.md").read_text()


def test_the_page_gives_a_chosen_protocols_speedups_verdict_and_sentence_in_full():
    """With a viscous reference and a chosen, confirmed protocol: its rows give the speed-ups
    to one decimal (20.0 and 20.0 over the reference, 10.0 and 8.0 over the viscous one),
    "yes" in accepted and chosen, "confirmed"; the last line is the whole choice sentence."""
    ref = reference_cases()
    cand = {k: replace(c, steps=5_000, wall_seconds=0.5) for k, c in ref.items()}
    visc = {k: replace(c, steps=50_000, wall_seconds=4.0) for k, c in ref.items()}
    variants = {"ref": ref, "twin": twin_of(ref), "cand": cand, "visc": visc}
    _, summary = compare(variants, "ref", "twin", SETS, "visc")
    lines = speed_report.markdown(summary).splitlines()
    rows = [ln for ln in lines if ln.startswith("| cand |")]
    assert len(rows) == 2
    for row, seeds in zip(rows, ("choose 1 2 3", "confirm 4 5 6"), strict=True):
        cells = [c.strip() for c in row.strip("|").split("|")]
        assert cells[1:7] == [seeds, "20.0", "20.0", "10.0", "8.0", "6/6"]
        assert cells[-3:] == ["yes", "yes", "confirmed"]
    assert lines[-1] == (
        "Chosen on seeds 1 2 3: cand (the cheapest accepted; speed-up 20.0 in steps x particles, "
        "20.0 in seconds); on the held-out seeds 4 5 6: confirmed."
    )
    summary.loc[summary["protocol"] == "ref", "accepted"] = False
    summary["chosen"] = False
    assert speed_report.choice_line(summary, "ref") == (
        "No candidate (a protocol other than the reference and its twin) is accepted on seeds 1 2 3; the "
        "reference itself, with zero error, is not accepted against its own floor: on these few cases the "
        "floor's own spread puts rule (b)'s bound above its limit."
    )
