"""Cost growth with the number of discs: steps, steps x particles and seconds of one compression.

For the default protocol (``fast``) and the reference (``paper``), against the number of
discs, with the fitted power-law exponents and a log-log figure (``cost_growth_report``).

Each (protocol, D_size, size) runs one case from the same lattice and seed (D_cohesion 0:
the cohesionless cases are the slowest at D_size 1). The reference runs only up to
``--reference-max`` discs (2,500 by default): at dt 1e-4 it takes ten steps for each of
the default's per unit of simulated time, so its larger sizes are left out here.

    .venv/bin/python -m forcechains.bench cost_growth --fresh     # every row again (hours)

The committed table (docs/benchmarks/cost_growth.csv) was made in three calls of the script
before the suite (``benchmarks/cost_growth.py``, the same options): the sizes
400-10,000 (``--fresh``, the reference up to 2,500 discs, while other runs shared the two
cores), the reference at 4,900 discs run beside the 100 x 100 check, and the check's
seed-1 reference runs imported::

    .venv/bin/python -m forcechains.bench cost_growth --sizes 70 --reference-max 4900 \
        --protocols viscous --cores-shared
    .venv/bin/python -m forcechains.bench cost_growth --sizes --protocols \
        --from-runs "reference, viscous drag=runs/paper_check/results/variants/reference"

A call keeps the rows of the CSV beside ``--out`` it does not make again (``--fresh`` drops
them). Points too costly to run here come from a pipeline run of the same case
(``--from-runs NAME=DIR``, DIR a variant's results directory, e.g. after `make paper-check`; the
case's stored protocol, lattice, physics and case values are checked against NAME's). Every
row names its ``source``: seconds enter the exponents and speed-ups only from rows this
benchmark ran as part of the table's main call (source ``cost_growth.py``, the script's name
before the suite); ``--cores-shared`` rows and imported rows keep steps only (an imported run
that resumed from a checkpoint has no seconds at all: they would time its last segment).
Steps do not depend on the machine.
"""

from __future__ import annotations

import argparse
import dataclasses
import io
import json
import math
import os
import tempfile
from pathlib import Path

import xarray as xr

from ..config.build import physics_of, protocol_of, system_of
from ..model.params import Case, case_name
from ..model.protocol import read_keys
from ..simulate.runner import simulate_in
from .cost_growth_report import HERE, PROTOCOLS, SHARED, figure, summary
from .distance import resumed_run
from .suite import Report, read_csv

#: short names for ``--protocols``
SHORT = dict(zip(("fast", "paper", "viscous"), PROTOCOLS, strict=True))


#: protocol settings that leave a run's dynamics alone: the step budget and output cadence
#: (those runner._checkpoint_key leaves out, so that a longer budget continues a run)
NOT_COMPARED = ("max_steps", "thermo_every", "checkpoint_every")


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
        # numpy scalars as Python numbers, so that a refusal prints them plainly
        attrs = {k: v.item() if hasattr(v, "item") else v for k, v in st.attrs.items()}
    run = json.loads((d / "run.json").read_text())
    meta = json.loads((d / "packing.json").read_text())
    if int(run["steps"]) < 0:
        raise SystemExit(f"cost_growth: {d}: the simulation failed ({run.get('reason')}): no steps to import")
    system = system_of(int(attrs["system_sites_per_row"]), int(attrs["system_rows"]))
    protocol = dataclasses.asdict(protocol_of(PROTOCOLS[name]))
    # a case records the protocol keys its stop reads (config.build.case_protocol)
    read = set(read_keys(protocol["stop"])) - set(NOT_COMPARED)
    expected = {f"protocol_{k}": v for k, v in protocol.items() if k in read}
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
    """Rows of an earlier call's CSV (rows without a source were run by this benchmark)."""
    return [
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
        for r in read_csv(path)
    ]


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--sizes", type=int, nargs="*", default=[20, 30, 50, 70, 100], help="sites per row = rows")
    p.add_argument(
        "--d-size", type=float, nargs="+", default=[0.1, 1.0], help="D_size of the cases (D_cohesion 0)"
    )
    p.add_argument(
        "--protocols", nargs="*", choices=list(SHORT), default=list(SHORT), help="protocols to run"
    )
    p.add_argument("--reference-max", type=int, default=2500, help="largest disc count the reference runs")
    p.add_argument(
        "--from-runs",
        action="append",
        default=[],
        metavar="NAME=DIR",
        help=f"a pipeline variant's seed-1 D_cohesion-0 cases as protocol NAME, one of {list(PROTOCOLS)}",
    )
    p.add_argument("--fresh", action="store_true", help="drop the rows of the CSV this call does not make")
    p.add_argument(
        "--cores-shared", action="store_true", help="other work shares the cores: keep these seconds out"
    )


def imported_rows(specs: list[str], d_sizes: list[float]) -> list[dict]:
    """The rows of ``--from-runs NAME=DIR``, each checked to be a run of NAME."""
    imports = []
    for spec in specs:
        name, _, directory = spec.partition("=")
        if name not in PROTOCOLS or not Path(directory).is_dir():
            raise SystemExit(
                f"cost_growth: --from-runs {spec!r}: NAME must be one of {list(PROTOCOLS)}, DIR a directory"
            )
        imports.append((name, Path(directory)))
    return [imported_row(name, d, D_size) for name, d in imports for D_size in d_sizes]


def run(args: argparse.Namespace) -> Report:
    rows = imported_rows(args.from_runs, args.d_size)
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
    kept = [] if args.fresh else read_rows(args.out.with_suffix(".csv"))
    # one row per (protocol, D_size, discs): a later row (this call's runs) replaces an earlier
    by_key = {(r["protocol"], r["D_size"], r["discs"]): r for r in kept + rows}
    rows = sorted(
        by_key.values(), key=lambda r: (r["D_size"], r["discs"], list(PROTOCOLS).index(r["protocol"]))
    )
    png = io.BytesIO()
    figure(rows).savefig(png, format="png", dpi=120)
    return Report(
        "Cost growth with the number of discs", summary(rows), records=rows, files={".png": png.getvalue()}
    )
