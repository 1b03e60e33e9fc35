"""The approach stage (``protocol.approach_damping``): why it is cohesionless only, and
why its damping time depends on the size. The decay rate of the largest contact residual
over the last two thirds of the approach (the compaction front's arrival to the stop; 1/time:
its slowest mode's; a viscous drag 1/tau decays an underdamped mode at 1/(2 tau), an
overdamped one of frequency w at w^2 tau) is read (1) from the LAMMPS logs of a run of the
default protocol ``fast`` at the paper's size (``--logs``: a simulate log directory), and (2)
from a screen of whole compressions at a small size with the stage's damping time set to each
of ``--times`` ("off": the paper's drag throughout), cohesionless, on seeds no paired check
uses; per run also the steps of the compaction (the unloaded stage's end to the front's
arrival) and of the approach.

    .venv/bin/python benchmarks/approach_stage.py \
        --logs runs/compaction_check/logs/simulate/variants/fast --out docs/benchmarks/approach_stage.md
"""

from __future__ import annotations

import argparse
import re
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd
from throughput import git_describe, table

from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.params import Case
from forcechains.simulate.readers import front_step, read_thermo
from forcechains.simulate.runner import simulate_in


def decay_rate(thermo: pd.DataFrame, front: int) -> float:
    """Decay rate (1/time) of the largest contact residual over the last two thirds of the
    thermo lines from step ``front`` on: minus the slope of its logarithm, least squares."""
    t = thermo[thermo["Step"] >= front]
    t = t.iloc[len(t) // 3 :]
    if len(t) < 3:
        return float("nan")
    slope = np.polyfit(t["Step"].to_numpy() * 1e-3, np.log(t["v_fmax_rel"].to_numpy()), 1)[0]
    return -slope


def largest_rebound(thermo: pd.DataFrame, front: int) -> float:
    """The approach's largest rebound: the most the largest contact residual rose above its
    lowest value so far (a ratio, 1 for a residual that only falls), from step ``front`` on.
    A linear mode's decay has none; a rearrangement (a burst of creep) makes one."""
    f = thermo[thermo["Step"] >= front]["v_fmax_rel"].to_numpy()
    return float(np.max(f / np.minimum.accumulate(f))) if f.size else float("nan")


def log_rates(logs: Path) -> list[list]:
    """Per LAMMPS log ``Dsize<a>_Dcoh<b>_seed<c>.lammps.log`` in ``logs``: the case, the
    front's arrival (past the unloaded stage's 1,100 steps or more: the first thermo line
    past the first line with the wall unloaded), the steps, and the approach's decay rate."""
    rows = []
    for log in sorted(logs.glob("*.lammps.log")):
        m = re.fullmatch(r"Dsize([0-9.]+)_Dcoh([0-9.]+)_seed(\d+)\.lammps\.log", log.name)
        if m is None:
            continue
        t = read_thermo(log)
        unloaded = t[t["v_wall_res"] > 0.5]["Step"]
        front = front_step(t, after=int(unloaded.iloc[0]) if len(unloaded) else 0)
        rows.append([f"{float(m[1]):g}", f"{float(m[2]):g}", int(m[3]), int(t["Step"].iloc[-1]),
                     int(front), f"{decay_rate(t, int(front)):.3f}",
                     f"{largest_rebound(t, int(front)):.1f}"])  # fmt: skip
    return rows


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--times", type=float, nargs="+", default=[2.0, 3.0, 5.0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[61])
    ap.add_argument("--size", type=int, default=30, help="discs per row and rows")
    ap.add_argument("--groups", nargs="+", default=["1:0", "0.1:0"], help="D_size:D_cohesion")
    ap.add_argument("--logs", type=Path, required=True, help="simulate logs of a run of fast")
    ap.add_argument("--out", default="docs/benchmarks/approach_stage.md")
    args = ap.parse_args(argv)
    physics = physics_of()
    rates = log_rates(args.logs)
    if not rates:
        raise SystemExit(f"--logs {args.logs}: no Dsize*_Dcoh*_seed*.lammps.log there")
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
                                 f"{decay_rate(read_thermo(work / 'log.lammps'), r.front_steps):.3f}", r.done,
                                 f"{r.y_indenter:.4f}"])  # fmt: skip
                    print(rows[-1], flush=True)
    md = [
        "# The approach stage: its decay rates",
        "",
        f"Made by `python benchmarks/approach_stage.py --logs {args.logs} --size {args.size}`",
        f"(`git describe` {git_describe()}). The decay rate: of the largest contact residual over",
        "the last two thirds of the approach to the stop (1/time), by least squares on its logarithm.",
        "A viscous drag of damping time tau decays an underdamped mode at 1/(2 tau) (0.5 for",
        "`fast`'s tau = 1) and an overdamped one of frequency w at w^2 tau.",
        "",
        "## Under the paper's drag, at the size of the logs",
        "",
        "Front: the step of the compaction front's arrival (the bottom wall loaded within 1 %).",
        "Largest rebound: the most the largest contact residual rose above its lowest value so far",
        "in the approach (1: it only fell; a linear mode's decay has none, a rearrangement makes one).",
        "",
        *table(["D_size", "D_cohesion", "seed", "steps", "front", "decay rate", "largest rebound"], rates),
        "",
        f"## The screen at {args.size} x {args.size} discs",
        "",
        "The default protocol `fast` (damping time 1) with `approach_damping` set (off: the paper's",
        "drag throughout). Steps of the whole compression, of the compaction (to the front's arrival,",
        "at the thermo lines, every 1,000 steps, without the stage; at the stage's own check, every",
        "100 steps, with it), of the approach; the decay rate; whether it converged; the plate's height.",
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
