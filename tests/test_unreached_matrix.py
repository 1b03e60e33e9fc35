"""The claims matrix (``study.matrix``) of a sweep whose every reading has its own N_F.

The sweep is the paper-like one of tests/test_claims.py, without its order measures (the
claims about N_F are the ones a reading changes). Under one reading N_F rises with cohesion,
so there the cohesion claim fails. Each row is held to ``claims.check`` of the sweep with
that reading's N_F put in by hand.
"""

from __future__ import annotations

import pandas as pd
import pytest
import xarray as xr

from forcechains.analyse.readings import MODEL, all_readings, label
from forcechains.config.build import default_config
from forcechains.study import matrix as mx
from forcechains.study.claims import check
from tests.test_claims import PAPER, dataset

#: The paper-like sweep without the order measures and their amorphous reference.
SWEEP = {**PAPER, "order": None, "ref": None}
#: N_F rises with cohesion at D_size 0.1 and 1: the cohesion claim fails.
RISING = {**SWEEP, "nf_coh": {0.1: [0.4, 0.45, 0.5], 1.0: [0.25, 0.3, 0.35]}}
#: The reading under which N_F rises (an index of ``all_readings``).
ODD = 3
#: What the matrix must never read: N_F_reading of a case that did not converge.
UNREAD = 9.0


def reading_nf() -> dict[str, xr.DataArray]:
    """Each reading's N_F: the paper-like N_F plus 0.001 per reading, or the rising one."""
    base, rising = dataset(**SWEEP)["N_F"], dataset(**RISING)["N_F"]
    return {label(r): rising if k == ODD else base + 0.001 * k for k, r in enumerate(all_readings())}


def readings_sweep(min_chain_size: int = 4) -> xr.Dataset:
    """The paper-like sweep with N_F_reading over (reading, D_size, D_cohesion, seed)."""
    ds = dataset(**SWEEP)
    nf = reading_nf()
    run = ds["converged"] == 1
    values = xr.concat([v.where(run, UNREAD) for v in nf.values()], dim="reading")
    ds["N_F_reading"] = values.assign_coords(reading=list(nf))
    return ds.assign_attrs(min_chain_size=min_chain_size)


def expected_claims(ds: xr.Dataset, name: str, alpha: float, margin: float):
    """The claims of ``ds`` with reading ``name``'s N_F where a case converged, its N_F elsewhere."""
    by_hand = ds.drop_vars("N_F_reading")
    by_hand["N_F"] = reading_nf()[name].where(ds["converged"] == 1, ds["N_F"])
    return check(by_hand, alpha, margin)


def test_each_row_is_a_claim_checked_on_that_readings_N_F():
    """One row per (reading, claim), readings in their order, each with the reading's choices.
    The verdict, tests and numbers are the claims' on the sweep with that reading's N_F.
    So the cohesion claim fails only where N_F rises; the dataset itself is left alone."""
    ds = readings_sweep()
    kept = ds.copy(deep=True)
    table = mx.matrix(ds, alpha=0.05, margin=0.02, min_size=4)
    rows = iter(table.to_dict("records"))
    for reading in all_readings():
        for c in expected_claims(ds, label(reading), 0.05, 0.02):
            row = next(rows)
            assert {k: row[k] for k in ("claim", "statement", "reading")} == {
                "claim": c.name, "statement": c.statement, "reading": label(reading)
            }  # fmt: skip
            assert (row["verdict"], row["tests"], row["numbers"]) == (c.verdict, c.tests, c.numbers)
            for key in MODEL:
                want = reading.get(key, 4 if key == "min_size" else MODEL[key])
                assert row[key] == want or (pd.isna(row[key]) and want is None), (key, row[key])
    assert next(rows, None) is None
    xr.testing.assert_identical(ds, kept)
    cohesion = table[table["claim"] == "cohesion"].set_index("reading")["verdict"]
    odd = label(all_readings()[ODD])
    assert cohesion[odd] == "does not hold"
    assert set(cohesion.drop(odd)) == {"holds"}


def test_a_dataset_without_readings_is_refused():
    """A dataset made before the chains step evaluated every reading has no N_F_reading."""
    with pytest.raises(KeyError) as err:
        mx.under_reading(dataset(**SWEEP), all_readings()[0])
    assert err.value.args[0] == (
        "the dataset has no N_F_reading (made before the chains step evaluated every reading)"
    )


def test_write_reads_the_chain_cut_from_the_dataset_and_writes_md_and_csv(tmp_path):
    """The sweep's own min_chain_size is each row's cut but the prototype's.
    The .md names the dataset and the levels; the .csv holds every row."""
    f = tmp_path / "forcechains.nc"
    readings_sweep(min_chain_size=3).to_netcdf(f)
    table = mx.write(f, tmp_path / "out" / "claims_matrix", alpha=0.1, margin=0.05)
    own = [r.get("min_size", 3) for r in all_readings()]
    assert list(table.drop_duplicates("reading")["min_size"]) == own
    assert list(dict.fromkeys(table["reading"])) == [label(r) for r in all_readings()]
    md = (tmp_path / "out" / "claims_matrix.md").read_text()
    assert md.splitlines()[0] == "# The claims under every analysis-only reading"
    assert f"from `{f}`. {mx.INTRO} (alpha 0.1, margin ±0.05);" in md
    csv = pd.read_csv(tmp_path / "out" / "claims_matrix.csv")
    assert list(csv.columns) == list(table.columns) and len(csv) == len(table)
    assert list(csv["verdict"]) == list(table["verdict"])


def test_the_command_takes_the_schemas_levels_unless_given(tmp_path):
    """``python -m forcechains.study.matrix``: RESULTS/forcechains.nc to OUT.md and OUT.csv.
    Without --alpha and --margin, the schema's claim_alpha and claim_margin (given: next test)."""
    (tmp_path / "results").mkdir()
    readings_sweep().to_netcdf(tmp_path / "results" / "forcechains.nc")
    levels = default_config()["analysis"]
    mx.main(["--results", str(tmp_path / "results"), "--out", str(tmp_path / "m")])
    text = (tmp_path / "m.md").read_text()
    assert f"(alpha {levels['claim_alpha']:g}, margin ±{levels['claim_margin']:g});" in text
    assert text.splitlines()[0] == "# The claims under every analysis-only reading"
    assert len(pd.read_csv(tmp_path / "m.csv")["reading"].unique()) == len(all_readings())


def variant_study() -> xr.Dataset:
    """Two variants of the paper-like sweep: the model and one where N_F rises with cohesion."""
    study = xr.concat([dataset(**SWEEP), dataset(**RISING)], dim="variant")
    return study.assign_coords(variant=["model", "rising"])


def test_the_command_on_a_study_gives_the_claims_per_variant(tmp_path):
    """--study: one row per variant, titled as the variants' matrix, at the given levels."""
    study = tmp_path / "study.nc"
    variant_study().to_netcdf(study)
    mx.main(["--study", str(study), "--out", str(tmp_path / "v"), "--alpha", "0.1", "--margin", "0.03"])
    md = (tmp_path / "v.md").read_text()
    assert md.splitlines()[0] == "# The claims in every variant"
    assert f"from `{study}`. {mx.VARIANT_INTRO} (alpha 0.1, margin ±0.03);" in md
    csv = pd.read_csv(tmp_path / "v.csv")
    assert list(dict.fromkeys(csv["reading"])) == ["model", "rising"]
    verdicts = csv.set_index(["reading", "claim"])["verdict"]
    assert (verdicts["model", "cohesion"], verdicts["rising", "cohesion"]) == ("holds", "does not hold")
    assert set(csv["claim"]) == {c.name for c in check(dataset(**SWEEP), 0.1, 0.03)}
