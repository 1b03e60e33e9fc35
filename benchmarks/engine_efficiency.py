"""Engine efficiency: particle-steps per second of the project's compression input
against bare LAMMPS runs, side by side on this machine:

- "bare dynamics": the same input without what the project adds (stop and blow-up checks,
  thermo output): same pair interactions, walls, damping and indenter, so the same work;
- "bare NVE": only the pair interactions and walls under fix nve. Not the same work: with
  nothing holding the indenter a cohesionless packing springs apart and loses contacts.

All runs start from the same loaded configuration (an equilibrium of the case) and run
the same number of steps; the timing is LAMMPS' own "Loop time" of the main run. Runs
alternate, median of 3.

    .venv/bin/python benchmarks/engine_efficiency.py
"""

from __future__ import annotations

import re
import statistics
import tempfile
from pathlib import Path

from forcechains import engine
from forcechains.lammps_input import render, render_probe
from forcechains.lattice import Packing, build_packing, write_data_file
from forcechains.params import Case, Physics, System
from forcechains.presets import PRESETS
from forcechains.protocol import Protocol
from forcechains.readers import read_atoms_dump
from forcechains.runner import simulate_in

STEPS = 20_000
SYSTEM = System(50, 50)


def loop_seconds(log: Path) -> float:
    times = re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps", log.read_text())
    return max(float(t) for t, n in times if int(n) > 0)


def loaded_packing(case: Case, work: Path) -> Packing:
    simulate_in(
        work / "eq",
        SYSTEM,
        Physics(),
        Protocol(**PRESETS["fast"]),
        case,
    )
    _, atoms = read_atoms_dump(work / "eq" / "atoms.dump")
    p = build_packing(SYSTEM, case.D_size, case.seed)
    return Packing(
        x=atoms["x"].to_numpy(),
        y=atoms["y"].to_numpy(),
        type=atoms["type"].to_numpy(),
        radius=atoms["v_radius"].to_numpy(),
        Lx=p.Lx,
        y_indenter=float(atoms["y"].max()),
        y_box_hi=p.y_box_hi,
        a=p.a,
        R_A=p.R_A,
        R_B=p.R_B,
    )


def timed(work: Path, text: str) -> float:
    (work / "in.lmp").write_text(text)
    engine.run("in.lmp", "log.lammps", cwd=work, label="benchmark")
    return loop_seconds(work / "log.lammps")


def main() -> None:
    physics = Physics()
    # the default protocol (presets.PRESETS["fast"]), run for exactly STEPS steps
    protocol = Protocol(
        **{
            **PRESETS["fast"],
            "ke_threshold": 1e-300,
            "force_tol": 1e-300,
            "velocity_tol": 1e-300,
            "max_steps": STEPS,
            "checkpoint_every": 0,
        }
    )
    for case in (Case(1.0, 0.0, 1), Case(1.0, 1.0, 1)):
        with tempfile.TemporaryDirectory() as tmp:
            work = Path(tmp)
            packing = loaded_packing(case, work)
            write_data_file(packing, work / "in.data")
            files = dict(data_file="in.data", atoms_dump="a.dump", pairs_dump="p.dump", summary_file="s.json")
            project = render(case, packing, physics, protocol, **files)
            dynamics = "\n".join(
                "thermo          0" if ln.startswith("thermo    ") else ln
                for ln in project.splitlines()
                if not ln.startswith(
                    ("fix             stop", "fix             blowup", "unfix           stop")
                )
                and not ln.startswith("unfix           blowup")
            )
            nve = render_probe(
                packing.R_A,
                packing.R_B,
                physics,
                case.D_cohesion,
                data_file="in.data",
                forces_dump="f.dump",
                timestep=protocol.timestep,
                nve_steps=STEPS,
                thermo_every=STEPS,
            )
            inputs = {"project": project, "bare dynamics": dynamics, "bare NVE": nve}
            times = {k: [] for k in inputs}
            for _ in range(3):
                for name, text in inputs.items():
                    times[name].append(timed(work, text))
            n = packing.x.size
            rate = {k: n * STEPS / statistics.median(v) / 1e6 for k, v in times.items()}
            print(
                f"{case.name}: {n} atoms x {STEPS} steps, M particle-steps/s: "
                + ", ".join(f"{k} {v:.2f}" for k, v in rate.items())
                + f"; project / bare dynamics = {rate['project'] / rate['bare dynamics']:.3f}"
            )


if __name__ == "__main__":
    main()
