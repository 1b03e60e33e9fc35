"""The file-in/file-out analysis steps of one case (dumps -> state.nc -> chains, g(r); all
three in one job: :func:`analyse`) and of a sweep (figures, claims). Snakemake scripts, tests
and benchmarks call these."""

from __future__ import annotations

import json
from pathlib import Path

import xarray as xr

from .analyse.case import Case, Settings
from .analyse.observables import evaluate
from .analyse.rdf import bin_centres
from .analyse.state import atomic_write_netcdf, build_state, failed_state, open_state
from .infra.atomic import replacing, write_text_atomic
from .infra.provenance import params_hash, project_version, provenance
from .simulate.record import RunRecord


def extract(
    atoms_dump: str | Path,
    pairs_dump: str | Path,
    run_file: str | Path,
    meta_file: str | Path,
    state_file: str | Path,
    attrs: dict,
    *,
    stress_tol: float,
) -> xr.Dataset:
    """Dumps + run record → ``state.nc`` (``stress_tol``: the config's
    ``analysis.stress_tol``, the tolerance of the stress-balance check)."""
    run = RunRecord.read(run_file)
    meta = json.loads(Path(meta_file).read_text())
    attrs = {
        **attrs,
        "Lx": meta["Lx"],
        "lattice_spacing": meta["a"],
        "R_A": meta["R_A"],
        "R_B": meta["R_B"],
        "lammps_version": run.lammps_version,
        "project_version": run.project_version,
        "params_hash": params_hash(attrs),
    }
    if run.failed:
        ds = failed_state(run, attrs)
    else:
        ds = build_state(atoms_dump, pairs_dump, run, attrs, stress_tol=stress_tol)
    atomic_write_netcdf(ds, state_file)
    return ds


def chains(
    state_file: str | Path,
    out_file: str | Path,
    graph_file: str | Path,
    *,
    min_size: int,
    tie_tol: float,
    edge_mean: str,
    peters_tolerance: float,
    peters_min_length: int,
) -> dict:
    """Force chains of one case → ``chains.json`` (the chains step's observables,
    ``observables.of_step("chains")``, with the chain sizes and the reading) and the graph
    (GraphML, before/after pruning)."""
    import networkx as nx

    ds = open_state(state_file)
    settings = Settings(
        min_size=min_size,
        tie_tol=tie_tol,
        edge_mean=edge_mean,
        peters_tolerance=peters_tolerance,
        peters_min_length=peters_min_length,
    )
    case = Case(ds, settings)
    summary = evaluate("chains", case)
    reading = {
        "min_chain_size": min_size,
        "tie_tol": tie_tol,
        "edge_mean": edge_mean,
        "peters_tolerance": peters_tolerance,
        "peters_min_length": peters_min_length,
    }
    g = nx.Graph()
    if case.failed:
        nan = float("nan")  # pragma: no mutate: nan
        summary.update(chain_sizes=[], peters_chain_sizes=[], n_nodes_before_pruning=nan, **reading)
    else:
        res = case.chains
        summary.update(chain_sizes=res.chain_sizes, n_nodes_before_pruning=res.n_nodes_before, **reading)
        summary.update(peters_chain_sizes=case.peters.chain_sizes)
        summary.update(provenance(ds.attrs))
        nodes = res.graph_before.nodes(data=True)
        g.add_nodes_from((n, {**d, "kept": int(n in res.graph)}) for n, d in nodes)
        g.add_edges_from(res.graph_before.edges(data=True))
    with replacing(graph_file) as tmp:
        nx.write_graphml(g, tmp)
    write_text_atomic(json.dumps(summary, indent=1), out_file)  # pragma: no mutate: format
    return summary


def radial_distribution(state_file: str | Path, out_file: str | Path, *, r_max: float, dr: float) -> None:
    """g(r) of one case → netCDF with coordinate r, and the rdf step's scalar observables
    (``observables.of_step("rdf")``: the packing order ``psi6``, ``psi6_global``,
    ``g_first_min``) in its attributes."""
    ds = open_state(state_file)
    values = evaluate("rdf", Case(ds, Settings(r_max=r_max, dr=dr)))
    r = bin_centres(r_max, dr)
    out = xr.Dataset({"g_r": ("r", values.pop("g_r"))}, coords={"r": r})
    out["r"].attrs.update(units="d", description="centre distance")
    out["g_r"].attrs.update(units="1", description="radial distribution of grain centres (2D)")
    out.attrs.update(lattice_spacing=ds.attrs["lattice_spacing"], **values, **provenance(ds.attrs))
    atomic_write_netcdf(out, out_file)


def analyse(
    atoms_dump: str | Path,
    pairs_dump: str | Path,
    run_file: str | Path,
    meta_file: str | Path,
    state_file: str | Path,
    chains_file: str | Path,
    graph_file: str | Path,
    rdf_file: str | Path,
    attrs: dict,
    *,
    stress_tol: float,
    min_size: int,
    tie_tol: float,
    edge_mean: str,
    r_max: float,
    dr: float,
    peters_tolerance: float,
    peters_min_length: int,
) -> tuple[xr.Dataset, dict]:
    """One case's whole analysis (the analyse rule, one job): :func:`extract`, then
    :func:`chains` and :func:`radial_distribution` of the state it wrote, each with the
    config's analysis settings of the same names. Returns the state and the chains' summary."""
    ds = extract(atoms_dump, pairs_dump, run_file, meta_file, state_file, attrs, stress_tol=stress_tol)
    summary = chains(
        state_file,
        chains_file,
        graph_file,
        min_size=min_size,
        tie_tol=tie_tol,
        edge_mean=edge_mean,
        peters_tolerance=peters_tolerance,
        peters_min_length=peters_min_length,
    )
    radial_distribution(state_file, rdf_file, r_max=r_max, dr=dr)
    return ds, summary


def make_figure(name: str, inputs: dict, output_png: str | Path, params: dict) -> list[Path]:
    """Draw figure ``name`` (``figures.FIGURES``) from its input files; write PNG and PDF
    (same stem) with provenance in their metadata."""
    from .study import figures as fg

    fig = fg.draw(name, inputs, params)
    prov = {"project_version": project_version(), "figure": name}
    if "dataset" in inputs:
        with xr.open_dataset(inputs["dataset"][0]) as ds:
            prov.update({k: ds.attrs[k] for k in ("config_hash", "lammps_version") if k in ds.attrs})
    return fg.save(fig, str(output_png).removesuffix(".png"), prov)


def write_claims(dataset_file: str | Path, out_file: str | Path, alpha: float, margin: float) -> list:
    """results/claims.md from the dataset (tests at level ``alpha``, equivalence ``margin``)."""
    from .study.claims import check
    from .study.claims_markdown import to_markdown

    with xr.open_dataset(dataset_file) as ds:
        ds = ds.load()
    claims = check(ds, alpha, margin)
    write_text_atomic(to_markdown(claims, ds, alpha, margin), out_file)
    return claims
