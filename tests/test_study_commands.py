"""The study's own commands (``main`` of ``forcechains.study.verdict_table``, ``axis_summary`` and
``matrix``), run in-process as a user runs them: each writes what its kernel makes of its
inputs, at the schema's test levels where none is given."""

import shutil

import pandas as pd
import xarray as xr

from forcechains.config.build import default_config
from forcechains.study import axis_summary, matrix, verdict_table
from tests.conftest import ROOT
from tests.test_claims import PAPER, dataset
from tests.test_dataset import assemble, record

MATRIX = ROOT / "docs" / "results" / "paper" / "claims_matrix.csv"


def test_verdict_table_rewrites_a_stale_readme_table_from_the_matrix(tmp_path):
    """The README's verdict table is current, so the command leaves a copy of it unchanged;
    a copy whose table was emptied gets the table back, and nothing else changes."""
    readme = tmp_path / "README.md"
    shutil.copy(ROOT / "README.md", readme)
    verdict_table.main(["--readme", str(readme), "--matrix", str(MATRIX)])
    assert readme.read_text() == (ROOT / "README.md").read_text()
    text = readme.read_text()
    start, end = text.index(verdict_table.BEGIN), text.index(verdict_table.END)
    readme.write_text(text[: start + len(verdict_table.BEGIN)] + "\n" + text[end:])
    verdict_table.main(["--readme", str(readme), "--matrix", str(MATRIX)])
    assert readme.read_text() == (ROOT / "README.md").read_text()


def test_axis_summary_prints_the_table_of_a_dataset_file(tmp_path, capsys):
    """``axis_summary DATASET AXIS --command C`` prints ``summary`` of that file along the axis,
    naming the command and the file."""
    axis = {"name": "pressure", "config_key": "physics.pressure", "units": "force / d", "description": "load"}
    recs = [
        {
            **record(1.0, 0.0, s, 0.1 * p + 0.01 * s),
            "attrs": {"K_rep": 1e5, "pressure": p, "indenter": "plate"},
            "axes": {"pressure": p},
        }
        for p in (1.0, 4.0)
        for s in (1, 2)
    ]
    path = tmp_path / "sweep.nc"
    ds = assemble(recs, axes=[{**axis, "default": 4.0}])
    ds.to_netcdf(path)
    axis_summary.main([str(path), "pressure", "--command", "snakemake --cores 2"])
    with xr.open_dataset(path) as back:
        want = axis_summary.summary(back.load(), "pressure", "snakemake --cores 2", str(path))
    out = capsys.readouterr().out
    assert out == want and "snakemake --cores 2" in out and str(path) in out


def test_matrix_of_a_study_writes_each_variants_claims_at_the_schemas_levels(tmp_path):
    """``matrix --study FILE --out STEM`` writes STEM.md and STEM.csv: the claims of each variant,
    judged at the schema's claim_alpha and claim_margin unless given."""
    rising = {**PAPER, "nf_coh": {0.1: [0.4, 0.45, 0.5], 1.0: [0.25, 0.3, 0.35]}}
    study = xr.concat([dataset(**PAPER), dataset(**rising)], dim="variant").assign_coords(
        variant=["model", "rising"]
    )
    path = tmp_path / "study.nc"
    study.to_netcdf(path)
    levels = default_config()["analysis"]
    matrix.main(["--study", str(path), "--out", str(tmp_path / "m")])
    got = pd.read_csv(tmp_path / "m.csv")
    want = matrix.variant_matrix(study, alpha=levels["claim_alpha"], margin=levels["claim_margin"])
    assert got["verdict"].tolist() == want["verdict"].tolist()
    assert (tmp_path / "m.md").read_text().startswith("# The claims in every variant")
    matrix.main(
        ["--study", str(path), "--out", str(tmp_path / "loose"), "--alpha", "1e-9", "--margin", "0.001"]
    )
    loose = pd.read_csv(tmp_path / "loose.csv")
    assert (
        loose["verdict"].tolist()
        == matrix.variant_matrix(study, alpha=1e-9, margin=0.001)["verdict"].tolist()
    )
    assert loose["verdict"].tolist() != got["verdict"].tolist()
