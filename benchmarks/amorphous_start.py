"""The amorphous reference of the order claims by two routes, side by side: today's slab route
(``system.start: amorphous``: random sequential addition filling half a slab, which the plate
compacts under the load) and the dense route (``system.start: dense``: random overlapping
positions at packing fraction ``lattice.DENSE_FILL``, relaxed by FIRE with the plate held,
then loaded). Each case is the reference as the pipeline builds it (``variants.reference_config``
of the shipped config of its size: ``config/config.yaml`` at 40 x 40, ``config/paper.yaml`` at
100 x 100; D_size 1, no cohesion, that config's protocol, stop and checks), on seeds no shipped
config uses (401-405 at 40 x 40, 411-413 at 100 x 100).

Per route and size: the steps (the dense route's FIRE iterations, its unloaded stage and the
load), local |psi6|, global |<psi6>|, the g(r) first minimum, the contact number and the plate
height per grain (y_plate L_x / N, the area per grain below the plate), each as seed mean, sd
and range, and for each quantity the test, stated before the runs: the dense route passes when
its seed mean lies within the slab route's seed range [min, max] and Welch's two-sided t-test
(``scipy.stats.ttest_ind``, unequal variances) does not tell the two apart at 0.05. A case that
did not converge (``converged`` of its state) enters no mean and is listed.

    .venv/bin/python benchmarks/amorphous_start.py run --route slab --size 100   # about 800k steps a case
    .venv/bin/python benchmarks/amorphous_start.py run --route dense --size 100
    .venv/bin/python benchmarks/amorphous_start.py run --route slab --size 40
    .venv/bin/python benchmarks/amorphous_start.py run --route dense --size 40
    .venv/bin/python benchmarks/amorphous_start.py table --out docs/benchmarks/amorphous_start.md

``run`` keeps each case under ``runs/amorphous_start/<route>_<size>/seed<k>/``: the commit it
was simulated at (``commit.txt``), its run and state, and its ``row.json``. A case whose run
record is there is not simulated again, only analysed anew (checkpoints let a killed run
resume); ``table`` writes the table and its CSV from every row there.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import statistics
import subprocess
from pathlib import Path

from _bench import write_csv
from scipy import stats

from forcechains.analyse.case import Case as StateCase
from forcechains.analyse.case import Settings
from forcechains.analyse.rdf import first_minimum
from forcechains.analyse.state import open_state
from forcechains.config import build
from forcechains.config.variants import deep_merge, reference_config
from forcechains.model.params import Case
from forcechains.simulate.record import RunRecord
from forcechains.simulate.runner import simulate_in
from forcechains.steps import extract

ROOT = Path(__file__).resolve().parents[1]
RUNS = ROOT / "runs" / "amorphous_start"
#: route -> system.start
ROUTES = {"slab": "amorphous", "dense": "dense"}
#: size -> (the shipped config whose reference it is, its seeds here: none a shipped config uses)
SIZES = {40: ("config/config.yaml", (401, 402, 403, 404, 405)), 100: ("config/paper.yaml", (411, 412, 413))}
#: the compared quantities: column -> label
QUANTITIES = {
    "psi6": "local |psi6|",
    "psi6_global": "global |<psi6>|",
    "g_first_min": "g(r) first minimum",
    "contact_number": "contact number",
    "height_per_grain": "plate height per grain (d^2)",
}
#: the level of the Welch test
ALPHA = 0.05


def reference(size: int, route: str) -> dict:
    """The validated config of the amorphous reference of ``size``'s shipped config, by ``route``."""
    config = build.load(ROOT / SIZES[size][0])
    ref = reference_config(config, build.SCHEMA)
    return build.validated(deep_merge(ref, {"system": {"start": ROUTES[route]}}))


def commit() -> str:
    """The commit the runs are made at (with ``+dirty`` if the tree has uncommitted changes)."""
    head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True)
    dirty = subprocess.run(["git", "status", "--porcelain", "src", "workflow"], cwd=ROOT, capture_output=True)
    return head.stdout.strip() + ("+dirty" if dirty.stdout.strip() else "")


def relax_iterations(log: Path) -> int:
    """FIRE's iterations in a compression log, summed over its minimisations (0 where it ran none)."""
    return sum(int(n) for n in re.findall(r"Iterations, force evaluations = (\d+) \d+", log.read_text()))


def case_dir(route: str, size: int, seed: int) -> Path:
    return RUNS / f"{route}_{size}" / f"seed{seed}"


def run_case(route: str, size: int, seed: int, at: str) -> dict:
    """One reference case: simulated unless its run record is there (the commit ``at`` goes to
    ``commit.txt`` first), then analysed into its row (``row.json``)."""
    d = case_dir(route, size, seed)
    cfg, case = reference(size, route), Case(1.0, 0.0, seed)
    if not (d / "run.json").exists():
        d.mkdir(parents=True, exist_ok=True)
        (d / "commit.txt").write_text(at + "\n")
        simulate_in(
            d, build.system(cfg), build.physics(cfg, 0.0), build.protocol(cfg), case, checkpoints=True
        )
    row = row_of(d, cfg, case, route, size)
    (d / "row.json").write_text(json.dumps(row, indent=1) + "\n")
    return row


def row_of(d: Path, cfg: dict, case: Case, route: str, size: int) -> dict:
    """The row of a simulated case: its state (extracted as the pipeline does), the steps by
    stage, the compared quantities and the commit it was simulated at."""
    analysis = cfg["analysis"]
    files = ("atoms.dump", "pairs.dump", "run.json", "packing.json", "state.nc")
    extract(*(d / f for f in files), build.case_attrs(cfg, case), stress_tol=analysis["stress_tol"])
    st, run = open_state(d / "state.nc"), RunRecord.read(d / "run.json")
    c = StateCase(st, Settings(r_max=analysis["rdf_r_max"], dr=analysis["rdf_dr"]))
    psi6, psi6_global = c.order
    return dict(
        route=route,
        size=size,
        seed=case.seed,
        converged=int(st.attrs["converged"]),
        reason=str(st.attrs.get("not_converged_reason", "")),
        steps=int(run.steps),
        relax_steps=relax_iterations(d / "log.lammps"),
        settle_steps=int(run.settle_steps),
        load_steps=int(run.steps - run.settle_steps),
        front_steps=float(run.front_steps),
        approach_steps=float(run.steps - run.front_steps),
        psi6=psi6,
        psi6_global=psi6_global,
        g_first_min=first_minimum(*c.rdf),
        contact_number=c.contacts[0],
        height_per_grain=float(st.attrs["y_indenter"]) * float(st.attrs["Lx"]) / st.sizes["particle"],
        max_overlap=float(st.attrs["max_overlap"]),
        wall_seconds=run.wall_seconds,
        commit=(d / "commit.txt").read_text().strip(),
    )


def rows() -> list[dict]:
    """Every row under RUNS, by size, route and seed."""
    found = [json.loads(p.read_text()) for p in RUNS.glob("*/seed*/row.json")]
    return sorted(found, key=lambda r: (r["size"], r["route"], r["seed"]))


def spread(values: list[float]) -> dict:
    """Mean, sd (NaN for one value), min and max."""
    sd = statistics.stdev(values) if len(values) > 1 else math.nan
    return dict(mean=statistics.fmean(values), sd=sd, lo=min(values), hi=max(values), n=len(values))


def compare(slab: list[float], dense: list[float]) -> dict:
    """The stated test: the dense mean within the slab's seed range, and Welch's two-sided p >= ALPHA."""
    a, b = spread(slab), spread(dense)
    p = float(stats.ttest_ind(dense, slab, equal_var=False).pvalue) if min(a["n"], b["n"]) > 1 else math.nan
    inside = a["lo"] <= b["mean"] <= a["hi"]
    return dict(slab=a, dense=b, p=p, inside=inside, passes=bool(inside and p >= ALPHA))


#: the step counts reported beside the tested quantities: column -> label
STEPS = {
    "steps": "steps in all",
    "relax_steps": "FIRE iterations (relaxation)",
    "settle_steps": "unloaded stage (relaxation included)",
    "load_steps": "under the load",
    "front_steps": "to the wall carrying the load within 1 % (the compaction front's arrival)",
    "approach_steps": "from then to the stop (the approach)",
}


def summary(table: list[dict]) -> list[dict]:
    """Per size, the steps and then each tested quantity: both routes' spreads over the
    converged seeds, and for a quantity the test. A size without both routes is left out."""
    out = []
    for size in sorted({r["size"] for r in table}):
        ok = {
            route: [r for r in table if r["size"] == size and r["route"] == route and r["converged"]]
            for route in ROUTES
        }
        if not all(ok.values()):
            continue
        for q in STEPS:
            spreads = {route: spread([r[q] for r in ok[route]]) for route in ROUTES}
            out.append(dict(size=size, quantity=q, **spreads))
        for q in QUANTITIES:
            out.append(
                dict(
                    size=size, quantity=q, **compare([r[q] for r in ok["slab"]], [r[q] for r in ok["dense"]])
                )
            )
    return out


def fmt(v: float, digits: int = 3) -> str:
    """A table value: NaN as a dash, integers and values >= 1000 with thousands separators."""
    if isinstance(v, float) and math.isnan(v):
        return "–"
    if isinstance(v, int) or abs(v) >= 1000:
        return f"{v:,.0f}"
    return f"{v:.{digits}f}"


def label(q: str) -> str:
    """A quantity's label, its bars escaped for a Markdown table."""
    return {**STEPS, **QUANTITIES}[q].replace("|", "\\|")


def markdown(table: list[dict], summ: list[dict], command: str) -> str:
    """The committed table: how it was made, the verdict per size, the per-quantity rows, the cases."""
    commits = sorted({r["commit"] for r in table})
    lines = [
        "# The amorphous reference: dense start against slab compaction",
        "",
        f"Made by `{command}` from the rows of `runs/amorphous_start/`",
        f"(each case run at {', '.join(commits)}; `run --route <slab|dense> --size <40|100>` makes them).",
        "Each case is the pipeline's reference (D_size 1, no cohesion, the shipped config's protocol and",
        "checks) on seeds no shipped config uses. Test, stated before the runs: the dense route passes",
        "a quantity when its seed mean lies within the slab route's seed range and Welch's two-sided",
        f"p >= {ALPHA}.",
        "",
    ]
    for size in sorted({s["size"] for s in summ}):
        block = [s for s in summ if s["size"] == size]
        lines += size_section(size, block)
    lines += ["## Cases", "", "| " + " | ".join(CASE_COLUMNS) + " |", "|" + "---|" * len(CASE_COLUMNS)]
    for r in table:
        lines.append(
            "| " + " | ".join(str(r[c]) if c in RAW_COLUMNS else fmt(r[c], 4) for c in CASE_COLUMNS) + " |"
        )
    return "\n".join(lines) + "\n"


def pm(x: dict, digits: int) -> str:
    """A spread as two table cells: mean ± sd, then the range."""
    mean, sd, lo, hi = (fmt(x[k], digits) for k in ("mean", "sd", "lo", "hi"))
    return f"{mean} ± {sd} | {lo}–{hi}"


def size_section(size: int, block: list[dict]) -> list[str]:
    """One size's heading (the step ratio, the verdict) and its rows."""
    ratio = block[0]["slab"]["mean"] / block[0]["dense"]["mean"]  # block[0]: steps in all
    failed = [label(s["quantity"]) for s in block if "passes" in s and not s["passes"]]
    verdict = "every quantity passes" if not failed else "fails: " + ", ".join(failed)
    lines = [
        f"## {size} × {size}: step ratio {ratio:.2f} (slab / dense, seed means); {verdict}",
        "",
        "| quantity | slab mean ± sd | slab range | dense mean ± sd | dense range "
        "| dense mean in slab range | Welch p | passes |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for s in block:
        a, b, test = s["slab"], s["dense"], "passes" in s
        digits = 4 if test else 0  # quantities to 4 decimals, step counts whole
        lines.append(
            f"| {label(s['quantity'])} (n = {a['n']}, {b['n']}) | {pm(a, digits)} | {pm(b, digits)} "
            f"| {('yes' if s['inside'] else 'no') if test else '–'} | {fmt(s['p']) if test else '–'} "
            f"| {('yes' if s['passes'] else 'no') if test else '–'} |"
        )
    return [*lines, ""]


CASE_COLUMNS = (
    "size",
    "route",
    "seed",
    "converged",
    "steps",
    "relax_steps",
    "settle_steps",
    "load_steps",
    "front_steps",
    "approach_steps",
    *QUANTITIES,
    "max_overlap",
    "commit",
    "reason",
)


#: the case columns shown as they are (the rest as numbers, steps with thousands separators)
RAW_COLUMNS = ("size", "route", "seed", "converged", "commit", "reason")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="what", required=True)
    r = sub.add_parser("run", help="run one route at one size on its seeds")
    r.add_argument("--route", choices=sorted(ROUTES), required=True)
    r.add_argument("--size", type=int, choices=sorted(SIZES), required=True)
    r.add_argument("--seeds", type=int, nargs="*", help="default: the size's seeds")
    t = sub.add_parser("table", help="write the table and its CSV from the rows")
    t.add_argument("--out", type=Path, default=ROOT / "docs" / "benchmarks" / "amorphous_start.md")
    args = ap.parse_args()
    if args.what == "run":
        at = commit()
        for seed in args.seeds or SIZES[args.size][1]:
            row = run_case(args.route, args.size, seed, at)
            print(json.dumps(row), flush=True)
        return
    table = rows()
    write_csv(table, args.out.with_suffix(".csv"))
    out = args.out.resolve()
    shown = out.relative_to(ROOT) if out.is_relative_to(ROOT) else out
    command = f".venv/bin/python benchmarks/amorphous_start.py table --out {shown}"
    args.out.write_text(markdown(table, summary(table), command))
    print(f"{args.out}: {len(table)} cases")


if __name__ == "__main__":
    main()
