"""Where the time of one 10,000-disc case goes: LAMMPS against everything the pipeline
does around it (packing, extraction, force chains, g(r) and order), step by step with
the pipeline's own functions. Snakemake's per-job start-up (~1-2 s a job) comes on top.

    .venv/bin/python benchmarks/overhead.py [D_size] [D_cohesion]
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

from forcechains.config.build import default_config, physics_of, protocol_of, system_of
from forcechains.model.lattice import make_packing
from forcechains.model.params import Case
from forcechains.simulate.runner import simulate_in
from forcechains.steps import chains, extract, radial_distribution


def main() -> None:
    D_size = float(sys.argv[1]) if len(sys.argv) > 1 else 1.0
    D_coh = float(sys.argv[2]) if len(sys.argv) > 2 else 0.0
    system, case = system_of(100, 100), Case(D_size, D_coh, 1)
    protocol = protocol_of("fast")  # the default protocol of config/config.yaml
    attrs = {
        "D_size": D_size,
        "D_cohesion": D_coh,
        "seed": 1,
        "K_rep": 1e5,
        "pressure": 4.0,
        "delta_cohesion": 0.01,
    }
    t = {}
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        t0 = time.perf_counter()
        make_packing(system, case, d / "in.data", d / "packing.json")
        t["packing"] = time.perf_counter() - t0
        run = simulate_in(d, system, physics_of(), protocol, case)
        t["LAMMPS"] = run.wall_seconds
        t0 = time.perf_counter()
        extract(
            d / "atoms.dump",
            d / "pairs.dump",
            d / "run.json",
            d / "packing.json",
            d / "state.nc",
            attrs,
            stress_tol=default_config()["analysis"]["stress_tol"],
        )
        t["extract"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        a = default_config()["analysis"]
        chains(
            d / "state.nc",
            d / "c.json",
            d / "g.graphml",
            min_size=a["min_chain_size"],
            tie_tol=a["tie_tol"],
            edge_mean=a["edge_mean"],
            peters_tolerance=a["peters_tolerance"],
            peters_min_length=a["peters_min_length"],
        )
        t["chains"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        radial_distribution(d / "state.nc", d / "rdf.nc", r_max=a["rdf_r_max"], dr=a["rdf_dr"])
        t["rdf + order"] = time.perf_counter() - t0
    total = sum(t.values())
    print(f"{case.name}, 10,000 discs, {run.steps} steps, converged criterion {run.done}:")
    for k, v in t.items():
        print(f"  {k:12s} {v:8.2f} s  {100 * v / total:5.1f} %")
    print(f"  outside LAMMPS: {100 * (total - t['LAMMPS']) / total:.1f} %")


if __name__ == "__main__":
    main()
