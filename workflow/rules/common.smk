# Helpers shared by all rules: config validation, the case list, per-case params.
import forcechains.config as fcc
from forcechains.params import case_name
from forcechains.pipeline import code_fingerprint

# Validate before any job is scheduled: a bad config stops here with one message.
try:
    fcc.validate(config, workflow.source_path("../schemas/config.schema.yaml"))
except fcc.ConfigError as err:
    raise WorkflowError(f"invalid configuration: {err}")

CASES = fcc.cases(config)
CASE_DIR = "results/cases/Dsize{D_size}_Dcoh{D_cohesion}_seed{seed}"
CASE_LOG = "Dsize{D_size}_Dcoh{D_cohesion}_seed{seed}"
CASE_NAMES = [c.name for c in CASES]
FIGURE_STEMS = ["fig4_1_nf_vs_disorder", "fig4_2_rdf", "fig4_3_nf_vs_cohesion"]
FIGURES = expand("results/figures/{stem}.{ext}", stem=FIGURE_STEMS, ext=["png", "pdf"])


wildcard_constraints:
    D_size=r"[0-9.e+-]+",
    D_cohesion=r"[0-9.e+-]+",
    seed=r"\d+",


def case_of(wildcards):
    """The Case of a job's wildcards (validated ranges)."""
    return fcc.Case(
        float(wildcards.D_size), float(wildcards.D_cohesion), int(wildcards.seed)
    )


def packing_params(wildcards):
    """Everything the initial packing depends on (system, D_size, seed)."""
    return fcc.canonical(
        {
            "system": config["system"],
            "D_size": float(wildcards.D_size),
            "seed": int(wildcards.seed),
        }
    )


def simulate_params(wildcards):
    """Everything a compression run depends on, and nothing else: delta_cohesion only
    for cohesive cases, so editing it re-runs exactly those."""
    c = case_of(wildcards)
    return fcc.canonical(
        {
            "case": {"D_size": c.D_size, "D_cohesion": c.D_cohesion, "seed": c.seed},
            "system": config["system"],
            "physics": fcc.case_physics(config, c.D_cohesion),
            "protocol": config["protocol"],
        }
    )


def case_attrs(wildcards):
    """Attributes stored in state.nc: case, physics and protocol values."""
    c = case_of(wildcards)
    attrs = {"D_size": c.D_size, "D_cohesion": c.D_cohesion, "seed": c.seed}
    attrs.update(config["physics"])
    attrs.update({f"protocol_{k}": v for k, v in config["protocol"].items()})
    attrs.update({f"system_{k}": v for k, v in config["system"].items()})
    return fcc.canonical(attrs)


def case_files(name):
    return [f"results/cases/{c}/{name}" for c in CASE_NAMES]


def sweep_sizes(name):
    """D_size values of a sweep (for figures)."""
    return sorted({float(v) for v in config["sweeps"].get(name, {}).get("D_size", [])})
