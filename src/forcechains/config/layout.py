"""Where the pipeline's files live: the one owner of the results layout.

Every rule (``workflow/rules/common.smk`` and the rule files), every figure row
(``study.figure_table``) and every summary (``docs.smk``, ``study.summary``) takes its paths
from here; nothing else spells ``results/.../cases/...``. Paths are relative to the run's
working directory (``snakemake --directory``). ``vdir`` is a sweep's results sub-directory:
``""`` for the sweep itself, ``variants/<name>/`` for a variant of a study config, either
followed by ``reference/`` for its amorphous reference (``config.variants``). A ``case`` is a
case directory's name (``model.params.case_name`` and the extra axes' fragments) or, in a
rule, the wildcard pattern :data:`CASE_NAME`.

The summary a config makes (config key ``docs``, the ``docs`` target) reads
:func:`summary_inputs` and writes :func:`summary_outputs`, under ``results/docs/<stem>/``.
"""

from __future__ import annotations

from .errors import ConfigError

#: A case directory's name as rule wildcards (``model.params.case_name`` + ``config.axes``).
CASE_NAME = "Dsize{D_size}_Dcoh{D_cohesion}_seed{seed}{axes}"


#: The built pair style plugin of every sweep of a run (``simulate.pair_plugin``): its
#: library and manifest, made by the ``pair_plugin`` rule.
PAIR_PLUGIN = "results/engine/pair_plugin"
#: Its log.
PAIR_PLUGIN_LOG = "logs/engine/pair_plugin.log"


def variant_dir(name: str) -> str:
    """The results sub-directory of a study's variant ``name``."""
    return f"variants/{name}/"


def cases_dir(vdir: str = "") -> str:
    """The directory of a sweep's case directories."""
    return f"results/{vdir}cases"


def case_dir(vdir: str, case: str) -> str:
    return f"{cases_dir(vdir)}/{case}"


def case_file(vdir: str, case: str, file: str) -> str:
    """One per-case file (``state.nc``, ``chains.json``, ...)."""
    return f"{case_dir(vdir, case)}/{file}"


def checkpoints(vdir: str, case: str) -> str:
    """Where a case's LAMMPS restart files live (not an output of any rule)."""
    return f"results/{vdir}checkpoints/{case}"


def dataset(vdir: str = "") -> str:
    """A sweep's dataset (the aggregate of its cases)."""
    return f"results/{vdir}forcechains.nc"


def claims() -> str:
    return "results/claims.md"


def claims_matrix(ext: str) -> str:
    return f"results/claims_matrix.{ext}"


def figure(stem: str, ext: str = "png") -> str:
    return f"results/figures/{stem}.{ext}"


def study_dataset(name: str) -> str:
    """A study's variants stacked along ``variant``."""
    return f"results/study/{name}.nc"


def study_claims(name: str, ext: str) -> str:
    return f"results/study/{name}_claims.{ext}"


def study_figure(name: str, ext: str = "png") -> str:
    return figure(f"study_{name}", ext)


def benchmark(file: str) -> str:
    """A speed-against-error table (``speed_vs_error*.csv``, ``.md``)."""
    return f"results/benchmarks/{file}"


def docs_dir(stem: str) -> str:
    """The directory of a config's summary (``make docs`` copies it into docs/results)."""
    return f"results/docs/{stem}"


#: The variants each study summary compares (None: any; it compares the first with the rest,
#: or the first against the second for ``size``).
SUMMARY_VARIANTS = {
    "indenter": ("plate", "points"),
    "stages": ("model", "load_at_t0", "snapshot_stop"),
    "size": None,
    "robustness": None,
}


def summary_kind(config: dict) -> str:
    """The summary a validated config makes: its ``docs.summary``, where ``auto`` (the
    default) is ``sweep`` for a config without variants and ``none`` for a study config."""
    kind = config["docs"]["summary"]
    if kind == "auto":
        return "none" if config.get("variants") else "sweep"
    return kind


def check_docs(config: dict) -> None:
    """A config's ``docs.summary`` fits what it runs: ``sweep`` a config without variants,
    a study summary a config with the variants it compares. A config not yet validated (no
    ``docs`` block, the schema fills it) declares none: nothing to check."""
    if "docs" not in config:
        return
    kind, variants = summary_kind(config), list(config.get("variants") or {})
    if kind == "sweep" and variants:
        raise ConfigError(
            "config key docs.summary = 'sweep': allowed is a config without variants; a study "
            "config names its summary (indenter, size, stages, robustness) or none"
        )
    if kind in SUMMARY_VARIANTS:
        need = SUMMARY_VARIANTS[kind]
        if need is None and len(variants) < 2 or need is not None and not set(need) <= set(variants):
            what = f"the variants {list(need)}" if need else "two variants or more"
            raise ConfigError(
                f"config key docs.summary = {kind!r}: allowed is a config with {what}; it has {variants}"
            )


def summary_inputs(config: dict, figures: list[str], run_time: str | None = None) -> dict:
    """The files the summary of ``config`` reads, by name: ``figures`` are the stems of the
    figures the sweep draws (``study.figure_table``); ``run_time`` a wall-time record
    (``docs.run_time``, as the caller resolves it)."""
    kind = summary_kind(config)
    name = study_name(config)
    variants = [variant_dir(v) for v in config.get("variants") or {}]
    if kind == "sweep":
        files = {
            "dataset": dataset(),
            "claims": claims(),
            "matrix_md": claims_matrix("md"),
            "matrix_csv": claims_matrix("csv"),
            "figures": [figure(s) for s in figures],
        }
    elif kind in ("indenter", "stages"):
        files = {"study": study_dataset(name)}
    elif kind == "size":
        files = {"small": dataset(variants[0]), "large": dataset(variants[1])}
    elif kind == "robustness":
        files = {
            "study": study_dataset(name),
            "claims": study_claims(name, "md"),
            "claims_csv": study_claims(name, "csv"),
            "figure": study_figure(name),
            "model": dataset(variants[0]),
        }
    else:
        return {}
    if run_time and kind in ("sweep", "robustness"):
        files["run_time"] = run_time
    return files


def study_name(config: dict) -> str | None:
    """The name of a config's study (``study.name``, required with variants), None without."""
    return config["study"]["name"] if "study" in config else None


def summary_outputs(config: dict, figures: list[str]) -> dict:
    """The files the summary of ``config`` writes, by name, under :func:`docs_dir`."""
    kind, stem = summary_kind(config), config["docs"]["stem"]
    name = study_name(config)
    names = {
        "sweep": {
            "md": f"{stem}.md",
            "cases": f"{stem}_cases.csv",
            "claims": "claims.md",
            "matrix_md": "claims_matrix.md",
            "matrix_csv": "claims_matrix.csv",
            "figures": [f"figures/{s}.png" for s in figures],
        },
        "indenter": {"md": f"{stem}.md", "csv": f"{stem}.csv"},
        "size": {"md": f"{stem}.md", "csv": f"{stem}.csv"},
        "stages": {"md": f"{stem}.md", "paired": "paired.csv"},
        "robustness": {
            "md": f"{stem}.md",
            "cases": "cases.csv",
            "paired": "paired.csv",
            "claims": "claims.md",
            "claims_csv": "claims.csv",
            "matrix_md": "claims_matrix.md",
            "matrix_csv": "claims_matrix.csv",
            "figure": f"figures/study_{name}.png",
        },
    }.get(kind, {})
    root = docs_dir(stem)
    return {k: [f"{root}/{f}" for f in v] if isinstance(v, list) else f"{root}/{v}" for k, v in names.items()}
