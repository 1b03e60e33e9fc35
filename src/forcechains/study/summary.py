"""Tables under docs/results from a sweep's outputs, so that every number the docs quote
comes from a file a command regenerates (``python -m forcechains.study.summary``, ``make docs``)."""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from ..analyse.state import open_state
from ..infra.atomic import write_text_atomic
from .claims import check
from .claims_markdown import to_markdown
from .matrix import nf_under
from .verdicts import DEFAULT_MARGIN

#: Per-case columns of the case table (dataset variables).
CASE_COLUMNS = (
    "N_F",
    "converged",
    "steps",
    "wall_seconds",
    "contact_force_residual",
    "max_grain_speed",
    "wall_residual",
    "indenter_residual",
    "y_indenter",
    "psi6",
    "psi6_global",
    "g_first_min",
)


def case_table(ds: xr.Dataset) -> pd.DataFrame:
    """One row per case that was run (converged 1 or 0), with its measurements."""
    df = ds[[c for c in CASE_COLUMNS if c in ds]].to_dataframe().reset_index()
    df = df[df["converged"] >= 0].copy()
    df["not_converged_reason"] = [
        str(ds["not_converged_reason"].sel(D_size=r.D_size, D_cohesion=r.D_cohesion, seed=r.seed).item())
        for r in df.itertuples()
    ]
    return df.reset_index(drop=True)


def group_table(cases: pd.DataFrame) -> pd.DataFrame:
    """Per (D_size, D_cohesion): cases run and converged, N_F mean and seed standard
    deviation over converged cases, LAMMPS steps (median, max)."""
    rows = []
    for (ds_, dc), g in cases.groupby(["D_size", "D_cohesion"]):
        ok = g[g["converged"] == 1]
        rows.append(
            {
                "D_size": ds_,
                "D_cohesion": dc,
                "cases": len(g),
                "converged": len(ok),
                "N_F_mean": ok["N_F"].mean(),
                "N_F_std": ok["N_F"].std(ddof=1) if len(ok) > 1 else np.nan,
                "steps_median": g["steps"].median(),
                "steps_max": g["steps"].max(),
            }
        )
    return pd.DataFrame(rows)


def reading_effect(state_files: list[Path], *, edge_mean: str, tie_tol: float, min_size: int) -> pd.DataFrame:
    """N_F of every converged case under the run's reading, with the boundary rows left out
    of the node set (they still count in the mean stress and the number of grains), and
    under each edge reading of ``chains.EDGE_MEANS`` (analysis only, from the states)."""
    from ..analyse.chains import EDGE_MEANS

    model = {"edge_mean": edge_mean, "boundary_rows": "included", "stress": "sigma"}
    kw = dict(tie_tol=tie_tol, min_size=min_size)
    rows = []
    for path in state_files:
        st = open_state(path)
        if st.attrs.get("converged") != 1:
            continue
        row = {
            "D_size": float(st.attrs["D_size"]),
            "D_cohesion": float(st.attrs["D_cohesion"]),
            "seed": int(st.attrs["seed"]),
            "N_F": nf_under(st, model, **kw),
            "N_F_without_boundary_rows": nf_under(st, {**model, "boundary_rows": "excluded"}, **kw),
        }
        for reading in EDGE_MEANS:
            row[f"N_F_{reading}"] = nf_under(st, {**model, "edge_mean": reading}, **kw)
        rows.append(row)
    return pd.DataFrame(rows)


def paired_comparison(study: xr.Dataset, a: str, b: str, var: str = "N_F") -> pd.DataFrame:
    """Variant a against variant b on the same cases (same lattices and seeds): per
    (D_size, D_cohesion) the seed means and the mean and standard deviation of the paired
    difference a - b over seeds where both converged."""
    rows = []
    for ds_ in study["D_size"].values:
        for dc in study["D_cohesion"].values:
            sel = study.sel(D_size=ds_, D_cohesion=dc)
            ok = (sel["converged"].sel(variant=a) == 1) & (sel["converged"].sel(variant=b) == 1)
            if not bool(ok.any()):
                continue
            va, vb = (sel[var].sel(variant=v).where(ok).values for v in (a, b))
            diff = (va - vb)[np.isfinite(va - vb)]
            rows.append(
                {
                    "D_size": float(ds_),
                    "D_cohesion": float(dc),
                    "seeds": int(diff.size),
                    f"{var}_{a}": float(np.nanmean(va)),
                    f"{var}_{b}": float(np.nanmean(vb)),
                    "paired_diff_mean": float(diff.mean()),
                    "paired_diff_std": float(diff.std(ddof=1)) if diff.size > 1 else np.nan,
                }
            )
    return pd.DataFrame(rows)


def size_comparison(study: xr.Dataset, small: str, large: str, var: str = "N_F") -> pd.DataFrame:
    """Two sizes of the same sweep (different lattices, so not paired): per (D_size,
    D_cohesion) the seed means, their difference small - large, the seed standard deviations
    and the difference in units of the standard error of a difference of means."""
    rows = []
    for ds_ in study["D_size"].values:
        for dc in study["D_cohesion"].values:
            sel = study.sel(D_size=ds_, D_cohesion=dc)
            vals = {
                v: sel[var].sel(variant=v).where(sel["converged"].sel(variant=v) == 1).values
                for v in (small, large)
            }
            vals = {v: x[np.isfinite(x)] for v, x in vals.items()}
            if min(x.size for x in vals.values()) < 2:
                continue
            a, b = vals[small], vals[large]
            se = float(np.hypot(a.std(ddof=1) / np.sqrt(a.size), b.std(ddof=1) / np.sqrt(b.size)))
            rows.append(
                {
                    "D_size": float(ds_),
                    "D_cohesion": float(dc),
                    f"{var}_{small}": float(a.mean()),
                    f"{var}_{large}": float(b.mean()),
                    "difference": float(a.mean() - b.mean()),
                    f"std_{small}": float(a.std(ddof=1)),
                    f"std_{large}": float(b.std(ddof=1)),
                    "difference_in_se": float((a.mean() - b.mean()) / se) if se > 0 else np.nan,
                }
            )
    return pd.DataFrame(rows)


def markdown(df: pd.DataFrame, digits: int = 4) -> str:
    """A GitHub table of ``df`` (floats to ``digits`` significant digits)."""

    def cell(v) -> str:
        if isinstance(v, float | np.floating):
            return "—" if not np.isfinite(v) else f"{v:.{digits}g}"
        return str(v)

    lines = ["| " + " | ".join(df.columns) + " |", "|" + "---|" * len(df.columns)]
    lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in df.itertuples(index=False)]
    return "\n".join(lines) + "\n"


def _write(path: Path, text: str) -> None:
    write_text_atomic(text, path)


def wall_time(timing: dict) -> str:
    """The sentence for a sweep's wall time as ``benchmarks/timed_run.py`` recorded it."""
    steal = (
        f", while the host took {timing['cpu_steal_fraction']:.0%} of this virtual machine's CPU time "
        "for others (steal)."
        if "cpu_steal_fraction" in timing
        else "."
    )
    return (
        f"Wall time from empty results (`{timing['command']}`, {timing['jobs']} jobs, {timing['date']}, "
        f"project {timing.get('project_version', '?')}, `benchmarks/timed_run.py`): "
        f"**{timing['wall_seconds'] / 60:.1f} min**{steal}"
        + (f" {timing['note']}." if "note" in timing else "")
    )


def default_run(results: Path, out: Path, run_time: Path | None, stem: str = "default_run") -> None:
    """docs/results/<stem>.md and _cases.csv, the claims (with their robustness matrix) and
    the figures of a sweep."""
    with xr.open_dataset(results / "forcechains.nc") as ds:
        ds = ds.load()
    cases = case_table(ds)
    groups = group_table(cases)
    states = sorted((results / "cases").glob("*/state.nc"))
    first = open_state(states[0]).attrs
    reading = {k: ds.attrs.get(k) for k in ("edge_mean", "tie_tol", "min_chain_size")}
    effect = reading_effect(
        states,
        edge_mean=str(reading["edge_mean"]),
        tie_tol=float(reading["tie_tol"]),
        min_size=int(reading["min_chain_size"]),
    )
    effect_groups = effect.groupby(["D_size", "D_cohesion"]).mean().drop(columns="seed").reset_index()
    timing = json.loads(run_time.read_text()) if run_time and run_time.exists() else None
    protocol = {k.removeprefix("protocol_"): v for k, v in first.items() if k.startswith("protocol_")}
    lines = [
        f"# {stem.replace('_', ' ').capitalize()}: what it measured",
        "",
        f"Generated by `make docs` (`python -m forcechains.study.summary {stem.split('_')[0]}`) from",
        f"`results/forcechains.nc` (config hash {ds.attrs.get('config_hash')}, project "
        f"{ds.attrs.get('project_version')}, LAMMPS {ds.attrs.get('lammps_version')}). Do not edit.",
        "",
        f"- Model: indenter `{ds.attrs.get('indenter')}`, edges `{reading['edge_mean']}`, "
        f"tie_tol {reading['tie_tol']}, chains of at least {reading['min_chain_size']} nodes.",
        "- Protocol: " + ", ".join(f"{k} {v}" for k, v in sorted(protocol.items())) + ".",
        f"- Cases: {len(cases)} run, {int((cases['converged'] == 1).sum())} converged; LAMMPS steps "
        f"median {cases['steps'].median():.0f}, max {cases['steps'].max():.0f}; LAMMPS seconds in all "
        f"{cases['wall_seconds'].sum():.0f}; largest contact-force residual "
        f"{cases['contact_force_residual'].max():.3g} P a.",
    ]
    if timing:
        lines.append(f"- {wall_time(timing)}")
    lines += [
        "",
        "## N_F per group (mean and seed standard deviation over converged cases)",
        "",
        markdown(groups),
        "## What the boundary rows and the edge reading do to N_F",
        "",
        "Seed means. N_F: the run's reading; without boundary rows: the grains touching the wall",
        "or the plate left out of the node set (they still count in the mean stress and in the",
        "number of grains); N_F_<reading>: the same states under each edge reading (analysis only).",
        "",
        markdown(effect_groups),
        f"Per-case numbers: `{stem}_cases.csv`; claims: `claims.md`, under every analysis-only "
        "reading: `claims_matrix.md` (.csv); figures: `figures/`.",
        "",
    ]
    _write(out / f"{stem}.md", "\n".join(lines))
    _write(out / f"{stem}_cases.csv", cases.to_csv(index=False))
    for name in ("claims.md", "claims_matrix.md", "claims_matrix.csv"):
        shutil.copy(results / name, out / name)
    (out / "figures").mkdir(parents=True, exist_ok=True)
    for png in sorted((results / "figures").glob("fig*.png")):
        shutil.copy(png, out / "figures" / png.name)


def indenter_study(study_file: Path, out: Path) -> None:
    """docs/results/indenter.md and .csv: plate against point row on the same cases."""
    with xr.open_dataset(study_file) as st:
        st = st.load()
    table = paired_comparison(st, "plate", "points")
    text = "\n".join(
        [
            "# The plate against the point row (same lattices, same seeds)",
            "",
            "Generated by `make docs` (`python -m forcechains.study.summary indenter`) from",
            f"`{study_file}` (`config/indenter.yaml`). Do not edit. Paired difference = plate − points.",
            "",
            markdown(table),
        ]
    )
    _write(out / "indenter.md", text)
    _write(out / "indenter.csv", table.to_csv(index=False))


def size_study(small: Path, large: Path, out: Path) -> None:
    """docs/results/size_default.md and .csv: the default sweep at 40 x 40 (``small``, a
    forcechains.nc) against 50 x 50 (``large``), e.g. the variants of config/size_default.yaml."""
    from .dataset import combine_variants

    st = combine_variants([small, large], ["n1600", "n2500"], [1600, 2500])
    table = size_comparison(st, "n1600", "n2500")
    far = int((table["difference_in_se"].abs() > 2).sum())
    versions = [str(xr.open_dataset(p).attrs.get("project_version")) for p in (small, large)]
    text = "\n".join(
        [
            "# The default sweep at 40 x 40 against 50 x 50 discs (same seeds, other lattices)",
            "",
            "Generated by `make docs` (`python -m forcechains.study.summary size`) from",
            f"`{small}` (project {versions[0]}) and `{large}` (project {versions[1]}), the variants",
            "of `config/size_default.yaml`. Do not edit. difference = 1,600 − 2,500 discs;",
            "difference_in_se = difference / standard error of a difference of two 3-seed means.",
            "",
            f"Groups: {len(table)}; |difference| > 2 standard errors in {far}; largest |difference| "
            f"{table['difference'].abs().max():.3g}; mean difference {table['difference'].mean():.3g}.",
            "",
            markdown(table),
        ]
    )
    _write(out / "size_default.md", text)
    _write(out / "size_default.csv", table.to_csv(index=False))


def robustness_study(
    results: Path, run_time: Path | None, out: Path, name: str = "robustness", readings: bool = True
) -> None:
    """docs/results/robustness/: the claims in every variant of config/robustness.yaml (the
    choices that need their own simulations), each variant's N_F against the model's on the
    same cases, every case with its convergence, the run's wall time and the study figure;
    with ``readings``, also every claim under every reading (:func:`whole_matrix`, which
    reads the model variant's states)."""
    study_file = results / "study" / f"{name}.nc"
    with xr.open_dataset(study_file) as st:
        st = st.load()
    variants = [str(v) for v in st["variant"].values]
    base = variants[0]
    cases = pd.concat(
        [case_table(st.sel(variant=v).drop_vars("variant")).assign(variant=v) for v in variants],
        ignore_index=True,
    )
    cases = cases[["variant", *[c for c in cases.columns if c != "variant"]]]
    per_variant = (
        cases.groupby("variant", sort=False)
        .agg(
            cases=("converged", "size"),
            converged=("converged", "sum"),
            steps_median=("steps", "median"),
            steps_max=("steps", "max"),
            lammps_seconds=("wall_seconds", "sum"),
        )
        .reset_index()
    )
    paired = pd.concat(
        [
            paired_comparison(st, v, base).rename(columns={f"N_F_{v}": "N_F_variant"}).assign(variant=v)
            for v in variants[1:]
        ],
        ignore_index=True,
    )
    paired = paired[["variant", *[c for c in paired.columns if c != "variant"]]]
    timing = json.loads(run_time.read_text()) if run_time and run_time.exists() else None
    lines = [
        "# The claims under the choices that need their own simulations",
        "",
        f"Generated by `python -m forcechains.study.summary {name}` from `{study_file}` (project "
        f"{st.attrs.get('project_version')}, LAMMPS {st.attrs.get('lammps_version')}), the variants of",
        f"`config/{name}.yaml`. Do not edit. Verdicts per variant: `claims.md` (.csv).",
        "",
    ]
    if timing:
        lines += [wall_time(timing), ""]
    lines += [
        "## Cases per variant",
        "",
        markdown(per_variant),
        f"## N_F of each variant against `{base}` (same lattices and seeds)",
        "",
        f"paired_diff = variant − {base}, over the seeds where both converged.",
        "",
        markdown(paired),
        f"Per-case numbers: `cases.csv`, `paired.csv`; figure: `figures/study_{name}.png`.",
        "",
    ]
    out.mkdir(parents=True, exist_ok=True)
    _write(out / "robustness.md", "\n".join(lines))
    _write(out / "cases.csv", cases.to_csv(index=False))
    _write(out / "paired.csv", paired.to_csv(index=False))
    for suffix in ("md", "csv"):
        shutil.copy(results / "study" / f"{name}_claims.{suffix}", out / f"claims.{suffix}")
    if readings:
        whole_matrix(results / "variants" / base, st, base, out / "claims_matrix")
    (out / "figures").mkdir(parents=True, exist_ok=True)
    shutil.copy(results / "figures" / f"study_{name}.png", out / "figures" / f"study_{name}.png")


def whole_matrix(model: Path, study: xr.Dataset, base: str, out_stem: Path) -> pd.DataFrame:
    """<out_stem>.md and .csv: every claim under every reading in one table, the analysis-only
    readings (edge criterion x boundary rows x node stress) on the model variant's states
    and then each simulated variant, at the default config's levels of the claims' tests."""
    from ..config.build import default_config
    from . import matrix as mx

    levels = default_config()["analysis"]  # the schema's (and the default config's) levels
    alpha, margin = levels["claim_alpha"], levels["claim_margin"]
    states = sorted((model / "cases").glob("*/state.nc"))
    analysis = mx.sweep_matrix(model / "forcechains.nc", states, alpha=alpha, margin=margin)
    variants = mx.variant_matrix(study, alpha=alpha, margin=margin)
    table = pd.concat([analysis, variants[variants["reading"] != base]], ignore_index=True)
    intro = (
        f"{mx.INTRO}. Below them, each variant simulated on the same lattices and seeds (its own "
        f"states, read the model's way); `{base}` is the model"
    )
    text = mx.to_markdown(table, alpha, margin, str(model), "The claims under every reading tried", intro)
    _write(out_stem.with_suffix(".md"), text)
    _write(out_stem.with_suffix(".csv"), table.to_csv(index=False))
    return table


def recheck(cases_csv: Path, out: Path, alpha: float, margin: float) -> None:
    """The claims under the current rules from a committed per-case table (``*_cases.csv``):
    what a rule change does to a run's verdicts without its states. Claims that need a
    quantity the table lacks (fraction_tension; the amorphous reference of the order claims)
    say so."""
    cases = pd.read_csv(cases_csv)
    keep = [
        c
        for c in ("N_F", "converged", "psi6", "psi6_global", "g_first_min", "fraction_tension")
        if c in cases
    ]
    ds = cases.set_index(["D_size", "D_cohesion", "seed"])[keep].to_xarray()
    text = to_markdown(check(ds, alpha, margin), ds, alpha, margin)
    preface = (
        f"Recomputed by `python -m forcechains.study.summary recheck` from `{cases_csv.name}` (per-case N_F, "
        "psi6, convergence) under the claim rules of the current code. Do not edit.\n\n"
    )
    _write(out, preface + text)


def stages_study(results: Path, out: Path, name: str = "stages") -> None:
    """docs/results/stages/: what the unloaded stage and the held stop change (config/stages.yaml),
    each paired on the same lattices and seeds: the unloaded stage (model against load_at_t0)
    and the held stop (load_at_t0 against snapshot_stop), in N_F, steps and plate height."""
    study_file = results / "study" / f"{name}.nc"
    with xr.open_dataset(study_file) as st:
        st = st.load()
    lines = [
        "# The unloaded stage and the stop that holds, paired",
        "",
        f"Generated by `python -m forcechains.study.summary {name}` from `{study_file}` (project "
        f"{st.attrs.get('project_version')}), the variants of `config/{name}.yaml`. Do not edit.",
        "paired_diff = first − second over the seeds where both converged (mean and standard",
        "deviation over the 3 seeds).",
        "",
    ]
    tables = []
    for a, b, what in (
        ("model", "load_at_t0", "the unloaded stage (both with the held stop)"),
        ("load_at_t0", "snapshot_stop", "the held stop (both loaded at t = 0)"),
    ):
        for var in ("N_F", "steps", "y_indenter"):
            df = paired_comparison(st, a, b, var).assign(comparison=f"{a} - {b}", quantity=var)
            tables.append(df.rename(columns={f"{var}_{a}": "first", f"{var}_{b}": "second"}))
            lines += [
                f"## {var}: {what}, `{a}` − `{b}`",
                "",
                markdown(tables[-1].drop(columns=["comparison", "quantity"])),
            ]
    # converged is 1 / 0 on the cases and a fill value (-1) where the grid has no case
    converged = {str(v): int((st["converged"].sel(variant=v) == 1).sum()) for v in st["variant"].values}
    cases = {str(v): int((st["converged"].sel(variant=v) >= 0).sum()) for v in st["variant"].values}
    lines += [f"Converged cases per variant: {converged} of {cases}.", ""]
    out.mkdir(parents=True, exist_ok=True)
    _write(out / f"{name}.md", "\n".join(lines))
    _write(out / "paired.csv", pd.concat(tables, ignore_index=True).to_csv(index=False))


#: Subcommands: help and their path options with defaults.
COMMANDS = {
    "default": (
        "the default run: tables, claims, figures",
        {"results": "results", "time": "docs/results/default_run_time.json", "out": "docs/results"},
    ),
    "paper": (
        "the paper's study (config/paper.yaml): tables, claims, figures",
        {
            "results": "runs/paper/results",
            "time": "docs/results/paper/paper_run_time.json",
            "out": "docs/results/paper",
        },
    ),
    "recheck": (
        "the paper study's claims under the current rules, from its committed per-case table",
        {"cases": "docs/results/paper/paper_run_cases.csv", "out": "docs/results/paper/claims_recheck.md"},
    ),
    "stages": (
        "the unloaded stage and the held stop against the load at t = 0 and the snapshot stop",
        {"results": "results", "out": "docs/results/stages"},
    ),
    "indenter": (
        "the plate against the point row",
        {"study": "results/study/indenter.nc", "out": "docs/results"},
    ),
    "robustness": (
        "the claims in every variant of config/robustness.yaml",
        {
            "results": "results",
            "time": "docs/results/robustness/run_time.json",
            "out": "docs/results/robustness",
        },
    ),
    "size": (
        "the default sweep at 40 x 40 against 50 x 50",
        {
            "small": "results/variants/n1600/forcechains.nc",
            "large": "results/variants/n2500/forcechains.nc",
            "out": "docs/results",
        },
    ),
}


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(
        prog="python -m forcechains.study.summary", description=__doc__.splitlines()[0]
    )
    sub = ap.add_subparsers(dest="what", required=True)
    for name, (text, options) in COMMANDS.items():
        p = sub.add_parser(name, help=text)
        for option, default in options.items():
            p.add_argument(f"--{option}", type=Path, default=Path(default))
    args = ap.parse_args(argv)
    if args.what in ("default", "paper"):
        default_run(args.results, args.out, args.time, stem=f"{args.what}_run")
    elif args.what == "recheck":
        recheck(args.cases, args.out, alpha=0.05, margin=DEFAULT_MARGIN)
    elif args.what == "stages":
        stages_study(args.results, args.out)
    elif args.what == "indenter":
        indenter_study(args.study, args.out)
    elif args.what == "robustness":
        robustness_study(args.results, args.time, args.out)
    else:
        size_study(args.small, args.large, args.out)


if __name__ == "__main__":
    main()
