"""The docs/results tables: paired and unpaired comparisons computed as stated."""

import numpy as np
import pytest
import xarray as xr

from forcechains.summary import markdown, paired_comparison, size_comparison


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
