"""Sweep configuration: validation against the JSON schema, with one message naming the key,
the value and what is allowed, and the checks the schema cannot state (the small-overlap load,
the analysis lengths against the packings, ``lengths``, and every point of a sweep's extra
axes, ``forcechains.config.axes``).
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

import jsonschema
import yaml

from ..model.params import radii
from ..model.presets import PRESETS
from . import axes as fcaxes
from . import axes_schema
from .errors import ConfigError, allowed_by
from .lengths import check_lengths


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
                # pragma: no mutate start, validated
                instance[key] = [int(v) if isinstance(v, float) else v for v in instance[key]]
                # pragma: no mutate end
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


def validate(config: dict, schema_path: str | Path, *, sweep: bool = True) -> dict:
    """Validate ``config`` against the schema and fill defaults (in place; returned).
    ``sweep=False`` is for a config read only for its parameter objects (``build.system_of``),
    never run: its analysis lengths are not checked against its packings.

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
        raise ConfigError(f"config key {_key(e.path)} = {e.instance!r}: allowed is {allowed_by(e)}")
    _fill_defaults(config, schema)
    # the reference's seeds default to the sweep's own (a value the schema cannot hold)
    config["order_reference"].setdefault("seeds", list(config["seeds"]))
    _integers_as_int(config, schema)
    check_physics(config)
    if sweep:
        check_lengths(config)
    check_axes(config, schema, sweep=sweep)
    return config


def check_axes(config: dict, schema: dict, *, sweep: bool = True) -> None:
    """Refuse a sweep's extra axis the schema does not allow (``axes_schema.check``), and a point
    of the axes whose settings the model refuses (check_physics) or whose packing cannot fit
    the analysis lengths (``lengths.check_lengths``)."""
    axes_schema.check(config, schema)
    combos = {tuple(sorted(at.items())) for _, at in fcaxes.points(config)}
    for combo in sorted(combos):
        applied = fcaxes.apply(config, dict(combo))
        try:
            check_physics(applied)
            if sweep:
                check_lengths(applied)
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
