"""Whether a change of the engine's inputs keeps the results, case by case.

The same cases run by the code of another commit and by this tree; their final states compared.

Each case runs in a separate Python process per tree (``PYTHONPATH=<tree>/src``), with the
default protocol (``fast``) and, in this tree, ``protocol.pair_style`` as given. Per case:
steps, whether ``atoms.dump`` and ``pairs.dump`` are byte-identical, and the largest
difference of a grain's position and of a pair force.

    .venv/bin/forcechains same identity --before 3affbe7 --pair-style hybrid --out docs/benchmarks/fix_cuts.md

Exit status 0 when every case's dumps are byte-identical and its run records equal, else 1.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

#: the tree this package is in (src/forcechains/equivalence/identity.py)
ROOT = Path(__file__).resolve().parents[3]

RUN = """
import json, sys
from dataclasses import replace
from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.params import Case
from forcechains.simulate.runner import simulate_in
a = json.loads(sys.argv[1])
proto = protocol_of("fast")
extra = {}
if "pair_style" in {f for f in proto.__dataclass_fields__}:
    proto = replace(proto, pair_style=a["pair_style"])
    if a["library"]:
        extra["pair_library"] = a["library"]
run = simulate_in(a["dir"], system_of(a["n"], a["n"]), physics_of(), proto,
                  Case(a["D_size"], a["D_cohesion"], a["seed"]), **extra)
print(json.dumps({"steps": run.steps, "done": run.done}))
"""


def run_case(tree: Path, work: Path, args: dict) -> dict:
    env = {**os.environ, "PYTHONPATH": str(tree / "src")}
    out = subprocess.run(
        [sys.executable, "-c", RUN, json.dumps({**args, "dir": str(work)})],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(out.stdout.splitlines()[-1])


def table_of(path: Path, skip: int) -> np.ndarray:
    return np.loadtxt(path, skiprows=skip)


#: Run record entries that say how a run went, not what it found.
RUN_META = ("wall_seconds", "project_version", "lammps_pair_style")


def record_difference(a: Path, b: Path) -> float:
    """The largest relative difference of the two run records' numbers, but for how the run
    went (:data:`RUN_META`); inf if any other entry differs."""
    ra, rb = (json.loads((d / "run.json").read_text()) for d in (a, b))
    worst = 0.0
    for k in (set(ra) | set(rb)) - set(RUN_META):
        x, y = ra.get(k), rb.get(k)
        if isinstance(x, float) and isinstance(y, float) and x != y:
            worst = max(worst, abs(x - y) / max(abs(x), abs(y)))
        elif x != y:
            return float("inf")
    return worst


def compare(a: Path, b: Path) -> dict:
    """Byte identity of the two states' dumps, the run records' values, and the largest
    differences of positions and pair forces."""
    same = {n: (a / n).read_bytes() == (b / n).read_bytes() for n in ("atoms.dump", "pairs.dump")}
    same["run.json"] = f"{record_difference(a, b):.1e}"
    xa, xb = table_of(a / "atoms.dump", 9), table_of(b / "atoms.dump", 9)
    dpos = float(np.abs(xa[:, 3:5] - xb[:, 3:5]).max()) if xa.shape == xb.shape else float("nan")
    pa, pb = table_of(a / "pairs.dump", 9), table_of(b / "pairs.dump", 9)
    dforce = float(np.abs(pa[:, 5] - pb[:, 5]).max()) if pa.shape == pb.shape else float("nan")
    return dict(**same, dpos=dpos, dforce=dforce)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--before", required=True, help="the commit to compare with")
    p.add_argument("--pair-style", required=True, choices=["plugin", "hybrid"], help="this tree's pair style")
    p.add_argument("--sites", type=int, default=30, help="sites per row = rows of each case's lattice")
    p.add_argument("--seeds", type=int, nargs="+", required=True, help="seeds no sweep uses")
    p.add_argument("--out", required=True, type=Path, help="the Markdown table to write")


def main(args: argparse.Namespace) -> int:
    """Run every case in both trees, write the table; 1 if any case differs."""
    command = (
        f"forcechains same identity --before {args.before} --pair-style {args.pair_style} "
        f"--sites {args.sites} --seeds {' '.join(map(str, args.seeds))} --out {args.out}"
    )
    head = subprocess.run(
        ["git", "describe", "--always", "--dirty"], cwd=ROOT, capture_output=True, text=True
    )
    rows = []
    with tempfile.TemporaryDirectory(prefix="identity-") as tmp:
        tmp = Path(tmp)
        before = tmp / "before"
        subprocess.run(["git", "worktree", "add", "--detach", str(before), args.before], cwd=ROOT, check=True)
        try:
            library = None
            if args.pair_style == "plugin":
                from forcechains.simulate import pair_plugin

                pair_plugin.build(tmp / "plugin")
                library = pair_plugin.library(tmp / "plugin")
            for D_size in (0.1, 1.0):
                for D_coh in (0.0, 0.1):
                    for seed in args.seeds:
                        case = dict(n=args.sites, D_size=D_size, D_cohesion=D_coh, seed=seed)
                        case |= dict(pair_style=args.pair_style, library=library)
                        name = f"Dsize{D_size}_Dcoh{D_coh}_seed{seed}"
                        ra = run_case(before, tmp / "a" / name, case)
                        rb = run_case(ROOT, tmp / "b" / name, case)
                        c = compare(tmp / "a" / name, tmp / "b" / name)
                        rows.append([name, ra["steps"], rb["steps"], c["atoms.dump"], c["pairs.dump"],
                                     c["run.json"], f"{c['dpos']:.2e}", f"{c['dforce']:.2e}"])  # fmt: skip
                        print(rows[-1], flush=True)
        finally:
            subprocess.run(["git", "worktree", "remove", "--force", str(before)], cwd=ROOT, check=False)
    md = [
        "# The same cases before and after a change to the inputs",
        "",
        f"Made by `{command}` at `{head.stdout.strip()}`: {args.sites} x {args.sites} sites,",
        f"protocol `fast`, `protocol.pair_style` {args.pair_style} after; the code of {args.before} before.",
        "",
        "| case | steps before | steps after | atoms.dump identical | pairs.dump identical "
        "| run record's largest relative difference | max |Δ position| | max |Δ pair force| |",
        "|---|---|---|---|---|---|---|---|",
        *("| " + " | ".join(str(v) for v in r) + " |" for r in rows),
    ]
    Path(args.out).write_text("\n".join(md) + "\n")
    print("\n".join(md))
    identical = all(r[3] and r[4] and r[5] == "0.0e+00" for r in rows)
    return 0 if identical else 1
