"""The axes of a sweep against the schema (``forcechains.config.axes`` defines them): which
keys an axis may set, each value checked against its key's definition, a ``variant`` value's
settings stored dotted (a named protocol resolved as the top level resolves it), and each
axis described with its units for the dataset's coordinate.
"""

from __future__ import annotations

from typing import Any

import jsonschema

from ..model.presets import PRESETS
from .axes import (
    CASE_AXES,
    REFUSED,
    SECTIONS,
    VARIANT,
    Axis,
    Value,
    away,
    default_value,
    keys,
    listed,
    text,
    value_of,
)
from .errors import ConfigError, allowed_by

#: Units of the settings an axis may vary (reduced units: d = 1, unit grain mass);
#: a numeric key not listed here gets units "see config/README.md", a choice none.
UNITS = {
    "physics.pressure": "force / d",
    "physics.K_rep": "force / d",
    "physics.delta_cohesion": "r_rep",
    "system.sites_per_row": "1",
    "system.rows": "1",
    "system.fraction_A": "1",
    "system.indenter_spacing": "d",
    "protocol.timestep": "time unit",
    "protocol.damping": "time unit",
    "protocol.max_steps": "1",
}


def _spec(schema: dict, key: str) -> dict | None:
    section, _, setting = key.partition(".")
    if section not in SECTIONS:
        return None
    return schema["properties"][section].get("properties", {}).get(setting)


def allowed_keys(schema: dict) -> list[str]:
    """The dotted keys an axis may set: every setting of SECTIONS, less REFUSED."""
    return sorted(
        f"{section}.{setting}"
        for section in SECTIONS
        for setting in schema["properties"][section].get("properties", {})
        if f"{section}.{setting}" not in REFUSED
    )


def axes(config: dict, schema: dict) -> list[Axis]:
    """The extra axes of a validated config, with their defaults (the config's values)."""
    out = []
    for key in keys(config):
        values = tuple(listed(config, key))
        if key == VARIANT:
            sets = tuple(sorted({k for n in values for k in away(config, key, n)}))
            shown = "; ".join(
                f"{n}: "
                + (
                    ", ".join(f"{k} = {text(v)}" for k, v in away(config, key, n).items())
                    or "the config's own"
                )
                for n in values
            )
            desc = f"named sets of settings (sweeps.<name>.variant), away from the config's: {shown}"
            out.append(Axis(key, default_value(config, key), "", desc, values, sets))
            continue
        spec = _spec(schema, key) or {}
        units = UNITS.get(key, "see config/README.md" if spec.get("type") in ("number", "integer") else "")
        out.append(Axis(key, value_of(config, key), units, spec.get("description", key), values, (key,)))
    return out


def _check_value(schema: dict, where: str, key: str, value: Any) -> Value:
    """``value`` checked against the schema's definition of ``key``; int or float as its type."""
    spec = _spec(schema, key)
    err = jsonschema.exceptions.best_match(jsonschema.Draft202012Validator(spec).iter_errors(value))
    numeric = spec.get("type") in ("number", "integer")
    if err is not None or (numeric and isinstance(value, bool)):
        shown = allowed_by(err) if err is not None else f"a value of type {spec['type']}"
        raise ConfigError(f"config key {where} = {value!r}: allowed is {shown}")
    if numeric:
        return int(value) if spec["type"] == "integer" else float(value)
    return value


def _refuse_key(schema: dict, where: str, key: str) -> None:
    allowed = allowed_keys(schema)
    if key not in allowed:
        why = f" ({REFUSED[key]})" if key in REFUSED else ""
        raise ConfigError(f"config key {where} is not an axis setting{why}: allowed keys are {allowed}")


def _named_protocol(schema: dict, where: str, proto: Any) -> dict[str, Any]:
    """Every protocol setting of a named protocol (the schema's defaults, the preset's, its
    overrides), as the top level resolves it (``validate.expand_preset``)."""
    name = proto if isinstance(proto, str) else proto["preset"]
    if name not in PRESETS:
        raise ConfigError(
            f"config key {where} = {name!r}: allowed is one of the named protocols {sorted(PRESETS)}"
        )
    props = schema["properties"]["protocol"]["properties"]
    full = {k: s["default"] for k, s in props.items() if "default" in s}
    full.update(PRESETS[name])
    if isinstance(proto, dict):
        full.update({k: v for k, v in proto.items() if k != "preset"})
    return {f"protocol.{k}": v for k, v in full.items()}


def flat(schema: dict, where: str, settings: dict) -> dict[str, Value]:
    """A variant value's settings as dotted keys, each checked against its key's definition."""
    out: dict[str, Any] = {}
    for k, v in (settings or {}).items():
        if "." in k:
            out[k] = v
        elif k == "protocol" and (isinstance(v, str) or (isinstance(v, dict) and "preset" in v)):
            out.update(_named_protocol(schema, f"{where}.protocol", v))
        elif k in SECTIONS and isinstance(v, dict):
            out.update({f"{k}.{s}": x for s, x in v.items()})
        else:
            raise ConfigError(
                f"config key {where}.{k} = {v!r}: allowed are settings of {list(SECTIONS)}, nested "
                "(system: {indenter: points}) or dotted (system.indenter: points)"
            )
    for k in out:
        _refuse_key(schema, f"{where}.{k}", k)
        out[k] = _check_value(schema, f"{where}.{k}", k, out[k])
    return dict(sorted(out.items()))


def check(config: dict, schema: dict) -> None:
    """Refuse an axis the schema does not allow, in the style of config.validate, and store
    each value as the config's types: a dotted key must be an allowed key, its name unique and
    each value valid for that key; a ``variant`` value's settings are stored dotted, one name
    means one set in every sweep, and it sets no key that is an axis of its own sweep."""
    names: dict[str, str] = {}
    seen: dict[str, dict] = {}
    for sweep, grid in config["sweeps"].items():
        for key in (k for k in grid if k not in CASE_AXES):
            where = f"sweeps.{sweep}.{key}"
            if key == VARIANT:
                grid[key] = {n: flat(schema, f"{where}.{n}", s) for n, s in grid[key].items()}
                for n, sets in grid[key].items():
                    if sets != seen.setdefault(n, sets):
                        raise ConfigError(
                            f"config key {where}.{n}: allowed is the same settings in every sweep"
                        )
                    clash = sorted(set(sets) & set(grid))
                    if clash:
                        raise ConfigError(
                            f"config key {where}.{n} sets {clash[0]}, an axis of the sweep: "
                            "allowed is one of them"
                        )
                continue
            _refuse_key(schema, where, key)
            other = names.setdefault(key.split(".")[-1], key)
            if other != key:
                raise ConfigError(
                    f"config key {where}: its axis name is that of {other}; allowed is one of them"
                )
            grid[key] = [_check_value(schema, f"{where}[{i}]", key, v) for i, v in enumerate(grid[key])]


def coords_attrs(axis: Axis) -> dict:
    """The attributes of an extra axis' dataset coordinate (``sets``: the dotted keys its
    values set, comma-separated)."""
    return {
        "description": axis.description,
        "units": axis.units,
        "config_key": axis.key,
        "default": axis.default if axis.numeric else text(axis.default),
        "sets": ", ".join(axis.sets),
    }
