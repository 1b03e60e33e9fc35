"""A figure by name from the figure rule's input files (``FIGURES``; which files, the rule's
table ``forcechains.study.figure_table``), saved as PNG and PDF with provenance in their
metadata; the per-case figures' file readers and the chain-size distribution.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

from . import look  # noqa: E402
from .axis_figures import load_at_default, nf_vs_axis, observable_vs_disorder  # noqa: E402
from .dataset_figures import contact_law, nf_vs_cohesion, nf_vs_disorder, nf_vs_order, rdf_panels


def save(fig: plt.Figure, stem: str | Path, provenance: dict | None = None) -> list[Path]:
    """Save as ``stem.png`` (200 dpi) and ``stem.pdf``, each written to a temporary
    name and renamed into place; ``provenance`` goes into the files' metadata."""
    from ..infra.atomic import replacing

    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    text = "; ".join(f"{k}={v}" for k, v in sorted((provenance or {}).items()))
    paths = []
    for ext, meta in (
        ("png", {"Software": "forcechains", "Comment": text}),
        ("pdf", {"Creator": "forcechains", "Subject": text}),
    ):
        final = stem.with_suffix(f".{ext}")
        with replacing(final) as tmp:
            fig.savefig(tmp, format=ext, dpi=200, bbox_inches="tight", metadata=meta)
        paths.append(final)
    plt.close(fig)
    return paths


def _load(path) -> xr.Dataset:
    with xr.open_dataset(path) as ds:
        return ds.load()


def _stress_cdf(inputs: dict, params: dict) -> plt.Figure:
    from .case_pictures import stress_cdfs

    groups: dict = {}
    for st in map(_load, inputs["states"]):
        if st.attrs["converged"] != 1:
            continue
        s = st["sigma_yy"].values / st["sigma_yy"].values.mean()
        by = groups.setdefault(float(st.attrs["D_size"]), {})
        by[float(st.attrs["D_cohesion"])] = np.concatenate([by.get(float(st.attrs["D_cohesion"]), []), s])
    return stress_cdfs(groups, params["n_seeds"])


def _network(inputs: dict, params: dict) -> plt.Figure:
    import networkx as nx

    from .case_pictures import network

    return network(_load(inputs["states"][0]), nx.read_graphml(inputs["graph"][0], node_type=int))


def _chains_by_definition(inputs: dict, params: dict) -> plt.Figure:
    import networkx as nx

    from .definition_figures import chains_by_definition

    graph = nx.read_graphml(inputs["graph"][0], node_type=int)
    return chains_by_definition(_load(inputs["states"][0]), graph, params)


def _nf_by_definition(ds: xr.Dataset) -> plt.Figure:
    from .definition_figures import nf_by_definition

    return nf_by_definition(ds)


def _nf_paper_and_prototype(ds: xr.Dataset) -> plt.Figure:
    from .definition_figures import nf_paper_and_prototype

    return nf_paper_and_prototype(ds)


def _initial_packings(inputs: dict, params: dict) -> plt.Figure:
    from ..model.lattice import read_packing
    from .case_pictures import initial_packings

    packings = [read_packing(d, m) for d, m in zip(inputs["data"], inputs["meta"], strict=True)]
    return initial_packings(list(zip(params["D_sizes"], packings, strict=True)))


def _stress_maps(inputs: dict, params: dict) -> plt.Figure:
    from .case_pictures import stress_maps

    return stress_maps([_load(p) for p in inputs["states"]], params["pressure"])


def ccdf(values) -> tuple[np.ndarray, np.ndarray]:
    """The distinct values n and the fraction of values >= n (a step function that is
    constant on each (n_{k-1}, n_k]: draw with ``where="pre"``)."""
    v = np.sort(np.asarray(values))
    n, first = np.unique(v, return_index=True)
    return n, 1.0 - first / v.size


def chain_sizes(groups: dict[float, dict[float, list[int]]], title: str) -> plt.Figure:
    """Beyond the paper: the distribution of force-chain sizes, P(size >= n) over the chains
    of all seeds, one panel per D_size, one curve per D_cohesion, log-log.
    ``groups[D_size][D_cohesion]`` holds the chain sizes."""
    fig, axes = plt.subplots(
        1,
        len(groups),
        figsize=(look.DISTRIBUTION_PANEL[0] * len(groups), look.DISTRIBUTION_PANEL[1]),
        squeeze=False,
        sharey=True,
        layout="constrained",
    )
    for ax, (dsz, by_coh) in zip(axes.flat, sorted(groups.items()), strict=True):
        for dc, sizes in sorted(by_coh.items()):
            if sizes:
                n, at_least = ccdf(sizes)
                ax.step(n, at_least, where="pre", label=f"{dc:g} ({len(sizes)} chains)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("chain size n (grains)")
        ax.set_title(rf"$D_\mathrm{{size}} = {dsz:g}$; {title}", **look.TITLE)
        ax.legend(title=r"$D_\mathrm{cohesion}$", **look.SMALL)
    axes.flat[0].set_ylabel(r"fraction of chains with size $\geq n$")
    return fig


def _chain_sizes(inputs: dict, params: dict) -> plt.Figure:
    import json
    from pathlib import Path

    groups: dict[float, dict[float, list[int]]] = {}
    for path in inputs["chains"]:
        c = json.loads(Path(path).read_text())
        if not c.get("failed"):
            groups.setdefault(float(c["D_size"]), {}).setdefault(float(c["D_cohesion"]), []).extend(
                c["chain_sizes"]
            )
    return chain_sizes(groups, params["title"])


FIGURES = {
    "fig2_1_contact_law": lambda i, p: contact_law(p["delta_cohesion"]),
    "fig2_2_initial_packings": _initial_packings,
    "fig2_3_stress_maps": _stress_maps,
    "fig2_4_network": _network,
    "fig4_1_nf_vs_disorder": lambda i, p: nf_vs_disorder(load_at_default(i["dataset"][0])),
    "fig4_2_rdf": lambda i, p: rdf_panels(load_at_default(i["dataset"][0]), p["D_sizes"]),
    "fig4_3_nf_vs_cohesion": lambda i, p: nf_vs_cohesion(load_at_default(i["dataset"][0]), p["D_sizes"]),
    "fig4_4_stress_cdf": _stress_cdf,
    "fig_nf_vs_order": lambda i, p: nf_vs_order(load_at_default(i["dataset"][0])),
    "fig_chain_sizes": _chain_sizes,
    "fig_chains_by_definition": _chains_by_definition,
    "fig_nf_by_definition": lambda i, p: _nf_by_definition(load_at_default(i["dataset"][0])),
    "fig_nf_paper_and_prototype": lambda i, p: _nf_paper_and_prototype(load_at_default(i["dataset"][0])),
}


def draw(name: str, inputs: dict, params: dict) -> plt.Figure:
    """Figure ``name`` (a key of ``FIGURES``) from its input files and settings."""
    if name.startswith("fig_nf_vs_") and "axis" in params:  # an extra axis (figure_table)
        return nf_vs_axis(_load(inputs["dataset"][0]), params["axis"])
    if "observable" in params:  # an observable's own figure (figure_table)
        return observable_vs_disorder(_load(inputs["dataset"][0]), params["observable"])
    if name not in FIGURES:
        raise ValueError(f"figure {name!r}: unknown; allowed are {sorted(FIGURES)}")
    return FIGURES[name](inputs, params)


def parser() -> argparse.ArgumentParser:
    """The command line of ``python -m forcechains.study.figures`` (docs/cli.md lists it)."""
    ap = argparse.ArgumentParser(
        prog="python -m forcechains.study.figures",
        description="one figure of FIGURES from a run's dataset (forcechains.nc)",
    )
    ap.add_argument(
        "name",
        choices=sorted(n for n in FIGURES if n.startswith("fig_nf_") or n.startswith("fig4_1")),
        help="the figure",
    )
    ap.add_argument("--dataset", type=Path, required=True, help="a run's dataset (forcechains.nc)")
    ap.add_argument("--out", type=Path, required=True, help="the PNG; a PDF is written beside it")
    return ap


def main(argv: list[str] | None = None) -> None:
    """A dataset figure by hand, as the figure rule draws it, from any run's dataset:
    ``python -m forcechains.study.figures NAME --dataset DATASET --out STEM.png``."""
    from ..infra.provenance import project_version

    args = parser().parse_args(argv)
    fig = draw(args.name, {"dataset": [str(args.dataset)]}, {})
    prov = {"project_version": project_version(), "figure": args.name}
    with xr.open_dataset(args.dataset) as ds:
        prov.update({k: ds.attrs[k] for k in ("config_hash", "lammps_version") if k in ds.attrs})
    for path in save(fig, args.out.with_suffix(""), prov):
        print(path)


if __name__ == "__main__":
    main()
