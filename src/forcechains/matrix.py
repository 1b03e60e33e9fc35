"""The robustness matrix: each of the paper's claims under every reading the paper leaves
open that changes only the analysis, from the same equilibrium states.

Readings (a reading = one value of each choice; the first is the model's, docs/model.md):
- edge criterion ``edge_mean``: magnitude, signed, repulsive (``chains.EDGE_MEANS``);
- the boundary rows (grains touching the wall or the plate) in the node set, or left out
  (they still count in the mean stress and the number of grains);
- the stress a node is judged by: sigma_yy = virial / (pi R^2), or the per-atom virial
  itself as LAMMPS prints it (``S_yy = sigma_yy pi R^2``, what the authors' script used).

For each reading N_F is recomputed for every converged case and the claims are checked
(``claims.check``) on the dataset with that N_F. Choices that need other simulations
(damping, delta_cohesion, indenter) enter through study configs, not here.

    .venv/bin/python -m forcechains.matrix --results results --out results/claims_matrix
"""

from __future__ import annotations

import argparse
import itertools
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from .atomic import write_text_atomic
from .chains import EDGE_MEANS, force_chains
from .claims import check
from .state import open_state

BOUNDARY = ("included", "excluded")
STRESS = ("sigma", "virial")


def boundary_rows(state: xr.Dataset) -> np.ndarray:
    """Ids of the grains touching the bottom wall or the indenter (y < R or y_I - y < R)."""
    y, R = state["y"].values, state["radius"].values
    touching = (y < R) | (float(state.attrs["y_indenter"]) - y < R)
    return state["id"].values[touching]


def readings() -> list[dict]:
    """Every combination of the analysis-only choices, the model's reading first."""
    return [
        {"edge_mean": e, "boundary_rows": b, "stress": s}
        for e, b, s in itertools.product(EDGE_MEANS, BOUNDARY, STRESS)
    ]


def label(reading: dict) -> str:
    return f"{reading['edge_mean']}, boundary {reading['boundary_rows']}, {reading['stress']}"


def nf_under(state: xr.Dataset, reading: dict, *, min_size: int, tie_tol: float) -> float:
    """N_F of one equilibrium state under ``reading``."""
    stress = state["sigma_yy"].values
    if reading["stress"] == "virial":
        stress = stress * np.pi * state["radius"].values ** 2
    exclude = boundary_rows(state) if reading["boundary_rows"] == "excluded" else None
    return force_chains(
        state["id"].values,
        stress,
        state["pair_i"].values,
        state["pair_j"].values,
        state["force"].values,
        min_size=min_size,
        tie_tol=tie_tol,
        edge_mean=reading["edge_mean"],
        exclude=exclude,
    ).N_F


def matrix(
    dataset: xr.Dataset,
    state_files: list[Path],
    *,
    alpha: float,
    margin: float,
    min_size: int,
    tie_tol: float,
) -> pd.DataFrame:
    """One row per (claim, reading): verdict and numbers."""
    states = [open_state(p) for p in state_files]
    states = [s for s in states if s.attrs.get("converged") == 1]
    rows = []
    for reading in readings():
        ds = dataset.copy(deep=True)
        nf = ds["N_F"].where(ds["converged"] != 1)  # the converged values are all recomputed
        for st in states:
            where = dict(D_size=st.attrs["D_size"], D_cohesion=st.attrs["D_cohesion"], seed=st.attrs["seed"])
            nf.loc[where] = nf_under(st, reading, min_size=min_size, tie_tol=tie_tol)
        ds["N_F"] = nf
        for c in check(ds, alpha, margin):
            rows.append(
                {"claim": c.name, "statement": c.statement, "reading": label(reading), **reading}
                | {"verdict": c.verdict, "tests": c.tests, "numbers": c.numbers}
            )
    return pd.DataFrame(rows)


def variant_matrix(study: xr.Dataset, *, alpha: float, margin: float) -> pd.DataFrame:
    """One row per (claim, variant) of a study (``results/study/<name>.nc``): the claims
    checked on each variant's own simulations (for the choices that need them: damping,
    delta_cohesion, indenter)."""
    rows = []
    for v in study["variant"].values:
        ds = study.sel(variant=v).drop_vars(["variant", "n_grains"], errors="ignore")
        for c in check(ds, alpha, margin):
            rows.append(
                {"claim": c.name, "statement": c.statement, "reading": str(v)}
                | {"verdict": c.verdict, "tests": c.tests, "numbers": c.numbers}
            )
    return pd.DataFrame(rows)


INTRO = (
    "Same equilibrium states, N_F recomputed per reading; claims tested as in `claims.md`. A reading: "
    "the edge criterion (magnitude = the model, signed, repulsive), the boundary rows in the node set "
    "or excluded, the node stress sigma_yy (virial / pi R^2, the model) or the per-atom virial. The "
    "first row is the model's reading"
)
VARIANT_INTRO = (
    "Each row is a variant of the study config, simulated on the same lattices and seeds; claims "
    "tested as in `claims.md`. The first row is the model's reading"
)


def to_markdown(
    table: pd.DataFrame,
    alpha: float,
    margin: float,
    source: str,
    title: str = "The claims under every analysis-only reading",
    intro: str = INTRO,
) -> str:
    """Readings as rows, claims as columns, verdicts in the cells; the last row says which
    claims keep their verdict under every reading."""
    claims = list(dict.fromkeys(table["claim"]))
    cols = list(dict.fromkeys(table["reading"]))
    wide = table.pivot(index="reading", columns="claim", values="verdict").loc[cols, claims]
    statements = dict(zip(table["claim"], table["statement"], strict=False))
    lines = [
        f"# {title}",
        "",
        f"Generated by `python -m forcechains.matrix` from `{source}`. {intro} (alpha {alpha:g}, margin "
        f"±{margin:g}); the numbers of every cell are in the CSV of the same name.",
        "",
        "Claims: " + "; ".join(f"**{c}**: {statements[c]}".replace("|", "\\|") for c in claims) + ".",
        "",
        "| reading | " + " | ".join(claims) + " |",
        "|---|" + "---|" * len(claims),
    ]
    for r in cols:
        lines.append(f"| {r} | " + " | ".join(str(wide.loc[r, c]) for c in claims) + " |")
    same = ["yes" if wide[c].nunique() == 1 else "**no**" for c in claims]
    lines.append("| *same verdict under every reading* | " + " | ".join(same) + " |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(prog="python -m forcechains.matrix", description=__doc__.splitlines()[0])
    ap.add_argument("--results", type=Path, default=Path("results"))
    ap.add_argument(
        "--out", type=Path, default=Path("results/claims_matrix"), help="stem of the .md and .csv"
    )
    ap.add_argument("--alpha", type=float, default=0.05)
    ap.add_argument("--margin", type=float, default=0.02)
    ap.add_argument("--study", type=Path, help="a study dataset: the claims per variant instead")
    args = ap.parse_args(argv)
    if args.study:
        write_study(args.study, args.out, alpha=args.alpha, margin=args.margin)
        return
    write(
        args.results / "forcechains.nc",
        sorted((args.results / "cases").glob("*/state.nc")),
        args.out,
        alpha=args.alpha,
        margin=args.margin,
    )


def sweep_matrix(dataset_file: Path, state_files: list[Path], *, alpha: float, margin: float) -> pd.DataFrame:
    """:func:`matrix` of a sweep's dataset file and states, its chain settings from the dataset."""
    with xr.open_dataset(dataset_file) as ds:
        ds = ds.load()
    return matrix(
        ds,
        state_files,
        alpha=alpha,
        margin=margin,
        min_size=int(ds.attrs.get("min_chain_size", 4)),
        tie_tol=float(ds.attrs.get("tie_tol", 1e-3)),
    )


def write(
    dataset_file: Path, state_files: list[Path], out_stem: Path, *, alpha: float, margin: float
) -> pd.DataFrame:
    """claims_matrix.md and .csv beside ``out_stem`` from a sweep's dataset and states."""
    table = sweep_matrix(dataset_file, state_files, alpha=alpha, margin=margin)
    out_stem = Path(out_stem)
    write_text_atomic(to_markdown(table, alpha, margin, str(dataset_file)), out_stem.with_suffix(".md"))
    write_text_atomic(table.to_csv(index=False), out_stem.with_suffix(".csv"))
    return table


def write_study(study_file: Path, out_stem: Path, *, alpha: float, margin: float) -> pd.DataFrame:
    """<out_stem>.md and .csv: the claims of every variant of a study."""
    with xr.open_dataset(study_file) as ds:
        table = variant_matrix(ds.load(), alpha=alpha, margin=margin)
    out_stem = Path(out_stem)
    text = to_markdown(table, alpha, margin, str(study_file), "The claims in every variant", VARIANT_INTRO)
    write_text_atomic(text, out_stem.with_suffix(".md"))
    write_text_atomic(table.to_csv(index=False), out_stem.with_suffix(".csv"))
    return table


if __name__ == "__main__":
    main()
