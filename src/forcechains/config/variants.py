"""A config's layers and what it expands to: a study config on the default one, the variants
and the amorphous references of a sweep (each validated like a config of its own), the cases,
and the canonical form and hash of a config.

A case is (D_size, D_cohesion, seed), and its values of any extra axes a sweep lists
(``forcechains.config.axes``). The cases of a config are the union of every sweep's grid times the
seeds; a point shared by two sweeps is one case.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import yaml

from ..model.params import Case
from . import axes as fcaxes
from .errors import ConfigError
from .layout import check_docs
from .validate import validate


def cases(config: dict) -> list[Case]:
    """Union of every sweep's grid (the product of its axes) times the seeds, sorted, each
    case once (``axes.cases``: a case at every axis default is the plain case)."""
    return fcaxes.cases(config)


def config_hash(config: dict) -> str:
    """SHA-256 (first 16 hex digits) of the canonical JSON of the config."""
    return hashlib.sha256(json.dumps(config, sort_keys=True).encode()).hexdigest()[:16]


def canonical(value: Any) -> Any:
    """Nested dicts with sorted keys: Snakemake compares params by their text, so key
    order in a hand-edited config must not trigger re-runs."""
    if isinstance(value, dict):
        return {k: canonical(value[k]) for k in sorted(value)}
    if isinstance(value, list):
        return [canonical(v) for v in value]
    return value


def deep_merge(base: dict, overrides: dict) -> dict:
    """A copy of ``base`` with ``overrides`` applied key by key (nested dicts merged)."""
    out = json.loads(json.dumps(base))
    for k, v in overrides.items():
        out[k] = deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


#: Keys a study config replaces whole when layered on the default config: a study names the
#: sweeps, seeds and variants it runs (merging them would add the default's), and a protocol
#: is one preset or one set of settings (``{preset: fast, damping: 3}`` to change one).
REPLACED_WHOLE = ("protocol", "sweeps", "seeds", "variants")


def read_yaml(path: str | Path) -> dict:
    """The mapping of a YAML config file (empty for an empty file)."""
    return yaml.safe_load(Path(path).read_text()) or {}


def layered(base: dict, study: dict) -> dict:
    """A study config on top of the default one: ``study``'s keys override ``base``'s, nested
    sections (system, physics, analysis, ...) key by key, the keys of REPLACED_WHOLE whole.
    A study config then states only what it changes."""
    out = deep_merge(base, {k: v for k, v in study.items() if k not in REPLACED_WHOLE})
    out.update({k: json.loads(json.dumps(study[k])) for k in REPLACED_WHOLE if k in study})
    return out


def benchmark_seed_sets(config: dict) -> dict[str, list[int]]:
    """The seed sets of a benchmark config: ``{"choose": [...], "confirm": [...]}``.

    ``choose`` is ``benchmark.choose_seeds`` (absent: all of ``seeds``); ``confirm`` is
    ``benchmark.confirm_seeds``, left out when absent or empty.
    """
    bench = config.get("benchmark", {})
    out = {"choose": list(bench.get("choose_seeds", config["seeds"]))}
    if bench.get("confirm_seeds"):
        out["confirm"] = list(bench["confirm_seeds"])
    return out


def check_benchmark(config: dict) -> None:
    """Refuse a benchmark whose protocols are not variants (the twin must differ from the
    reference) or whose seed sets are not disjoint subsets of ``seeds``."""
    bench, variants = config.get("benchmark"), sorted(config.get("variants") or {})
    if bench is None:
        return
    for key in ("reference", "twin", "viscous_reference"):
        name = bench.get(key)
        if name is not None and name not in variants:
            raise ConfigError(
                f"config key benchmark.{key} = {name!r}: allowed is the name of a variant ({variants})"
            )
    if bench.get("twin") == bench.get("reference"):
        raise ConfigError(
            f"config key benchmark.twin = {bench['twin']!r}: allowed is a variant other than "
            f"benchmark.reference (the reference with only the neighbour skin changed)"
        )
    for key in ("choose_seeds", "confirm_seeds"):
        outside = [s for s in bench.get(key, []) if s not in config["seeds"]]
        if outside:
            raise ConfigError(
                f"config key benchmark.{key} = {bench[key]!r}: allowed is a subset of seeds "
                f"{config['seeds']!r} ({outside} not among them)"
            )
    sets = benchmark_seed_sets(config)
    shared = sorted(set(sets["choose"]) & set(sets.get("confirm", [])))
    if shared:
        raise ConfigError(
            f"config key benchmark.confirm_seeds = {sets['confirm']!r}: allowed are seeds disjoint from "
            f"benchmark.choose_seeds {sets['choose']!r} ({shared} in both)"
        )


def variant_configs(config: dict, schema_path: str | Path) -> dict[str, dict]:
    """Configs of the sweep's variants, keyed by their results sub-directory.

    Without ``variants`` that is just ``{"": config}`` (results/cases/...). With
    ``variants: {name: overrides}`` each name gives ``"variants/<name>/"`` with the
    overrides merged into the config and validated like a config of its own.
    """
    variants = config.get("variants")
    check_benchmark(config)
    check_docs(config)
    if not variants:
        return {"": config}
    if "study" not in config:
        raise ConfigError("config key study is missing: it is required when variants are given")
    out = {}
    base = {k: v for k, v in config.items() if k not in ("variants", "study", "benchmark", "docs")}
    for name, overrides in variants.items():
        overrides = dict(overrides or {})
        proto = overrides.get("protocol")
        whole = isinstance(proto, str) or (isinstance(proto, dict) and "preset" in proto)
        if whole:  # a named protocol replaces the base's, it is not merged into it
            overrides.pop("protocol")
        merged = deep_merge(base, overrides)
        if whole:
            merged["protocol"] = proto
        try:
            out[f"variants/{name}/"] = validate(merged, schema_path)
        except ConfigError as err:
            raise ConfigError(f"in variants.{name}: {err}") from err
    return out


#: The sections a top-level variant may set that make its results differ (execution does not).
VARIED_SECTIONS = ("system", "physics", "protocol", "analysis")


def variant_axis(config: dict, variants: dict[str, dict]) -> dict:
    """The top-level ``variants`` as the axis ``variant`` (``config.axes``): the attributes of
    the study dataset's ``variant`` coordinate, as an in-sweep axis' (``axes_schema.coords_attrs``):
    each value's settings away from the config's own, the first value setting none as the
    default (``axes.BASE`` where none does), and the keys the values set."""

    def leaves(c: dict) -> dict:
        return {f"{s}.{k}": v for s in VARIED_SECTIONS for k, v in c[s].items()}

    base = leaves(config)
    away = {
        vdir.split("/")[1]: {k: v for k, v in leaves(c).items() if base.get(k) != v}
        for vdir, c in variants.items()
        if vdir
    }
    shown = "; ".join(
        f"{n}: " + (", ".join(f"{k} = {fcaxes.text(v)}" for k, v in a.items()) or "the config's own")
        for n, a in away.items()
    )
    return {
        "description": f"named sets of settings (variants), away from the config's: {shown}",
        "units": "",
        "config_key": "variants",
        "default": next((n for n, a in away.items() if not a), fcaxes.BASE),
        "sets": ", ".join(sorted({k for a in away.values() for k in a})),
    }


#: Results sub-directory of a sweep's amorphous reference, below the sweep's own.
REFERENCE_DIR = "reference/"


def reference_config(config: dict, schema_path: str | Path) -> dict | None:
    """The config of a sweep's amorphous reference (``order_reference``), or None if it has
    none: the sweep's validated config with ``system.start: amorphous``, one sweep of the
    reference's D_size at D_cohesion 0 and the reference's seeds; everything else (system
    size, physics, protocol, execution, analysis) is the sweep's. It has no reference,
    variants, study, benchmark or docs of its own."""
    ref = config.get("order_reference", {})
    if not ref.get("D_size"):
        return None
    out = {k: v for k, v in config.items() if k not in ("variants", "study", "benchmark", "docs")}
    out = deep_merge(out, {"system": {"start": "amorphous"}})
    out["sweeps"] = {"order_reference": {"D_size": list(ref["D_size"]), "D_cohesion": [0.0]}}
    out["seeds"] = list(ref["seeds"])
    out["order_reference"] = {"D_size": []}
    try:
        return validate(out, schema_path)
    except ConfigError as err:
        raise ConfigError(f"in order_reference: {err}") from err


def reference_configs(variants: dict[str, dict], schema_path: str | Path) -> dict[str, dict]:
    """The amorphous references of a sweep's variants (``variant_configs``), keyed by their
    results sub-directory: ``reference/`` for the sweep itself, ``variants/<name>/reference/``
    for a variant; a variant without a reference is left out."""
    out = {}
    for vdir, c in variants.items():
        ref = reference_config(c, schema_path)
        if ref is not None:
            out[f"{vdir}{REFERENCE_DIR}"] = ref
    return out


def sweep_configs(config: dict, schema_path: str | Path) -> dict[str, dict]:
    """Every sweep a run of ``config`` makes, keyed by its results sub-directory, as the
    workflow builds them (common.smk's ``CONFIGS``): its variants (or itself) and their
    amorphous references."""
    variants = variant_configs(config, schema_path)
    return {**variants, **reference_configs(variants, schema_path)}
