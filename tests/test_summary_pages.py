"""The pages of docs/results (forcechains.study.summary) from a hand-made dataset: every number a
page quotes is the dataset's (counts, medians, sums, maxima, group means), the provenance line
names the dataset, its config hash and versions, the copies are byte-identical, and a page whose
inputs are missing is refused with their names."""

import json

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from forcechains.analyse.observables import reading_labels
from forcechains.study import summary
from forcechains.study.dataset import assemble
from tests.conftest import ROOT
from tests.test_dataset import record as dataset_record

SIZES, COHESIONS, SEEDS = (0.1, 1.0), (0.0, 0.5), (1, 2, 3)


def record(D_size, D_cohesion, seed):
    """One case: N_F and the step counts vary with the case, seed 3 of (1, 0.5) did not converge."""
    k = SIZES.index(D_size) * 6 + COHESIONS.index(D_cohesion) * 3 + seed
    converged = 0 if (D_size, D_cohesion, seed) == (1.0, 0.5, 3) else 1
    rec = dataset_record(D_size, D_cohesion, seed, 0.1 + 0.01 * k, converged)
    rec["attrs"].update(protocol_timestep=0.001, protocol_damping=1.0)
    rec.update(
        name=f"case{k}",
        reason="" if converged else "the kinetic energy did not fall below its tolerance",
        steps=1000.0 * k,
        settle_steps=10.0 * k,
        front_steps=500.0 * k,
        wall_seconds=2.0 * k,
        contact_force_residual=1e-4 * k,
        N_F_reading={label: 0.1 + 0.01 * k + 0.001 * i for i, label in enumerate(reading_labels())},
        reading={"edge_mean": "magnitude", "tie_tol": 1e-9, "min_chain_size": 4},
    )
    return rec


@pytest.fixture
def sweep_files(tmp_path):
    """The inputs of a sweep's summary: its dataset (netCDF), claims, matrix and two figures."""
    recs = [record(s, c, seed) for s in SIZES for c in COHESIONS for seed in SEEDS]
    ds = assemble(
        recs, attrs={"config_hash": "abc123", "project_version": "1.2.3", "lammps_version": "22Jul"}
    )
    inputs = {"dataset": tmp_path / "in" / "forcechains.nc"}
    inputs["dataset"].parent.mkdir()
    ds.to_netcdf(inputs["dataset"])
    for name, text in (("claims", "# claims\n"), ("matrix_md", "| m |\n"), ("matrix_csv", "m\n1\n")):
        inputs[name] = tmp_path / "in" / f"{name}.txt"
        inputs[name].write_text(text)
    inputs["figures"] = [tmp_path / "in" / "fig" / f"f{i}.png" for i in (1, 2)]
    inputs["figures"][0].parent.mkdir()
    for i, f in enumerate(inputs["figures"]):
        f.write_bytes(bytes([i]) * 10)
    out = tmp_path / "out"
    outputs = {name: out / f"{name}.txt" for name in ("md", "cases", "claims", "matrix_md", "matrix_csv")}
    outputs["figures"] = [out / "figures" / f.name for f in inputs["figures"]]
    return ds, inputs, outputs


def test_a_sweeps_page_quotes_the_datasets_own_numbers(sweep_files):
    """The sweep's page: its title from the stem, the dataset and its provenance, the model's
    reading, the protocol's settings in order, the cases run and converged, the steps' median and
    maximum, the LAMMPS seconds summed, the largest residual; one group row per (D_size,
    D_cohesion) with the converged seeds' mean N_F; the per-case CSV; the copies byte for byte."""
    ds, inputs, outputs = sweep_files
    summary.default_run(inputs, outputs, "default_run")
    lines = outputs["md"].read_text().splitlines()
    assert lines[0] == "# Default run: what it measured"
    assert lines[3] == (
        f"`{inputs['dataset']}` (config hash abc123, project 1.2.3, LAMMPS 22Jul). Do not edit."
    )
    assert (
        lines[5] == "- Model: indenter `plate`, edges `magnitude`, tie_tol 1e-09, chains of at least 4 nodes."
    )
    assert lines[6] == "- Protocol: damping 1.0, timestep 0.001."
    steps = [1000.0 * k for k in range(1, 13)]
    assert lines[7] == (
        f"- Cases: 12 run, 11 converged; LAMMPS steps median {np.median(steps):.0f}, max 12000; "
        f"LAMMPS seconds in all {2.0 * sum(range(1, 13)):.0f}; largest contact-force residual 0.0012 P a."
    )
    text = "\n".join(lines)
    head = lines.index("## N_F per group (mean and seed standard deviation over converged cases)")
    effect = lines.index("## What the boundary rows and the edge reading do to N_F")
    groups = [ln for ln in lines[head:effect] if ln.startswith("| 0.1 |") or ln.startswith("| 1 |")]
    assert len(groups) == 4
    assert groups[0].startswith(
        "| 0.1 | 0 | 3 | 3 | 0.12 | 0.01 | 2000 | 3000 | 20 | 980 | 1000 |"
    )  # k = 1, 2, 3
    assert groups[3].startswith(
        "| 1 | 0.5 | 3 | 2 | 0.205 | 0.007071 | 1.1e+04 | 1.2e+04 | 110 | 5390 | 5500 |"
    )  # k = 10, 11
    effects = [ln for ln in lines[effect:] if ln.startswith("| 0.1 |") or ln.startswith("| 1 |")]
    assert len(effects) == 4 and effects[0].startswith("| 0.1 | 0 | 0.12 |")
    assert "Per-case numbers: `default_run_cases.csv`" in text
    cases = pd.read_csv(outputs["cases"])
    assert len(cases) == 12 and cases["N_F"].tolist() == pytest.approx([0.1 + 0.01 * k for k in range(1, 13)])
    assert cases["not_converged_reason"].fillna("").tolist().count("") == 11
    for name in ("claims", "matrix_md", "matrix_csv"):
        assert outputs[name].read_bytes() == inputs[name].read_bytes()
    assert [f.read_bytes() for f in outputs["figures"]] == [f.read_bytes() for f in inputs["figures"]]


def test_a_sweeps_page_gives_its_wall_time_when_the_run_was_timed(sweep_files, tmp_path):
    """With the timed run's record the page carries its wall time in minutes, its jobs and the
    host's steal."""
    _, inputs, outputs = sweep_files
    inputs["run_time"] = tmp_path / "run_time.json"
    record = {"command": "snakemake --cores 2", "jobs": 124, "date": "2026-12-21", "wall_seconds": 309.0}
    inputs["run_time"].write_text(
        json.dumps(record | {"cpu_steal_fraction": 0.001, "project_version": "1.2.3"})
    )
    summary.default_run(inputs, outputs, "default_run")
    line = outputs["md"].read_text().splitlines()[8]
    assert line == (
        "- Wall time from empty results (`snakemake --cores 2`, 124 jobs, 2026-12-21, project 1.2.3, "
        "`python -m forcechains.bench timed_run`): **5.2 min**, while the host took 0% of this virtual "
        "machine's CPU time for others (steal)."
    )


def test_a_page_whose_inputs_are_missing_is_refused_and_writes_nothing(sweep_files):
    """A missing input: the error names the summary and the file, and no output is written."""
    _, inputs, outputs = sweep_files
    inputs["claims"].unlink()
    with pytest.raises(
        FileNotFoundError, match=rf"the default_run summary reads files that are missing: {inputs['claims']}"
    ):
        summary.default_run(inputs, outputs, "default_run")
    assert not outputs["md"].parent.exists()


def test_figure_copies_must_keep_the_figures_names(tmp_path):
    """The copies of the figures take their file names; other names are refused, naming both."""
    a = tmp_path / "a.png"
    a.write_bytes(b"x")
    with pytest.raises(ValueError, match=r"figure copies \['b.png'\] do not match \['a.png'\]"):
        summary.copy_figures([a], [tmp_path / "out" / "b.png"])
    summary.copy_figures([a], [tmp_path / "out" / "a.png"])
    assert (tmp_path / "out" / "a.png").read_bytes() == b"x"


def variant_study(variants, shift) -> xr.Dataset:
    """A study: each variant's N_F, steps and plate height on one group's 3 seeds; variant i
    adds ``shift[i]`` to the first variant's values."""
    dims = ("variant", "D_size", "D_cohesion", "seed")
    base = np.array([0.30, 0.40, 0.50])
    values = np.array([base + d for d in shift])[:, None, None, :]
    return xr.Dataset(
        {
            "N_F": (dims, values),
            "steps": (dims, 1e4 * values),
            "y_indenter": (dims, 100 * values),
            "converged": (dims, np.ones(values.shape, int)),
        },
        coords={"variant": list(variants), "D_size": [1.0], "D_cohesion": [0.0], "seed": [1, 2, 3]},
        attrs={"project_version": "1.2.3"},
    )


def test_the_stages_page_pairs_the_unloaded_stage_and_the_held_stop(tmp_path):
    """stages.md: for each quantity (N_F, steps, plate height) the pair model - load_at_t0 (the
    unloaded stage) and load_at_t0 - snapshot_stop (the held stop), each with its paired
    difference; the cases converged per variant; paired.csv holds both comparisons."""
    study = variant_study(("model", "load_at_t0", "snapshot_stop"), (0.0, -0.01, 0.02))
    study["converged"].loc[{"variant": "snapshot_stop", "seed": 3}] = 0
    inputs = {"study": tmp_path / "study.nc"}
    study.to_netcdf(inputs["study"])
    outputs = {"md": tmp_path / "stages.md", "paired": tmp_path / "paired.csv"}
    summary.stages_study(inputs, outputs, name="stages")
    lines = outputs["md"].read_text().splitlines()
    assert lines[0] == "# The unloaded stage and the stop that holds, paired"
    assert f"`{inputs['study']}` (project 1.2.3), the variants of `config/studies/stages.yaml`" in lines[2]
    heads = [ln for ln in lines if ln.startswith("## ")]
    assert heads == [
        f"## {var}: {what}, `{a}` − `{b}`"
        for a, b, what in (
            ("model", "load_at_t0", "the unloaded stage (both with the held stop)"),
            ("load_at_t0", "snapshot_stop", "the held stop (both loaded at t = 0)"),
        )
        for var in ("N_F", "steps", "y_indenter")
    ]
    assert lines[-1] == (
        "Converged cases per variant: {'model': 3, 'load_at_t0': 3, 'snapshot_stop': 2} of "
        "{'model': 3, 'load_at_t0': 3, 'snapshot_stop': 3}."
    )
    paired = pd.read_csv(outputs["paired"])
    assert paired["comparison"].tolist() == ["model - load_at_t0"] * 3 + ["load_at_t0 - snapshot_stop"] * 3
    assert paired["quantity"].tolist() == ["N_F", "steps", "y_indenter"] * 2
    assert paired["paired_diff_mean"].tolist() == pytest.approx([0.01, 100.0, 1.0, -0.03, -300.0, -3.0])


def test_the_indenter_page_is_the_paired_difference_plate_minus_points(tmp_path):
    """indenter.md and .csv: plate − points per group, paired over the seeds."""
    inputs = {"study": tmp_path / "indenter.nc"}
    variant_study(("plate", "points"), (0.0, -0.02)).to_netcdf(inputs["study"])
    outputs = {"md": tmp_path / "indenter.md", "csv": tmp_path / "indenter.csv"}
    summary.indenter_study(inputs, outputs)
    text = outputs["md"].read_text()
    assert text.startswith("# The plate against the point row (same lattices, same seeds)\n")
    assert "Paired difference = plate − points." in text
    table = pd.read_csv(outputs["csv"])
    assert table["paired_diff_mean"].tolist() == pytest.approx([0.02])
    assert text.endswith(summary.markdown(table))  # the table ends the page


def test_the_size_page_compares_two_sizes_in_standard_errors(tmp_path):
    """size_default.md and .csv: the 1,600-disc sweep against the 2,500-disc one per group,
    the count of groups beyond 2 standard errors, the largest and the mean difference."""
    one = variant_study(("x",), (0.0,)).isel(variant=0, drop=True)
    inputs = {"small": tmp_path / "small.nc", "large": tmp_path / "large.nc"}
    one.to_netcdf(inputs["small"])
    one.assign(N_F=one["N_F"] - 0.3).to_netcdf(inputs["large"])
    outputs = {"md": tmp_path / "size.md", "csv": tmp_path / "size.csv"}
    summary.size_study(inputs, outputs)
    lines = outputs["md"].read_text().splitlines()
    assert lines[0] == "# The default sweep at 40 x 40 against 50 x 50 discs (same seeds, other lattices)"
    se = np.hypot(0.1, 0.1) / np.sqrt(3)
    assert (
        lines[7]
        == "Groups: 1; |difference| > 2 standard errors in 1; largest |difference| 0.3; mean difference 0.3."
    )
    table = pd.read_csv(outputs["csv"])
    assert table["difference_in_se"].tolist() == pytest.approx([0.3 / se])  # 3.7: beyond 2


def test_by_hand_a_configs_summary_reads_its_run_and_writes_where_its_docs_rule_would(tmp_path, capsys):
    """``summary run --configfile <study> --directory D`` reads D/results/study/<name>.nc and
    writes the docs rule's pages under D/results/docs/<stem>/ (or ``--out``), the same pages as
    the page function on the same inputs; it prints where it wrote."""
    run = tmp_path / "run"
    (run / "results" / "study").mkdir(parents=True)
    variant_study(("plate", "points"), (0.0, -0.02)).to_netcdf(run / "results" / "study" / "indenter.nc")
    config = ROOT / "config" / "studies" / "indenter.yaml"
    summary.main(["run", "--configfile", str(config), "--directory", str(run)])
    where = run / "results" / "docs" / "indenter"
    assert capsys.readouterr().out.strip() == str(where)
    direct = {"md": tmp_path / "direct.md", "csv": tmp_path / "direct.csv"}
    summary.indenter_study({"study": run / "results" / "study" / "indenter.nc"}, direct)
    assert (where / "indenter.md").read_text() == direct["md"].read_text()
    assert (where / "indenter.csv").read_text() == direct["csv"].read_text()
    assert summary.from_config(config, run, tmp_path / "elsewhere") == tmp_path / "elsewhere"
    assert (tmp_path / "elsewhere" / "indenter.md").read_text() == direct["md"].read_text()
