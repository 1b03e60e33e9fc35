"""The docs/results summaries are rules of the DAG: the docs target of a config runs one
summary job on exactly the files it reads (config.layout), a summary refuses missing inputs
by name, and nothing in the package or the benchmarks globs case directories."""

from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT

SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))


def dry_run_jobs(tmp_path: Path, configfile: str) -> dict[str, list[dict]]:
    """The jobs of ``snakemake -n docs`` for ``configfile`` in an empty working directory
    (``--directory``): ``{rule: [{"input": [...], "output": [...]}, ...]}``."""
    proc = subprocess.run(
        [SNAKEMAKE, "-n", "--cores", "2", "docs", "--configfile", str(ROOT / configfile)]
        + ["--directory", str(tmp_path)],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    jobs: dict[str, list[dict]] = {}
    for block in re.split(r"\n(?=(?:local)?rule \w+:)", proc.stdout):
        head = re.match(r"(?:local)?rule (\w+):", block)
        if not head:
            continue
        fields = {k: v.split(", ") for k, v in re.findall(r"^\s+(input|output): (.*)$", block, re.M)}
        jobs.setdefault(head.group(1), []).append(fields)
    return jobs


def flat(files: dict) -> set[str]:
    return {p for v in files.values() for p in (v if isinstance(v, list) else [v])}


def layout_files(configfile: str) -> tuple[set[str], set[str]]:
    """What config.layout says the config's summary reads and writes."""
    from forcechains.config import build, layout
    from forcechains.config.variants import cases
    from forcechains.study.figure_table import figure_table

    config = build.load(ROOT / configfile)
    figures = sorted(figure_table(config, cases(config))) if layout.summary_kind(config) == "sweep" else []
    return flat(layout.summary_inputs(config, figures)), flat(layout.summary_outputs(config, figures))


@pytest.mark.parametrize(
    "configfile, stem, reads",
    [
        (
            "config/config.yaml",
            "default_run",
            {"results/forcechains.nc", "results/claims.md", "results/claims_matrix.md",
             "results/claims_matrix.csv", "results/figures/fig4_1_nf_vs_disorder.png"},
        ),
        ("config/studies/indenter.yaml", "indenter", {"results/study/indenter.nc"}),
    ],
)  # fmt: skip
def test_docs_target_runs_one_summary_job_on_exactly_its_files(tmp_path, configfile, stem, reads):
    """A dry run of the docs target (default config; the indenter study) has one summary job
    whose inputs are exactly the files config.layout names (the dataset, claims, claims
    matrix and every figure the sweep draws; the study dataset), none of them a case file,
    and whose outputs all lie under results/docs/<stem>/; the docs job asks for them all."""
    jobs = dry_run_jobs(tmp_path, configfile)
    assert len(jobs.get("summary", [])) == 1, sorted(jobs)
    summary = jobs["summary"][0]
    inputs, outputs = layout_files(configfile)
    assert set(summary["input"]) == inputs and reads <= inputs
    assert not any("/cases/" in p for p in summary["input"])
    assert set(summary["output"]) == outputs
    assert all(p.startswith(f"results/docs/{stem}/") for p in outputs)
    assert f"results/docs/{stem}/{stem}.md" in outputs
    assert set(jobs["docs"][0]["input"]) == outputs


def summary_files(tmp_path: Path, kind: str) -> tuple[dict, dict]:
    """A summary's inputs and outputs (config.layout's names) under ``tmp_path``, none made."""
    from forcechains.config import build, layout

    config = build.default_config()
    if kind != "sweep":
        variants = dict.fromkeys(layout.SUMMARY_VARIANTS[kind] or ("a", "b"), {})
        config = build.default_config(study={"name": "s", "x": "variant"}, variants=variants)
    config["docs"]["summary"] = kind
    figures = ["fig4_1_nf_vs_disorder"] if kind == "sweep" else []
    at = lambda v: [tmp_path / p for p in v] if isinstance(v, list) else tmp_path / v  # noqa: E731
    ins = {k: at(v) for k, v in layout.summary_inputs(config, figures).items()}
    outs = {k: at(v) for k, v in layout.summary_outputs(config, figures).items()}
    return ins, outs


@pytest.mark.parametrize("kind", ["sweep", "indenter", "size", "stages", "robustness"])
def test_a_summary_refuses_missing_inputs_naming_each_file(tmp_path, kind):
    """Every summary checks its inputs before it reads any: with none of them made, it
    raises FileNotFoundError naming every missing file, and writes nothing."""
    from forcechains.study.summary import write

    ins, outs = summary_files(tmp_path, kind)
    with pytest.raises(FileNotFoundError) as err:
        write(kind, ins, outs, stem="x", name="s")
    for p in flat(ins):
        assert str(p) in str(err.value)
    assert not any(Path(p).exists() for p in flat(outs))


def test_a_summary_names_only_the_file_that_is_missing(tmp_path):
    """With every input of the sweep summary present but its claims matrix (CSV), the error
    names that one file and no other."""
    from forcechains.study.summary import write

    ins, outs = summary_files(tmp_path, "sweep")
    for p in flat(ins) - {ins["matrix_csv"]}:
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text("x")
    with pytest.raises(FileNotFoundError, match="missing: [^,]*claims_matrix.csv \\("):
        write("sweep", ins, outs, stem="x", name="s")


def test_a_summary_writes_every_output_the_layout_declares(tmp_path):
    """The indenter summary from a two-variant study dataset writes exactly the files
    config.layout declares as the docs rule's outputs (its table in Markdown and CSV)."""
    import numpy as np
    import xarray as xr

    from forcechains.study.summary import write

    ins, outs = summary_files(tmp_path, "indenter")
    dims = ("variant", "D_size", "D_cohesion", "seed")
    nf = np.array([[0.41, 0.52, 0.33], [0.40, 0.50, 0.30]])[:, None, None, :]
    st = xr.Dataset(
        {"N_F": (dims, nf), "converged": (dims, np.ones(nf.shape, int))},
        coords={"variant": ["plate", "points"], "D_size": [0.1], "D_cohesion": [0.0], "seed": [1, 2, 3]},
    )
    ins["study"].parent.mkdir(parents=True)
    st.to_netcdf(ins["study"])
    write("indenter", ins, outs, stem="indenter", name="s")
    assert all(Path(p).exists() for p in flat(outs)) and set(outs) == {"md", "csv"}
    assert "| 0.1 | 0 | 3 |" in Path(outs["md"]).read_text()


def test_docs_summary_must_fit_the_config():
    """docs.summary auto is the sweep's summary without variants and none with; a sweep
    summary of a study config, or a study summary without the variants it compares, is a
    config error naming the key."""
    from forcechains.config import build, layout
    from forcechains.config.errors import ConfigError

    study = dict(study={"name": "s", "x": "variant"}, variants={"a": {}, "b": {}})
    assert layout.summary_kind(build.default_config()) == "sweep"
    assert layout.summary_kind(build.default_config(**study)) == "none"
    for bad in (dict(study, docs={"summary": "sweep"}), dict(study, docs={"summary": "indenter"})):
        with pytest.raises(ConfigError, match="docs.summary"):
            layout.check_docs(build.default_config(**bad))
    layout.check_docs(build.default_config(**dict(study, docs={"summary": "size"})))


#: Calls that list a directory's files.
LISTING = {"glob", "rglob", "iterdir", "iglob", "scandir", "listdir", "walk"}


def listings_of_cases(path: Path) -> list[str]:
    """The calls in ``path`` that list files (glob, rglob, iterdir, os.listdir, ...) with
    ``cases`` or a recursive results pattern in their text (receiver and arguments)."""
    text = path.read_text()
    found = []
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Call):
            f = node.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
            seg = ast.get_source_segment(text, node) or ""
            if name in LISTING and ("cases" in seg or "results/**" in seg):
                found.append(f"{path.relative_to(ROOT)}:{node.lineno}: {seg}")
    return found


@pytest.mark.source
def test_nothing_outside_a_rule_globs_case_directories():
    """No module of the package (the benchmarks among them) or workflow script lists case
    directories (glob, rglob, iterdir ... whose text mentions cases or results/**): each reads
    the paths config.layout gives or a run's dataset; nor does the Makefile spell a case path."""
    files = [*(ROOT / "src").rglob("*.py")]
    files += [*(ROOT / "workflow" / "scripts").glob("*.py")]
    found = [hit for f in sorted(files) for hit in listings_of_cases(f)]
    assert found == []
    assert "cases/" not in (ROOT / "Makefile").read_text()
