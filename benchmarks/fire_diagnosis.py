"""Why FIRE leaves the bottom wall unloaded (issue 26, item 2): FIRE on a case where it must
converge, then with the plate coupled, then with one setting changed at a time.

One creeping case (D_size 1, no cohesion, default 30 x 30 discs, seed 31, which no sweep
uses). First the default protocol (`fast`, damped dynamics) brings it to equilibrium: the
plate at y_eq, every grain at rest. Then, for each ``--kick`` (default 1e-5 d, below the
contacts' overlaps of about P / K_rep = 4e-5 d, and 1e-3 d, which opens most contacts), every
grain displaced at random by up to the kick, the plate where it is, and from there:

- damped dynamics (`fast`), what the default protocol needs from that start;
- FIRE with the plate held at y_eq (no load, no motion): a minimisation in a fixed box;
- FIRE with the plate coupled (free under its load), as production FIRE runs (fire.md);
- the same with FIRE's largest step 1e-3 (tmax 1) instead of 2.5e-3 (tmax 2.5; the lattice's
  stable step is 2.6e-3);
- the same with the plate's mass 1 instead of the sites per row.

And from the initial lattice: FIRE (tmax 2.5, as fire.md), FIRE with tmax 1, and damped
dynamics until both balances are within 1 % (the front has reached the wall) followed by FIRE
with tmax 1 down to 5e-4 P a (method ``hybrid``).

FIRE: LAMMPS ``min_style fire`` (FIRE 2.0) with the template's settings, stopping at the
largest per-atom force < 2e-3 P a or after ``--budget`` iterations.

    .venv/bin/python benchmarks/fire_diagnosis.py --out docs/benchmarks/fire_diagnosis.md
"""

from __future__ import annotations

import argparse
import json
import math
import re
import shlex
import sys
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np
from _bench import FILES
from throughput import fmt, git_describe, table

from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.lattice import TYPE_INDENTER, build_packing, write_data_file
from forcechains.model.params import Case
from forcechains.simulate import engine
from forcechains.simulate.lammps_input import render
from forcechains.simulate.readers import read_atoms
from forcechains.simulate.runner import simulate_in

HELD = "fix             ind_y indenter setforce 0.0 0.0 0.0\n"


def held_plate(text: str) -> str:
    """A FIRE input with the plate held where it starts: its addforce (load plus the walls'
    reaction) replaced by a zero force, so the minimiser never moves it."""
    lines = text.splitlines(keepends=True)
    k = [i for i, ln in enumerate(lines) if ln.startswith("fix             ind_y indenter addforce")]
    if len(k) != 1:
        raise ValueError("no single plate addforce in the input")
    lines[k[0]] = HELD
    return "".join(lines)


def fire_stats(log: str) -> dict:
    """Iterations and the stopping criterion of the (last) minimisation in a LAMMPS log."""
    stop = re.findall(r"Stopping criterion = (.+)", log)
    its = re.findall(r"Iterations, force evaluations = (\d+) (\d+)", log)
    return {"stop": stop[-1].strip() if stop else "", "iterations": int(its[-1][0]) if its else 0}


def run_fire(work: Path, text: str) -> dict:
    work.mkdir(parents=True, exist_ok=True)
    (work / "in.lmp").write_text(text)
    engine.run("in.lmp", "log.lammps", cwd=work, label=work.name)
    out = fire_stats((work / "log.lammps").read_text())
    out |= json.loads((work / FILES["summary_file"]).read_text())
    return out


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=30)
    ap.add_argument("--seed", type=int, default=31)
    ap.add_argument("--budget", type=int, default=200_000)
    ap.add_argument(
        "--kick", type=float, nargs="+", default=[1e-5, 1e-3], help="largest random displacements (d)"
    )
    ap.add_argument("--out", default="docs/benchmarks/fire_diagnosis.md")
    args = ap.parse_args(argv)
    command = "python benchmarks/fire_diagnosis.py " + " ".join(
        shlex.quote(a) for a in (argv or sys.argv[1:])
    )
    system, physics, case = system_of(args.size, args.size), physics_of(), Case(1.0, 0.0, args.seed)
    fire = {"preset": "fast", "method": "fire", "force_tol": 2e-3, "fire_tmax": 2.5, "max_steps": args.budget}
    rows = []
    with tempfile.TemporaryDirectory(prefix="fire-diag-") as tmp:
        t = Path(tmp)

        def record(name: str, r) -> None:
            rows.append([name, r.steps, "held stop" if r.done else "budget", r.wall_residual,
                         r.indenter_residual, r.fmax_rel, r.y_indenter, r.done])  # fmt: skip

        def fire_row(name: str, p, settings: dict, edit=None) -> None:
            work = t / re.sub(r"\W+", "_", name)
            work.mkdir()
            write_data_file(p, work / FILES["data_file"])
            text = render(case, p, physics, protocol_of(settings), **FILES)
            r = run_fire(work, edit(text) if edit else text)
            rows.append([name, r["iterations"], r["stop"], r["wall_residual"], r["indenter_residual"],
                         r["fmax_rel"], r["y_indenter"], r["done"]])  # fmt: skip
            print(rows[-1], flush=True)

        damped = simulate_in(t / "damped", system, physics, protocol_of("fast"), case)
        record("damped (fast)", damped)
        y_eq = damped.y_indenter
        packing = build_packing(system, case.D_size, case.seed)
        _, atoms = read_atoms(t / "damped" / "atoms.dump")
        atoms = atoms.sort_values("id")
        grains = packing.type != TYPE_INDENTER
        for kick in args.kick:
            rng = np.random.default_rng(args.seed)
            x, y = atoms["x"].to_numpy(float).copy(), atoms["y"].to_numpy(float).copy()
            x[grains] += rng.uniform(-kick, kick, grains.sum())
            y[grains] += rng.uniform(-kick, kick, grains.sum())
            kicked = replace(packing, x=x % packing.Lx, y=y, y_indenter=y_eq)
            tag = f"kick {kick:g}"
            record(
                f"{tag}: damped (fast)",
                simulate_in(t / tag, system, physics, protocol_of("fast"), case, packing=kicked),
            )
            fire_row(f"{tag}: FIRE, plate held at y_eq", kicked, fire, held_plate)
            fire_row(f"{tag}: FIRE, plate coupled", kicked, fire)
            fire_row(f"{tag}: FIRE, plate coupled, tmax 1", kicked, {**fire, "fire_tmax": 1.0})
            fire_row(f"{tag}: FIRE, plate coupled, plate mass 1", replace(kicked, indenter_mass=1.0), fire)
        fire_row("lattice: FIRE", packing, fire)
        fire_row("lattice: FIRE, tmax 1", packing, {**fire, "fire_tmax": 1.0})
        hybrid = {
            "preset": "fast",
            "method": "hybrid",
            "hybrid_switch": 1e-3,
            "fire_tmax": 1.0,
            "force_tol": 5e-4,
        }
        record("lattice: damped to both balances within 1 %, then FIRE tmax 1 to 5e-4 P a",
               simulate_in(t / "hybrid", system, physics, protocol_of(hybrid), case))  # fmt: skip
    body = [[a, b, c, fmt(d), fmt(e), fmt(f), f"{g:.4f}", h] for a, b, c, d, e, f, g, h in rows]
    head = ["run", "steps or iterations", "stop", "wall residual", "plate residual", "largest residual / P a",
            "plate height", "done"]  # fmt: skip
    md = [
        "# Why FIRE leaves the bottom wall unloaded",
        "",
        f"Made by `{command}` (`git describe` {git_describe()}): D_size 1, no cohesion,",
        f"{args.size} x {args.size} discs, seed {args.seed}; FIRE 2.0 stops at the largest per-atom force",
        f"< 2e-3 P a or after {args.budget} iterations; kicks {args.kick} d. Residuals: |force - load|",
        "/ load of the bottom wall and of the plate (for the held plate: its reaction against the load",
        "P Lx it would carry), the largest contact residual on a grain in P a, at the end.",
        "",
        *table(head, body),
    ]
    out = Path(args.out)
    out.write_text("\n".join(md) + "\n")
    print(out.read_text())
    if any(isinstance(r[3], float) and math.isnan(r[3]) for r in rows):
        sys.exit("a run has no residuals")


if __name__ == "__main__":
    main()
