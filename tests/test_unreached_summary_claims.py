"""The robustness page with its whole claims matrix (``study.summary_claims``), and its wall time.

The model variant's dataset has every reading's N_F (tests/test_unreached_matrix.py). The study
has the model and a variant where N_F rises with cohesion. The matrix is the model's readings
followed by every variant but the model.
"""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from forcechains.config.build import default_config
from forcechains.study import matrix as mx
from forcechains.study.summary_claims import robustness_study, study_page, variant_cases, variant_pairs
from forcechains.study.summary_tables import wall_time
from tests.test_unreached_matrix import readings_sweep, variant_study

TIMING = {"command": "make robustness", "jobs": 24, "date": "2025-03-01", "wall_seconds": 600.0}
OUTPUTS = ("md", "cases", "paired", "claims", "claims_csv", "matrix_md", "matrix_csv", "figure")


def study():
    """The two-variant study with the per-case columns its page reads."""
    st = variant_study()
    dims, shape = st["N_F"].dims, st["N_F"].shape
    st["steps"] = (dims, np.full(shape, 1000.0))
    st["wall_seconds"] = (dims, np.full(shape, 2.0))
    st["not_converged_reason"] = (dims, np.full(shape, "", dtype=object))
    return st


@pytest.fixture
def files(tmp_path):
    """(inputs, outputs) of the robustness page, the inputs written."""
    inputs = {k: tmp_path / "in" / n for k, n in (("study", "st.nc"), ("model", "model.nc"))}
    inputs["study"].parent.mkdir()
    study().to_netcdf(inputs["study"])
    readings_sweep().to_netcdf(inputs["model"])
    for k in ("claims", "claims_csv", "figure"):
        inputs[k] = tmp_path / "in" / f"{k}.txt"
        inputs[k].write_text(k)
    inputs["run_time"] = tmp_path / "in" / "time.json"
    inputs["run_time"].write_text(json.dumps(TIMING))
    outputs = {k: tmp_path / "out" / f"{k}.txt" for k in OUTPUTS}
    outputs["figure"] = tmp_path / "out" / "figures" / "study_r.png"
    return inputs, outputs


def test_the_whole_matrix_is_every_reading_of_the_model_then_every_other_variant(files):
    """matrix_csv: the model's dataset under every reading, then the variant "rising" (not the
    model again), at the default config's levels; matrix_md titles it and names the model."""
    inputs, outputs = files
    robustness_study(inputs, outputs, name="r")
    levels = default_config()["analysis"]
    alpha, margin = levels["claim_alpha"], levels["claim_margin"]
    table = pd.read_csv(outputs["matrix_csv"])
    analysis = mx.matrix(readings_sweep(), alpha=alpha, margin=margin, min_size=4)
    assert list(dict.fromkeys(table["reading"])) == [*dict.fromkeys(analysis["reading"]), "rising"]
    assert list(table["verdict"]) == [
        *analysis["verdict"],
        *mx.variant_matrix(study(), alpha=alpha, margin=margin).query("reading == 'rising'")["verdict"],
    ]
    md = outputs["matrix_md"].read_text()
    assert md.splitlines()[0] == "# The claims under every reading tried"
    assert f"from `{inputs['model']}`. {mx.INTRO}. Below them, each variant simulated" in md
    assert f"(its own states, read the model's way); `model` is the model (alpha {alpha:g}," in md
    assert outputs["figure"].read_text() == "figure" and outputs["claims_csv"].read_text() == "claims_csv"


def test_the_page_gives_the_runs_wall_time_when_it_was_timed(files):
    """With a wall-time record the page quotes it after its provenance; the rest is unchanged."""
    inputs, outputs = files
    robustness_study(inputs, outputs, name="r", readings=False)
    st = study()
    variants = ["model", "rising"]
    cases, paired = variant_cases(st, variants), variant_pairs(st, variants)
    untimed = study_page(st, str(inputs["study"]), "r", "model", cases, paired, None)
    assert untimed[4:6] == ["", "## Cases per variant"]
    assert outputs["md"].read_text() == "\n".join([*untimed[:5], wall_time(TIMING), "", *untimed[5:]])
    assert "`make robustness`, 24 jobs, 2025-03-01" in wall_time(TIMING) and "**10.0 min**" in wall_time(
        TIMING
    )


def test_without_readings_the_model_dataset_is_not_needed_but_with_them_it_is(files):
    """readings=False: no matrix, and the model's dataset may be missing.
    readings=True: a missing model dataset is refused, naming it."""
    inputs, outputs = files
    inputs["model"].unlink()
    robustness_study(inputs, outputs, name="r", readings=False)
    assert outputs["md"].exists() and not outputs["matrix_csv"].exists()
    with pytest.raises(FileNotFoundError) as err:
        robustness_study(inputs, outputs, name="r")
    assert str(err.value) == (
        f"the r summary reads files that are missing: {inputs['model']} "
        "(the config's own run writes them: snakemake --configfile <config> docs)"
    )


def test_the_study_page_lists_its_provenance_and_each_variant_in_the_studys_order(files):
    """The page's head word for word (the study file, its project and LAMMPS versions, the
    config it names); per variant, in the study's order (not sorted): its cases, converged,
    step median and largest, LAMMPS seconds summed; the case and pair tables as CSV without an
    index column, the variant first; the figure's folder made when absent."""
    inputs, outputs = files
    st = study()
    st.attrs.update(project_version="v9", lammps_version="22 Jul 2025")
    st = st.assign_coords(variant=["rising", "model"])  # "rising" first: the order is the study's
    st.to_netcdf(inputs["study"])
    robustness_study(inputs, outputs, name="r", readings=False)
    lines = outputs["md"].read_text().splitlines()
    assert lines[:5] == [
        "# The claims under the choices that need their own simulations",
        "",
        f"Generated by `make docs` (the `docs` target) from `{inputs['study']}` (project "
        "v9, LAMMPS 22 Jul 2025), the variants of",
        "`config/studies/r.yaml`. Do not edit. Verdicts per variant: `claims.md` (.csv).",
        "",
    ]
    cases = pd.read_csv(outputs["cases"])
    assert list(cases.columns)[0] == "variant" and "Unnamed: 0" not in cases.columns
    assert list(dict.fromkeys(cases["variant"])) == ["rising", "model"]
    head = lines.index("## Cases per variant")
    table = lines[head + 2 : head + 6]
    assert table[0] == "| variant | cases | converged | steps_median | steps_max | lammps_seconds |"
    n = int((st["converged"].sel(variant="rising") >= 0).sum())
    assert table[2].startswith(f"| rising | {n} | ") and table[3].startswith("| model | ")
    assert table[2].endswith(f"| 1000 | 1000 | {2 * n} |")
    paired = pd.read_csv(outputs["paired"])
    assert list(paired.columns)[0] == "variant" and "Unnamed: 0" not in paired.columns
    assert outputs["figure"].parent.is_dir()
