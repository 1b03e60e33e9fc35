"""FIRE 2.0 against damped dynamics on the creeping cases: iterations (FIRE) or steps
(damped dynamics), force evaluations either way, seconds, whether the case converged, and
the paired differences of N_F and the indenter height against the default protocol.

Creeping cases: D_size 1, where the default protocol needs the most steps (the long
overdamped creep of a disordered packing). Every protocol starts from the same lattice
and seed; FIRE's step starts at the protocol's timestep and grows to tmax x timestep
(2.5e-3 with tmax 2.5, below the stable 2.6e-3). FIRE stops on the largest force on any
atom, the plate's included, so its force_tol must be tight enough for the balances
(plate residual / load = force_tol / sites per row): force_tol 2e-3, i.e. 6.7e-5 of the load at
30 sites per row (the committed run), below balance_tol 1e-4. FIRE's force test is LAMMPS'
``min_modify norm``: the largest per-atom force (``max``, the default) or the length of the
global force vector (``two``, stricter by up to sqrt(atoms)); both are run.

    .venv/bin/python benchmarks/fire.py --size 30 --seeds 1 2 --cohesion 0.0   (docs/benchmarks/fire.csv, .md)

Prints one line per run and a Markdown summary per protocol (means over the cases; dN_F
and dy_indenter paired against the default protocol on the same case); nothing else runs meanwhile
for the seconds to mean anything (steps and iterations do not depend on the machine).
"""

from __future__ import annotations

import argparse
import csv
import re
import tempfile
from pathlib import Path

import numpy as np
from _bench import write_csv

from forcechains.config.build import default_config, physics_of, protocol_of, system_of
from forcechains.model.params import Case
from forcechains.simulate.runner import simulate_in
from forcechains.steps import chains, extract

#: FIRE's settings: the default protocol's step, tmax x dt = 2.5e-3, a budget of 300,000
#: iterations (about six times the default protocol's mean steps on the committed cases)
FIRE = {"preset": "fast", "fire_tmax": 2.5, "max_steps": 300_000}
#: name -> protocol settings (over the schema's defaults)
PROTOCOLS: dict[str, dict | str] = {
    "default (damped, fast)": "fast",
    "FIRE 2.0": {**FIRE, "method": "fire", "force_tol": 2e-3},
    "FIRE 2.0, two-norm force test": {**FIRE, "method": "fire", "force_tol": 2e-3, "fire_norm": "two"},
    "ABC-FIRE": {**FIRE, "method": "fire", "force_tol": 2e-3, "fire_abc": True},
    "FIRE 2.0, then damped": {**FIRE, "method": "fire_damped"},
}


def run_one(work: Path, size: int, settings: dict | str, case: Case) -> dict:
    """One compression and its N_F: the run record's numbers as a row."""
    system, physics, protocol = system_of(size, size), physics_of(), protocol_of(settings)
    run = simulate_in(work, system, physics, protocol, case)
    attrs = {"D_size": case.D_size, "D_cohesion": case.D_cohesion, "seed": case.seed}
    attrs |= {"K_rep": physics.K_rep, "pressure": physics.pressure}
    state = extract(
        work / "atoms.dump",
        work / "pairs.dump",
        work / "run.json",
        work / "packing.json",
        work / "state.nc",
        attrs,
        stress_tol=default_config()["analysis"]["stress_tol"],
    )
    result = chains(
        work / "state.nc",
        work / "chains.json",
        work / "graph.graphml",
        min_size=default_config()["analysis"]["min_chain_size"],
        tie_tol=default_config()["analysis"]["tie_tol"],
        edge_mean=default_config()["analysis"]["edge_mean"],
    )
    return {
        "steps_or_iterations": run.steps,
        "wall_seconds": round(run.wall_seconds, 2),
        "converged": int(state.attrs["converged"]),  # the pipeline's own verdict
        "fmax_rel": run.fmax_rel,
        "balance_residual": max(run.wall_residual, run.indenter_residual),
        # which balance fails: the bottom wall's (load not yet through the packing) or the plate's
        "wall_residual": run.wall_residual,
        "indenter_residual": run.indenter_residual,
        "N_F": result["N_F"],
        "y_indenter": run.y_indenter,
        "fire_stop": fire_stop(work / "log.lammps"),
    }


def fire_stop(log: Path) -> str:
    """Why LAMMPS' minimiser stopped (its "Stopping criterion" line), "" for damped dynamics."""
    found = re.findall(r"Stopping criterion = (.+)", log.read_text())
    return found[-1].strip() if found else ""


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=50, help="sites per row = rows")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--cohesion", type=float, nargs="+", default=[0.0, 0.01])
    ap.add_argument("--out", default="docs/benchmarks/fire.csv")
    ap.add_argument("--summary-only", action="store_true", help="remake the .md from the CSV")
    args = ap.parse_args()
    if args.summary_only:
        with open(args.out, newline="") as fh:
            write_summary(list(csv.DictReader(fh)), args)
        return
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for D_coh in args.cohesion:
            for seed in args.seeds:
                case = Case(1.0, D_coh, seed)
                for k, (name, settings) in enumerate(PROTOCOLS.items()):
                    row = {
                        "protocol": name,
                        "discs": args.size**2,
                        "D_size": 1.0,
                        "D_cohesion": D_coh,
                        "seed": seed,
                    }
                    row |= run_one(Path(tmp) / f"{case.name}_{k}", args.size, settings, case)
                    rows.append(row)
                    print(row, flush=True)
    ref = {(r["D_cohesion"], r["seed"]): r for r in rows if r["protocol"] == next(iter(PROTOCOLS))}
    for r in rows:
        base = ref[(r["D_cohesion"], r["seed"])]
        r["dN_F"] = r["N_F"] - base["N_F"]
        r["dy_indenter"] = r["y_indenter"] - base["y_indenter"]
    write_csv(rows, args.out)
    write_summary(rows, args)


def write_summary(rows: list[dict], args: argparse.Namespace) -> None:
    """The Markdown summary (means per protocol over the cases) beside the CSV."""
    size = int(round(float(rows[0]["discs"]) ** 0.5))
    seeds = sorted({int(r["seed"]) for r in rows})
    cohesion = sorted({float(r["D_cohesion"]) for r in rows})
    command = f"benchmarks/fire.py --size {size} --seeds {' '.join(map(str, seeds))} --cohesion " + " ".join(
        f"{c:g}" for c in cohesion
    )
    lines = [
        "# FIRE 2.0 against damped dynamics on the creeping cases",
        "",
        f"Made by `.venv/bin/python {command}` (`--summary-only` remakes this file from `fire.csv`):",
        f"D_size 1, D_cohesion {cohesion}, {size} x {size} discs, seeds {seeds}; means over the cases;",
        "dN_F and dy_indenter paired against the default protocol on the same case; residuals:",
        "|force - load| / load of the bottom wall and of the plate at the end; seconds on one",
        "core of a shared machine.",
        "",
        "| protocol | converged | steps or iterations | seconds | dN_F | dy_indenter "
        "| wall / plate residual | minimiser stop |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name in PROTOCOLS:
        sel = [r for r in rows if r["protocol"] == name]
        lines.append(
            f"| {name} | {sum(int(r['converged']) for r in sel)}/{len(sel)} "
            f"| {np.mean([float(r['steps_or_iterations']) for r in sel]):.0f} "
            f"| {np.mean([float(r['wall_seconds']) for r in sel]):.1f} "
            f"| {np.mean([float(r['dN_F']) for r in sel]):+.4f} "
            f"| {np.mean([float(r['dy_indenter']) for r in sel]):+.2e} "
            f"| {np.mean([float(r['wall_residual']) for r in sel]):.2g} / "
            f"{np.mean([float(r['indenter_residual']) for r in sel]):.2g} "
            f"| {'; '.join(sorted({r['fire_stop'] for r in sel if r['fire_stop']}))} |"
        )
    text = "\n".join(lines) + "\n"
    Path(args.out).with_suffix(".md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
