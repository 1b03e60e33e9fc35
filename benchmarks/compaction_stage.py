"""The relative-drag compaction stage (``protocol.compaction_damping``): which rate, and what
one of its steps costs. (1) The screen that chose the rate: steps of whole compressions at
30 x 30 discs, D_size 1, no cohesion, seeds 51-52, for a few rates and without the stage.
(2) Loop time per step of the stage at 10,000 discs (D_size 1, seed 101, the first 8,000
steps: the unloaded stage, then the stage, which the front does not end by then), with the
drag as ``bpm/spring`` (the production lines), as ``dpd/tstat`` at T = 0 (the same drag
law's kind, weight (1 - r / r_c)^2, one random number per pair and step) and without the
stage (the damping fix), in alternation.

    .venv/bin/python benchmarks/compaction_stage.py --out docs/benchmarks/compaction_stage.md
"""

from __future__ import annotations

import argparse
import re
import tempfile
from pathlib import Path

from _bench import FILES, alternating, median
from throughput import git_describe, table

from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.lattice import build_packing, write_data_file
from forcechains.model.params import Case
from forcechains.model.protocol import RELATIVE_DRAG_CUTOFF
from forcechains.simulate import engine
from forcechains.simulate.lammps_input import render
from forcechains.simulate.runner import simulate_in


def as_dpd(text: str, R: dict[int, float], c: float) -> str:
    """The stage's drag written as ``dpd/tstat`` at T = 0: F = -gamma (1 - r / r_c)^2
    (n . v_ij) n, gamma scaled so that it is c at contact; same reach r_c."""
    gamma = c / (1.0 - 1.0 / RELATIVE_DRAG_CUTOFF) ** 2
    cut = max(RELATIVE_DRAG_CUTOFF * (R[i] + R[j]) for i in (1, 2) for j in (1, 2))
    out = []
    for line in text.splitlines():
        if line.startswith("pair_style") and "bpm/spring" in line:
            line = line.replace("bpm/spring", f"dpd/tstat 0.0 0.0 {cut!r} 1")
        m = re.match(r"pair_coeff\s+(\d) (\d) bpm/spring 0\.0 (\S+) \S+$", line)
        if m:
            line = f"pair_coeff      {m[1]} {m[2]} dpd/tstat {gamma!r} {m[3]}"
        out.append(line)
    if text.count("bpm/spring") and "\n".join(out).count("bpm/spring"):
        raise ValueError("as_dpd: a bpm/spring line was left")
    return "\n".join(out) + "\n"


def stage_ms_per_step(work: Path, text: str) -> float:
    """Loop time per step of the input's second run (the stage), in ms."""
    (work / "in.lmp").write_text(text)
    engine.run("in.lmp", "log.lammps", cwd=work, label="stage")
    loops = re.findall(
        r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps", (work / "log.lammps").read_text()
    )
    seconds, steps = loops[1]
    return 1e3 * float(seconds) / int(steps)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rates", type=float, nargs="+", default=[3.0, 10.0, 30.0])
    ap.add_argument("--seeds", type=int, nargs="+", default=[51, 52])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", default="docs/benchmarks/compaction_stage.md")
    args = ap.parse_args(argv)
    physics = physics_of()
    screen = []
    with tempfile.TemporaryDirectory(prefix="compaction-") as tmp:
        t = Path(tmp)
        for seed in args.seeds:
            for rate in [None, *args.rates]:
                work = t / f"screen_{seed}_{rate}"
                work.mkdir()
                proto = protocol_of({"preset": "fast", "compaction_damping": rate})
                r = simulate_in(work, system_of(30, 30), physics, proto, Case(1.0, 0.0, seed))
                screen.append([seed, "off" if rate is None else f"{rate:g}", r.steps,
                               r.front_steps - r.settle_steps, r.done, f"{r.y_indenter:.4f}"])  # fmt: skip
                print(screen[-1], flush=True)
        case = Case(1.0, 0.0, 101)
        packing = build_packing(system_of(100, 100), case.D_size, case.seed)
        R = {1: packing.R_A, 2: packing.R_B}
        texts = {}
        for name, rate in (("damping fix", None), ("bpm/spring", 10.0)):
            proto = protocol_of({"preset": "fast", "max_steps": 8000, "compaction_damping": rate})
            texts[name] = render(case, packing, physics, proto, **FILES)
        texts["dpd/tstat"] = as_dpd(texts["bpm/spring"], R, 10.0)
        for name in texts:
            (t / name.replace("/", "_")).mkdir()
            write_data_file(packing, t / name.replace("/", "_") / FILES["data_file"])
        times = alternating(
            list(texts), args.repeats, lambda n: stage_ms_per_step(t / n.replace("/", "_"), texts[n])
        )
    base = median(times["damping fix"])
    cost = [[n, " ".join(f"{v:.3f}" for v in ts), f"{median(ts):.3f}", f"{median(ts) / base:.2f}"]
            for n, ts in times.items()]  # fmt: skip
    md = [
        "# The compaction stage: its rate and its cost",
        "",
        f"Made by `python benchmarks/compaction_stage.py` (`git describe` {git_describe()}).",
        "",
        "## The rate screen (30 x 30 discs, D_size 1, no cohesion)",
        "",
        "Steps of the whole compression, of its compaction (unloaded stage's end to the first",
        "thermo line with the bottom wall loaded within 1 %), whether it converged, the plate's height.",
        "",
        *table(["seed", "compaction_damping", "steps", "compaction", "done", "y_indenter"], screen),
        "",
        "## One step of the stage (100 x 100 discs, D_size 1, seed 101)",
        "",
        f"Loop time per step of steps 1,100-8,000 (the stage, or the damping fix), ms; {args.repeats} rounds",
        "in alternation; the ratio of medians to the damping fix's.",
        "",
        *table(["drag", "ms per step, each round", "median", "ratio"], cost),
    ]
    Path(args.out).write_text("\n".join(md) + "\n")
    print(Path(args.out).read_text())


if __name__ == "__main__":
    main()
