"""One function per workflow step: files in, files out. The Snakemake scripts are thin
adapters around these; tests and benchmarks call them directly."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import xarray as xr

from . import __version__, engine
from .chains import force_chains
from .lammps_input import render
from .lattice import Packing, build_packing, write_data_file
from .order import mean_hexatic
from .params import Case, Physics, Protocol, System
from .rdf import bin_centres, rdf
from .shortcut import lattice_equilibrium
from .state import atomic_write_netcdf, build_state, failed_state, open_state


def project_version() -> str:
    """``git describe`` of the project checkout, else the package version."""
    try:
        out = subprocess.run(
            ["git", "describe", "--always", "--dirty", "--tags"],
            cwd=Path(__file__).parent,
            capture_output=True,
            text=True,
            check=True,
        )
        return out.stdout.strip() or __version__
    except (OSError, subprocess.CalledProcessError):
        return __version__


def provenance(attrs: dict) -> dict:
    """What identifies where a per-case result came from (copied from its state)."""
    keys = ("project_version", "lammps_version", "params_hash", "D_size", "D_cohesion", "seed")
    return {k: (attrs[k].item() if hasattr(attrs[k], "item") else attrs[k]) for k in keys if k in attrs}


def params_hash(params: dict) -> str:
    """SHA-256 (16 hex digits) of a case's complete parameters (canonical JSON)."""
    import hashlib

    return hashlib.sha256(json.dumps(params, sort_keys=True, default=str).encode()).hexdigest()[:16]


def make_packing(system: System, case: Case, data_file: str | Path, meta_file: str | Path) -> None:
    """Write the initial LAMMPS data file and a JSON of its geometry."""
    packing = build_packing(system, case.D_size, case.seed)
    write_data_file(packing, data_file)
    meta = {
        "Lx": packing.Lx,
        "a": packing.a,
        "R_A": packing.R_A,
        "R_B": packing.R_B,
        "y_indenter": packing.y_indenter,
        "n_grains": packing.n_grains,
        "n_indenter": packing.n_indenter,
    }
    Path(meta_file).write_text(json.dumps(meta, indent=1))


FAILED_DUMP = "# FAILED: this case did not produce a state; see run.json\n"


def _checkpoint_key(system: System, physics: Physics, protocol: Protocol, case: Case, tasks: int) -> str:
    """What a checkpoint must share with a run to be resumed by it: everything but the
    step budget and output cadence (raising max_steps continues a run)."""
    import hashlib
    from dataclasses import asdict

    proto = {
        k: v
        for k, v in asdict(protocol).items()
        if k not in ("max_steps", "thermo_every", "checkpoint_every")
    }
    blob = json.dumps(
        {
            "system": asdict(system),
            "physics": asdict(physics),
            "protocol": proto,
            "case": asdict(case),
            "tasks": tasks,
            "code": code_fingerprint("simulate"),
        },
        sort_keys=True,
    )
    return hashlib.sha256(blob.encode()).hexdigest()


def _checkpoints(directory: Path, key: str) -> list[Path]:
    """Restart files of ``directory`` usable for ``key``, newest first."""
    if not (directory / "key").exists() or (directory / "key").read_text() != key:
        return []
    files = [f for f in directory.glob("ckpt.*") if f.suffix[1:].isdigit() and f.stat().st_size > 0]
    return sorted(files, key=lambda f: int(f.suffix[1:]), reverse=True)


def simulate(
    system: System,
    physics: Physics,
    protocol: Protocol,
    case: Case,
    data_file: str | Path,
    *,
    atoms_dump: str | Path,
    pairs_dump: str | Path,
    run_file: str | Path,
    input_file: str | Path,
    log_file: str | Path,
    tasks: int = 1,
    packing: Packing | None = None,
    checkpoint_dir: str | Path | None = None,
    on_failure: str = "raise",
    lattice_shortcut: bool = False,
) -> dict:
    """Run the LAMMPS compression of one case, then move its outputs into place (the
    run record last, so that it marks a complete run).

    The scratch directory sits beside ``run_file`` so every move is an atomic rename.
    With ``checkpoint_dir`` LAMMPS writes restart files every
    ``protocol.checkpoint_every`` steps, and a later call with the same parameters
    (``max_steps`` may grow) resumes from the newest readable one. Checkpoints are removed
    once the case converged. ``on_failure = "record"`` turns a LAMMPS failure into a run
    record with ``failed = 1`` and its reason (the sweep goes on); ``"raise"`` raises
    :class:`engine.SimulationError`. ``packing`` overrides the lattice of ``system`` (tests
    of hand-built geometries); it must be the packing ``data_file`` holds.
    ``lattice_shortcut`` starts a monodisperse lattice at its equilibrium by symmetry and
    runs no dynamics (``forcechains.shortcut``; the run record says ``shortcut = 1``).
    """
    packing = packing or build_packing(system, case.D_size, case.seed)
    # The perfect lattice: start at its equilibrium by symmetry (forcechains.shortcut) and
    # let LAMMPS only evaluate forces and stresses there (run 0).
    equilibrium = lattice_equilibrium(packing, physics) if lattice_shortcut else None
    if equilibrium is not None:
        packing = equilibrium
        protocol = replace(protocol, max_steps=0, method="damped", checkpoint_every=0)
    out_dir = Path(run_file).parent
    out_dir.mkdir(parents=True, exist_ok=True)
    for stale in out_dir.glob(".simulate-*"):  # scratch of a killed run: never a result
        shutil.rmtree(stale, ignore_errors=True)
    # Restart files resume damped dynamics; a FIRE stage restarts its own step-size state,
    # so runs with a FIRE stage are not checkpointed.
    resumable = protocol.method == "damped" and protocol.checkpoint_every
    ckpt = Path(checkpoint_dir).resolve() if checkpoint_dir and resumable else None
    key = _checkpoint_key(system, physics, protocol, case, tasks)
    candidates = _checkpoints(ckpt, key) if ckpt else []
    if ckpt:
        if not candidates and ckpt.exists():
            shutil.rmtree(ckpt)
        ckpt.mkdir(parents=True, exist_ok=True)
        (ckpt / "key").write_text(key)
    with tempfile.TemporaryDirectory(prefix=".simulate-", dir=out_dir) as tmp:
        work = Path(tmp)
        if equilibrium is not None:
            write_data_file(equilibrium, work / "in.data")
        else:
            shutil.copy(data_file, work / "in.data")
        t0 = time.perf_counter()
        error: engine.SimulationError | None = None
        for restart in [*candidates, None]:
            text = render(
                case,
                packing,
                physics,
                protocol,
                data_file="in.data",
                atoms_dump="atoms.dump",
                pairs_dump="pairs.dump",
                summary_file="summary.json",
                restart_file=str(restart) if restart else None,
                checkpoint_pattern=str(ckpt / "ckpt.*") if ckpt else None,
            )
            (work / "in.lmp").write_text(text)
            try:
                engine.run(
                    "in.lmp",
                    "log.lammps",
                    cwd=work,
                    tasks=tasks,
                    threads=protocol.omp_threads,
                    label=case.name,
                )
                error = None
                break
            except engine.SimulationError as err:
                error = err
                if restart is not None and "restart" in str(err).lower():
                    restart.unlink()  # unreadable (cut short by a kill): try the previous one
                    continue
                break
            finally:
                if (work / "log.lammps").exists():
                    Path(log_file).parent.mkdir(parents=True, exist_ok=True)
                    shutil.copy(work / "log.lammps", log_file)
        seconds = time.perf_counter() - t0
        meta = dict(
            wall_seconds=seconds,
            max_steps=protocol.max_steps,
            tasks=tasks,
            lammps_version=engine.lammps_version(),
            project_version=project_version(),
            resumed_from_step=int(restart.suffix[1:]) if restart else 0,
            shortcut=int(equilibrium is not None),
            indenter=packing.indenter,
        )
        if error is not None:
            if ckpt:
                shutil.rmtree(ckpt, ignore_errors=True)
            if on_failure != "record":
                raise error
            run = {"failed": 1, "reason": str(error), "done": 0, "steps": -1, **meta}
            for name in ("atoms.dump", "pairs.dump"):
                (work / name).write_text(FAILED_DUMP)
        else:
            from .readers import read_summary

            run = {"failed": 0, "reason": "", **read_summary(work / "summary.json"), **meta}
            if ckpt and run["done"]:
                shutil.rmtree(ckpt, ignore_errors=True)
        for src, dst in (("in.lmp", input_file), ("atoms.dump", atoms_dump), ("pairs.dump", pairs_dump)):
            os.replace(work / src, dst)
        (work / "run.json").write_text(json.dumps(run, indent=1))
        os.replace(work / "run.json", run_file)
    return run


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
        nx.write_graphml(nx.Graph(), f"{graph_file}.tmp")
        os.replace(f"{graph_file}.tmp", graph_file)
        Path(f"{out_file}.tmp").write_text(json.dumps(summary, indent=1))
        os.replace(f"{out_file}.tmp", out_file)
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
    tmp = Path(f"{graph_file}.tmp")
    nx.write_graphml(g, tmp)
    os.replace(tmp, graph_file)
    tmp = Path(f"{out_file}.tmp")
    tmp.write_text(json.dumps(summary, indent=1))
    os.replace(tmp, out_file)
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


def log_to(path: str | Path):
    """Send this process's logging and Python warnings to ``path``; return a logger."""
    import logging

    Path(path).parent.mkdir(parents=True, exist_ok=True)
    logging.basicConfig(
        filename=str(path), level=logging.INFO, format="%(asctime)s %(levelname)s %(message)s", force=True
    )
    logging.captureWarnings(True)
    log = logging.getLogger("forcechains")

    def hook(kind, value, tb):
        log.error("failed: %s: %s", kind.__name__, value, exc_info=(kind, value, tb))
        sys.__excepthook__(kind, value, tb)

    sys.excepthook = hook
    return log


#: Package files each step's results depend on (besides its params).
STEP_CODE = {
    "packing": ("lattice.py", "params.py"),
    "simulate": (
        "lattice.py",
        "contact.py",
        "lammps_input.py",
        "engine.py",
        "protocol.py",
        "templates/compress.lmp.j2",
        "templates/interactions.lmp.j2",
    ),
    "lattice_shortcut": ("shortcut.py",),
    "extract": ("state.py", "readers.py", "stress.py", "contact.py"),
    "chains": ("chains.py",),
    "rdf": ("rdf.py", "order.py"),
}


def code_fingerprint(step: str) -> str:
    """SHA-256 (16 hex digits) of the package files ``step`` depends on. Given to the
    rule as a param, so editing e.g. the LAMMPS template re-runs exactly the steps it
    affects (Snakemake's own code trigger sees only the rule's script)."""
    import hashlib

    here = Path(__file__).parent
    h = hashlib.sha256()
    for name in STEP_CODE[step]:
        h.update(name.encode())
        h.update((here / name).read_bytes())
    return h.hexdigest()[:16]


def make_figure(name: str, inputs: dict, output_png: str | Path, params: dict) -> list[Path]:
    """Draw figure ``name`` from its input files; write PNG and PDF (same stem)."""
    import networkx as nx

    from . import figures as fg

    stem = str(output_png).removesuffix(".png")

    def states(paths):
        out = []
        for p in paths:
            with xr.open_dataset(p) as ds:
                out.append(ds.load())
        return out

    def dataset():
        with xr.open_dataset(inputs["dataset"][0]) as ds:
            return ds.load()

    if name == "fig2_1_contact_law":
        fig = fg.contact_law(params["delta_cohesion"])
    elif name == "fig2_2_initial_packings":
        system = System(**params["system"])
        fig = fg.initial_packings([(d, build_packing(system, d, params["seed"])) for d in params["D_sizes"]])
    elif name == "fig2_3_stress_maps":
        fig = fg.stress_maps(states(inputs["states"]), params["pressure"])
    elif name == "fig2_4_network":
        (state,) = states(inputs["states"])
        fig = fg.network(state, nx.read_graphml(inputs["graph"][0], node_type=int))
    elif name == "fig4_4_stress_cdf":
        groups: dict = {}
        for st in states(inputs["states"]):
            if st.attrs["converged"] != 1:
                continue
            s = st["sigma_yy"].values / st["sigma_yy"].values.mean()
            by = groups.setdefault(float(st.attrs["D_size"]), {})
            by[float(st.attrs["D_cohesion"])] = np.concatenate([by.get(float(st.attrs["D_cohesion"]), []), s])
        fig = fg.stress_cdfs(groups, params["n_seeds"])
    elif name == "fig4_1_nf_vs_disorder":
        fig = fg.nf_vs_disorder(dataset())
    elif name == "fig4_2_rdf":
        fig = fg.rdf_panels(dataset(), params["D_sizes"])
    elif name == "fig4_3_nf_vs_cohesion":
        fig = fg.nf_vs_cohesion(dataset(), params["D_sizes"])
    elif name == "fig_nf_vs_order":
        fig = fg.nf_vs_order(dataset())
    else:
        raise ValueError(f"figure {name!r}: unknown")
    prov = {"project_version": project_version(), "figure": name}
    if "dataset" in inputs:
        with xr.open_dataset(inputs["dataset"][0]) as ds:
            prov.update({k: ds.attrs[k] for k in ("config_hash", "lammps_version") if k in ds.attrs})
    return fg.save(fig, stem, prov)


def write_claims(dataset_file: str | Path, out_file: str | Path) -> list:
    """results/claims.md from the dataset."""
    from .claims import check, to_markdown

    with xr.open_dataset(dataset_file) as ds:
        ds = ds.load()
    claims = check(ds)
    tmp = Path(f"{out_file}.tmp")
    tmp.write_text(to_markdown(claims, ds))
    os.replace(tmp, out_file)
    return claims


def simulate_in(
    directory: str | Path,
    system: System,
    physics: Physics,
    protocol: Protocol,
    case: Case,
    *,
    packing: Packing | None = None,
    checkpoints: bool = False,
    **kwargs,
) -> dict:
    """Packing (unless already there) and compression of one case in ``directory``,
    with the pipeline's file names (in.data, atoms.dump, pairs.dump, run.json, in.lmp,
    log.lammps; checkpoints in ckpt/). For tests, benchmarks and scripts."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    if packing is not None:
        write_data_file(packing, d / "in.data")
    elif not (d / "in.data").exists():
        make_packing(system, case, d / "in.data", d / "packing.json")
    return simulate(
        system,
        physics,
        protocol,
        case,
        d / "in.data",
        atoms_dump=d / "atoms.dump",
        pairs_dump=d / "pairs.dump",
        run_file=d / "run.json",
        input_file=d / "in.lmp",
        log_file=d / "log.lammps",
        packing=packing,
        checkpoint_dir=d / "ckpt" if checkpoints else None,
        **kwargs,
    )
