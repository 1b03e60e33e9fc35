"""The analysis steps of a case whose simulation failed, and the claims step (``steps``).

A failed run leaves its run record and dumps marked FAILED (``runner``). Its analysis still
writes every file: an empty state, chains with no sizes, an empty graph, and NaN g(r).
"""

from __future__ import annotations

import json
import math
import shutil

import networkx as nx
import pytest
import xarray as xr

from forcechains import steps
from forcechains.analyse.observables import of_step
from forcechains.simulate.runner import FAILED_DUMP
from forcechains.study import claims_markdown
from forcechains.study.claims import check
from tests.conftest import FIXTURE_ATTRS, FIXTURES
from tests.test_claims import PAPER, dataset

REASON = "ERROR: Lost atoms: original 37 current 36"
#: A run record's entries that say how the run went (runner._record keeps them on failure).
META = ("wall_seconds", "max_steps", "tasks", "lammps_version", "project_version", "omp_threads", "indenter")
SETTINGS = {"min_size": 3, "tie_tol": 0.002, "edge_mean": "signed", "peters_tolerance": 30.0}


@pytest.fixture
def failed(tmp_path):
    """A failed run's files as the runner leaves them, and the fixture's packing."""
    record = json.loads((FIXTURES / "small_run.json").read_text())
    run = dict(failed=1, reason=REASON, done=0, steps=-1, **{k: record[k] for k in META})
    (tmp_path / "run.json").write_text(json.dumps(run))
    for name in ("atoms.dump", "pairs.dump"):
        (tmp_path / name).write_text(FAILED_DUMP)
    shutil.copy(FIXTURES / "small_packing.json", tmp_path / "packing.json")
    return tmp_path, run


def analyse(d):
    names = ("atoms.dump", "pairs.dump", "run.json", "packing.json", "state.nc", "chains.json", "g.graphml")
    return steps.analyse(
        *(d / n for n in names), d / "rdf.nc", dict(FIXTURE_ATTRS), stress_tol=1e-3, r_max=1.5, dr=0.05,
        peters_min_length=4, **SETTINGS,
    )  # fmt: skip


def test_a_failed_run_has_an_empty_state_that_says_why(failed):
    """No grains, no pairs; failed 1, converged 0, LAMMPS' reason, the run's wall time and indenter.
    Every measurement of the run is NaN; the case's attributes are kept."""
    d, run = failed
    ds, _ = analyse(d)
    assert dict(ds.sizes) == {"particle": 0, "pair": 0}
    assert (ds.attrs["failed"], ds.attrs["converged"]) == (1, 0)
    assert ds.attrs["not_converged_reason"] == f"simulation failed: {REASON}"
    assert (ds.attrs["wall_seconds"], ds.attrs["indenter"]) == (run["wall_seconds"], run["indenter"])
    assert math.isnan(ds.attrs["steps"]) and math.isnan(ds.attrs["y_indenter"])
    assert {k: ds.attrs[k] for k in FIXTURE_ATTRS} == FIXTURE_ATTRS
    with xr.open_dataset(d / "state.nc") as st:
        assert st.attrs["failed"] == 1 and st.sizes["particle"] == 0


def test_a_failed_runs_chains_have_no_sizes_and_their_reading(failed):
    """The chains step's observables are NaN but ``failed``; no chain sizes, no nodes counted.
    The reading is recorded; the provenance of a state is not (there is none)."""
    d, _ = failed
    _, summary = analyse(d)
    assert json.loads((d / "chains.json").read_text()).keys() == summary.keys()
    assert summary["failed"] == 1.0
    names = [o.name for o in of_step("chains") if not o.dims and o.name != "failed"]
    assert names and all(math.isnan(summary[n]) for n in names)
    assert (summary["chain_sizes"], summary["peters_chain_sizes"]) == ([], [])
    assert math.isnan(summary["n_nodes_before_pruning"])
    reading = {"min_chain_size": 3, "tie_tol": 0.002, "edge_mean": "signed", "peters_tolerance": 30.0}
    assert {k: summary[k] for k in reading} == reading and summary["peters_min_length"] == 4
    assert "project_version" not in summary and "params_hash" not in summary
    graph = nx.read_graphml(d / "g.graphml")
    assert (graph.number_of_nodes(), graph.number_of_edges()) == (0, 0)
    with xr.open_dataset(d / "rdf.nc") as rdf:
        assert rdf.sizes["r"] == 30 and bool(rdf["g_r"].isnull().all())


def test_the_claims_step_writes_the_claims_page_of_the_dataset(tmp_path):
    """write_claims: the claims of the dataset file at the given level and margin, as markdown."""
    ds = dataset(**PAPER)
    ds.to_netcdf(tmp_path / "forcechains.nc")
    found = steps.write_claims(tmp_path / "forcechains.nc", tmp_path / "out" / "claims.md", 0.1, 0.03)
    assert found == check(ds, 0.1, 0.03)
    assert (tmp_path / "out" / "claims.md").read_text() == claims_markdown.to_markdown(found, ds, 0.1, 0.03)
