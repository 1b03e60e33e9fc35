"""A sweep's wall time with and without an execution setting (the start order), measured.

The sweep from nothing under ``snakemake --cores 2``, once with ``execution.<setting>: true`` (the
default) and once with ``false``, in alternation (A B, then B A in the next round, so that a slow spell of the
shared machine hits both alike), each in its own directory under ``runs/start_order/``.
The setting (``--setting``): ``longest_first``, the start order (the rules' priority from
the expected cost against every job at priority 0); the script at 36508d1 also measured the
retired ``execution.wide_tail`` (docs/benchmarks/archive/wide_tail.md). Reports the seconds of each
run, the host's CPU steal meanwhile, the share of the machine's CPU time that processes
other than the sweep used meanwhile ("other load": anything else running on the machine),
and per round the ratio without / with (> 1: the setting makes the sweep faster). The
simulated counterpart from the committed case times is ``makespan.md`` (`make makespan`).

Rows are kept in a CSV beside the table (``--out`` with ``.csv``): a call appends its runs
to the rows already there, so that a study too long for one sitting (the paper study takes
about 1.5 h per run) can be measured one order at a time (``--values``). A round's ratio is
given only once both of its values are measured. ``--fresh`` drops the committed rows;
``--rounds 0`` only rewrites the table from the CSV. Each run records how many of its cases
ran on 2 ranks and how many converged (the pipeline's verdict, the ``converged`` variable of
the run's datasets; for a row measured before that column, read from its run directory if it
is still there).

    .venv/bin/python -m forcechains.bench start_order --rounds 2 --fresh
    .venv/bin/python -m forcechains.bench start_order --configfile config/studies/paper.yaml --values true \
        --out docs/benchmarks/start_order_paper.md

Refuses to reuse a run directory (nothing computed is deleted: remove runs/start_order/
yourself). Run it with nothing else on the machine.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import time
from datetime import date
from pathlib import Path

from .suite import Report, read_csv, write_csv
from .timing import ROOT, SNAKEMAKE, cpu_jiffies, other_load, steal_fraction

#: setting -> {value: label}
SETTINGS = {
    "longest_first": {"true": "longest first", "false": "Snakemake's own (priority 0)"},
}
FIELDS = ("round", "setting", "value", "seconds", "steal", "other_load", "wide_cases", "converged", "date")
OUT = "docs/benchmarks/start_order.md"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--configfile", default="config/config.yaml", help="the sweep's config")
    p.add_argument("--rounds", type=int, default=1, help="rounds, each value once per round in alternation")
    p.add_argument(
        "--first-round",
        type=int,
        default=None,
        help="number of the first round (default: after the kept rows)",
    )
    p.add_argument(
        "--setting",
        choices=list(SETTINGS),
        default="longest_first",
        help="the execution setting timed on and off",
    )
    p.add_argument(
        "--values",
        nargs="+",
        choices=["true", "false"],
        default=["true", "false"],
        help="values to run (default both)",
    )
    p.add_argument("--fresh", action="store_true", help="drop the rows already in the CSV")


def run_dir(configfile: Path, setting: str, value: str, round_: int) -> Path:
    """Where one run of the sweep happens (and stays, for its results to be read)."""
    return ROOT / "runs" / "start_order" / f"{configfile.stem}_{setting}_{value}_{round_}"


def sweeps(configfile: Path) -> dict[str, dict]:
    """The sweeps a run of ``configfile`` makes (its variants, or itself, and their amorphous
    references) by results sub-directory, as the workflow builds them (common.smk)."""
    from ..config import build
    from ..config import variants as fcv

    return fcv.sweep_configs(build.load(configfile), build.SCHEMA)


def converged(workdir: Path, configfile: Path) -> str:
    """The pipeline's own verdict over a finished run's cases, "k/n" (the ``converged``
    variable of every dataset of the run: 1 or 0 on a case, -1 where the grid has none);
    "" if the run's directory (or a dataset) is gone."""
    import xarray as xr

    from ..config import layout

    files = [workdir / layout.dataset(vdir) for vdir in sweeps(configfile)]
    if not all(f.exists() for f in files):
        return ""
    done = cases = 0
    for path in files:
        with xr.open_dataset(path) as ds:
            done += int((ds["converged"] == 1).sum())
            cases += int((ds["converged"] >= 0).sum())
    return f"{done}/{cases}"


def case_runs(workdir: Path, configfile: Path) -> list[dict]:
    """The run.json of every case of the run (``config.layout``; none globbed)."""
    from ..config import layout
    from ..config.variants import cases

    files = [
        workdir / layout.case_file(v, c.name, "run.json")
        for v, cfg in sweeps(configfile).items()
        for c in cases(cfg)
    ]
    return [json.loads(p.read_text()) for p in files if p.exists()]


def timed_sweep(configfile: Path, setting: str, value: str, workdir: Path) -> dict:
    """Run the sweep of ``configfile`` from nothing in ``workdir``; its seconds, the steal
    and the other load meanwhile."""
    if workdir.exists():
        raise SystemExit(f"start_order: {workdir} exists; remove it to measure from nothing")
    workdir.mkdir(parents=True)
    override = workdir / "order.yaml"
    override.write_text(f"execution: {{{setting}: {value}}}\n")
    cmd = [SNAKEMAKE, "--cores", "2", "--configfile", str(configfile), str(override)]
    cmd += ["--directory", str(workdir)]
    c0, j0, t0 = os.times(), cpu_jiffies(), time.perf_counter()
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    seconds, j1, c1 = time.perf_counter() - t0, cpu_jiffies(), os.times()
    if proc.returncode:
        raise SystemExit(f"start_order: snakemake failed in {workdir}:\n{proc.stderr[-2000:]}")
    own = (c1.children_user - c0.children_user) + (c1.children_system - c0.children_system)
    measured = bool(j0 and j1)
    runs = case_runs(workdir, configfile)
    return {
        "wide_cases": sum(r["tasks"] > 1 for r in runs),
        "converged": converged(workdir, configfile),
        "seconds": seconds,
        "steal": steal_fraction(j0, j1) if measured else math.nan,
        "other_load": other_load(j0, j1, own, seconds) if measured else math.nan,
        "date": date.today().isoformat(),
    }


def read_rows(path: Path) -> list[dict]:
    """Rows of an earlier call (none if the CSV does not exist). A CSV of the first version
    (a ``longest_first`` column, before ``execution.wide_tail`` existed) reads as the
    longest_first setting with no case widened."""
    rows = []
    for r in read_csv(path):
        if "setting" not in r:
            r |= {"setting": "longest_first", "value": r["longest_first"], "wide_cases": "0"}
        rows.append(
            {"round": int(r["round"]), "setting": r["setting"], "value": r["value"], "date": r["date"]}
            | {k: float(r[k]) for k in ("seconds", "steal", "other_load")}
            | {"wide_cases": int(r["wide_cases"]), "converged": r.get("converged") or ""}
        )
    return rows


def pct(share: float) -> str:
    """A share as a percentage; "not recorded" for NaN (rows from before the column)."""
    return "not recorded" if math.isnan(share) else f"{share:.1%}"


def table(rows: list[dict]) -> list[str]:
    """The markdown table of all rows, with per round the ratio without / with."""
    setting = rows[0]["setting"]
    lines = [
        "The whole sweep from nothing on 2 cores, each run in its own directory, in alternation;",
        "steal = the host's share of this machine's CPU time meanwhile; other load = the share of",
        "the machine's CPU time that processes other than the sweep used meanwhile. Each call adds",
        "its runs to the CSV beside this file (see its dates).",
        "",
        "| round | run | wall seconds | CPU steal | other load | cases on 2 ranks | converged | date |",
        "|---|---|---|---|---|---|---|---|",
    ]
    lines += [
        f"| {x['round']} | {SETTINGS[x['setting']][x['value']]} | {x['seconds']:.0f} | {x['steal']:.1%}"
        f" | {pct(x['other_load'])} | {x['wide_cases']} | {x['converged'] or 'not recorded'} | {x['date']} |"
        for x in rows
    ]
    lines += ["", f"| round | wall time without / with {setting} |", "|---|---|"]
    for r in sorted({x["round"] for x in rows}):
        t = {x["value"]: x["seconds"] for x in rows if x["round"] == r}
        ratio = f"{t['false'] / t['true']:.3f}" if len(t) == 2 else "(one of the two measured)"
        lines.append(f"| {r} | {ratio} |")
    return lines


def run(args: argparse.Namespace) -> Report:
    configfile = (ROOT / args.configfile).resolve()
    store = args.out.with_suffix(".csv")
    rows = [] if args.fresh else read_rows(store)
    if args.rounds < 1 and not rows:
        raise SystemExit(f"start_order: no rows in {store} and nothing to run (--rounds {args.rounds})")
    if any(x["setting"] != args.setting for x in rows):
        raise SystemExit(f"start_order: {store} holds another setting's rows; choose another --out")
    first = args.first_round or max((x["round"] for x in rows), default=0) + 1
    for x in rows:  # a run measured before the column: its directory may still say
        if not x["converged"]:
            x["converged"] = converged(run_dir(configfile, x["setting"], x["value"], x["round"]), configfile)
    for r in range(first, first + args.rounds):
        for value in args.values if r % 2 == 1 else args.values[::-1]:
            wd = run_dir(configfile, args.setting, value, r)
            rows.append(
                {"round": r, "setting": args.setting, "value": value}
                | timed_sweep(configfile, args.setting, value, wd)
            )
            print(rows[-1], flush=True)
            store.parent.mkdir(parents=True, exist_ok=True)
            write_csv(sorted(rows, key=lambda x: x["round"]), store, FIELDS)  # kept if a later run fails
    rows.sort(key=lambda x: x["round"])
    title = {"longest_first": "its start order"}[args.setting]
    return Report(f"A sweep's wall time against {title}, measured", table(rows), records=rows, columns=FIELDS)
