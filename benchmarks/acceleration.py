"""Throughput of one compression under LAMMPS execution settings, side by side: MPI ranks,
OpenMP threads (``-sf omp``), neighbour-list skin, and the point-row indenter's spacing
(what a denser row costs).

Each setting runs the same case from the same start for the same number of steps, bare
(``render(checks=False)``: no stop criterion, no output); the timing is LAMMPS' "Loop
time". Settings alternate, median of 3; throughput = particles x steps / second, compared
as ratios to the 1-rank default. Writes results/benchmarks/acceleration.csv.

    .venv/bin/python benchmarks/acceleration.py
"""

from __future__ import annotations

import tempfile
from dataclasses import replace
from pathlib import Path

from _bench import alternating, bare_seconds, median, write_csv

from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.lattice import build_packing
from forcechains.model.params import Case
from forcechains.model.protocol import SERIAL, Execution

BASE = protocol_of("fast")  # the default protocol (config/config.yaml)
SETTINGS = {
    # name: (protocol changes, system changes, execution)
    "1 rank (default)": ({}, {}, SERIAL),
    "2 MPI ranks": ({}, {}, Execution(tasks=2, omp_threads=1)),
    "1 rank x 2 OpenMP threads": ({}, {}, Execution(tasks=1, omp_threads=2)),
    "skin 0.1": ({"skin": 0.1}, {}, SERIAL),
    "skin 0.6": ({"skin": 0.6}, {}, SERIAL),
    "point-row indenter, spacing 0.1": ({}, {"indenter": "points"}, SERIAL),
    "point-row indenter, spacing 0.05": ({}, {"indenter": "points", "indenter_spacing": 0.05}, SERIAL),
}
SIZES = [(50, 20_000), (100, 5_000)]  # (sites per row = rows, steps)
REPEATS = 3


def main() -> None:
    case = Case(1.0, 0.0, 1)
    physics = physics_of()
    rows = []
    for n, steps in SIZES:
        particles = {}

        def one(name: str, n: int = n, steps: int = steps, particles: dict = particles) -> float:
            proto, sys_changes, execution = SETTINGS[name]
            system = system_of(n, n, **sys_changes)
            particles[name] = build_packing(system, case.D_size, case.seed).x.size
            protocol = replace(BASE, max_steps=steps, **proto)
            with tempfile.TemporaryDirectory() as tmp:
                return bare_seconds(Path(tmp), system, physics, protocol, case, execution)

        times = alternating(list(SETTINGS), REPEATS, one)
        t_default = median(times["1 rank (default)"])
        base = particles["1 rank (default)"] * steps / t_default
        for name, t in times.items():
            rate = particles[name] * steps / median(t)
            rows.append(
                {
                    "grains": n * n,
                    "particles": particles[name],
                    "steps": steps,
                    "setting": name,
                    "median_seconds": f"{median(t):.3f}",
                    "seconds": " ".join(f"{x:.3f}" for x in t),
                    "particle_steps_per_s": f"{rate:.4g}",
                    "time_ratio_to_default": f"{median(t) / t_default:.3f}",
                    "throughput_ratio_to_default": f"{rate / base:.3f}",
                }
            )
            print(rows[-1], flush=True)
    write_csv(rows, "results/benchmarks/acceleration.csv")


if __name__ == "__main__":
    main()
