"""Sweep configuration: validation against the JSON schema, and the list of cases.

A case is (D_size, D_cohesion, seed), and its values of any extra axes a sweep lists
(``forcechains.config.axes``). The cases of a config are the union of every sweep's grid times the
seeds; a point shared by two sweeps is one case.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from ..model.params import Case, radii
from ..model.presets import PRESETS
from ..model.protocol import FIRE_METHODS
from . import axes as fcaxes


class ConfigError(ValueError):
    """The configuration is invalid; the message names key, value and what is allowed."""


#: The schema's bounds keywords and how a message writes them.
BOUNDS = (("minimum", ">="), ("exclusiveMinimum", ">"), ("maximum", "<="), ("exclusiveMaximum", "<"))


def bounds(spec: dict, fmt: str = "") -> list[str]:
    """The bounds a schema entry sets, e.g. ``[">= 0", "<= 1"]`` (values in format ``fmt``)."""
    return [f"{word} {spec[key]:{fmt}}" for key, word in BOUNDS if key in spec]


def _allowed(error: jsonschema.ValidationError) -> str:
    s = error.schema if isinstance(error.schema, dict) else {}
    v = error.validator
    if v in ("minimum", "maximum", "exclusiveMinimum", "exclusiveMaximum", "type"):
        parts = [f"a value of type {s['type']}"] if "type" in s else []
        return " ".join(parts + bounds(s)) or error.message
    if v == "enum":
        return f"one of {s.get('enum')}"
    if v == "required":
        return f"the keys {s.get('required')} must all be present"
    if v == "additionalProperties":
        return f"only the keys {sorted(s.get('properties', {}))}"
    if v == "minItems":
        return f"a list of at least {s.get('minItems')} value(s)"
    if v == "uniqueItems":
        return "a list without duplicate values"
    if v == "minProperties":
        return "at least one entry"
    return error.message


def _key(path: Any) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "<top level>"


def _fill_defaults(instance: dict, schema: dict) -> None:
    for key, sub in schema.get("properties", {}).items():
        if key not in instance and "default" in sub:
            instance[key] = json.loads(json.dumps(sub["default"]))
        if isinstance(instance.get(key), dict):
            _fill_defaults(instance[key], sub)


def _integers_as_int(instance: Any, schema: dict) -> None:
    """JSON Schema accepts 10.0 as an integer; hand such values on as int (e.g. to
    ``mpiexec -n``)."""
    if isinstance(instance, dict):
        for key, sub in schema.get("properties", {}).items():
            if key not in instance:
                continue
            if sub.get("type") == "integer" and isinstance(instance[key], float):
                instance[key] = int(instance[key])
            elif sub.get("type") == "array" and sub.get("items", {}).get("type") == "integer":
                instance[key] = [int(v) if isinstance(v, float) else v for v in instance[key]]
            else:
                _integers_as_int(instance[key], sub)
        extra = schema.get("additionalProperties")
        if isinstance(extra, dict):
            for key in set(instance) - set(schema.get("properties", {})):
                _integers_as_int(instance[key], extra)


def _reject_nonfinite(value: Any, path: list) -> None:
    if isinstance(value, float) and not math.isfinite(value):
        raise ConfigError(f"config key {_key(path)} = {value!r}: allowed is a finite number")
    if isinstance(value, dict):
        for k, v in value.items():
            _reject_nonfinite(v, [*path, k])
    if isinstance(value, list):
        for k, v in enumerate(value):
            _reject_nonfinite(v, [*path, k])


#: YAML 1.2 floats in exponent form without a dot or exponent sign ("1.0e5", "1e-4"),
#: which PyYAML (YAML 1.1) loads as strings.
_YAML12_FLOAT = re.compile(r"^[-+]?(\d+(\.\d*)?|\.\d+)[eE][-+]?\d+$")


def _coerce_exponent_floats(value: Any) -> Any:
    if isinstance(value, str) and _YAML12_FLOAT.match(value):
        return float(value)
    if isinstance(value, dict):
        return {k: _coerce_exponent_floats(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_coerce_exponent_floats(v) for v in value]
    return value


def expand_preset(config: dict) -> None:
    """Resolve a named protocol (in place): ``protocol: <name>`` becomes the preset's
    settings, ``protocol: {preset: <name>, ...}`` the preset's settings with the given ones
    on top. Names are those of ``presets.PRESETS``."""
    proto = config.get("protocol")
    if isinstance(proto, dict) and "preset" in proto:
        name, key = proto["preset"], "protocol.preset"
        overrides = {k: v for k, v in proto.items() if k != "preset"}
    elif isinstance(proto, str):
        name, key, overrides = proto, "protocol", {}
    else:
        return
    if name not in PRESETS:
        raise ConfigError(
            f"config key {key} = {name!r}: allowed is a mapping of protocol settings "
            f"or one of the named protocols {sorted(PRESETS)}"
        )
    config["protocol"] = {**PRESETS[name], **overrides}


def validate(config: dict, schema_path: str | Path) -> dict:
    """Validate ``config`` against the schema and fill defaults (in place; returned).

    Raises :class:`ConfigError` with one message naming the key, the value and what
    is allowed, for the first violation found.
    """
    schema = yaml.safe_load(Path(schema_path).read_text())
    expand_preset(config)
    config.update(_coerce_exponent_floats(dict(config)))
    _reject_nonfinite(config, [])
    validator = jsonschema.Draft202012Validator(schema)
    errors = sorted(validator.iter_errors(config), key=lambda e: (len(e.path), list(map(str, e.path))))
    if errors:
        e = errors[0]
        if e.validator == "additionalProperties":
            extra = sorted(set(e.instance) - set(e.schema.get("properties", {})))
            raise ConfigError(
                f"config key {_key([*e.path, extra[0]])} is unknown: allowed keys in "
                f"{_key(e.path)} are {sorted(e.schema.get('properties', {}))}"
            )
        if e.validator == "required":
            missing = [k for k in e.schema["required"] if k not in e.instance]
            raise ConfigError(f"config key {_key([*e.path, missing[0]])} is missing: it is required")
        raise ConfigError(f"config key {_key(e.path)} = {e.instance!r}: allowed is {_allowed(e)}")
    _fill_defaults(config, schema)
    # the reference's seeds default to the sweep's own (a value the schema cannot hold)
    config["order_reference"].setdefault("seeds", list(config["seeds"]))
    _integers_as_int(config, schema)
    check_physics(config)
    check_fire_step(config)
    check_axes(config, schema)
    return config


def check_axes(config: dict, schema: dict) -> None:
    """Refuse a sweep's extra axis the schema does not allow (``axes.check``), and a point
    of the axes whose settings the model refuses (check_physics, check_fire_step)."""
    fcaxes.check(config, schema)
    combos = {tuple(sorted(at.items())) for _, at in fcaxes.points(config)}
    for combo in sorted(combos):
        applied = fcaxes.apply(config, dict(combo))
        try:
            check_physics(applied)
            check_fire_step(applied)
        except ConfigError as err:
            where = ", ".join(f"{k} = {v!r}" for k, v in combo)
            raise ConfigError(f"at the sweep point {where}: {err}") from err


#: Largest mean contact overlap accepted, as a fraction of the smallest radius.
MAX_MEAN_OVERLAP = 0.01


def check_physics(config: dict) -> None:
    """Refuse loads outside the small-overlap contact model, with the reason.

    In the triangular lattice each contact carries F = P a / sqrt(3), so the mean
    overlap is F / K_rep; it must stay below MAX_MEAN_OVERLAP of the smallest radius
    (force chains carry several times the mean).
    """
    P, K = config["physics"]["pressure"], config["physics"]["K_rep"]
    sizes = [d for sw in config["sweeps"].values() for d in sw["D_size"]]
    for D in sorted(set(sizes)):
        R_A, R_B = radii(D)
        overlap = P * 2 * R_A / (math.sqrt(3) * K)
        if overlap > MAX_MEAN_OVERLAP * R_B:
            limit = MAX_MEAN_OVERLAP * R_B * math.sqrt(3) * K / (2 * R_A)
            raise ConfigError(
                f"config key physics.pressure = {P!r} with physics.K_rep = {K!r}: at D_size = {D} the mean "
                f"contact overlap P a / (sqrt(3) K_rep) = {overlap:.3g} exceeds {MAX_MEAN_OVERLAP:.0%} of "
                f"the smallest radius {R_B:g}, outside the small-overlap contact model; "
                f"allowed is pressure <= {limit:.4g}"
            )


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
    if not variants:
        return {"": config}
    if "study" not in config:
        raise ConfigError("config key study is missing: it is required when variants are given")
    out = {}
    base = {k: v for k, v in config.items() if k not in ("variants", "study", "benchmark")}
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


#: Results sub-directory of a sweep's amorphous reference, below the sweep's own.
REFERENCE_DIR = "reference/"


def reference_config(config: dict, schema_path: str | Path) -> dict | None:
    """The config of a sweep's amorphous reference (``order_reference``), or None if it has
    none: the sweep's validated config with ``system.start: amorphous``, one sweep of the
    reference's D_size at D_cohesion 0 and the reference's seeds; everything else (system
    size, physics, protocol, execution, analysis) is the sweep's. It has no reference,
    variants, study or benchmark of its own."""
    ref = config.get("order_reference", {})
    if not ref.get("D_size"):
        return None
    out = {k: v for k, v in config.items() if k not in ("variants", "study", "benchmark")}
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


#: The stable Verlet step of the hex lattice's highest mode at K_rep = 1e5 and unit mass:
#: 2 / sqrt(6 K_rep / m) = 2.58e-3 (omega^2 = 6 K_rep / m at the Brillouin zone's M points,
#: nearest-neighbour springs K_rep; tested), rounded; it scales as sqrt(m / K_rep).
STABLE_STEP_AT_1E5 = 2.6e-3


def check_fire_step(config: dict) -> None:
    """Refuse a FIRE stage whose largest step fire_tmax x timestep exceeds the stable step
    2.6e-3 sqrt(1e5 / K_rep): FIRE would spend its steps on blow-ups and step-backs."""
    q, K = config["protocol"], config["physics"]["K_rep"]
    if q.get("method") not in FIRE_METHODS:
        return
    limit = STABLE_STEP_AT_1E5 * math.sqrt(1.0e5 / K)
    if q["fire_tmax"] * q["timestep"] > limit:
        raise ConfigError(
            f"config key protocol.fire_tmax = {q['fire_tmax']!r} with protocol.timestep = {q['timestep']!r}: "
            f"FIRE's largest step fire_tmax x timestep = {q['fire_tmax'] * q['timestep']:.3g} exceeds the "
            f"stable step {limit:.3g} at K_rep = {K!r}; allowed is fire_tmax <= {limit / q['timestep']:.4g}"
        )
