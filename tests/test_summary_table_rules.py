"""The rules of the docs/results tables (``forcechains.study.summary_tables``) on small hand-made
inputs, each expected number worked out from the inputs by the rule the docstring states: the
case table's rows and columns, the group statistics, the reading effect, the paired and the
unpaired comparison of two variants, the Markdown cells, and the refusal and wall-time texts."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from forcechains.analyse.readings import label
from forcechains.study.summary_tables import (
    case_table,
    group_table,
    markdown,
    paired_comparison,
    paths,
    reading_effect,
    require,
    size_comparison,
    wall_time,
)

DIMS = ("variant", "D_size", "D_cohesion", "seed")
GROUPS = {"D_size": [0.1, 1.0], "D_cohesion": [0.0, 0.5], "seed": [1, 2, 3]}


def two_variants(values, converged) -> xr.Dataset:
    """Variants x and y on 2 x 2 groups of 3 seeds: ``values`` and ``converged`` are nested
    lists [variant][D_size][D_cohesion][seed]."""
    return xr.Dataset(
        {"N_F": (DIMS, np.array(values, dtype=float)), "converged": (DIMS, np.array(converged))},
        coords={"variant": ["x", "y"], **GROUPS},
    )


def test_case_table_keeps_the_cases_run_with_their_own_reason_and_a_fresh_index():
    """One row per case run (converged 1 or 0, not the -1 of a grid point without a case), its
    columns the dimensions, the case columns the dataset has (no other variable) and the reason
    of that very case, indexed 0, 1, 2: the per-case CSV a reader opens is exactly that."""
    dims = ("D_size", "D_cohesion", "seed")
    ds = xr.Dataset(
        {
            "N_F": (dims, [[[0.1, 0.2]], [[0.3, 0.4]]]),
            "converged": (dims, [[[1, 0]], [[-1, 1]]]),
            "steps": (dims, [[[10.0, 20.0]], [[30.0, 40.0]]]),
            "unlisted": (dims, [[[9.0, 9.0]], [[9.0, 9.0]]]),
            "not_converged_reason": (dims, np.array([[["", "stalled"]], [["never run", ""]]], dtype=object)),
        },
        coords={"D_size": [0.1, 1.0], "D_cohesion": [0.0], "seed": [1, 2]},
    )
    table = case_table(ds)
    assert list(table.columns) == ["D_size", "D_cohesion", "seed", "N_F", "converged", "steps"] + [
        "not_converged_reason"
    ]
    assert list(table.index) == [0, 1, 2]
    assert list(zip(table["D_size"], table["seed"], strict=True)) == [(0.1, 1), (0.1, 2), (1.0, 2)]
    assert table["N_F"].tolist() == [0.1, 0.2, 0.4]
    assert table["not_converged_reason"].tolist() == ["", "stalled", ""]


def cases_frame() -> pd.DataFrame:
    """Three groups: (0.1, 0) with two of three converged and the unloaded stage unrecorded
    (NaN) in two runs, (1, 0) with one converged case, (1, 0.5) with none."""
    return pd.DataFrame(
        {
            "D_size": [0.1, 0.1, 0.1, 1.0, 1.0, 1.0],
            "D_cohesion": [0.0, 0.0, 0.0, 0.0, 0.5, 0.5],
            "N_F": [0.3, 0.5, 0.9, 0.7, 0.2, 0.4],
            "converged": [1, 1, 0, 1, 0, 0],
            "steps": [100.0, 300.0, 900.0, 400.0, 500.0, 700.0],
            "settle_steps": [np.nan, np.nan, 20.0, 5.0, 5.0, 5.0],
            "front_steps": [50.0, 110.0, 220.0, 105.0, 205.0, 405.0],
        }
    )


def test_group_table_counts_averages_and_splits_the_steps_per_group():
    """Per (D_size, D_cohesion), in sorted order: cases run and converged, N_F mean and seed
    standard deviation (ddof=1) over converged cases only (NaN for one case, both NaN for none),
    steps median and max over every case run, and the phases' medians with an unrecorded
    unloaded stage read as 0 steps: (0.1, 0) has N_F 0.3, 0.5 -> mean 0.4, sd 0.1 sqrt 2; steps
    100, 300, 900; stages 0, 0, 20; compaction 50, 110, 200; approach 50, 190, 680."""
    table = group_table(cases_frame())
    assert list(table.columns) == [
        *("D_size", "D_cohesion", "cases", "converged", "N_F_mean", "N_F_std"),
        *("steps_median", "steps_max", "settle_median", "front_median", "approach_median"),
    ]
    assert list(zip(table["D_size"], table["D_cohesion"], strict=True)) == [
        (0.1, 0.0),
        (1.0, 0.0),
        (1.0, 0.5),
    ]
    assert table["cases"].tolist() == [3, 1, 2] and table["converged"].tolist() == [2, 1, 0]
    first = table.iloc[0]
    assert first["N_F_mean"] == pytest.approx(0.4) and first["N_F_std"] == pytest.approx(0.1 * np.sqrt(2))
    assert (first["steps_median"], first["steps_max"]) == (300.0, 900.0)
    assert (first["settle_median"], first["front_median"], first["approach_median"]) == (0.0, 110.0, 190.0)
    assert table.iloc[1]["N_F_mean"] == pytest.approx(0.7) and np.isnan(table.iloc[1]["N_F_std"])
    assert np.isnan(table.iloc[2]["N_F_mean"]) and np.isnan(table.iloc[2]["N_F_std"])
    assert (table.iloc[2]["steps_median"], table.iloc[2]["steps_max"]) == (600.0, 700.0)


def test_group_table_has_phase_columns_only_when_both_phase_counts_were_recorded():
    """Without settle_steps (or without front_steps) the phases cannot be split: no phase
    column at all rather than a made-up one."""
    cases = cases_frame()
    for missing in ("settle_steps", "front_steps"):
        columns = group_table(cases.drop(columns=[missing])).columns
        assert not {"settle_median", "front_median", "approach_median"} & set(columns)


def readings_dataset() -> tuple[xr.Dataset, list[str]]:
    """N_F_reading of 2 x 1 x 2 cases under six readings, at two values of an extra axis whose
    default is 1.0; the run's own reading is ``signed``. The value is 0.1 k (case k = 1..4) plus
    0.01 i (reading i) plus 0.5 off the default; case 2 did not converge, and case 3 has no value
    under the repulsive reading. Its seeds are stored as floats (as a reindexed grid has them)."""
    edges = ("signed", "magnitude", "repulsive")
    readings = [label({"edge_mean": e, "boundary_rows": "included", "stress": "sigma"}) for e in edges]
    readings += [label({"edge_mean": e, "boundary_rows": "excluded", "stress": "sigma"}) for e in edges]
    k = np.arange(1, 5).reshape(2, 1, 2) / 10
    base = k[None, :, :, :, None] + np.arange(6)[None, None, None, None, :] / 100
    values = np.concatenate([base + 0.5, base])  # damping 0.5, damping 1.0
    values[:, 1, 0, 0, 2] = np.nan
    dims = ("damping", "D_size", "D_cohesion", "seed", "reading")
    ds = xr.Dataset(
        {
            "N_F_reading": (dims, values),
            "converged": (dims[1:4], [[[1, 0]], [[1, 1]]]),
        },
        coords={"damping": [0.5, 1.0], "D_size": [0.1, 1.0], "D_cohesion": [0.0], "seed": [1.0, 2.0]}
        | {"reading": readings},
        attrs={"edge_mean": "signed"},
    )
    ds["damping"].attrs.update(config_key="protocol.damping", default=1.0)
    return ds, readings


def test_reading_effect_reads_each_column_under_its_own_reading_at_the_axes_default():
    """N_F is the run's reading (signed, boundary rows included), N_F_without_boundary_rows the
    same with them excluded, N_F_<edge> each edge reading with them included; at damping's
    default 1.0 only; every converged case (case 2 left out), also one that lacks a value under
    some reading (case 3, kept with NaN); seeds as integers."""
    ds, readings = readings_dataset()
    table = reading_effect(ds)
    assert list(table.columns) == [
        *("D_size", "D_cohesion", "seed", "N_F", "N_F_without_boundary_rows"),
        *("N_F_magnitude", "N_F_signed", "N_F_repulsive"),
    ]
    assert table["seed"].tolist() == [1, 1, 2] and table["seed"].dtype.kind == "i"
    assert table["D_size"].tolist() == [0.1, 1.0, 1.0]
    k = np.array([0.1, 0.3, 0.4])
    index = {label_: i / 100 for i, label_ in enumerate(readings)}
    assert table["N_F"].to_numpy() == pytest.approx(k + index[readings[0]])
    assert table["N_F_signed"].to_numpy() == pytest.approx(k + index[readings[0]])
    assert table["N_F_magnitude"].to_numpy() == pytest.approx(k + index[readings[1]])
    assert table["N_F_without_boundary_rows"].to_numpy() == pytest.approx(k + index[readings[3]])
    repulsive = table["N_F_repulsive"].to_numpy()
    assert repulsive[[0, 2]] == pytest.approx(k[[0, 2]] + index[readings[2]]) and np.isnan(repulsive[1])


def test_paired_comparison_pairs_by_seed_where_both_variants_converged():
    """Per group (in grid order, a group with no seed where both converged left out, the group
    after it kept): the seeds where both converged, each variant's mean over them, and the mean and
    sd (ddof=1) of x - y seed by seed; one seed gives no sd. (0.1, 0): one pair 0.2 - 0.1;
    (0.1, 0.5): differences 0.10, 0.15, 0.00; (1, 0): no pair; (1, 0.5): y's seed 3
    unconverged, differences 0.1, 0.2."""
    x = [[[0.2, 0.3, 0.4], [0.50, 0.60, 0.70]], [[0.1, 0.1, 0.1], [0.3, 0.5, 0.9]]]
    y = [[[0.1, 0.9, 0.9], [0.40, 0.45, 0.70]], [[0.1, 0.1, 0.1], [0.2, 0.3, 0.0]]]
    cx = [[[1, 1, 1], [1, 1, 1]], [[1, 0, 1], [1, 1, 1]]]
    cy = [[[1, 0, 0], [1, 1, 1]], [[0, 1, 0], [1, 1, 0]]]
    table = paired_comparison(two_variants([x, y], [cx, cy]), "x", "y")
    assert list(table.columns) == [
        *("D_size", "D_cohesion", "seeds", "N_F_x", "N_F_y", "paired_diff_mean", "paired_diff_std")
    ]
    assert list(zip(table["D_size"], table["D_cohesion"], strict=True)) == [
        (0.1, 0.0),
        (0.1, 0.5),
        (1.0, 0.5),
    ]
    assert table["seeds"].tolist() == [1, 3, 2]
    assert table["N_F_x"].tolist() == pytest.approx([0.2, 0.6, 0.4])
    assert table["N_F_y"].tolist() == pytest.approx([0.1, 0.5166667, 0.25])
    assert table["paired_diff_mean"].tolist() == pytest.approx([0.1, 0.25 / 3, 0.15])
    std = table["paired_diff_std"].tolist()
    assert np.isnan(std[0]) and std[1] == pytest.approx(np.std([0.10, 0.15, 0.0], ddof=1))
    assert std[2] == pytest.approx(0.1 / np.sqrt(2))


def test_size_comparison_needs_two_seeds_of_each_and_names_a_zero_error_nan():
    """Unpaired, per group: each size's converged seeds (at least 2 of each, else the group is
    left out and the groups after it kept), their means, difference, sd (ddof=1) and the
    difference over sqrt(sd_x^2 / n_x + sd_y^2 / n_y); with no spread at all the last is NaN,
    not infinite. (0.1, 0): one seed of x, left out; (0.1, 0.5): 0.5, 0.6, 0.7 against 0.4,
    0.5, 0.6; (1, 0): 0.2, 0.4 against 0.1, 0.2, 0.3; (1, 0.5): 0.5 thrice against 0.25 thrice."""
    x = [[[0.1, 0.2, 0.3], [0.5, 0.6, 0.7]], [[0.2, 0.4, 0.9], [0.5, 0.5, 0.5]]]
    y = [[[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]], [[0.1, 0.2, 0.3], [0.25, 0.25, 0.25]]]
    cx = [[[1, 0, 0], [1, 1, 1]], [[1, 1, 0], [1, 1, 1]]]
    cy = [[[1, 1, 1], [1, 1, 1]], [[1, 1, 1], [1, 1, 1]]]
    table = size_comparison(two_variants([x, y], [cx, cy]), "x", "y")
    assert list(table.columns) == [
        *("D_size", "D_cohesion", "N_F_x", "N_F_y", "difference", "std_x", "std_y", "difference_in_se")
    ]
    groups = [(0.1, 0.5), (1.0, 0.0), (1.0, 0.5)]
    assert list(zip(table["D_size"], table["D_cohesion"], strict=True)) == groups
    assert table["N_F_x"].tolist() == pytest.approx([0.6, 0.3, 0.5])
    assert table["N_F_y"].tolist() == pytest.approx([0.5, 0.2, 0.25])
    assert table["difference"].tolist() == pytest.approx([0.1, 0.1, 0.25])
    assert table["std_x"].tolist() == pytest.approx([0.1, 0.1 * np.sqrt(2), 0.0])
    assert table["std_y"].tolist() == pytest.approx([0.1, 0.1, 0.0])
    se = [np.sqrt(0.01 / 3 + 0.01 / 3), np.sqrt(0.02 / 2 + 0.01 / 3)]
    assert table["difference_in_se"].tolist()[:2] == pytest.approx([0.1 / se[0], 0.1 / se[1]])
    assert np.isnan(table["difference_in_se"].iloc[2])


def test_markdown_writes_a_github_table_with_significant_digits_and_dashes():
    """The header, a ---| per column, one row per frame row: text and integers as they are,
    floats to ``digits`` significant digits (4 unless told), a missing or infinite number as
    an em dash; the table ends with a newline so the page's next line starts clean."""
    df = pd.DataFrame({"name": ["a", "b"], "n": [3, 10], "x": [0.123456, 12345.678], "y": [np.nan, np.inf]})
    assert markdown(df) == (
        "| name | n | x | y |\n|---|---|---|---|\n| a | 3 | 0.1235 | — |\n| b | 10 | 1.235e+04 | — |\n"
    )
    assert markdown(df, digits=2).splitlines()[2:] == ["| a | 3 | 0.12 | — |", "| b | 10 | 1.2e+04 | — |"]


def test_paths_reads_one_path_or_a_list_of_them():
    """A summary's named file is one path (str or Path) or a list or tuple of them: always a list
    of Paths, so ``require`` and the copies can walk every one."""
    assert paths("a/b.md") == [Path("a/b.md")]
    assert paths(Path("c.nc")) == [Path("c.nc")]
    assert paths(["a", Path("b")]) == [Path("a"), Path("b")]
    assert paths(("a",)) == [Path("a")]


def test_require_names_every_missing_file_in_order_and_passes_when_all_exist(tmp_path):
    """The refusal lists each missing file, those of list-valued inputs too, in the inputs'
    order and separated by a comma, then says which command makes them; nothing is refused
    when every input exists."""
    present = tmp_path / "present.nc"
    present.write_text("x")
    gone = [tmp_path / "gone.nc", tmp_path / "f1.png", tmp_path / "f2.png"]
    inputs = {"dataset": gone[0], "claims": present, "figures": [gone[1], present, gone[2]]}
    with pytest.raises(FileNotFoundError) as err:
        require(inputs, "sweep")
    assert str(err.value) == (
        f"the sweep summary reads files that are missing: {gone[0]}, {gone[1]}, {gone[2]} "
        "(the config's own run writes them: snakemake --configfile <config> docs)"
    )
    assert require({"dataset": present, "figures": [present]}, "sweep") is None


def test_wall_time_without_steal_or_version_ends_plainly_and_appends_a_note():
    """Without the host's steal the sentence ends after the minutes with a full stop; an
    unrecorded project version reads '?'; a note is appended as its own sentence."""
    timing = {"command": "make docs", "jobs": 3, "date": "2025-01-02", "wall_seconds": 90.0}
    head = (
        "Wall time from empty results (`make docs`, 3 jobs, 2025-01-02, project ?, "
        "`python -m forcechains.bench timed_run`): **1.5 min**"
    )
    assert wall_time(timing) == head + "."
    assert wall_time(timing | {"note": "Two cores"}) == head + ". Two cores."
    assert wall_time(timing | {"cpu_steal_fraction": 0.25, "project_version": "2.0"}) == (
        head.replace("project ?", "project 2.0")
        + ", while the host took 25% of this virtual machine's CPU time for others (steal)."
    )
