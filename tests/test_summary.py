"""The docs/results tables: paired and unpaired comparisons computed as stated."""

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from forcechains.study.summary_tables import markdown, paired_comparison, size_comparison


def study(a, b):
    """Two variants x one group x 3 seeds of N_F, all converged."""
    nf = np.array([a, b], dtype=float)[:, None, None, :]
    return xr.Dataset(
        {"N_F": (("variant", "D_size", "D_cohesion", "seed"), nf),
         "converged": (("variant", "D_size", "D_cohesion", "seed"), np.ones(nf.shape, int))},
        coords={"variant": ["x", "y"], "D_size": [0.1], "D_cohesion": [0.0], "seed": [1, 2, 3]},
    )  # fmt: skip


def test_paired_difference_is_the_mean_of_per_seed_differences():
    """plate - points per seed (same lattice): differences 0.01, 0.02, 0.03 -> mean 0.02,
    standard deviation 0.01, whatever the seeds' own spread."""
    table = paired_comparison(study([0.41, 0.52, 0.33], [0.40, 0.50, 0.30]), "x", "y")
    assert table["paired_diff_mean"].item() == pytest.approx(0.02)
    assert table["paired_diff_std"].item() == pytest.approx(0.01)


def test_size_difference_in_standard_errors():
    """Unpaired: (mean a - mean b) / sqrt(se_a^2 + se_b^2) with se = std / sqrt(3)."""
    a, b = [0.40, 0.42, 0.44], [0.38, 0.40, 0.42]
    table = size_comparison(study(a, b), "x", "y")
    se = np.hypot(np.std(a, ddof=1), np.std(b, ddof=1)) / np.sqrt(3)
    assert table["difference"].item() == pytest.approx(0.02)
    assert table["difference_in_se"].item() == pytest.approx(0.02 / se)


def test_unconverged_cases_are_left_out_and_the_table_renders():
    st = study([0.41, 0.52, 0.33], [0.40, 0.50, 0.30])
    st["converged"][0, 0, 0, 2] = 0
    table = paired_comparison(st, "x", "y")
    assert table["seeds"].item() == 2 and table["paired_diff_mean"].item() == pytest.approx(0.015)
    text = markdown(table)
    assert text.splitlines()[0].startswith("| D_size |") and "0.015" in text


def test_robustness_summary_pairs_every_variant_with_the_model(tmp_path):
    """docs/results/robustness from a study: each variant's N_F minus the model's (its first
    variant) case by case, every case listed with its convergence, an unconverged case
    counted and left out of the pairs, and the study's claims and figure copied."""
    from forcechains.study.summary_claims import robustness_study

    two = study([0.40, 0.50, 0.30], [0.41, 0.52, 0.33]).assign_coords(variant=["model", "damping_3"])
    third = study([0.40, 0.50, 0.30], [0.40, 0.49, 0.30]).assign_coords(variant=["model", "delta_0.02"])
    st = xr.concat([two, third.sel(variant=["delta_0.02"])], dim="variant")
    shape = st["N_F"].shape
    st["steps"] = (st["N_F"].dims, np.full(shape, 1000.0))
    st["wall_seconds"] = (st["N_F"].dims, np.ones(shape))
    st["not_converged_reason"] = (st["N_F"].dims, np.full(shape, "", dtype=object))
    st["converged"][1, 0, 0, 2] = 0
    (tmp_path / "study").mkdir()
    (tmp_path / "figures").mkdir()
    st.to_netcdf(tmp_path / "study" / "robustness.nc")
    for f in ("study/robustness_claims.md", "study/robustness_claims.csv", "figures/study_robustness.png"):
        (tmp_path / f).write_text("x")
    out = tmp_path / "out"
    inputs = {
        "study": tmp_path / "study" / "robustness.nc",
        "claims": tmp_path / "study" / "robustness_claims.md",
        "claims_csv": tmp_path / "study" / "robustness_claims.csv",
        "figure": tmp_path / "figures" / "study_robustness.png",
    }
    names = {"md": "robustness.md", "cases": "cases.csv", "paired": "paired.csv", "claims": "claims.md",
             "claims_csv": "claims.csv", "figure": "figures/study_robustness.png"}  # fmt: skip
    out.mkdir()
    robustness_study(
        inputs, {k: out / v for k, v in names.items()}, name="robustness", readings=False
    )  # no model dataset
    cases = pd.read_csv(out / "cases.csv")
    assert len(cases) == 9 and int(cases["converged"].sum()) == 8
    paired = pd.read_csv(out / "paired.csv").set_index("variant")
    assert list(paired.index) == ["damping_3", "delta_0.02"] and list(paired["seeds"]) == [2, 3]
    assert list(paired.columns) == list(dict.fromkeys(paired.columns))  # one column per quantity
    assert paired.loc["damping_3", "paired_diff_mean"] == pytest.approx(0.015)
    assert paired.loc["delta_0.02", "N_F_variant"] == pytest.approx(0.39667, abs=1e-5)
    assert (out / "claims.md").read_text() == "x" and (out / "figures" / "study_robustness.png").exists()
    assert "| damping_3 | 3 | 2 |" in (out / "robustness.md").read_text()


def test_recheck_decides_the_claims_from_a_cases_table_and_names_what_it_lacks(tmp_path):
    """summary.recheck: the claims from a per-case table alone (no states); a claim whose
    quantity the table lacks (fraction_tension) is 'not checked' with the reason, and the
    N_F claims follow the rules (a rise of 0.4 in every seed holds)."""
    import pandas as pd

    from forcechains.study.summary_claims import recheck

    rows = [
        {"D_size": s, "D_cohesion": 0.0, "seed": k, "N_F": 0.0 if s == 0 else 0.4 + 0.001 * k, "converged": 1}
        for s in (0.0, 0.005)
        for k in (1, 2, 3)
    ]
    pd.DataFrame(rows).to_csv(tmp_path / "cases.csv", index=False)
    recheck(tmp_path / "cases.csv", tmp_path / "claims.md", alpha=0.05, margin=0.02)
    text = (tmp_path / "claims.md").read_text()
    assert "| **not checked** | — | no fraction_tension in the dataset |" in text
    assert "sharp rise of N_F at small D_size (0 -> 0.005, to at least half the peak) | **holds**" in text
    assert "All cases converged." in text


def test_group_table_splits_the_steps_into_their_phases():
    """Per group, the medians of the unloaded stage (settle_steps), the compaction (front_steps
    less the stage) and the approach (steps - front_steps): three seeds whose phases are
    (1100, 9000, 20000), (1100, 10000, 30000), (1100, 40000, 10000) give 1100, 10000, 20000;
    a dataset without the phases gives no phase columns."""
    from forcechains.study.summary_tables import group_table

    cases = pd.DataFrame(
        {
            "D_size": [1.0] * 3,
            "D_cohesion": [0.0] * 3,
            "N_F": [0.4, 0.41, 0.42],
            "converged": [1, 1, 1],
            "settle_steps": [1100, 1100, 1100],
            "front_steps": [10100, 11100, 41100],
            "steps": [30100, 41100, 51100],
        }
    )
    row = group_table(cases).iloc[0]
    assert (row["settle_median"], row["front_median"], row["approach_median"]) == (1100, 10000, 20000)
    assert "front_median" not in group_table(cases.drop(columns=["front_steps"])).columns


def test_the_paper_studys_recheck_is_what_the_current_rules_make_of_its_committed_cases(tmp_path):
    """docs/results/paper/claims_recheck.md is regenerated byte for byte by ``python -m
    forcechains.study.summary recheck`` from the committed per-case table, at the schema's
    levels (regenerate it when a claim's rule or wording changes)."""
    from forcechains.study import summary
    from tests.conftest import ROOT

    paper = ROOT / "docs" / "results" / "paper"
    out = tmp_path / "claims_recheck.md"
    summary.main(["recheck", "--cases", str(paper / "paper_run_cases.csv"), "--out", str(out)])
    assert out.read_text() == (paper / "claims_recheck.md").read_text()
