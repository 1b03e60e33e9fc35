"""Cost growth with the number of discs: LAMMPS steps, steps x particles and seconds of one
compression for the default protocol (``fast``) and the reference (``paper``), against
the number of discs, with the fitted power-law exponents and a log-log figure.

Each (protocol, D_size, size) runs one case from the same lattice and seed (D_cohesion 0:
the cohesionless cases are the slowest at D_size 1). The reference runs only up to
``--reference-max`` discs (2,500 by default): at dt 1e-4 it takes ten steps for each of
the default's per unit of simulated time, so its larger sizes are left out.

    .venv/bin/python benchmarks/cost_growth.py --out docs/benchmarks/cost_growth.csv \
        --figure docs/benchmarks/cost_growth.png

Run it with nothing else on the machine for the seconds (steps do not depend on the machine).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np
from _bench import write_csv

from forcechains.build import physics_of, protocol_of, system_of
from forcechains.params import Case
from forcechains.runner import simulate_in

#: name -> protocol; the reference also with viscous drag (the same dynamics without random
#: numbers), so that the default's speed-up in seconds is not only a cheaper thermostat
PROTOCOLS: dict[str, str | dict] = {
    "default (fast)": "fast",
    "reference (paper)": "paper",
    "reference, viscous drag": {"preset": "paper", "thermostat": "viscous"},
}


def exponent(n: list[float], y: list[float]) -> float:
    """Least-squares slope of log y against log n (the power-law exponent)."""
    return float(np.polyfit(np.log(n), np.log(y), 1)[0])


def figure(rows: list[dict], path: str) -> None:
    """Steps, steps x particles and seconds against discs, log-log, one line per protocol
    and D_size, the fitted exponent in the legend."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    keys = [("steps", "LAMMPS steps"), ("cost", "steps x particles"), ("wall_seconds", "seconds (1 core)")]
    for ax, (key, label) in zip(axes, keys, strict=True):
        for proto in PROTOCOLS:
            for D_size, ls in ((0.1, "--"), (1.0, "-")):
                sel = [r for r in rows if r["protocol"] == proto and r["D_size"] == D_size]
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


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--sizes", type=int, nargs="+", default=[20, 30, 50, 70, 100], help="sites per row = rows"
    )
    ap.add_argument("--d-size", type=float, nargs="+", default=[0.1, 1.0])
    ap.add_argument("--reference-max", type=int, default=2500, help="largest disc count the reference runs")
    ap.add_argument("--out", default="docs/benchmarks/cost_growth.csv")
    ap.add_argument("--figure", default="docs/benchmarks/cost_growth.png")
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for D_size in args.d_size:
            for size in args.sizes:
                for name, preset in PROTOCOLS.items():  # one size's protocols side by side
                    if preset != "fast" and size * size > args.reference_max:
                        continue
                    case, system = Case(D_size, 0.0, 1), system_of(size, size)
                    work = Path(tmp) / f"{len(rows)}"
                    run = simulate_in(work, system, physics_of(), protocol_of(preset), case)
                    particles = system.n_grains + 1
                    row = {"protocol": name, "D_size": D_size, "discs": system.n_grains, "steps": run.steps}
                    row |= {"cost": run.steps * particles, "wall_seconds": round(run.wall_seconds, 2)}
                    row |= {"converged": int(run.done == 1)}
                    rows.append(row)
                    print(row, flush=True)
    write_csv(rows, args.out)
    figure(rows, args.figure)
    Path(args.out).with_suffix(".md").write_text(summary(rows))


def summary(rows: list[dict]) -> str:
    """Markdown: the fitted exponents per protocol and D_size, and the default's speed-ups
    over the reference (Langevin) and over its viscous counterpart at each size both ran."""
    lines = [
        "# Cost growth with the number of discs",
        "",
        "Made by `.venv/bin/python benchmarks/cost_growth.py` (`cost_growth.csv`, `cost_growth.png`):",
        "one compression per protocol, D_size and size (seed 1, D_cohesion 0); seconds on one core.",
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
            fits = [exponent(n, [r[k] for r in sel]) for k in ("steps", "cost", "wall_seconds")]
            ok = sum(r["converged"] for r in sel)
            lines.append(
                f"| {name} | {D_size:g} | {min(n)}-{max(n)} | {ok}/{len(sel)} | "
                + " | ".join(f"{f:.2f}" for f in fits)
                + " |"
            )
    lines += [
        "",
        "Speed-up of the default over the reference and over the reference with viscous drag",
        "(same case, run side by side):",
        "",
        "| D_size | discs | steps x particles vs reference | seconds vs reference | seconds vs viscous |",
        "|---|---|---|---|---|",
    ]
    by = {(r["protocol"], r["D_size"], r["discs"]): r for r in rows}
    names = list(PROTOCOLS)
    for (proto, D_size, discs), fast in by.items():
        ref, visc = by.get((names[1], D_size, discs)), by.get((names[2], D_size, discs))
        if proto != names[0] or ref is None or visc is None:
            continue
        t = fast["wall_seconds"]
        lines.append(
            f"| {D_size:g} | {discs} | {ref['cost'] / fast['cost']:.1f} | "
            f"{ref['wall_seconds'] / t:.1f} | {visc['wall_seconds'] / t:.1f} |"
        )
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
