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
  and its pair rows; the states keep the plate, boundary contacts in full, the ½–½ split);
- another definition of the chains: Peters et al. (2005), principal stresses and their
  alignment with branch vectors (``analyse.peters``), at three tolerance angles
  (``readings.PETERS_TOLERANCES``). The markdown ends with the verdicts under each definition
  (:func:`definitions_section`).

For each reading N_F of every converged case is read from the dataset (``N_F_reading``, which
the chains step evaluates per case: ``readings``, ``observables``) and the claims are checked
(``claims.check``) on the dataset with that N_F. Choices that need other simulations
(damping, delta_cohesion, indenter) enter through study configs, not here.

    .venv/bin/python -m forcechains.study.matrix --results results --out results/claims_matrix
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd
import xarray as xr

from ..analyse.readings import MODEL, PETERS_TOLERANCES, all_readings, compared_definitions, label
from ..infra.atomic import write_text_atomic
from .claims import check


def under_reading(dataset: xr.Dataset, reading: dict) -> xr.DataArray:
    """N_F of every case under ``reading``, read from the dataset's ``N_F_reading`` (the
    chains step evaluated every reading per case, ``observables``); a case that did not
    converge keeps its N_F (the claims leave it out)."""
    if "N_F_reading" not in dataset:
        raise KeyError("the dataset has no N_F_reading (made before the chains step evaluated every reading)")
    nf = dataset["N_F_reading"].sel(reading=label(reading), drop=True)
    return nf.where(dataset["converged"] == 1, dataset["N_F"])


def matrix(dataset: xr.Dataset, *, alpha: float, margin: float, min_size: int) -> pd.DataFrame:
    """One row per (claim, reading): verdict and numbers."""
    rows = []
    for reading in all_readings():
        ds = dataset.copy(deep=True)
        ds["N_F"] = under_reading(dataset, reading).transpose(*dataset["N_F"].dims)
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
    "Same equilibrium states, N_F under each reading (evaluated per case by the chains step); "
    "claims tested as in `claims.md`. A reading: "
    "the edge criterion (magnitude = the model, signed, repulsive), the boundary rows in the node set "
    "or excluded, the node stress sigma_yy (virial / pi R^2, the model) or the per-atom virial; then, "
    "each on the model's reading, the branch-vector stress split R_i / (R_i + R_j) instead of ½–½, "
    "nodes at or above the 60th percentile of compressive stress instead of s > 1, components of "
    "<= 25 nodes removed instead of < 4, the edge mean over every pair within 1.1 r_rep (zero forces "
    "included) instead of the nonzero forces, the prototype's node threshold and cut together, and "
    "the prototype's script (those two, the virial, its pair rows); last, the chains of Peters et al. "
    f"(2005) at tolerance angles of {', '.join(f'{t:g}' for t in PETERS_TOLERANCES)} degrees. "
    "The first row is the model's reading"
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
        f"(alpha {alpha:g}, margin ±{margin:g}); the numbers of every cell are in the CSV of the same name.",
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
    lines += definitions_section(wide, claims)
    return "\n".join(lines) + "\n"


#: The claims about N_F: the ones a definition of the chains can change.
N_F_CLAIMS = ("zero", "rise", "plateau", "decrease", "cohesion")


def definitions_section(wide: pd.DataFrame, claims: list[str]) -> list[str]:
    """The verdicts of the N_F claims under each chain definition
    (``readings.compared_definitions``) present among ``wide``'s readings, as lines of a
    markdown section; none if fewer than two are."""
    names = {name: label(r) for name, r in compared_definitions().items() if label(r) in wide.index}
    claims = [c for c in claims if c in N_F_CLAIMS]
    if len(names) < 2:
        return []
    lines = [
        "",
        "## Under each force-chain definition",
        "",
        "The rows above for the paper's stated reading, the authors' prototype (nodes at or above the "
        "60th percentile, components of <= 25 nodes removed) and the chains of Peters et al. (2005) "
        'at three tolerance angles (docs/model.md, "Peters chains"): the claims about N_F.',
        "",
        "| definition | " + " | ".join(claims) + " |",
        "|---|" + "---|" * len(claims),
    ]
    for name, lab in names.items():
        lines.append(f"| {name} | " + " | ".join(str(wide.loc[lab, c]) for c in claims) + " |")
    return lines


def parser() -> argparse.ArgumentParser:
    """The command line of ``python -m forcechains.study.matrix`` (docs/cli.md lists it)."""
    ap = argparse.ArgumentParser(
        prog="python -m forcechains.study.matrix", description=" ".join(__doc__.split("\n\n")[0].split())
    )
    ap.add_argument("--results", type=Path, default=Path("results"), help="the run's results folder")
    ap.add_argument(
        "--out", type=Path, default=Path("results/claims_matrix"), help="stem of the .md and .csv"
    )
    ap.add_argument("--alpha", type=float, help="test level (default: the schema's analysis.claim_alpha)")
    ap.add_argument("--margin", type=float, help="equivalence margin (default: analysis.claim_margin's)")
    ap.add_argument("--study", type=Path, help="a study dataset: the claims per variant instead")
    return ap


def main(argv: list[str] | None = None) -> None:
    args = parser().parse_args(argv)
    from ..config.build import default_config

    levels = default_config()["analysis"]
    args.alpha = levels["claim_alpha"] if args.alpha is None else args.alpha
    args.margin = levels["claim_margin"] if args.margin is None else args.margin
    if args.study:
        write_study(args.study, args.out, alpha=args.alpha, margin=args.margin)
        return
    write(args.results / "forcechains.nc", args.out, alpha=args.alpha, margin=args.margin)


def sweep_matrix(dataset_file: Path, *, alpha: float, margin: float) -> pd.DataFrame:
    """:func:`matrix` of a sweep's dataset file at every extra axis' default, its chain
    settings from the dataset."""
    from .axis_select import at_default

    with xr.open_dataset(dataset_file) as ds:
        ds = at_default(ds.load())
    return matrix(ds, alpha=alpha, margin=margin, min_size=int(ds.attrs["min_chain_size"]))


def write(dataset_file: Path, out_stem: Path, *, alpha: float, margin: float) -> pd.DataFrame:
    """claims_matrix.md and .csv beside ``out_stem`` from a sweep's dataset."""
    table = sweep_matrix(dataset_file, alpha=alpha, margin=margin)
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
