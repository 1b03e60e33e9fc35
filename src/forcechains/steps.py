"""The file-in/file-out analysis steps of one case (dumps -> state.nc -> chains, g(r))
and of a sweep (figures, claims). Snakemake scripts, tests and benchmarks call these."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import xarray as xr

from .atomic import replacing, write_text_atomic
from .chains import force_chains
from .lattice import build_packing
from .order import mean_hexatic
from .params import System
from .provenance import params_hash, project_version, provenance
from .rdf import bin_centres, rdf
from .state import atomic_write_netcdf, build_state, failed_state, open_state


def extract(
    atoms_dump: str | Path,
    pairs_dump: str | Path,
    run_file: str | Path,
    meta_file: str | Path,
    state_file: str | Path,
    attrs: dict,
    stress_tol: float = 1e-3,
) -> xr.Dataset:
    """Dumps + run record → ``state.nc``."""
    run = json.loads(Path(run_file).read_text())
    meta = json.loads(Path(meta_file).read_text())
    attrs = {
        **attrs,
        "Lx": meta["Lx"],
        "lattice_spacing": meta["a"],
        "R_A": meta["R_A"],
        "R_B": meta["R_B"],
        "lammps_version": run.get("lammps_version", ""),
        "project_version": run.get("project_version", ""),
        "params_hash": params_hash(attrs),
    }
    if run.get("failed"):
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
    edge_mean: str = "magnitude",
) -> dict:
    """Force chains of one case → JSON summary and the graph (GraphML, before/after)."""
    import networkx as nx

    ds = open_state(state_file)
    if ds.attrs.get("failed", 0):
        summary = {
            k: float("nan")
            for k in ("N_F", "n_chains", "largest_chain", "n_nodes_before_pruning", "fraction_tension")
        }
        summary.update(
            chain_sizes=[], min_chain_size=min_size, tie_tol=tie_tol, edge_mean=edge_mean, failed=1
        )
        with replacing(graph_file) as tmp:
            nx.write_graphml(nx.Graph(), tmp)
        write_text_atomic(json.dumps(summary, indent=1), out_file)
        return summary
    res = force_chains(
        ds["id"].values,
        ds["sigma_yy"].values,
        ds["pair_i"].values,
        ds["pair_j"].values,
        ds["force"].values,
        min_size=min_size,
        tie_tol=tie_tol,
        edge_mean=edge_mean,
    )
    n_tension = int(np.count_nonzero(res.normalized_stress < 0))
    n = int(ds.sizes["particle"])
    summary = {
        "N_F": res.N_F,
        "n_chains": res.n_chains,
        "chain_sizes": res.chain_sizes,
        "largest_chain": max(res.chain_sizes, default=0),
        "n_nodes_before_pruning": res.n_nodes_before,
        "fraction_tension": n_tension / n,
        "min_chain_size": min_size,
        "tie_tol": tie_tol,
        "edge_mean": edge_mean,
        **provenance(ds.attrs),
    }
    g = nx.Graph()
    g.add_nodes_from((n, {**d, "kept": int(n in res.graph)}) for n, d in res.graph_before.nodes(data=True))
    g.add_edges_from(res.graph_before.edges(data=True))
    with replacing(graph_file) as tmp:
        nx.write_graphml(g, tmp)
    write_text_atomic(json.dumps(summary, indent=1), out_file)
    return summary


def radial_distribution(state_file: str | Path, out_file: str | Path, *, r_max: float, dr: float) -> None:
    """g(r) of one case → netCDF with coordinate r."""
    ds = open_state(state_file)
    a = ds.attrs["lattice_spacing"]
    if ds.attrs.get("failed", 0):
        r = bin_centres(r_max, dr)
        g, psi6 = np.full(r.size, np.nan), float("nan")
    else:
        x, y, Lx, H = ds["x"].values, ds["y"].values, ds.attrs["Lx"], ds.attrs["y_indenter"]
        r, g = rdf(x, y, Lx, H, r_max=r_max, dr=dr)
        psi6 = mean_hexatic(x, y, Lx, H)
    out = xr.Dataset({"g_r": ("r", g)}, coords={"r": r})
    out["r"].attrs.update(units="d", description="centre distance")
    out["g_r"].attrs.update(units="1", description="radial distribution of grain centres (2D)")
    out.attrs.update(lattice_spacing=a, psi6=psi6, **provenance(ds.attrs))
    atomic_write_netcdf(out, out_file)


def _states(paths: list) -> list[xr.Dataset]:
    out = []
    for p in paths:
        with xr.open_dataset(p) as ds:
            out.append(ds.load())
    return out


def _dataset(inputs: dict) -> xr.Dataset:
    with xr.open_dataset(inputs["dataset"][0]) as ds:
        return ds.load()


def _stress_cdf(inputs: dict, params: dict):
    from . import figures as fg

    groups: dict = {}
    for st in _states(inputs["states"]):
        if st.attrs["converged"] != 1:
            continue
        s = st["sigma_yy"].values / st["sigma_yy"].values.mean()
        by = groups.setdefault(float(st.attrs["D_size"]), {})
        by[float(st.attrs["D_cohesion"])] = np.concatenate([by.get(float(st.attrs["D_cohesion"]), []), s])
    return fg.stress_cdfs(groups, params["n_seeds"])


def _network(inputs: dict, params: dict):
    import networkx as nx

    from . import figures as fg

    (state,) = _states(inputs["states"])
    return fg.network(state, nx.read_graphml(inputs["graph"][0], node_type=int))


def _figures() -> dict:
    """The registry: figure name -> builder(inputs, params) -> matplotlib figure."""
    from . import figures as fg

    return {
        "fig2_1_contact_law": lambda i, p: fg.contact_law(p["delta_cohesion"]),
        "fig2_2_initial_packings": lambda i, p: fg.initial_packings(
            [(d, build_packing(System(**p["system"]), d, p["seed"])) for d in p["D_sizes"]]
        ),
        "fig2_3_stress_maps": lambda i, p: fg.stress_maps(_states(i["states"]), p["pressure"]),
        "fig2_4_network": _network,
        "fig4_4_stress_cdf": _stress_cdf,
        "fig4_1_nf_vs_disorder": lambda i, p: fg.nf_vs_disorder(_dataset(i)),
        "fig4_2_rdf": lambda i, p: fg.rdf_panels(_dataset(i), p["D_sizes"]),
        "fig4_3_nf_vs_cohesion": lambda i, p: fg.nf_vs_cohesion(_dataset(i), p["D_sizes"]),
        "fig_nf_vs_order": lambda i, p: fg.nf_vs_order(_dataset(i)),
    }


def make_figure(name: str, inputs: dict, output_png: str | Path, params: dict) -> list[Path]:
    """Draw figure ``name`` (a key of the registry ``_figures``) from its input files;
    write PNG and PDF (same stem) with provenance in their metadata."""
    from . import figures as fg

    registry = _figures()
    if name not in registry:
        raise ValueError(f"figure {name!r}: unknown; allowed are {sorted(registry)}")
    fig = registry[name](inputs, params)
    prov = {"project_version": project_version(), "figure": name}
    if "dataset" in inputs:
        with xr.open_dataset(inputs["dataset"][0]) as ds:
            prov.update({k: ds.attrs[k] for k in ("config_hash", "lammps_version") if k in ds.attrs})
    return fg.save(fig, str(output_png).removesuffix(".png"), prov)


def write_claims(dataset_file: str | Path, out_file: str | Path) -> list:
    """results/claims.md from the dataset."""
    from .claims import check, to_markdown

    with xr.open_dataset(dataset_file) as ds:
        ds = ds.load()
    claims = check(ds)
    write_text_atomic(to_markdown(claims, ds), out_file)
    return claims
