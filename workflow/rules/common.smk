# Helpers shared by all rules: config validation, the case list, per-case params.
import os

import forcechains.config.axes as fcaxes
import forcechains.config.axes_schema as fcaxes_schema
import forcechains.config.build as build
import forcechains.config.errors as fce
import forcechains.config.layout as layout
import forcechains.config.validate as fcc
import forcechains.config.variants as fcv
import forcechains.bench.cost as fccost
from forcechains.study.figure_table import figure_table
from forcechains.infra.provenance import code_fingerprint
import forcechains.simulate.engine as fcengine
import forcechains.simulate.pair_plugin as fcplugin

# Validate before any job is scheduled: a bad config stops here with one message.
SCHEMA = workflow.source_path("../schemas/config.schema.yaml")
try:
    # A study config (--configfile) states only what it changes: it is layered on the
    # default config (forcechains.config.variants.layered), which the Snakefile then did not load.
    if workflow.overwrite_configfiles:
        _study = fcv.layered(
            fcv.read_yaml(workflow.source_path("../../config/config.yaml")), config
        )
        config.clear()
        config.update(_study)
    fcc.validate(config, SCHEMA)
    VARIANTS = fcv.variant_configs(config, SCHEMA)
    # each sweep's amorphous reference of the order claims (order_reference)
    REFERENCES = fcv.reference_configs(VARIANTS, SCHEMA)
except fce.ConfigError as err:
    raise WorkflowError(f"invalid configuration: {err}")

# Every path comes from forcechains.config.layout, the one owner of the results layout.
# {vdir} is "" for the sweep itself (results/cases/...) and "variants/<name>/" for a
# variant of a study config (results/variants/<name>/cases/...); a sweep's amorphous
# reference adds "reference/" to its own (results/reference/cases/...,
# results/variants/<name>/reference/cases/...): its cases run through the same rules.
CONFIGS = {**VARIANTS, **REFERENCES}
CASES = fcv.cases(config)
# {axes} is "" for a case at every extra axis' default, else its fragments (forcechains.config.axes)
CASE_DIR = layout.case_dir("{vdir}", layout.CASE_NAME)
CASE_LOG = f"{{vdir}}{layout.CASE_NAME}"
# a study's output name (the key is required with variants: forcechains.config.variants)
STUDY_NAME = config["study"]["name"] if "study" in config else None


wildcard_constraints:
    vdir=r"(variants/[A-Za-z0-9_.-]+/)?(reference/)?",
    D_size=r"[0-9.e+-]+",
    D_cohesion=r"[0-9.e+-]+",
    seed=r"\d+",
    axes=r"(_[A-Za-z][A-Za-z0-9_.+-]*)?",


def case_of(wildcards):
    """The case of a job's wildcards (validated ranges; its extra axes' values)."""
    return fcaxes.SweepCase(
        float(wildcards.D_size),
        float(wildcards.D_cohesion),
        int(wildcards.seed),
        fcaxes.parse(cfg(wildcards), wildcards.axes),
    )


def cfg(wildcards):
    """The (validated) config of the job's variant or reference."""
    return CONFIGS[wildcards.vdir]


def case_cfg(wildcards):
    """The config the job's case runs: its variant's with the case's axis values applied
    (the variant's own where the case is at every default)."""
    return fcaxes.case_config(cfg(wildcards), case_of(wildcards))


def simulate_params(wildcards):
    """Everything a compression run depends on, and nothing else: delta_cohesion only
    for cohesive cases, so editing it re-runs exactly those."""
    return build.simulate_params(case_cfg(wildcards), case_of(wildcards))


def simulate_tasks(wildcards):
    """MPI ranks of one LAMMPS run: the variant's."""
    return build.execution(cfg(wildcards)).tasks


def simulate_cores(wildcards):
    """Cores of one LAMMPS run (MPI ranks x OpenMP threads)."""
    return simulate_tasks(wildcards) * simulate_omp_threads(wildcards)


def simulate_omp_threads(wildcards):
    """OpenMP threads per rank of the job's variant."""
    return build.execution(cfg(wildcards)).omp_threads


def case_cost(c, case):
    """A case's expected LAMMPS particle-steps in millions (forcechains.bench.cost)."""
    c = fcaxes.case_config(c, case)
    return (
        fccost.expected_cost(
            build.system(c), build.protocol(c), case.D_size, case.D_cohesion
        )
        / 1e6
    )


def expected_cost(wildcards):
    """A case's expected LAMMPS particle-steps in millions
    (forcechains.bench.cost), so that the longest runs start first; 0 for every job with
    execution.longest_first false (Snakemake's own order)."""
    c = cfg(wildcards)
    return case_cost(c, case_of(wildcards)) if c["execution"]["longest_first"] else 0


def checkpoint_dir(wildcards):
    """Where a case's LAMMPS restart files live (not an output: they survive a failed or
    killed job, and are removed once the case converged)."""
    return layout.checkpoints(wildcards.vdir, case_of(wildcards).name)


def case_attrs(wildcards):
    """Attributes stored in state.nc: case, physics and protocol values."""
    return build.case_attrs(case_cfg(wildcards), case_of(wildcards))


def analyse_analysis(wildcards):
    """The analysis settings a case's analysis reads (stress_tol, the chains', g(r)'s)."""
    return build.analysis_params(cfg(wildcards), "analyse")


def claims_analysis(wildcards):
    """The levels of the claims' tests (claim_alpha, claim_margin)."""
    return build.analysis_params(config, "claims")


def variant_case_files(wildcards):
    """Per-case outputs the aggregate of a variant (or reference) needs, and the dataset of
    its amorphous reference where it has one."""
    names = [c.name for c in fcv.cases(cfg(wildcards))]
    files = {
        kind: [layout.case_file(wildcards.vdir, n, file) for n in names]
        for kind, file in (
            ("states", "state.nc"),
            ("chains", "chains.json"),
            ("rdfs", "rdf.nc"),
        )
    }
    ref = f"{wildcards.vdir}{fcv.REFERENCE_DIR}"
    if ref in REFERENCES:
        files["reference"] = layout.dataset(ref)
    return files


def variant_axes(wildcards):
    """The extra axes of a variant's dataset (forcechains.config.axes): their coordinates'
    attributes, and each grid point as (index of its case's files, its axis values); empty
    for a sweep without extra axes."""
    c = cfg(wildcards)
    found = fcaxes_schema.axes(c, fcv.read_yaml(SCHEMA))
    if not found:
        return {}
    index = {case: i for i, case in enumerate(fcv.cases(c))}
    by_key = {a.key: a for a in found}

    def coord(key, value):  # a named value's coordinate is its text
        return value if by_key[key].numeric else fcaxes.text(value)

    return {
        "axes": [
            {
                "name": a.name,
                "values": [coord(a.key, v) for v in a.values],
                **fcaxes_schema.coords_attrs(a),
            }
            for a in found
        ],
        "points": [
            [index[case], {by_key[k].name: coord(k, v) for k, v in at.items()}]
            for case, at in fcaxes.points(c)
        ],
    }


def variant_hash(wildcards):
    return build.results_hash(cfg(wildcards))


# The figures, one row each (forcechains.study.figure_table: what the figure rule reads, the
# settings it passes, its report category and labels, the axes it plots); a figure whose
# axes the sweeps do not vary is left out.
FIGURE_TABLE = figure_table(config, CASES)
FIGURES = [
    layout.figure(s, ext) for s in sorted(FIGURE_TABLE) for ext in ("png", "pdf")
]


def figure_inputs(wildcards):
    return FIGURE_TABLE[wildcards.figure]["inputs"]


def figure_params(wildcards):
    return FIGURE_TABLE[wildcards.figure]["params"]


def figure_category(wildcards):
    return FIGURE_TABLE[wildcards.figure].get("category", "Paper figures")


def figure_labels(wildcards):
    row = FIGURE_TABLE[wildcards.figure]
    return {"figure": row["label"], "shows": row["shows"]}


def benchmark_case_files(kind):
    """One per-case file of every variant's every case."""
    return [
        layout.case_file(v, c.name, kind)
        for v in VARIANTS
        if v
        for c in fcv.cases(VARIANTS[v])
    ]


# Benchmark (config key `benchmark`): each variant's case directory, by variant name.
def variant_name(vdir):
    """'variants/<name>/' -> '<name>'."""
    return vdir.split("/")[1]


BENCHMARK_CASE_DIRS = {variant_name(v): layout.cases_dir(v) for v in VARIANTS if v}
BENCHMARK_FILES = {
    "cases": layout.benchmark("speed_vs_error_cases.csv"),
    "table": layout.benchmark("speed_vs_error.csv"),
    "summary": layout.benchmark("speed_vs_error_summary.csv"),
    "markdown": layout.benchmark("speed_vs_error_summary.md"),
}

if len(VARIANTS) > 1 or "" not in VARIANTS:
    ALL_TARGETS = [
        layout.study_dataset(STUDY_NAME),
        layout.study_claims(STUDY_NAME, "md"),
        layout.study_figure(STUDY_NAME),
    ]
    if "benchmark" in config:
        ALL_TARGETS += [
            BENCHMARK_FILES["cases"],
            BENCHMARK_FILES["table"],
            BENCHMARK_FILES["summary"],
            layout.figure("speed_vs_error"),
        ]
else:
    ALL_TARGETS = [
        layout.dataset(),
        layout.claims(),
        layout.claims_matrix("md"),
        *FIGURES,
    ]

# The summary this config makes (config key docs, forcechains.config.layout; the docs target,
# docs.smk): the files it reads and writes. docs.run_time is relative to the repository.
DOCS_KIND = layout.summary_kind(config)
DOCS_FIGURES = sorted(FIGURE_TABLE) if DOCS_KIND == "sweep" else []
DOCS_INPUTS = layout.summary_inputs(
    config,
    DOCS_FIGURES,
    (
        os.path.join(workflow.basedir, config["docs"]["run_time"])
        if "run_time" in config["docs"]
        else None
    ),
)
DOCS_OUTPUTS = layout.summary_outputs(config, DOCS_FIGURES)


# the pair style plugin's sources (its rule rebuilds it when one changes) and the LAMMPS it
# is built for (a new LAMMPS rebuilds it too)
PLUGIN_SOURCES = [str(fcplugin.SOURCE_DIR / name) for name in fcplugin.SOURCES]
LAMMPS_VERSION = fcengine.lammps_version()


def plugin_input(wildcards):
    """The built plugin, for a case whose input states its law with it (a cohesive case under
    protocol.pair_style plugin); nothing for the others, which a rebuild then leaves alone.
    """
    pair_style = case_cfg(wildcards)["protocol"]["pair_style"]
    return (
        layout.PAIR_PLUGIN
        if fcplugin.wanted(pair_style, case_of(wildcards).D_cohesion)
        else []
    )
