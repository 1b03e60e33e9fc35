"""The results layout (``config.layout``) is the one the README and docs/operations.md describe:
every documented path is what the layout makes, and each summary reads and writes exactly the
files of its kind."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from forcechains.config import build, layout

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()
OPERATIONS = (ROOT / "docs" / "operations.md").read_text()


def documented(text: str) -> set[str]:
    """Every ``results/...`` path a page quotes in backticks."""
    return set(re.findall(r"`(results/[^`\s]*)`", text))


def test_the_readmes_outputs_are_where_the_layout_puts_them():
    """'What a run produces': the case directories, the dataset, the figures, the claims and
    their matrix, a summary's directory; placeholders <case>, <stem> as the layout spells them."""
    paths = documented(README)
    assert {
        layout.case_dir("", "<case>") + "/",
        layout.dataset(),
        str(Path(layout.figure("x")).parent) + "/",
        layout.claims(),
        layout.claims_matrix("md"),
        layout.docs_dir("<stem>") + "/",
    } <= paths
    assert layout.figure("fig4_1") == "results/figures/fig4_1.png" and layout.figure("a", "pdf").endswith(
        "/a.pdf"
    )


def test_the_operations_pages_paths_are_where_the_layout_puts_them():
    """A case's directory by its name's pattern, a study's variants and their references, the
    reference's cases and dataset, a study's dataset and figure, the checkpoints of a case."""
    paths = documented(OPERATIONS)
    variant = layout.variant_dir("<name>")
    made = {
        layout.case_dir("", "Dsize<D>_Dcoh<C>_seed<S>") + "/",
        "results/" + variant,
        "results/" + variant + "reference/",
        layout.cases_dir("reference/") + "/",
        layout.dataset("reference/"),
        layout.dataset(),
        layout.study_dataset("<name>"),
        layout.study_figure("<name>"),
        layout.checkpoints("", "<case>") + "/",
        str(Path(layout.figure("x")).parent) + "/",
        layout.claims(),
        layout.claims_matrix("md"),
        layout.docs_dir("<stem>") + "/",
    }
    assert made <= paths, made - paths
    assert variant == "variants/<name>/" and layout.case_dir("v/", "c") == "results/v/cases/c"


def test_every_file_of_a_sweep_or_study_has_one_place():
    """Per-case files under the case directory; claims' CSV beside their Markdown; a study's
    claims beside its dataset; the speed tables under results/benchmarks; the plugin's build."""
    assert layout.case_file("variants/a/", "c", "state.nc") == "results/variants/a/cases/c/state.nc"
    assert layout.claims_matrix("csv") == "results/claims_matrix.csv"
    assert layout.study_claims("s", "md") == "results/study/s_claims.md"
    assert layout.study_claims("s", "csv") == "results/study/s_claims.csv"
    assert layout.study_figure("s", "pdf") == "results/figures/study_s.pdf"
    assert layout.benchmark("speed_vs_error.csv") == "results/benchmarks/speed_vs_error.csv"
    assert layout.PAIR_PLUGIN == "results/engine/pair_plugin"
    assert layout.PAIR_PLUGIN_LOG == "logs/engine/pair_plugin.log"
    assert layout.CASE_NAME.format(D_size=1.0, D_cohesion=0.0, seed=3, axes="") == "Dsize1.0_Dcoh0.0_seed3"


def under(stem: str, names: dict) -> dict:
    """``names`` (a file name or a list of them) inside the summary's directory of ``stem``."""
    at = f"results/docs/{stem}/"
    return {k: [at + n for n in v] if isinstance(v, list) else at + v for k, v in names.items()}


def study(kind: str, **docs) -> dict:
    """A validated study config whose summary is ``kind``, with the variants it compares."""
    names = layout.SUMMARY_VARIANTS[kind] or ("small", "large")
    return build.default_config(
        study={"name": "s", "x": "variant"},
        variants=dict.fromkeys(names, {}),
        docs={"summary": kind, "stem": "st", **docs},
    )


def test_the_sweep_summary_reads_the_sweeps_results_and_writes_its_tables():
    """summary sweep: the dataset, claims, both claim matrices and the figures drawn (and the
    wall-time record when given); it writes its page, the cases' table, copies of the claims and
    matrices and a PNG of each figure, in results/docs/<stem>/."""
    config = build.default_config(docs={"stem": "st"})
    reads = layout.summary_inputs(config, ["f1", "f2"], run_time="t.json")
    assert reads == {
        "dataset": "results/forcechains.nc",
        "claims": "results/claims.md",
        "matrix_md": "results/claims_matrix.md",
        "matrix_csv": "results/claims_matrix.csv",
        "figures": ["results/figures/f1.png", "results/figures/f2.png"],
        "run_time": "t.json",
    }
    assert "run_time" not in layout.summary_inputs(config, [])
    assert layout.summary_outputs(config, ["f1"]) == under(
        "st",
        {
            "md": "st.md",
            "cases": "st_cases.csv",
            "claims": "claims.md",
            "matrix_md": "claims_matrix.md",
            "matrix_csv": "claims_matrix.csv",
            "figures": ["figures/f1.png"],
        },
    )


@pytest.mark.parametrize(
    "kind, reads, writes",
    [
        ("indenter", {"study": "results/study/s.nc"}, {"md": "st.md", "csv": "st.csv"}),
        ("stages", {"study": "results/study/s.nc"}, {"md": "st.md", "paired": "paired.csv"}),
        (
            "size",
            {
                "small": "results/variants/small/forcechains.nc",
                "large": "results/variants/large/forcechains.nc",
            },
            {"md": "st.md", "csv": "st.csv"},
        ),
    ],
)
def test_a_study_summary_reads_its_studys_files_only(kind, reads, writes):
    """indenter, stages: the stacked study dataset; size: the first two variants' datasets, in
    order; none of them takes the wall-time record (only a sweep's and robustness's do)."""
    config = study(kind)
    assert layout.summary_inputs(config, [], run_time="t.json") == reads
    assert layout.summary_outputs(config, []) == under("st", writes)


def test_the_robustness_summary_reads_the_study_and_its_model_variant():
    """robustness: the study dataset, its claims (md, csv), its figure, the first variant's
    dataset (the model), and the wall-time record; it writes its page and tables, copies of the
    claims and the figure."""
    config = build.default_config(
        study={"name": "r", "x": "variant"},
        variants={"model": {}, "other": {}},
        docs={"summary": "robustness", "stem": "rb"},
    )
    assert layout.summary_inputs(config, [], run_time="t.json") == {
        "study": "results/study/r.nc",
        "claims": "results/study/r_claims.md",
        "claims_csv": "results/study/r_claims.csv",
        "figure": "results/figures/study_r.png",
        "model": "results/variants/model/forcechains.nc",
        "run_time": "t.json",
    }
    assert layout.summary_outputs(config, []) == under(
        "rb",
        {
            "md": "rb.md",
            "cases": "cases.csv",
            "paired": "paired.csv",
            "claims": "claims.md",
            "claims_csv": "claims.csv",
            "matrix_md": "claims_matrix.md",
            "matrix_csv": "claims_matrix.csv",
            "figure": "figures/study_r.png",
        },
    )


def test_a_study_without_a_summary_reads_and_writes_nothing():
    """docs.summary auto on a study config is none: no inputs, no outputs; a config without a
    study has no study name."""
    config = build.default_config(study={"name": "s", "x": "variant"}, variants={"a": {}, "b": {}})
    assert layout.summary_kind(config) == "none"
    assert layout.summary_inputs(config, ["f"], run_time="t.json") == {}
    assert layout.summary_outputs(config, ["f"]) == {}
    assert layout.study_name(config) == "s" and layout.study_name(build.default_config()) is None
