"""One home per observable (``observables``): each per-case observable is declared once,
written by one step, and read (never recomputed) by the dataset and the claims matrix."""

import json

import numpy as np
import pytest
import xarray as xr

from forcechains.analyse import observables
from forcechains.analyse.case import Case, Settings
from forcechains.analyse.observables import OBSERVABLES, STEPS, evaluate, of_step
from forcechains.analyse.rdf import bin_centres
from forcechains.analyse.readings import all_readings, label, nf_under
from forcechains.steps import chains, radial_distribution
from forcechains.study import dataset
from forcechains.study.matrix import under_reading

KW = dict(min_size=4, tie_tol=1e-3, edge_mean="magnitude", peters_tolerance=45.0, peters_min_length=3)


def test_each_observable_is_declared_once_with_units_and_one_step():
    names = [o.name for o in OBSERVABLES]
    assert len(names) == len(set(names))
    assert all(o.units and o.description and o.step in STEPS for o in OBSERVABLES)
    # the dataset's per-case variables are exactly the registry's scalars, described by it
    assert dict(dataset.SCALARS) == {o.name: (o.description, o.units) for o in OBSERVABLES if not o.dims}
    assert {o.name: o.dims for o in OBSERVABLES if o.dims} == {"g_r": ("r",), "N_F_reading": ("reading",)}
    assert all(o.compute is None for o in of_step("extract"))
    assert all(o.compute is not None for o in of_step("chains") + of_step("rdf"))


def _write_steps(state_file, tmp_path):
    c, g, r = tmp_path / "chains.json", tmp_path / "chains.graphml", tmp_path / "rdf.nc"
    chains(state_file, c, g, **KW)
    radial_distribution(state_file, r, r_max=2.0, dr=0.05)
    return c, r


def test_each_step_writes_its_observables_and_the_dataset_reads_them_from_there(fixture_state_file, tmp_path):
    """chains.json holds every chains observable, rdf.nc every rdf one; load_case takes each
    from its step's file: a value changed in the file is the value in the record."""
    c, r = _write_steps(fixture_state_file, tmp_path)
    written = json.loads(c.read_text())
    assert {o.name for o in of_step("chains")} <= set(written)
    with xr.open_dataset(r) as rd:
        assert {o.name for o in of_step("rdf") if not o.dims} <= set(rd.attrs)
        psi6 = float(rd.attrs["psi6"])
    rec = dataset.load_case(fixture_state_file, c, r)
    assert rec["contact_number"] == written["contact_number"] and rec["psi6"] == psi6
    assert rec["N_F_reading"] == written["N_F_reading"]
    written["contact_number"] = 123.0
    written["N_F"] = 0.5
    c.write_text(json.dumps(written))
    with xr.open_dataset(r) as rd:
        tampered = rd.load()
    tampered.attrs["psi6"] = 0.25
    tampered.to_netcdf(tmp_path / "rdf2.nc")
    rec = dataset.load_case(fixture_state_file, c, tmp_path / "rdf2.nc")
    assert (rec["contact_number"], rec["N_F"], rec["psi6"]) == (123.0, 0.5, 0.25)


def test_n_f_under_each_reading_is_the_reading_kernel_on_the_state(
    fixture_state_file, fixture_state, tmp_path
):
    """The chains step's N_F_reading is nf_under for every reading (labels in order, the
    model's first, equal to N_F); the matrix takes a converged case's N_F from it."""
    c, _ = _write_steps(fixture_state_file, tmp_path)
    by_reading = json.loads(c.read_text())["N_F_reading"]
    assert list(by_reading) == [label(x) for x in all_readings()]
    for x in all_readings():
        assert by_reading[label(x)] == nf_under(fixture_state, x, min_size=4, tie_tol=1e-3, min_length=3)
    assert by_reading[label(all_readings()[0])] == json.loads(c.read_text())["N_F"]


def test_the_matrix_reads_n_f_per_reading_from_the_dataset():
    """under_reading: a converged case's N_F under a reading is the dataset's N_F_reading
    there; a case that did not converge keeps its N_F; a dataset without N_F_reading is
    refused rather than recomputed."""
    labels = observables.reading_labels()
    nf_r = np.array([[0.1 + 0.01 * k for k in range(len(labels))], [0.9] * len(labels)])
    ds = xr.Dataset(
        {
            "N_F": ("seed", [0.3, 0.4]),
            "converged": ("seed", [1, 0]),
            "N_F_reading": (("seed", "reading"), nf_r),
        },
        coords={"seed": [1, 2], "reading": labels},
    )
    second = all_readings()[1]
    assert under_reading(ds, second).values.tolist() == [pytest.approx(0.11), 0.4]
    with pytest.raises(KeyError, match="N_F_reading"):
        under_reading(ds.drop_vars("N_F_reading"), second)


def test_a_failed_case_is_nan_except_what_it_still_has(fixture_state):
    """A failed state: every observable NaN (arrays NaN-filled), except ``failed`` = 1 and
    the grains outside, which the failed run still counts."""
    st = fixture_state.isel(particle=slice(0, 0), pair=slice(0, 0))
    st.attrs.update(failed=1, grains_above_indenter=0, grains_below_wall=0)
    case = Case(
        st, Settings(r_max=3.0, dr=0.05, **{"min_size": 4, "tie_tol": 1e-3, "edge_mean": "magnitude"})
    )
    values = {**evaluate("chains", case), **evaluate("rdf", case)}
    assert values.pop("failed") == 1.0 and values.pop("grains_outside") == 0.0
    g_r = values.pop("g_r")
    assert g_r.shape == bin_centres(3.0, 0.05).shape and np.isnan(g_r).all()
    assert all(np.isnan(v) for v in values.pop("N_F_reading").values())
    assert all(np.isnan(v) for v in values.values()), values


def test_one_analysis_job_writes_what_the_three_steps_write(fixtures, tmp_path):
    """The analyse rule's one job (steps.analyse) on the fixture dumps real LAMMPS wrote:
    state.nc, chains.json and rdf.nc hold exactly what extract, then chains and g(r) of
    that state, write as three steps (every variable, attribute and observable equal)."""
    from forcechains.steps import analyse, extract
    from tests.conftest import FIXTURE_ATTRS, analysis

    a = analysis()
    dumps = [
        fixtures / n for n in ("small_atoms.dump", "small_pairs.dump", "small_run.json", "small_packing.json")
    ]
    one, three = tmp_path / "one", tmp_path / "three"
    one.mkdir(), three.mkdir()
    files = {
        d: [d / n for n in ("state.nc", "chains.json", "chains.graphml", "rdf.nc")] for d in (one, three)
    }
    ds, summary = analyse(
        *dumps,
        *files[one],
        dict(FIXTURE_ATTRS),
        stress_tol=a["stress_tol"],
        min_size=a["min_chain_size"],
        tie_tol=a["tie_tol"],
        edge_mean=a["edge_mean"],
        peters_tolerance=a["peters_tolerance"],
        peters_min_length=a["peters_min_length"],
        r_max=2.0,
        dr=0.05,
    )  # fmt: skip (the fixture's box is 6.6 wide: g(r) below half of it)
    state, chains_file, graph, rdf_file = files[three]
    extract(*dumps, state, dict(FIXTURE_ATTRS), stress_tol=a["stress_tol"])
    chains(
        state,
        chains_file,
        graph,
        min_size=a["min_chain_size"],
        tie_tol=a["tie_tol"],
        edge_mean=a["edge_mean"],
        peters_tolerance=a["peters_tolerance"],
        peters_min_length=a["peters_min_length"],
    )
    radial_distribution(state, rdf_file, r_max=2.0, dr=0.05)
    assert (
        json.loads(files[one][1].read_text())
        == json.loads(chains_file.read_text())
        == json.loads(json.dumps(summary))
    )
    assert files[one][2].read_text() == graph.read_text()
    for k in (0, 3):
        with xr.open_dataset(files[one][k]) as x, xr.open_dataset(files[three][k]) as y:
            xr.testing.assert_identical(x.load(), y.load())
    assert ds.sizes["particle"] > 0 and 0 < summary["N_F"] < 1


def test_a_step_and_a_state_attribute_are_refused_by_name(fixture_state):
    """An unknown step is refused naming it and the steps allowed; a state attribute is the
    extract step's to write, so evaluating that step refuses, naming the attribute."""
    with pytest.raises(ValueError) as err:
        of_step("plot")
    assert str(err.value) == "step = 'plot': allowed are ['extract', 'chains', 'rdf']"
    case = Case(fixture_state, Settings(r_max=3.0, dr=0.05, min_size=4, tie_tol=1e-3, edge_mean="magnitude"))
    with pytest.raises(ValueError) as err:
        evaluate("extract", case)
    assert str(err.value) == "observable 'steps' is a state attribute: the extract step writes it"


def test_the_peters_summaries_are_the_means_of_the_chains_and_nan_without_any(
    fixture_state_file, fixture_state, tmp_path
):
    """chains.json's Peters summaries: the mean chain size and mean angle of the Peters chains
    of the state (``readings.peters_of``), the largest chain; NaN means and size 0 without chains,
    with no numpy warning."""
    import math
    import warnings

    from forcechains.analyse.readings import peters_of

    c, _ = _write_steps(fixture_state_file, tmp_path)
    written = json.loads(c.read_text())
    p = peters_of(fixture_state, tolerance=45.0, min_length=3, tie_tol=1e-3)
    assert p.chain_sizes, "the fixture has Peters chains"
    assert written["chain_length_peters"] == pytest.approx(np.mean(p.chain_sizes))
    assert written["chain_angle_peters"] == pytest.approx(np.mean(p.orientations))
    assert written["largest_chain_peters"] == max(p.chain_sizes)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert math.isnan(observables._mean([]))


def test_a_case_record_names_its_directory_reason_and_reading_and_fills_what_old_files_lack(
    fixture_state_file, tmp_path
):
    """load_case: the record is named by its case directory, carries the state's reason for not
    converging ('' when it has none) and the chain reading the chains file records; an optional
    observable that an older file lacks is NaN (a scalar) or None (a per-reading one), while
    a required one that is missing is an error."""
    from forcechains.study.dataset import CHAIN_READING

    c, r = _write_steps(fixture_state_file, tmp_path)
    written = json.loads(c.read_text())
    with xr.open_dataset(fixture_state_file) as st:
        state = st.load()
    assert state.attrs.pop("not_converged_reason") == ""  # a converged case; older states lack it
    case_dir = tmp_path / "Dsize1.0_Dcoh0.0_seed7"
    case_dir.mkdir()
    state.to_netcdf(case_dir / "state.nc")
    rec = dataset.load_case(case_dir / "state.nc", c, r)
    assert rec["name"] == "Dsize1.0_Dcoh0.0_seed7" and rec["reason"] == ""
    assert rec["reading"] == {k: written[k] for k in CHAIN_READING} and set(CHAIN_READING) <= set(written)
    state.attrs["not_converged_reason"] = "kinetic energy above its bound"
    state.to_netcdf(case_dir / "state.nc")
    assert dataset.load_case(case_dir / "state.nc", c, r)["reason"] == "kinetic energy above its bound"
    old = {k: v for k, v in written.items() if k not in ("contact_number", "N_F_reading", "peters_tolerance")}
    c.write_text(json.dumps(old))
    rec = dataset.load_case(case_dir / "state.nc", c, r)
    assert np.isnan(rec["contact_number"]) and rec["N_F_reading"] is None
    assert rec["reading"] == {k: written[k] for k in CHAIN_READING if k != "peters_tolerance"}
    c.write_text(json.dumps({k: v for k, v in written.items() if k != "N_F"}))
    with pytest.raises(KeyError, match="N_F"):
        dataset.load_case(case_dir / "state.nc", c, r)
