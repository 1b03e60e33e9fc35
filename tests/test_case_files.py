"""A case's chains.json, chains.graphml and rdf.nc (``steps.chains``, ``steps.radial_distribution``)
hold what the data contract promises, from the state real LAMMPS wrote (the fixture case)."""

from __future__ import annotations

import json

import networkx as nx
import numpy as np
import pytest
import xarray as xr

from forcechains import steps
from forcechains.analyse.readings import peters_of
from forcechains.infra.provenance import provenance

SETTINGS = dict(min_size=3, tie_tol=0.002, edge_mean="magnitude", peters_tolerance=45.0, peters_min_length=3)


@pytest.fixture
def chains(fixture_state_file, tmp_path):
    """The chains step on the fixture state: its summary as written, and its graph."""
    out, graph = tmp_path / "chains.json", tmp_path / "chains.graphml"
    returned = steps.chains(fixture_state_file, out, graph, **SETTINGS)
    return json.loads(out.read_text()), nx.read_graphml(graph), returned


def test_the_chains_record_counts_the_network_before_and_after_pruning(chains, fixture_state):
    """n_nodes_before_pruning is the graph's every node; the kept ones (kept = 1) are the chains'
    grains, each chain at least min_size; N_F is them over the grains; the record is what the
    step returns, one entry per line."""
    summary, graph, returned = chains
    assert summary == json.loads(json.dumps(returned))
    kept = [n for n, d in graph.nodes(data=True) if d["kept"] == 1]
    assert summary["n_nodes_before_pruning"] == graph.number_of_nodes() > len(kept) > 0
    assert sum(summary["chain_sizes"]) == len(kept) and min(summary["chain_sizes"]) >= SETTINGS["min_size"]
    assert summary["N_F"] == pytest.approx(len(kept) / fixture_state.sizes["particle"])
    assert {d["kept"] for _, d in graph.nodes(data=True)} == {0, 1}


def test_the_chains_record_carries_its_reading_the_peters_chains_and_the_provenance(chains, fixture_state):
    """The reading's settings under their config names, the Peters chains' sizes at the given
    tolerance and length, and the state's provenance (version, code fingerprint)."""
    summary, _, _ = chains
    assert {k: summary[k] for k in ("tie_tol", "edge_mean", "peters_tolerance", "peters_min_length")} == {
        k: SETTINGS[k] for k in ("tie_tol", "edge_mean", "peters_tolerance", "peters_min_length")
    }
    assert summary["min_chain_size"] == SETTINGS["min_size"]
    peters = peters_of(fixture_state, tolerance=45.0, min_length=3, tie_tol=0.002)
    assert summary["peters_chain_sizes"] == peters.chain_sizes
    assert provenance(fixture_state.attrs) and provenance(fixture_state.attrs).items() <= summary.items()


def test_the_rdf_file_is_g_of_r_on_its_bins_with_units_and_the_states_attributes(
    fixture_state_file, tmp_path
):
    """rdf.nc: g_r along r at the bin centres up to r_max; r in diameters ("d", centre
    distance), g_r dimensionless ("1"); the order measures, the lattice spacing and the state's
    provenance in its attributes."""
    out = tmp_path / "rdf.nc"
    steps.radial_distribution(fixture_state_file, out, r_max=2.0, dr=0.05)
    with xr.open_dataset(out) as rdf, xr.open_dataset(fixture_state_file) as state:
        assert rdf["g_r"].dims == ("r",)
        assert np.allclose(rdf["r"].values, (np.arange(40) + 0.5) * 0.05)
        assert dict(rdf["r"].attrs) == {"units": "d", "description": "centre distance"}
        assert dict(rdf["g_r"].attrs) == {
            "units": "1",
            "description": "radial distribution of grain centres (2D)",
        }
        assert rdf.attrs["lattice_spacing"] == state.attrs["lattice_spacing"]
        assert {"psi6", "psi6_global", "g_first_min"} <= set(rdf.attrs)
        assert (
            provenance(dict(state.attrs)) and provenance(dict(state.attrs)).items() <= dict(rdf.attrs).items()
        )


def test_the_state_records_its_packing_its_run_and_the_hash_of_its_params(fixture_state):
    """state.nc's attributes beside the case's: the packing's box, spacing and radii
    (packing.json), the versions that ran it (run.json), and the hash of the case's params (the
    attributes given), which identifies the result across runs."""
    from forcechains.infra.provenance import params_hash
    from tests.conftest import FIXTURE_ATTRS, FIXTURES

    packing = json.loads((FIXTURES / "small_packing.json").read_text())
    run = json.loads((FIXTURES / "small_run.json").read_text())
    a = fixture_state.attrs
    assert (a["Lx"], a["lattice_spacing"], a["R_A"], a["R_B"]) == tuple(
        packing[k] for k in ("Lx", "a", "R_A", "R_B")
    )
    assert (a["lammps_version"], a["project_version"]) == (run["lammps_version"], run["project_version"])
    assert a["params_hash"] == params_hash(dict(FIXTURE_ATTRS))
    assert params_hash(dict(FIXTURE_ATTRS)) != params_hash(dict(FIXTURE_ATTRS, seed=8))
