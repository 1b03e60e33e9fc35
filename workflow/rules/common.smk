# Helpers shared by all rules: config validation, the case list, per-case params.
import functools

import forcechains.build as build
import forcechains.config as fcc
import forcechains.cost as fccost
from forcechains.params import case_name
from forcechains.provenance import code_fingerprint

# Validate before any job is scheduled: a bad config stops here with one message.
SCHEMA = workflow.source_path("../schemas/config.schema.yaml")
try:
    # A study config (--configfile) states only what it changes: it is layered on the
    # default config (forcechains.config.layered), which the Snakefile then did not load.
    if workflow.overwrite_configfiles:
        _study = fcc.layered(
            fcc.read_yaml(workflow.source_path("../../config/config.yaml")), config
        )
        config.clear()
        config.update(_study)
    fcc.validate(config, SCHEMA)
    VARIANTS = fcc.variant_configs(config, SCHEMA)
    # each sweep's amorphous reference of the order claims (order_reference)
    REFERENCES = fcc.reference_configs(VARIANTS, SCHEMA)
except fcc.ConfigError as err:
    raise WorkflowError(f"invalid configuration: {err}")

# {vdir} is "" for the sweep itself (results/cases/...) and "variants/<name>/" for a
# variant of a study config (results/variants/<name>/cases/...); a sweep's amorphous
# reference adds "reference/" to its own (results/reference/cases/...,
# results/variants/<name>/reference/cases/...): its cases run through the same rules.
CONFIGS = {**VARIANTS, **REFERENCES}
CASES = fcc.cases(config)
CASE_DIR = "results/{vdir}cases/Dsize{D_size}_Dcoh{D_cohesion}_seed{seed}"
CASE_LOG = "{vdir}Dsize{D_size}_Dcoh{D_cohesion}_seed{seed}"
STUDY_NAME = config.get("study", {}).get("name", "study")


wildcard_constraints:
    vdir=r"(variants/[A-Za-z0-9_.-]+/)?(reference/)?",
    D_size=r"[0-9.e+-]+",
    D_cohesion=r"[0-9.e+-]+",
    seed=r"\d+",


def case_of(wildcards):
    """The Case of a job's wildcards (validated ranges)."""
    return fcc.Case(
        float(wildcards.D_size), float(wildcards.D_cohesion), int(wildcards.seed)
    )


def cfg(wildcards):
    """The (validated) config of the job's variant or reference."""
    return CONFIGS[wildcards.vdir]


def packing_params(wildcards):
    """Everything the initial packing depends on (system, D_size, seed)."""
    return build.packing_params(cfg(wildcards), case_of(wildcards))


def simulate_params(wildcards):
    """Everything a compression run depends on, and nothing else: delta_cohesion only
    for cohesive cases, so editing it re-runs exactly those."""
    return build.simulate_params(cfg(wildcards), case_of(wildcards))


def local_cores():
    """--cores of a local run, read when the jobs are built (1 where not given, or where a
    cluster runs the jobs: each job there gets cores of its own)."""
    if not workflow.local_exec or workflow.remote_exec:
        return 1
    try:
        cores = int(workflow.cores)
    except (WorkflowError, TypeError, ValueError):
        return 1
    # --max-threads caps a job's threads: the wide tail's ranks follow
    return min(cores, workflow.resource_settings.max_threads or cores)


@functools.cache
def wide():
    """The long cases that run last on all cores (execution.wide_tail, forcechains.cost);
    computed on first use, when the jobs are built and the executor is known."""
    return build.wide_cases(CONFIGS, local_cores())


def is_wide(wildcards):
    return local_cores() > 1 and (wildcards.vdir, case_of(wildcards).name) in wide()


def simulate_tasks(wildcards):
    """MPI ranks of one LAMMPS run: the variant's, or all cores for a case of the wide tail."""
    return (
        local_cores() if is_wide(wildcards) else build.execution(cfg(wildcards)).tasks
    )


def simulate_cores(wildcards):
    """Cores of one LAMMPS run (MPI ranks x OpenMP threads)."""
    return simulate_tasks(wildcards) * simulate_omp_threads(wildcards)


def simulate_omp_threads(wildcards):
    """OpenMP threads per rank of the job's variant."""
    return build.execution(cfg(wildcards)).omp_threads


def case_cost(c, case):
    """A case's expected LAMMPS particle-steps in millions (forcechains.cost)."""
    return (
        fccost.expected_cost(
            build.system(c), build.protocol(c), case.D_size, case.D_cohesion
        )
        / 1e6
    )


def expected_cost(wildcards):
    """Priority of a case's packing job: its expected LAMMPS particle-steps in millions
    (forcechains.cost), so that the longest runs start first; 0 for every job with
    execution.longest_first false (Snakemake's own order)."""
    c = cfg(wildcards)
    return case_cost(c, case_of(wildcards)) if c["execution"]["longest_first"] else 0


@functools.cache
def tail_priority():
    """Below every other compression's priority and above the analysis jobs' 0: a case of
    the wide tail starts once the others have started and all cores are free."""
    return 0.5 * min(
        case_cost(c, case) for c in CONFIGS.values() for case in fcc.cases(c)
    )


def simulate_priority(wildcards):
    """Priority of a compression: its expected cost (as the packing's), or tail_priority
    for a case of the wide tail."""
    return tail_priority() if is_wide(wildcards) else expected_cost(wildcards)


def checkpoint_dir(wildcards):
    """Where a case's LAMMPS restart files live (not an output: they survive a failed or
    killed job, and are removed once the case converged)."""
    return f"results/{wildcards.vdir}checkpoints/{case_of(wildcards).name}"


def case_attrs(wildcards):
    """Attributes stored in state.nc: case, physics and protocol values."""
    return build.case_attrs(cfg(wildcards), case_of(wildcards))


def extract_analysis(wildcards):
    """The analysis settings extract reads (stress_tol)."""
    return build.analysis_params(cfg(wildcards), "extract")


def chains_analysis(wildcards):
    """The analysis settings the force-chain step reads."""
    return build.analysis_params(cfg(wildcards), "chains")


def rdf_analysis(wildcards):
    """The analysis settings g(r) reads."""
    return build.analysis_params(cfg(wildcards), "rdf")


def claims_analysis(wildcards):
    """The levels of the claims' tests (claim_alpha, claim_margin)."""
    return build.analysis_params(config, "claims")


def variant_case_files(wildcards):
    """Per-case outputs the aggregate of a variant (or reference) needs, and the dataset of
    its amorphous reference where it has one."""
    names = [c.name for c in fcc.cases(cfg(wildcards))]
    files = {
        kind: [f"results/{wildcards.vdir}cases/{n}/{file}" for n in names]
        for kind, file in (
            ("states", "state.nc"),
            ("chains", "chains.json"),
            ("rdfs", "rdf.nc"),
        )
    }
    ref = f"{wildcards.vdir}{fcc.REFERENCE_DIR}"
    if ref in REFERENCES:
        files["reference"] = f"results/{ref}forcechains.nc"
    return files


def variant_hash(wildcards):
    return build.results_hash(cfg(wildcards))


def sweep_sizes(name):
    """D_size values of a sweep (for figures)."""
    return sorted({float(v) for v in config["sweeps"].get(name, {}).get("D_size", [])})


def nearest(values, target):
    """The value of ``values`` closest to ``target``."""
    return sorted(values, key=lambda v: (abs(v - target), v))[0]


def state_file(D_size, D_cohesion, seed):
    return f"results/cases/{case_name(D_size, D_cohesion, seed)}/state.nc"


# Which cases the per-case figures show: the paper's D_size 0.1 and 1 (or the nearest
# in this sweep), cohesionless, first seed; the stress CDFs use every seed.
SEEDS = sorted(int(s) for s in config["seeds"])
COHESIONLESS_SIZES = sorted({c.D_size for c in CASES if c.D_cohesion == 0.0})
PICTURE_SIZES = (
    sorted({nearest(COHESIONLESS_SIZES, t) for t in (0.1, 1.0)})
    if COHESIONLESS_SIZES
    else []
)
NETWORK_SIZE = nearest(COHESIONLESS_SIZES, 1.0) if COHESIONLESS_SIZES else None
COHESION_SIZES = sweep_sizes("cohesion")
CDF_SIZES = (
    sorted({nearest(COHESION_SIZES, t) for t in (0.1, 1.0)}) if COHESION_SIZES else []
)
CDF_CASES = [c for c in CASES if c.D_size in CDF_SIZES]
RDF_SIZES = [
    d for d in sweep_sizes("disorder") if d in (0.0, 0.005, 0.01, 0.05, 0.1, 1.0)
] or sweep_sizes("disorder")


def case_file(D_size, D_cohesion, seed, file):
    return f"results/cases/{case_name(D_size, D_cohesion, seed)}/{file}"


# The paper's figures, one row each: what the figure rule reads (named inputs), the
# settings it passes (params), its report category and its labels in the report.
# A figure whose cases the sweep lacks is left out.
FIGURE_TABLE = {
    "fig2_1_contact_law": dict(
        label="Fig. 2.1b",
        shows="the contact law",
        inputs={},
        params={"delta_cohesion": config["physics"]["delta_cohesion"]},
    ),
    "fig4_1_nf_vs_disorder": dict(
        label="Fig. 4.1",
        shows="N_F against D_size",
        inputs={"dataset": "results/forcechains.nc"},
        params={},
    ),
}
if RDF_SIZES:
    FIGURE_TABLE["fig4_2_rdf"] = dict(
        label="Fig. 4.2",
        shows="g(r) per D_size",
        inputs={"dataset": "results/forcechains.nc"},
        params={"D_sizes": RDF_SIZES},
    )
if COHESION_SIZES:
    FIGURE_TABLE["fig4_3_nf_vs_cohesion"] = dict(
        label="Fig. 4.3",
        shows="N_F against D_cohesion",
        inputs={"dataset": "results/forcechains.nc"},
        params={"D_sizes": COHESION_SIZES},
    )
if PICTURE_SIZES:
    FIGURE_TABLE["fig2_2_initial_packings"] = dict(
        label="Fig. 2.2",
        shows="initial packings",
        inputs={
            "data": [
                case_file(d, 0.0, SEEDS[0], "initial.data") for d in PICTURE_SIZES
            ],
            "meta": [
                case_file(d, 0.0, SEEDS[0], "packing.json") for d in PICTURE_SIZES
            ],
        },
        params={"D_sizes": PICTURE_SIZES},
    )
    FIGURE_TABLE["fig2_3_stress_maps"] = dict(
        label="Fig. 2.3",
        shows="stress maps",
        inputs={"states": [state_file(d, 0.0, SEEDS[0]) for d in PICTURE_SIZES]},
        params={"pressure": config["physics"]["pressure"]},
    )
    FIGURE_TABLE["fig2_4_network"] = dict(
        label="Fig. 2.4",
        shows="force-chain network",
        inputs={
            "states": [state_file(NETWORK_SIZE, 0.0, SEEDS[0])],
            "graph": [case_file(NETWORK_SIZE, 0.0, SEEDS[0], "chains.graphml")],
        },
        params={},
    )
    FIGURE_TABLE["fig_nf_vs_order"] = dict(
        label="beyond the paper",
        shows="N_F against packing order",
        category="Packing order",
        inputs={"dataset": "results/forcechains.nc"},
        params={},
    )
if CDF_SIZES:
    FIGURE_TABLE["fig_chain_sizes"] = dict(
        label="beyond the paper",
        shows="chain-size distributions",
        category="Force chains",
        inputs={
            "chains": [
                case_file(c.D_size, c.D_cohesion, c.seed, "chains.json")
                for c in CDF_CASES
            ]
        },
        params={"title": f"all chains of {len(SEEDS)} seed(s) pooled per group"},
    )
    FIGURE_TABLE["fig4_4_stress_cdf"] = dict(
        label="Fig. 4.4",
        shows="stress distributions",
        inputs={
            "states": [state_file(c.D_size, c.D_cohesion, c.seed) for c in CDF_CASES]
        },
        params={"n_seeds": len(SEEDS)},
    )
FIGURES = expand(
    "results/figures/{stem}.{ext}", stem=sorted(FIGURE_TABLE), ext=["png", "pdf"]
)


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
        f"results/{v}cases/{c.name}/{kind}"
        for v in VARIANTS
        if v
        for c in fcc.cases(VARIANTS[v])
    ]


# Benchmark (config key `benchmark`): each variant's case directory, by variant name.
def variant_name(vdir):
    """'variants/<name>/' -> '<name>'."""
    return vdir.split("/")[1]


BENCHMARK_CASE_DIRS = {variant_name(v): f"results/{v}cases" for v in VARIANTS if v}

if len(VARIANTS) > 1 or "" not in VARIANTS:
    ALL_TARGETS = [
        f"results/study/{STUDY_NAME}.nc",
        f"results/study/{STUDY_NAME}_claims.md",
        f"results/figures/study_{STUDY_NAME}.png",
    ]
    if "benchmark" in config:
        ALL_TARGETS += [
            "results/benchmarks/speed_vs_error_cases.csv",
            "results/benchmarks/speed_vs_error.csv",
            "results/benchmarks/speed_vs_error_summary.csv",
            "results/figures/speed_vs_error.png",
        ]
else:
    ALL_TARGETS = [
        "results/forcechains.nc",
        "results/claims.md",
        "results/claims_matrix.md",
        *FIGURES,
    ]
