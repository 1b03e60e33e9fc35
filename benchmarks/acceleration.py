"""Throughput of one compression under LAMMPS execution settings, side by side: MPI ranks,
OpenMP threads (``-sf omp``), neighbour-list skin, and the indenter's point spacing (what
the indenter row costs, i.e. the most an analytic flat wall could save).

Each setting runs the same case from the same start for the same number of steps (the stop
criterion disabled); the timing is LAMMPS' "Loop time". Settings alternate, median of 3;
throughput = particles x steps / second, compared as ratios to the 1-rank default.
Writes results/benchmarks/acceleration.csv.

    .venv/bin/python benchmarks/acceleration.py
"""

from __future__ import annotations

import csv
import re
import statistics
import tempfile
from dataclasses import replace
from pathlib import Path

from forcechains.lattice import build_packing
from forcechains.params import Case, Physics, System
from forcechains.presets import PRESETS
from forcechains.protocol import Protocol
from forcechains.runner import simulate_in

# the default protocol (presets.PRESETS["fast"]) with the stop criterion disabled
BASE = Protocol(
    **{
        **PRESETS["fast"],
        "ke_threshold": 1e-300,
        "force_tol": 1e-300,
        "velocity_tol": 1e-300,
        "checkpoint_every": 0,
    }
)
SETTINGS = {
    # name: (protocol changes, system changes, MPI ranks)
    "1 rank (default)": ({}, {}, 1),
    "2 MPI ranks": ({}, {}, 2),
    "1 rank x 2 OpenMP threads": ({"omp_threads": 2}, {}, 1),
    "skin 0.1": ({"skin": 0.1}, {}, 1),
    "skin 0.6": ({"skin": 0.6}, {}, 1),
    "indenter spacing 0.05 (2x points)": ({}, {"indenter_spacing": 0.05}, 1),
}
SIZES = [(50, 20_000), (100, 5_000)]  # (sites per row = rows, steps)
REPEATS = 3


def loop_seconds(log: Path) -> float:
    times = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps", log.read_text())
    return max(float(t) for t, n in times if int(n) > 0)


def main() -> None:
    out = Path("results/benchmarks/acceleration.csv")
    out.parent.mkdir(parents=True, exist_ok=True)
    case = Case(1.0, 0.0, 1)
    rows = []
    for n, steps in SIZES:
        times: dict[str, list[float]] = {k: [] for k in SETTINGS}
        particles = {}
        for _ in range(REPEATS):
            for name, (proto, sys_changes, tasks) in SETTINGS.items():
                system = replace(System(n, n), **sys_changes)
                protocol = replace(BASE, max_steps=steps, **proto)
                with tempfile.TemporaryDirectory() as tmp:
                    simulate_in(tmp, system, Physics(), protocol, case, tasks=tasks)
                    times[name].append(loop_seconds(Path(tmp) / "log.lammps"))
                p = build_packing(system, case.D_size, case.seed)
                particles[name] = p.n_grains + p.n_indenter
        t_default = statistics.median(times["1 rank (default)"])
        base = particles["1 rank (default)"] * steps / t_default
        for name, t in times.items():
            rate = particles[name] * steps / statistics.median(t)
            rows.append(
                {
                    "grains": n * n,
                    "particles": particles[name],
                    "steps": steps,
                    "setting": name,
                    "median_seconds": f"{statistics.median(t):.3f}",
                    "seconds": " ".join(f"{x:.3f}" for x in t),
                    "particle_steps_per_s": f"{rate:.4g}",
                    "time_ratio_to_default": f"{statistics.median(t) / t_default:.3f}",
                    "throughput_ratio_to_default": f"{rate / base:.3f}",
                }
            )
            print(rows[-1], flush=True)
    with out.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    main()
