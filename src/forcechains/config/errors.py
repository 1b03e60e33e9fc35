"""A config error, and how its message writes what the schema allows (below both validation
and the sweep axes, which raise it).
"""

from __future__ import annotations

import jsonschema


class ConfigError(ValueError):
    """The configuration is invalid; the message names key, value and what is allowed."""


#: The schema's bounds keywords and how a message writes them.
BOUNDS = (("minimum", ">="), ("exclusiveMinimum", ">"), ("maximum", "<="), ("exclusiveMaximum", "<"))


def bounds(spec: dict, fmt: str = "") -> list[str]:
    """The bounds a schema entry sets, e.g. ``[">= 0", "<= 1"]`` (values in format ``fmt``)."""
    return [f"{word} {spec[key]:{fmt}}" for key, word in BOUNDS if key in spec]


def allowed_by(error: jsonschema.ValidationError) -> str:
    s = error.schema if isinstance(error.schema, dict) else {}  # pragma: no mutate: boolschema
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
