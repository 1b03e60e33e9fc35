"""Where a paired check's steps went: per protocol and case group, the median steps of the
unloaded stage, the compaction (to the first thermo line with the bottom wall loaded within
1 %, ``readers.front_step``), the approach to the stop, and in all; and the mean indenter
height, from the run records (``run.json``) of a finished run of a benchmark config, at the
paths ``config.layout`` gives its variants' cases (none globbed).

    .venv/bin/python benchmarks/phases.py config/compaction_check.yaml runs/compaction_check \
        --out docs/benchmarks/compaction_check/phases.md
"""

from __future__ import annotations

import argparse
import math
import statistics
from pathlib import Path

from forcechains.config import build, layout
from forcechains.config import variants as fcv
from forcechains.simulate.record import RunRecord


def phase_rows(configfile: Path, run_dir: Path) -> list[dict]:
    """One row per case of every variant of ``configfile`` whose run record is under
    ``run_dir``: its phases' steps (a case not yet run is left out)."""
    rows = []
    variants = fcv.variant_configs(build.load(configfile), build.SCHEMA)
    for vdir, cfg in variants.items():
        for case in fcv.cases(cfg):
            path = run_dir / layout.case_file(vdir, case.name, "run.json")
            if not path.exists():
                continue
            r = RunRecord.read(path)
            rows.append(
                dict(
                    protocol=vdir.removeprefix("variants/").rstrip("/") or "sweep",
                    D_size=case.D_size,
                    D_cohesion=case.D_cohesion,
                    seed=case.seed,
                    steps=r.steps,
                    settle=r.settle_steps,
                    compaction=r.front_steps - r.settle_steps,
                    approach=r.steps - r.front_steps,
                    y_indenter=r.y_indenter,
                    done=r.done,
                )
            )
    return rows


def median(values: list[float]) -> float:
    finite = [v for v in values if not math.isnan(v)]
    return statistics.median(finite) if finite else math.nan


def table(rows: list[dict]) -> list[str]:
    names = ["protocol", "D_size", "D_cohesion", "cases", "steps", "unloaded stage", "compaction"]
    names += ["approach", "mean y_indenter"]
    out = ["| " + " | ".join(names) + " |", "|" + "---|" * len(names)]
    groups = sorted({(r["protocol"], r["D_size"], r["D_cohesion"]) for r in rows})
    for p, D, c in groups:
        g = [r for r in rows if (r["protocol"], r["D_size"], r["D_cohesion"]) == (p, D, c)]
        med = {k: median([r[k] for r in g]) for k in ("steps", "settle", "compaction", "approach")}
        y = statistics.fmean(r["y_indenter"] for r in g)
        out.append(
            f"| {p} | {D:g} | {c:g} | {len(g)} | {med['steps']:,.0f} | {med['settle']:,.0f} | "
            f"{med['compaction']:,.0f} | {med['approach']:,.0f} | {y:.4f} |"
        )
    return out


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("configfile", type=Path, help="the benchmark config that was run")
    ap.add_argument("run_dir", type=Path, help="the directory it ran in")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    rows = phase_rows(args.configfile, args.run_dir)
    if not rows:
        raise SystemExit(f"phases: no run record of a case of {args.configfile} under {args.run_dir}")
    text = [
        "# Steps by phase",
        "",
        f"Made by `benchmarks/phases.py {args.configfile} {args.run_dir} --out {args.out}` from the run records of the",
        "paired check: per protocol and case group, medians over the seeds of the steps of the",
        "unloaded stage, of the compaction (to the first thermo line, every 1,000 steps, with the",
        "bottom wall loaded within 1 %) and of the approach to the stop; the mean indenter height.",
        "",
        *table(rows),
    ]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text("\n".join(text) + "\n")
    print(args.out.read_text())


if __name__ == "__main__":
    main()
