"""The robustness matrix: each of the paper's claims under every reading the paper leaves
open that changes only the analysis, from the same equilibrium states.

Readings (a reading = one value of each choice; the first is the model's, docs/model.md):
- edge criterion ``edge_mean``: magnitude, signed, repulsive (``chains.EDGE_MEANS``);
- the boundary rows (grains touching the wall or the plate) in the node set, or left out
  (they still count in the mean stress and the number of grains);
- the stress a node is judged by: sigma_yy = virial / (pi R^2), or the per-atom virial
  itself as LAMMPS prints it (``S_yy = sigma_yy pi R^2``, what the authors' script used).

Every combination of these three (12 readings, ``readings``), then more readings, each on
the model's reading (``MORE_READINGS``; the full product with the three below, 96 readings,
would repeat the same few contrasts):
- the stress split of a grain-grain pair: ½–½ (the model, LAMMPS' per-atom virial) or the
  branch-vector split R_i / (R_i + R_j) (``stress.SPLITS``, recomputed from the state);
- the node threshold: s > 1 (the model) or compressive stress at or above its 60th
  percentile (the authors' 2021 prototype; ``chains.NODE_THRESHOLDS``);
- the component cut: fewer than 4 nodes removed (the model, and the prototype notebook's
  <= 3) or <= 25 removed (the prototype's script, ``min_size`` 26);
- the pair rows of the edge mean: the pairs with a nonzero force (the model) or every
  grain pair within 1.1 r_rep, zero forces included (the prototype's pair dump,
  ``prototype_rows``);
- the prototype's chain reading (its node threshold and its cut together), and the
  prototype's script as far as these states allow (that, with its node stress, the virial,
  and its pair rows; the states keep the plate, boundary contacts in full, the ½–½ split).

For each reading N_F is recomputed for every converged case and the claims are checked
(``claims.check``) on the dataset with that N_F. Choices that need other simulations
(damping, delta_cohesion, indenter) enter through study configs, not here.

    .venv/bin/python -m forcechains.study.matrix --results results --out results/claims_matrix
"""

from __future__ import annotations

import argparse
import itertools
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

from ..analyse.chains import EDGE_MEANS, force_chains
from ..analyse.periodic import minimum_image
from ..analyse.state import open_state
from ..analyse.stress import resplit_sigma_yy
from ..infra.atomic import write_text_atomic
from .claims import check

BOUNDARY = ("included", "excluded")
STRESS = ("sigma", "virial")
#: PAIR_ROWS: the pair rows of the edge population; the first is the model's.
PAIR_ROWS = ("nonzero", "prototype")
#: The prototype's component cut (components of <= 25 nodes removed).
PROTOTYPE_MIN_SIZE = 26
#: The prototype's pair table ends at 1.1 r_rep; its pair dump lists every pair within it.
PROTOTYPE_CUTOFF = 1.1
#: The model's values of the choices beyond the first three (min_size None: the sweep's own
#: ``analysis.min_chain_size``, 4 by default).
MODEL = {"split": "half", "node_threshold": "mean", "min_size": None, "pair_rows": "nonzero"}
_PROTOTYPE_CHAINS = {"node_threshold": "percentile60", "min_size": PROTOTYPE_MIN_SIZE}
#: More readings, each on the model's reading (module docstring).
MORE_READINGS = (
    {"split": "branch"},
    {"node_threshold": "percentile60"},
    {"min_size": PROTOTYPE_MIN_SIZE},
    {"pair_rows": "prototype"},
    _PROTOTYPE_CHAINS,
    {"stress": "virial", **_PROTOTYPE_CHAINS, "pair_rows": "prototype"},
)


def boundary_rows(state: xr.Dataset) -> np.ndarray:
    """Ids of the grains touching the bottom wall or the indenter (y < R or y_I - y < R)."""
    y, R = state["y"].values, state["radius"].values
    touching = (y < R) | (float(state.attrs["y_indenter"]) - y < R)
    return state["id"].values[touching]


def readings() -> list[dict]:
    """Every combination of the first three analysis-only choices (edge criterion, boundary
    rows, node stress), the model's reading first."""
    return [
        {"edge_mean": e, "boundary_rows": b, "stress": s}
        for e, b, s in itertools.product(EDGE_MEANS, BOUNDARY, STRESS)
    ]


def all_readings() -> list[dict]:
    """The readings of the matrix: ``readings`` (the model's first), then MORE_READINGS, each
    on the model's reading."""
    first = readings()
    return first + [first[0] | more for more in MORE_READINGS]


def label(reading: dict) -> str:
    text = f"{reading['edge_mean']}, boundary {reading['boundary_rows']}, {reading['stress']}"
    more = []
    if reading.get("split", "half") != "half":
        more.append(f"{reading['split']} split")
    if reading.get("node_threshold", "mean") != "mean":
        more.append("nodes at or above the 60th percentile")
    if reading.get("min_size") is not None:
        more.append(f"components of <= {reading['min_size'] - 1} removed")
    if reading.get("pair_rows", "nonzero") != "nonzero":
        more.append(f"pair rows within {PROTOTYPE_CUTOFF:g} r_rep")
    return ", ".join([text, *more])


def pairs_within(x: np.ndarray, y: np.ndarray, radius: np.ndarray, Lx: float, factor: float):
    """Row indices (a, b), each pair once, of the grains whose centre distance (minimum image
    in x) is below factor (R_a + R_b)."""
    x, y, radius = (np.asarray(v, dtype=float) for v in (x, y, radius))
    order = np.argsort(y, kind="stable")
    ys = y[order]
    n = len(ys)
    reach = factor * 2 * (radius.max() if n else 0.0)
    counts = np.searchsorted(ys, ys + reach, side="right") - np.arange(1, n + 1)
    first = np.repeat(np.arange(n), counts)
    start = np.repeat(np.cumsum(counts) - counts, counts)
    a, b = order[first], order[first + 1 + np.arange(counts.sum()) - start]
    r = np.hypot(minimum_image(x[a] - x[b], Lx), y[a] - y[b])
    close = r < factor * (radius[a] + radius[b])
    return a[close], b[close]


def prototype_rows(state: xr.Dataset, cutoff: float = PROTOTYPE_CUTOFF):
    """(pair_i, pair_j, force): the state's pairs, then every other grain pair within
    ``cutoff`` r_rep with force 0, the rows of the prototype's pair dump (its table reaches
    1.1 r_rep and ``compute pair/local`` lists every pair within a style's cutoff)."""
    ids = state["id"].values
    pi, pj, force = (state[v].values for v in ("pair_i", "pair_j", "force"))
    a, b = pairs_within(
        state["x"].values, state["y"].values, state["radius"].values, float(state.attrs["Lx"]), cutoff
    )
    base = int(ids.max()) + 1 if ids.size else 1

    def key(p, q):
        return np.minimum(p, q).astype(np.int64) * base + np.maximum(p, q)

    new = ~np.isin(key(ids[a], ids[b]), key(pi, pj))
    zeros = np.zeros(int(new.sum()))
    return np.r_[pi, ids[a][new]], np.r_[pj, ids[b][new]], np.r_[force, zeros]


def nf_under(state: xr.Dataset, reading: dict, *, min_size: int, tie_tol: float) -> float:
    """N_F of one equilibrium state under ``reading`` (choices it does not name: MODEL's;
    ``min_size`` unless the reading names its own)."""
    r = MODEL | reading
    stress = state["sigma_yy"].values
    if r["split"] != "half":
        stress = resplit_sigma_yy(
            *(state[v].values for v in ("id", "radius", "x", "y", "sigma_yy", "pair_i", "pair_j", "force")),
            float(state.attrs["Lx"]),
            r["split"],
        )
    if reading["stress"] == "virial":
        stress = stress * np.pi * state["radius"].values ** 2
    exclude = boundary_rows(state) if reading["boundary_rows"] == "excluded" else None
    if r["pair_rows"] == "prototype":
        pair_i, pair_j, force = prototype_rows(state)
    else:
        pair_i, pair_j, force = (state[v].values for v in ("pair_i", "pair_j", "force"))
    return force_chains(
        state["id"].values,
        stress,
        pair_i,
        pair_j,
        force,
        min_size=min_size if r["min_size"] is None else r["min_size"],
        tie_tol=tie_tol,
        edge_mean=reading["edge_mean"],
        exclude=exclude,
        node_threshold=r["node_threshold"],
        pair_rows="all" if r["pair_rows"] == "prototype" else "nonzero",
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
    for reading in all_readings():
        ds = dataset.copy(deep=True)
        nf = ds["N_F"].where(ds["converged"] != 1)  # the converged values are all recomputed
        for st in states:
            where = dict(D_size=st.attrs["D_size"], D_cohesion=st.attrs["D_cohesion"], seed=st.attrs["seed"])
            nf.loc[where] = nf_under(st, reading, min_size=min_size, tie_tol=tie_tol)
        ds["N_F"] = nf
        for c in check(ds, alpha, margin):
            rows.append(
                {"claim": c.name, "statement": c.statement, "reading": label(reading)}
                | MODEL
                | {"min_size": min_size}
                | reading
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
    "or excluded, the node stress sigma_yy (virial / pi R^2, the model) or the per-atom virial; then, "
    "each on the model's reading, the branch-vector stress split R_i / (R_i + R_j) instead of ½–½, "
    "nodes at or above the 60th percentile of compressive stress instead of s > 1, components of "
    "<= 25 nodes removed instead of < 4, the edge mean over every pair within 1.1 r_rep (zero forces "
    "included) instead of the nonzero forces, the prototype's node threshold and cut together, and "
    "the prototype's script (those two, the virial, its pair rows). The first row is the model's "
    "reading"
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
        f"Generated by `python -m forcechains.study.matrix` from `{source}`. {intro} "
        f"(alpha {alpha:g}, margin "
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
    ap = argparse.ArgumentParser(
        prog="python -m forcechains.study.matrix", description=__doc__.splitlines()[0]
    )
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
    from ..config.axes import at_default

    with xr.open_dataset(dataset_file) as ds:
        ds = at_default(ds.load())  # the states are those at every default (report.smk)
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
