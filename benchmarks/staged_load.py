"""The staged load (``protocol.compaction_load``): why it is cohesionless only. Whole
compressions at a small size under the default protocol ``fast``, its round-off twin (skin
0.6) and ``fast`` with each load factor of ``--factors``, on seeds no paired check uses, in
a cohesionless and a cohesive group at D_size 1 and a cohesionless one at D_size 0.1. In the
cohesive group the stage is forced on (``cohesionless_stage`` patched for this screen: the
protocol itself never gives a cohesive case the stage). Per run the steps, the end of the
staged load and the plate's height; per group the mean over seeds of the height's shift from
``fast`` against the twin's mean absolute shift (the round-off floor of the screen).

    .venv/bin/python benchmarks/staged_load.py --out docs/benchmarks/staged_load.md
"""

from __future__ import annotations

import argparse
import itertools
import re
import tempfile
from pathlib import Path

import numpy as np
from throughput import git_describe, table

import forcechains.simulate.lammps_input as lammps_input
from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.params import Case
from forcechains.simulate.runner import simulate_in


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--factors", type=float, nargs="+", default=[2.0, 4.0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[61, 62, 63])
    ap.add_argument("--size", type=int, default=30, help="discs per row and rows")
    ap.add_argument("--out", default="docs/benchmarks/staged_load.md")
    args = ap.parse_args(argv)
    # the screen gives the cohesive group the stage too, to measure what the rule excludes
    lammps_input.cohesionless_stage = lambda value, D_cohesion: value is not None
    physics = physics_of()
    protocols = {"fast": "fast", "twin": {"preset": "fast", "skin": 0.6}}
    protocols |= {f"load x{f:g}": {"preset": "fast", "compaction_load": f} for f in args.factors}
    groups = [(1.0, 0.0), (1.0, 0.01), (0.1, 0.0)]
    rows, y = [], {}
    with tempfile.TemporaryDirectory(prefix="staged-") as tmp:
        for (D_size, D_coh), seed, (name, settings) in itertools.product(
            groups, args.seeds, protocols.items()
        ):
            work = Path(tmp) / f"{D_size}_{D_coh}_{seed}_{name.replace(' ', '')}"
            work.mkdir()
            r = simulate_in(
                work,
                system_of(args.size, args.size),
                physics,
                protocol_of(settings),
                Case(D_size, D_coh, seed),
            )
            ended = re.search(r"staged load ended at step (\d+)", (work / "log.lammps").read_text())
            y[D_size, D_coh, seed, name] = r.y_indenter
            rows.append([f"{D_size:g}", f"{D_coh:g}", seed, name, r.steps, ended[1] if ended else "-",
                         f"{r.y_indenter:.4f}", r.done])  # fmt: skip
            print(rows[-1], flush=True)
    shifts = []
    for D_size, D_coh in groups:
        floor = np.mean([abs(y[D_size, D_coh, s, "twin"] - y[D_size, D_coh, s, "fast"]) for s in args.seeds])
        for name in protocols:
            if name == "fast":
                continue
            d = [y[D_size, D_coh, s, name] - y[D_size, D_coh, s, "fast"] for s in args.seeds]
            shifts.append([f"{D_size:g}", f"{D_coh:g}", name, " ".join(f"{v:+.4f}" for v in d),
                           f"{np.mean(d):+.4f}", f"{floor:.4f}"])  # fmt: skip
    md = [
        "# The staged load: its screen",
        "",
        f"Made by `python benchmarks/staged_load.py --size {args.size}` (`git describe` {git_describe()}):",
        f"{args.size} x {args.size} discs, seeds {' '.join(map(str, args.seeds))}. Runs: steps, the step",
        "at which the staged load ended (the wall carrying lam P L_x within 1 %), the plate's height,",
        "whether it converged. In the cohesive group the stage is forced on for this screen.",
        "",
        *table(
            ["D_size", "D_cohesion", "seed", "protocol", "steps", "stage ended", "y_indenter", "done"], rows
        ),
        "",
        "## The plate's height against `fast`'s",
        "",
        "Per seed y - y_fast (d), their mean, and the twin's mean |y_twin - y_fast| (the floor).",
        "",
        *table(
            ["D_size", "D_cohesion", "protocol", "shift per seed", "mean shift", "twin's mean |shift|"],
            shifts,
        ),
    ]
    Path(args.out).write_text("\n".join(md) + "\n")
    print(Path(args.out).read_text())


if __name__ == "__main__":
    main()
