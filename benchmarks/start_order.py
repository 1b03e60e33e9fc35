"""Wall time of a whole sweep with and without the longest-first start order, measured:
the sweep from nothing under ``snakemake --cores 2``, once with the rules' priority
(``execution.longest_first: true``, the default) and once with every job at priority 0
(``false``), in alternation (A B, then B A in the next round, so that a slow spell of the
shared machine hits both alike), each in its own directory under ``runs/start_order/``.
Reports the seconds of each run, the host's CPU steal meanwhile, and per round the ratio
without / with (> 1: longest-first is faster). The simulated counterpart from the committed
case times is ``makespan.md`` (`make makespan`).

    .venv/bin/python benchmarks/start_order.py --rounds 2 --out docs/benchmarks/start_order.md

Refuses to reuse a run directory (nothing computed is deleted: remove runs/start_order/
yourself). Run it with nothing else on the machine.
"""

from __future__ import annotations

import argparse
import subprocess
import time
from datetime import date
from pathlib import Path

from timed_run import ROOT, SNAKEMAKE, cpu_jiffies, steal_fraction

ORDERS = {"longest first": "true", "Snakemake's own (priority 0)": "false"}


def timed_sweep(configfile: Path, longest_first: str, workdir: Path) -> dict:
    """Run the sweep of ``configfile`` from nothing in ``workdir``; its seconds and steal."""
    if workdir.exists():
        raise SystemExit(f"start_order: {workdir} exists; remove it to measure from nothing")
    workdir.mkdir(parents=True)
    override = workdir / "order.yaml"
    override.write_text(f"execution: {{longest_first: {longest_first}}}\n")
    cmd = [SNAKEMAKE, "--cores", "2", "--configfile", str(configfile), str(override)]
    cmd += ["--directory", str(workdir)]
    j0, t0 = cpu_jiffies(), time.perf_counter()
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    seconds, j1 = time.perf_counter() - t0, cpu_jiffies()
    if proc.returncode:
        raise SystemExit(f"start_order: snakemake failed in {workdir}:\n{proc.stderr[-2000:]}")
    return {"seconds": seconds, "steal": steal_fraction(j0, j1) if j0 and j1 else float("nan")}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--configfile", default="config/config.yaml")
    ap.add_argument("--rounds", type=int, default=1)
    ap.add_argument("--out", default="docs/benchmarks/start_order.md")
    args = ap.parse_args()
    configfile = (ROOT / args.configfile).resolve()
    rows = []
    for r in range(args.rounds):
        names = list(ORDERS) if r % 2 == 0 else list(ORDERS)[::-1]
        for name in names:
            wd = ROOT / "runs" / "start_order" / f"{ORDERS[name]}_{r + 1}"
            rows.append({"round": r + 1, "order": name} | timed_sweep(configfile, ORDERS[name], wd))
            print(rows[-1], flush=True)
    lines = [
        "# A sweep's wall time against its start order, measured",
        "",
        f"`.venv/bin/python benchmarks/start_order.py --configfile {args.configfile} --rounds {args.rounds}`"
        f" ({date.today().isoformat()}): the whole sweep from nothing on 2 cores, each order in its own",
        "directory, in alternation; steal = the host's share of this machine's CPU time meanwhile.",
        "",
        "| round | order | wall seconds | CPU steal |",
        "|---|---|---|---|",
    ]
    lines += [f"| {x['round']} | {x['order']} | {x['seconds']:.0f} | {x['steal']:.1%} |" for x in rows]
    lines += ["", "| round | wall time without / with longest first |", "|---|---|"]
    for r in range(1, args.rounds + 1):
        t = {x["order"]: x["seconds"] for x in rows if x["round"] == r}
        with_, without = (t[n] for n in ORDERS)
        lines.append(f"| {r} | {without / with_:.3f} |")
    Path(ROOT / args.out).write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
