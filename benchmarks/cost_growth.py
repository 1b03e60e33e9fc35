"""Cost growth with the number of discs: LAMMPS steps, steps x particles and seconds of one
compression for the default protocol (``fast``) and the reference (``paper``), against
the number of discs, with the fitted power-law exponents and a log-log figure.

Each (protocol, D_size, size) runs one case from the same lattice and seed (D_cohesion 0:
the cohesionless cases are the slowest at D_size 1). The reference runs only up to
``--reference-max`` discs (2,500 by default): at dt 1e-4 it takes ten steps for each of
the default's per unit of simulated time, so its larger sizes are left out here.

    .venv/bin/python benchmarks/cost_growth.py --fresh     # every row again (hours)

The committed table (docs/benchmarks/cost_growth.csv) was made in three calls: the sizes
400-10,000 (``--fresh``, the reference up to 2,500 discs, while other runs shared the two
cores), the reference at 4,900 discs run beside the 100 x 100 check, and the check's
seed-1 reference runs imported::

    .venv/bin/python benchmarks/cost_growth.py --sizes 70 --reference-max 4900 \
        --protocols viscous --cores-shared
    .venv/bin/python benchmarks/cost_growth.py --sizes --protocols \
        --from-runs "reference, viscous drag=runs/paper_check/results/variants/reference"

A call keeps the rows of ``--out`` it does not make again (``--fresh`` drops them). Points too
costly to run here come from a pipeline run of the same case (``--from-runs NAME=DIR``, DIR a
variant's results directory, e.g. after `make paper-check`; the case's stored protocol,
lattice, physics and case values are checked against NAME's). Every row names its
``source``: seconds enter the exponents and speed-ups only from rows this script ran as part
of the table's main call (source ``cost_growth.py``); ``--cores-shared`` rows and imported
rows keep steps only (an imported run that resumed from a checkpoint has no seconds at all:
they would time its last segment). Steps do not depend on the machine.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import math
import os
import tempfile
from pathlib import Path

import numpy as np
import xarray as xr
from _bench import write_csv

from forcechains.bench.distance import resumed_run
from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.params import Case, case_name
from forcechains.simulate.runner import simulate_in

#: name -> protocol; the reference also with viscous drag (the same dynamics without random
#: numbers), so that the default's speed-up in seconds is not only a cheaper thermostat
PROTOCOLS: dict[str, str | dict] = {
    "default (fast)": "fast",
    "reference (paper)": "paper",
    "reference, viscous drag": {"preset": "paper", "thermostat": "viscous"},
}
#: short names for ``--protocols``
SHORT = dict(zip(("fast", "paper", "viscous"), PROTOCOLS, strict=True))
#: the source of the rows the table's main call ran, one case at a time (their seconds are
#: compared); ``--cores-shared`` rows say so and keep steps only
HERE = "cost_growth.py"
SHARED = "cost_growth.py, cores shared"
#: protocol settings that leave a run's dynamics alone: the step budget and output cadence
#: (those runner._checkpoint_key leaves out, so that a longer budget continues a run)
NOT_COMPARED = ("max_steps", "thermo_every", "checkpoint_every")


def exponent(n: list[float], y: list[float]) -> float:
    """Least-squares slope of log y against log n (the power-law exponent)."""
    return float(np.polyfit(np.log(n), np.log(y), 1)[0])


def timed(rows: list[dict]) -> list[dict]:
    """The rows whose seconds are compared: run by the table's main call, seconds known."""
    return [r for r in rows if r["source"] == HERE and math.isfinite(float(r["wall_seconds"]))]


def figure(rows: list[dict], path: str) -> None:
    """Steps, steps x particles and seconds against discs, log-log, one line per protocol
    and D_size, the fitted exponent in the legend; seconds of this script's rows only."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    keys = [("steps", "LAMMPS steps"), ("cost", "steps x particles"), ("wall_seconds", "seconds (1 core)")]
    for ax, (key, label) in zip(axes, keys, strict=True):
        for proto in PROTOCOLS:
            for D_size, ls in ((0.1, "--"), (1.0, "-")):
                sel = [r for r in rows if r["protocol"] == proto and r["D_size"] == D_size]
                if key == "wall_seconds":
                    sel = timed(sel)
                if len(sel) < 2:
                    continue
                n, y = [r["discs"] for r in sel], [r[key] for r in sel]
                ax.plot(n, y, ls, marker="o", label=f"{proto}, D_size {D_size:g}: n^{exponent(n, y):.2f}")
        ax.set(xscale="log", yscale="log", xlabel="discs", ylabel=label)
        ax.legend(fontsize=7)
    fig.suptitle("Cost of one compression to equilibrium against the number of discs (seed 1, D_cohesion 0)")
    fig.tight_layout()
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120)


def run_row(name: str, D_size: float, size: int, work: Path, source: str = HERE) -> dict:
    """One compression of seed 1, D_cohesion 0 at ``size`` x ``size`` sites under ``name``."""
    case, system = Case(D_size, 0.0, 1), system_of(size, size)
    run = simulate_in(work, system, physics_of(), protocol_of(PROTOCOLS[name]), case)
    particles = system.n_grains + 1
    return _row(name, D_size, system.n_grains, particles, run.steps, run.wall_seconds, run.done, source)


def _row(name: str, D_size: float, discs: int, particles: int, steps, seconds, done, source: str) -> dict:
    row = {"protocol": name, "D_size": float(D_size), "discs": int(discs), "steps": int(steps)}
    row |= {"cost": int(steps) * int(particles), "wall_seconds": round(float(seconds), 2)}
    return row | {"converged": int(done == 1), "source": source}


def _same(stored, value) -> bool:
    """Whether a netCDF attribute holds ``value`` (booleans and numbers are stored as numbers)."""
    if isinstance(value, bool | int | float) and stored is not None and not isinstance(stored, str):
        return float(stored) == float(value)
    return str(stored) == str(value)


def imported_row(name: str, variant_dir: Path, D_size: float) -> dict:
    """The seed-1, D_cohesion-0 case at ``D_size`` of a pipeline variant directory as a row
    of ``name``: refused unless it finished and its protocol (but for the step budget and
    output cadence), lattice, physics and case are those this script would run; seconds NaN
    if the run resumed from a checkpoint."""
    d = variant_dir / "cases" / case_name(D_size, 0.0, 1)
    if not (d / "state.nc").exists():
        raise SystemExit(f"cost_growth: --from-runs {name}={variant_dir}: no finished case {d}")
    with xr.open_dataset(d / "state.nc") as st:
        attrs = dict(st.attrs)
    run = json.loads((d / "run.json").read_text())
    meta = json.loads((d / "packing.json").read_text())
    if int(run["steps"]) < 0:
        raise SystemExit(f"cost_growth: {d}: the simulation failed ({run.get('reason')}): no steps to import")
    system = system_of(int(attrs["system_sites_per_row"]), int(attrs["system_rows"]))
    protocol = dataclasses.asdict(protocol_of(PROTOCOLS[name]))
    expected = {f"protocol_{k}": v for k, v in protocol.items() if k not in NOT_COMPARED}
    expected |= {f"system_{k}": v for k, v in dataclasses.asdict(system).items()}
    # delta_cohesion is not a case value where D_cohesion = 0 (state.nc leaves it out)
    expected |= {k: v for k, v in dataclasses.asdict(physics_of()).items() if k != "delta_cohesion"}
    expected |= {"D_size": D_size, "D_cohesion": 0.0, "seed": 1}
    differ = {k: (attrs.get(k), v) for k, v in expected.items() if not _same(attrs.get(k), v)}
    stored = {
        k for k in attrs if k.startswith("protocol_") and k.removeprefix("protocol_") not in NOT_COMPARED
    }
    differ |= {k: (attrs[k], "no such setting") for k in stored - set(expected)}
    if differ:
        raise SystemExit(f"cost_growth: {d} is not a run of {name!r}: (theirs, expected) {differ}")
    seconds = math.nan if resumed_run(d / "run.json") else run["wall_seconds"]
    particles = int(meta["n_grains"]) + int(meta["n_indenter"])
    source = f"pipeline {os.path.relpath(d)}"  # relative to the working directory
    return _row(name, D_size, meta["n_grains"], particles, run["steps"], seconds, run["done"], source)


def read_rows(path: Path) -> list[dict]:
    """Rows of an earlier ``--out`` (rows without a source were run by this script)."""
    with path.open(newline="") as fh:
        rows = list(csv.DictReader(fh))
    out = []
    for r in rows:
        out.append(
            {
                "protocol": r["protocol"],
                "D_size": float(r["D_size"]),
                "discs": int(r["discs"]),
                "steps": int(r["steps"]),
                "cost": int(r["cost"]),
                "wall_seconds": float(r["wall_seconds"]),
                "converged": int(r["converged"]),
                "source": r.get("source") or HERE,
            }
        )
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--sizes", type=int, nargs="*", default=[20, 30, 50, 70, 100], help="sites per row = rows"
    )
    ap.add_argument("--d-size", type=float, nargs="+", default=[0.1, 1.0])
    ap.add_argument("--protocols", nargs="*", choices=list(SHORT), default=list(SHORT))
    ap.add_argument("--reference-max", type=int, default=2500, help="largest disc count the reference runs")
    ap.add_argument(
        "--from-runs",
        action="append",
        default=[],
        metavar="NAME=DIR",
        help=f"a pipeline variant's seed-1 D_cohesion-0 cases as protocol NAME, one of {list(PROTOCOLS)}",
    )
    ap.add_argument("--fresh", action="store_true", help="drop the rows of --out this call does not make")
    ap.add_argument(
        "--cores-shared", action="store_true", help="other work shares the cores: keep these seconds out"
    )
    ap.add_argument("--out", default="docs/benchmarks/cost_growth.csv")
    ap.add_argument("--figure", default="docs/benchmarks/cost_growth.png")
    args = ap.parse_args()
    imports = []
    for spec in args.from_runs:
        name, _, directory = spec.partition("=")
        if name not in PROTOCOLS or not Path(directory).is_dir():
            raise SystemExit(
                f"cost_growth: --from-runs {spec!r}: NAME must be one of {list(PROTOCOLS)}, DIR a directory"
            )
        imports.append((name, Path(directory)))
    rows = [imported_row(name, d, D_size) for name, d in imports for D_size in args.d_size]
    names = [SHORT[p] for p in args.protocols]
    source = SHARED if args.cores_shared else HERE
    with tempfile.TemporaryDirectory() as tmp:
        for D_size in args.d_size:
            for size in args.sizes:
                for name in names:  # one size's protocols side by side
                    if name != SHORT["fast"] and size * size > args.reference_max:
                        continue
                    rows.append(run_row(name, D_size, size, Path(tmp) / f"{len(rows)}", source))
                    print(rows[-1], flush=True)
    kept = read_rows(Path(args.out)) if not args.fresh and Path(args.out).exists() else []
    # one row per (protocol, D_size, discs): a later row (this call's runs) replaces an earlier
    by_key = {(r["protocol"], r["D_size"], r["discs"]): r for r in kept + rows}
    rows = sorted(
        by_key.values(), key=lambda r: (r["D_size"], r["discs"], list(PROTOCOLS).index(r["protocol"]))
    )
    write_csv(rows, args.out)
    figure(rows, args.figure)
    Path(args.out).with_suffix(".md").write_text(summary(rows))


def summary(rows: list[dict]) -> str:
    """Markdown: the fitted exponents per protocol and D_size, and the default's speed-ups
    over the reference (Langevin) and over its viscous counterpart at each size both ran."""
    imported = sorted({r["source"] for r in rows if r["source"].startswith("pipeline ")})
    shared = sorted({(r["protocol"], r["D_size"], r["discs"]) for r in rows if r["source"] == SHARED})
    lines = [
        "# Cost growth with the number of discs",
        "",
        "Made by `.venv/bin/python benchmarks/cost_growth.py` (`cost_growth.csv`, `cost_growth.png`; the",
        "calls that made the committed table are in its docstring): one compression per protocol,",
        "D_size and size (seed 1, D_cohesion 0); seconds on one core. The committed main call's runs",
        "shared the machine's two cores with other work: its seconds compare protocols within one",
        "size (run one after the other), and their exponents carry that load's drift.",
    ]
    if imported:
        lines += [
            "Rows from pipeline runs (the CSV's `source`; the same case, protocol, physics and lattice,",
            "checked; seconds left out of the fits and speed-ups, and unknown where the run resumed",
            "from a checkpoint): " + "; ".join(f"`{s.removeprefix('pipeline ')}`" for s in imported) + ".",
        ]
    if shared:
        lines += [
            "Rows run while other work shared the cores (source `" + SHARED + "`; their seconds are",
            "left out of the fits and speed-ups): "
            + "; ".join(f"{p} at D_size {d:g} and {n} discs" for p, d, n in shared)
            + ".",
        ]
    lines += [
        "",
        "| protocol | D_size | discs | converged | exponent of steps | of steps x particles | of seconds |",
        "|---|---|---|---|---|---|---|",
    ]
    for name in PROTOCOLS:
        for D_size in sorted({r["D_size"] for r in rows}):
            sel = [r for r in rows if r["protocol"] == name and r["D_size"] == D_size]
            if len(sel) < 2:
                continue
            n = [r["discs"] for r in sel]
            fits = [exponent(n, [r[k] for r in sel]) for k in ("steps", "cost")]
            ok = sum(r["converged"] for r in sel)
            fit = " - "
            if len(t := timed(sel)) > 1:
                n_t = [r["discs"] for r in t]
                fit = f" {exponent(n_t, [r['wall_seconds'] for r in t]):.2f} ({min(n_t)}-{max(n_t)}) "
            lines.append(
                f"| {name} | {D_size:g} | {min(n)}-{max(n)} | {ok}/{len(sel)} | "
                + " | ".join(f"{f:.2f}" for f in fits)
                + f" |{fit}|"
            )
    lines += [
        "",
        "Speed-up of the default over the reference and over the reference with viscous drag",
        "(same case; seconds only where this script ran both side by side). In steps x particles",
        "the viscous reference stands for the Langevin one where only it ran: the two take the same",
        "steps (byte-identical runs, `thermostat_identity.md`), marked *.",
        "",
        "| D_size | discs | steps x particles vs reference | seconds vs reference | seconds vs viscous |",
        "|---|---|---|---|---|",
    ]
    by = {(r["protocol"], r["D_size"], r["discs"]): r for r in rows}
    names = list(PROTOCOLS)

    def seconds_ratio(base: dict | None, fast: dict) -> str:
        if base is None or len(timed([base, fast])) < 2:
            return "-"
        return f"{base['wall_seconds'] / fast['wall_seconds']:.1f}"

    for (proto, D_size, discs), fast in by.items():
        ref, visc = by.get((names[1], D_size, discs)), by.get((names[2], D_size, discs))
        if proto != names[0] or (ref is None and visc is None):
            continue
        cost = (
            f"{ref['cost'] / fast['cost']:.1f}" if ref is not None else f"{visc['cost'] / fast['cost']:.1f}*"
        )
        lines.append(
            f"| {D_size:g} | {discs} | {cost} | {seconds_ratio(ref, fast)} | {seconds_ratio(visc, fast)} |"
        )
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
