"""The parameter objects of a case, each built from a validated config by one function.

Defaults live in the schema only (``workflow/schemas/config.schema.yaml``): a config is
validated (which fills them in) before anything here reads it. The Snakemake rules
(``workflow/rules/common.smk``), the benchmarks and the tests all build their
``System``/``Physics``/``Protocol``/``Execution`` and the rule params through these
functions. Each rule param holds only what its step reads, so an edit re-runs exactly
the steps it affects.
"""

from __future__ import annotations

from dataclasses import fields
from pathlib import Path

from ..model.params import Case, Physics, System
from ..model.protocol import Execution, Protocol, read_keys
from . import validate as fcc
from . import variants as fcv

#: The repository the package is installed from (editable install: ``pip install -e .``).
ROOT = Path(__file__).resolve().parents[3]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"
DEFAULT_CONFIG = ROOT / "config" / "config.yaml"

#: The analysis keys each per-case analysis step reads; its rule receives only these.
ANALYSIS_KEYS: dict[str, tuple[str, ...]] = {
    "analyse": (
        "stress_tol",
        "min_chain_size",
        "tie_tol",
        "edge_mean",
        "peters_tolerance",
        "peters_min_length",
        "rdf_r_max",
        "rdf_dr",
    ),
    "claims": ("claim_alpha", "claim_margin"),
}


def validated(config: dict, *, sweep: bool = True) -> dict:
    """A validated copy of ``config`` with the schema's defaults filled in (``sweep=False``:
    read only for its parameter objects, so its analysis lengths are not checked against
    its packings; ``validate.validate``)."""
    return fcc.validate(fcv.deep_merge({}, config), SCHEMA, sweep=sweep)


def load(path: str | Path) -> dict:
    """The validated config of a YAML file, layered on the default config as the workflow
    layers a ``--configfile`` (``config.variants.layered``)."""
    return validated(fcv.layered(fcv.read_yaml(DEFAULT_CONFIG), fcv.read_yaml(path)))


def default_config(**sections: dict | str) -> dict:
    """The default sweep's config (``config/config.yaml``) with overrides layered on it as a
    study config is (``config.variants.layered``), validated. For tests, benchmarks and scripts."""
    return validated(fcv.layered(fcv.read_yaml(DEFAULT_CONFIG), sections))


def system_of(sites_per_row: int, rows: int, **settings) -> System:
    """``System`` of the given size, the rest from the default config and the schema (a
    System has no analysis lengths, so none is checked against its packing)."""
    sections = {"system": {"sites_per_row": sites_per_row, "rows": rows, **settings}}
    return system(validated(fcv.layered(fcv.read_yaml(DEFAULT_CONFIG), sections), sweep=False))


def physics_of(**settings) -> Physics:
    """``Physics`` of the default config with ``settings`` on top (delta_cohesion kept)."""
    return physics(default_config(physics=settings))


def protocol_of(settings: dict | str) -> Protocol:
    """``Protocol`` of ``settings`` (or a preset's name), the rest from the schema."""
    return protocol(default_config(protocol=settings))


def system(config: dict) -> System:
    """The lattice and indenter of a validated config."""
    return System(**config["system"])


def case_physics(config: dict, D_cohesion: float) -> dict:
    """The physics values a case depends on: ``delta_cohesion`` only where D_cohesion > 0
    (``None`` otherwise), so editing it re-runs only cohesive cases."""
    phys = dict(config["physics"])
    if D_cohesion == 0.0:
        phys["delta_cohesion"] = None
    return phys


def physics(config: dict, D_cohesion: float | None = None) -> Physics:
    """The physics of one case of a validated config (see ``case_physics``); without a
    D_cohesion, the config's physics whole (for any case)."""
    if D_cohesion is None:
        return Physics(**config["physics"])
    return Physics(**case_physics(config, D_cohesion))


def protocol(config: dict) -> Protocol:
    """The equilibration protocol of a validated config."""
    return Protocol(**config["protocol"])


def execution(config: dict) -> Execution:
    """MPI ranks and OpenMP threads of a validated config's LAMMPS runs (the start order,
    ``execution.longest_first``, is the workflow's: ``common.smk``'s ``expected_cost``)."""
    e = config["execution"]
    return Execution(tasks=e["tasks"], omp_threads=e["omp_threads"])


def case_protocol(config: dict) -> dict:
    """The protocol values a compression reads: the keys of its stop
    (``protocol.read_keys``), so editing another (e.g. velocity_tol under the force stop)
    re-runs nothing."""
    p = config["protocol"]
    return {k: p[k] for k in read_keys(p["stop"])}


def simulate_params(config: dict, case: Case) -> dict:
    """Everything a compression run depends on, and nothing else."""
    return fcv.canonical(
        {
            "case": {"D_size": case.D_size, "D_cohesion": case.D_cohesion, "seed": case.seed},
            "system": config["system"],
            "physics": case_physics(config, case.D_cohesion),
            "protocol": case_protocol(config),
        }
    )


def from_simulate_params(params: dict) -> tuple[System, Physics, Protocol, Case]:
    """The objects ``simulate_params`` describes (what the simulate job runs); a protocol
    key the stop does not read is absent there and ``None`` here."""
    proto = params["protocol"]
    return (
        System(**params["system"]),
        Physics(**params["physics"]),
        Protocol(**{f.name: proto.get(f.name) for f in fields(Protocol)}),
        Case(**params["case"]),
    )


def case_attrs(config: dict, case: Case) -> dict:
    """Attributes a case's ``state.nc`` records: the case, its physics, protocol and system
    (the simulate params, flattened; ``delta_cohesion`` absent where it does not apply, and
    the protocol keys its stop does not read)."""
    attrs: dict = {"D_size": case.D_size, "D_cohesion": case.D_cohesion, "seed": case.seed}
    attrs.update({k: v for k, v in case_physics(config, case.D_cohesion).items() if v is not None})
    # netCDF attributes have no boolean type: a switch is stored as 0 / 1
    proto = case_protocol(config)
    attrs.update({f"protocol_{k}": int(v) if isinstance(v, bool) else v for k, v in proto.items()})
    attrs.update({f"system_{k}": v for k, v in config["system"].items()})
    return fcv.canonical(attrs)


def analysis_params(config: dict, step: str) -> dict:
    """The analysis settings ``step`` (analyse, claims) reads, and no others."""
    return fcv.canonical({k: config["analysis"][k] for k in ANALYSIS_KEYS[step]})


def results_hash(config: dict) -> str:
    """Hash of what a sweep's results depend on: the validated config without its
    ``execution`` block (ranks and threads change round-off, not the model) and its ``docs``
    block (which summary of the results the docs target writes)."""
    return fcv.config_hash({k: v for k, v in config.items() if k not in ("execution", "docs")})
