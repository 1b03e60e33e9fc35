"""The tables the docs/results summaries are made of (``forcechains.study.summary``): per case,
per group of seeds, a chain reading's effect, paired and unpaired comparisons of two variants,
Markdown, and the wall time of a run.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from ..analyse.readings import label
from ..infra.atomic import write_text_atomic

#: Per-case columns of the case table (dataset variables).
CASE_COLUMNS = (
    "N_F",
    "converged",
    "steps",
    "settle_steps",
    "front_steps",
    "wall_seconds",
    "contact_force_residual",
    "max_grain_speed",
    "wall_residual",
    "indenter_residual",
    "y_indenter",
    "psi6",
    "psi6_global",
    "g_first_min",
    "contact_number",
    "rattler_fraction",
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
    deviation over converged cases, LAMMPS steps (median, max) and their phases' medians: the
    unloaded stage, the compaction until the front reaches the wall (``front_steps`` less the
    unloaded stage) and the approach to the stop (``steps - front_steps``)."""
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
                **_phases(g),
            }
        )
    return pd.DataFrame(rows)


def _phases(g: pd.DataFrame) -> dict[str, float]:
    """Median steps of each phase of a group's runs (NaN where the dataset has no phases)."""
    if "front_steps" not in g or "settle_steps" not in g:
        return {}
    settle = g["settle_steps"].fillna(0)
    return {
        "settle_median": settle.median(),
        "front_median": (g["front_steps"] - settle).median(),
        "approach_median": (g["steps"] - g["front_steps"]).median(),
    }


def reading_effect(ds: xr.Dataset) -> pd.DataFrame:
    """N_F of every converged case under the run's reading, with the boundary rows left out
    of the node set (they still count in the mean stress and the number of grains), and
    under each edge reading of ``chains.EDGE_MEANS``: read from the dataset's N_F_reading
    (the chains step evaluated them, ``analyse.observables``), at each extra axis' default."""
    from ..analyse.chains import EDGE_MEANS
    from .axis_select import at_default

    ds = at_default(ds)
    model = {"edge_mean": str(ds.attrs["edge_mean"]), "boundary_rows": "included", "stress": "sigma"}
    columns = {"N_F": model, "N_F_without_boundary_rows": {**model, "boundary_rows": "excluded"}}
    columns |= {f"N_F_{e}": {**model, "edge_mean": e} for e in EDGE_MEANS}
    table = xr.Dataset(
        {name: ds["N_F_reading"].sel(reading=label(r), drop=True) for name, r in columns.items()}
    )
    df = table.where(ds["converged"] == 1).to_dataframe().reset_index().dropna(subset=["N_F"])
    df["seed"] = df["seed"].astype(int)
    return df[["D_size", "D_cohesion", "seed", *columns]].reset_index(drop=True)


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


def write_output(path: Path | str, text: str) -> None:
    write_text_atomic(text, Path(path))


def paths(value) -> list[Path]:
    """A named input or output of a summary (one path or a list) as a list of paths."""
    return [Path(p) for p in (value if isinstance(value, list | tuple) else [value])]


def require(inputs: Mapping, what: str) -> None:
    """Refuse to write the ``what`` summary unless every one of its ``inputs`` exists,
    naming each missing file (the docs target, ``snakemake ... docs``, makes them)."""
    missing = [str(p) for v in inputs.values() for p in paths(v) if not p.exists()]
    if missing:
        raise FileNotFoundError(
            f"the {what} summary reads files that are missing: {', '.join(missing)} "
            "(the config's own run writes them: snakemake --configfile <config> docs)"
        )


def wall_time(timing: dict) -> str:
    """The sentence for a sweep's wall time as the ``timed_run`` benchmark recorded it."""
    steal = (
        f", while the host took {timing['cpu_steal_fraction']:.0%} of this virtual machine's CPU time "
        "for others (steal)."
        if "cpu_steal_fraction" in timing
        else "."
    )
    return (
        f"Wall time from empty results (`{timing['command']}`, {timing['jobs']} jobs, {timing['date']}, "
        f"project {timing.get('project_version', '?')}, `python -m forcechains.bench timed_run`): "
        f"**{timing['wall_seconds'] / 60:.1f} min**{steal}"
        + (f" {timing['note']}." if "note" in timing else "")
    )
