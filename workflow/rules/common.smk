# Helpers shared by all rules: config validation, the case list, per-case params.
import forcechains.config as fcc
from forcechains.params import case_name
from forcechains.provenance import code_fingerprint

# Validate before any job is scheduled: a bad config stops here with one message.
SCHEMA = workflow.source_path("../schemas/config.schema.yaml")
try:
    fcc.validate(config, SCHEMA)
    VARIANTS = fcc.variant_configs(config, SCHEMA)
except fcc.ConfigError as err:
    raise WorkflowError(f"invalid configuration: {err}")

# {vdir} is "" for the sweep itself (results/cases/...) and "variants/<name>/" for a
# variant of a study config (results/variants/<name>/cases/...).
CASES = fcc.cases(config)
CASE_DIR = "results/{vdir}cases/Dsize{D_size}_Dcoh{D_cohesion}_seed{seed}"
CASE_LOG = "{vdir}Dsize{D_size}_Dcoh{D_cohesion}_seed{seed}"
STUDY_NAME = config.get("study", {}).get("name", "study")


wildcard_constraints:
    vdir=r"(variants/[A-Za-z0-9_.-]+/)?",
    D_size=r"[0-9.e+-]+",
    D_cohesion=r"[0-9.e+-]+",
    seed=r"\d+",


def case_of(wildcards):
    """The Case of a job's wildcards (validated ranges)."""
    return fcc.Case(
        float(wildcards.D_size), float(wildcards.D_cohesion), int(wildcards.seed)
    )


def cfg(wildcards):
    """The (validated) config of the job's variant."""
    return VARIANTS[wildcards.vdir]


def packing_params(wildcards):
    """Everything the initial packing depends on (system, D_size, seed)."""
    return fcc.canonical(
        {
            "system": cfg(wildcards)["system"],
            "D_size": float(wildcards.D_size),
            "seed": int(wildcards.seed),
        }
    )


def simulate_params(wildcards):
    """Everything a compression run depends on, and nothing else: delta_cohesion only
    for cohesive cases, so editing it re-runs exactly those."""
    c = case_of(wildcards)
    conf = cfg(wildcards)
    return fcc.canonical(
        {
            "case": {"D_size": c.D_size, "D_cohesion": c.D_cohesion, "seed": c.seed},
            "system": conf["system"],
            "physics": fcc.case_physics(conf, c.D_cohesion),
            "protocol": conf["protocol"],
        }
    )


def checkpoint_dir(wildcards):
    """Where a case's LAMMPS restart files live (not an output: they survive a failed or
    killed job, and are removed once the case converged)."""
    return f"results/{wildcards.vdir}checkpoints/{case_of(wildcards).name}"


def case_attrs(wildcards):
    """Attributes stored in state.nc: case, physics and protocol values."""
    c = case_of(wildcards)
    conf = cfg(wildcards)
    attrs = {"D_size": c.D_size, "D_cohesion": c.D_cohesion, "seed": c.seed}
    attrs.update(conf["physics"])
    attrs.update({f"protocol_{k}": v for k, v in conf["protocol"].items()})
    attrs.update({f"system_{k}": v for k, v in conf["system"].items()})
    return fcc.canonical(attrs)


def analysis(wildcards):
    """The analysis settings of the job's variant."""
    return fcc.canonical(cfg(wildcards)["analysis"])


def variant_case_files(wildcards):
    """Per-case outputs the aggregate of a variant needs."""
    names = [c.name for c in fcc.cases(cfg(wildcards))]
    return {
        kind: [f"results/{wildcards.vdir}cases/{n}/{file}" for n in names]
        for kind, file in (
            ("states", "state.nc"),
            ("chains", "chains.json"),
            ("rdfs", "rdf.nc"),
        )
    }


def variant_hash(wildcards):
    return fcc.config_hash(cfg(wildcards))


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

FIGURE_STEMS = [
    "fig2_1_contact_law",
    "fig4_1_nf_vs_disorder",
    "fig4_2_rdf",
    "fig4_3_nf_vs_cohesion",
]
if PICTURE_SIZES:
    FIGURE_STEMS += [
        "fig2_2_initial_packings",
        "fig2_3_stress_maps",
        "fig2_4_network",
        "fig_nf_vs_order",
    ]
if CDF_SIZES:
    FIGURE_STEMS += ["fig4_4_stress_cdf"]
FIGURES = expand(
    "results/figures/{stem}.{ext}", stem=sorted(FIGURE_STEMS), ext=["png", "pdf"]
)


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
        f"results/figures/study_{STUDY_NAME}.png",
    ]
    if "benchmark" in config:
        ALL_TARGETS += [
            "results/benchmarks/speed_vs_error.csv",
            "results/benchmarks/speed_vs_error_summary.csv",
            "results/figures/speed_vs_error.png",
        ]
else:
    ALL_TARGETS = ["results/forcechains.nc", "results/claims.md", *FIGURES]
