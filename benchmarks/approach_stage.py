"""The approach stage (``protocol.approach_damping``): the screen that chose its damping
time. Whole compressions under the default protocol ``fast`` with the damping fix's damping
time changed to each value from the compaction front's arrival on ("off": unchanged), on
cases of seeds never used by a paired check; per run the steps of the compaction (unloaded
stage's end to the first thermo line with the bottom wall loaded within 1 %) and of the
approach to the stop, and the decay rate of the largest contact residual over the approach's
last two thirds (1/time: the slowest mode's; a viscous drag 1/tau decays an underdamped mode
at 1/(2 tau) and an overdamped one of frequency w at w^2 tau).

    .venv/bin/python benchmarks/approach_stage.py --out docs/benchmarks/approach_stage.md
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np
from throughput import git_describe, table

from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.params import Case
from forcechains.simulate.readers import read_thermo
from forcechains.simulate.runner import simulate_in


def decay_rate(log: Path, front: int) -> float:
    """Decay rate (1/time) of the largest contact residual over the last two thirds of the
    thermo lines from step ``front`` on: minus the slope of its logarithm, least squares."""
    t = read_thermo(log)
    t = t[t["Step"] >= front]
    t = t.iloc[len(t) // 3 :]
    if len(t) < 3:
        return float("nan")
    slope = np.polyfit(t["Step"].to_numpy() * 1e-3, np.log(t["v_fmax_rel"].to_numpy()), 1)[0]
    return -slope


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--times", type=float, nargs="+", default=[2.0, 3.0, 5.0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[61])
    ap.add_argument("--size", type=int, default=30, help="discs per row and rows")
    ap.add_argument("--groups", nargs="+", default=["1:0", "0.1:0", "1:0.01"], help="D_size:D_cohesion")
    ap.add_argument("--out", default="docs/benchmarks/approach_stage.md")
    args = ap.parse_args(argv)
    physics = physics_of()
    rows = []
    with tempfile.TemporaryDirectory(prefix="approach-") as tmp:
        for group in args.groups:
            D_size, D_coh = (float(v) for v in group.split(":"))
            for seed in args.seeds:
                for tau in [None, *args.times]:
                    work = Path(tmp) / f"{group}_{seed}_{tau}"
                    work.mkdir()
                    proto = protocol_of({"preset": "fast", "approach_damping": tau})
                    system = system_of(args.size, args.size)
                    r = simulate_in(work, system, physics, proto, Case(D_size, D_coh, seed))
                    rows.append([f"{D_size:g}", f"{D_coh:g}", seed, "off" if tau is None else f"{tau:g}",
                                 r.steps, r.front_steps - r.settle_steps, r.steps - r.front_steps,
                                 f"{decay_rate(work / 'log.lammps', r.front_steps):.3f}", r.done,
                                 f"{r.y_indenter:.4f}"])  # fmt: skip
                    print(rows[-1], flush=True)
    md = [
        "# The approach stage: the screen of its damping time",
        "",
        f"Made by `python benchmarks/approach_stage.py --size {args.size}`",
        f"(`git describe` {git_describe()}):",
        f"{args.size} x {args.size} discs, the default protocol `fast` (damping time 1) with",
        "`approach_damping` set (off: the paper's damping throughout). Steps of the whole",
        "compression, of the compaction, of the approach; the largest contact residual's decay",
        "rate over the approach's last two thirds (1/time); whether it converged; the plate's height.",
        "",
        *table(
            [
                "D_size",
                "D_cohesion",
                "seed",
                "approach_damping",
                "steps",
                "compaction",
                "approach",
                "decay rate",
                "done",
                "y_indenter",
            ],
            rows,
        ),  # fmt: skip
    ]
    Path(args.out).write_text("\n".join(md) + "\n")
    print(Path(args.out).read_text())


if __name__ == "__main__":
    main()
