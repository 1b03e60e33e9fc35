"""The axes of a sweep: one definition of what a sweep varies.

A sweep (``sweeps.<name>`` in the config) is a grid over axes: always ``D_size`` and
``D_cohesion``, and any others it lists. An axis is a name and a list of values, and **a
value is a named set of settings** of ``physics``, ``system`` or ``protocol`` (dotted keys):

- a dotted key with its values, ``physics.pressure: [1.0, 4.0, 16.0]`` or
  ``system.indenter: [plate, points]``, is the axis ``pressure`` (``indenter``) whose value
  ``16.0`` sets ``{physics.pressure: 16.0}``: the shorthand where a value names itself;
- ``variant: {name: settings}`` is the axis ``variant`` whose values are named by hand, each
  setting any keys: ``{damping_3: {protocol: {preset: fast, damping: 3.0}}, points:
  {system.indenter: points}}``. Settings are nested (``system: {...}``) or dotted; a named
  protocol (``protocol: paper``, ``protocol: {preset: fast, ...}``) sets every protocol key,
  as it does at the top level. :func:`check` stores them dotted.

The cases are the product of each sweep's axes and the seeds (the union over sweeps). A value
that sets nothing away from the config's own settings is the axis' default: a case there is
the case without the axis, so its name, directory and params are exactly those of the same
case of a sweep without the axis; a case elsewhere gets the fragment ``_<name><value>``
(``Dsize1.0_Dcoh0.0_seed1_pressure16.0``, ``..._seed1_variantdamping_3``). A setting that does
not enter a case is dropped from it: ``physics.delta_cohesion`` at D_cohesion 0
(``build.case_physics``), so a cohesionless case runs once for every delta.

``system.start`` is refused (the amorphous reference is built from it). The top-level
``variants`` key is the same axis ``variant`` given to every sweep, each value's cases in a
folder of their own (``results/variants/<name>/``, ``config.variants``): the spelling for a
value that changes what a whole sweep shares (its size, execution, analysis, the amorphous
reference, a benchmark's protocols). The claims and the paper's figures read a dataset at
each extra axis' default (``study.axis_select.at_default``). Which keys may be axes and
how a value is checked against the schema: ``config.axes_schema``.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from itertools import product
from typing import Any

from ..model.params import Case, fmt

#: The sections whose settings an axis value may set.
SECTIONS = ("physics", "system", "protocol")
#: The two axes every sweep has: name -> (units, description) (also the dataset's).
CASE_AXES = {
    "D_size": ("1", "size disorder: R_A,B = 0.5 (1 +- 0.1 D_size)"),
    "D_cohesion": ("1", "cohesion factor K_att / K_rep"),
}
#: The axis whose values are named by hand.
VARIANT = "variant"
#: Its value at the config's own settings where no listed value is (a sweep without the axis).
BASE = "config"
#: Keys that are refused as axes, with the reason.
REFUSED = {"system.start": "the amorphous reference of the order claims is built from it"}
Value = float | int | str | bool


@dataclass(frozen=True)
class Axis:
    """An extra axis of a config: its key (dotted, or ``variant``), the value that is the
    config's own (its default), its values in the order listed, and the keys they set."""

    key: str
    default: Value
    units: str
    description: str
    values: tuple = ()
    sets: tuple[str, ...] = ()

    @property
    def name(self) -> str:
        return self.key.split(".")[-1]

    @property
    def numeric(self) -> bool:
        return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in self.values)


@dataclass(frozen=True)
class SweepCase(Case):
    """A case with the values of its extra axes away from their defaults, as sorted
    ``(axis key, value)`` pairs; without them it is the plain (D_size, D_cohesion, seed)
    case, named as before."""

    axes: tuple[tuple[str, Value], ...] = ()

    @property
    def name(self) -> str:
        return super().name + "".join(f"_{k.split('.')[-1]}{text(v)}" for k, v in self.axes)

    @property
    def values(self) -> dict[str, Value]:
        return dict(self.axes)


def text(value: Value) -> str:
    """A value as case names and coordinates spell it (a float round-trips, a switch is
    ``true``/``false``)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, str)):
        return str(value)
    return fmt(value)


def keys(config: dict) -> list[str]:
    """The keys of the extra axes every sweep of ``config`` lists, sorted."""
    return sorted({k for sw in config["sweeps"].values() for k in sw if k not in CASE_AXES})


def value_of(config: dict, key: str) -> Any:
    """The config's value of a dotted key."""
    section, _, setting = key.partition(".")
    return config[section][setting]


def variant_values(config: dict) -> dict[str, dict[str, Value]]:
    """Every ``variant`` value of the sweeps, by name, with its dotted settings (:func:`check`
    made one name mean one set in every sweep)."""
    return {n: s for sw in config["sweeps"].values() for n, s in sw.get(VARIANT, {}).items()}


def assignments(config: dict, key: str, value: Value) -> dict[str, Value]:
    """The dotted settings an axis value sets: ``{key: value}`` for a dotted key, the named
    set for a ``variant`` (none for BASE)."""
    if key != VARIANT:
        return {key: value}
    return {} if value == BASE and value not in variant_values(config) else variant_values(config)[value]


def away(config: dict, key: str, value: Value) -> dict[str, Value]:
    """The settings of a value that differ from the config's own."""
    return {k: v for k, v in assignments(config, key, value).items() if value_of(config, k) != v}


def default_value(config: dict, key: str) -> Value:
    """The value of an axis that is the config's own: its key's value, or for ``variant`` the
    first value that sets nothing away from it (BASE where none does)."""
    if key != VARIANT:
        return value_of(config, key)
    return next((n for n in variant_values(config) if not away(config, VARIANT, n)), BASE)


def listed(config: dict, key: str) -> list[Value]:
    """The values of an axis in the order the sweeps list them, its default first where a
    sweep does not list it."""
    out = [] if all(key in sw for sw in config["sweeps"].values()) else [default_value(config, key)]
    for sw in config["sweeps"].values():
        out += [v for v in sw.get(key, []) if v not in out]
    return out


def apply(config: dict, values: dict[str, Value]) -> dict:
    """``config`` with the axis values' settings applied (``config`` itself where there are
    none, so a case at every default has exactly the params it had without the axes)."""
    sets = {k: v for key, value in values.items() for k, v in assignments(config, key, value).items()}
    if not sets:
        return config
    out = json.loads(json.dumps(config))
    for key, value in sets.items():
        section, _, setting = key.partition(".")
        out[section][setting] = value
    return out


def normalized(config: dict, D_cohesion: float, values: dict[str, Value]) -> tuple[tuple[str, Value], ...]:
    """The values a case keeps: those setting something away from the config's own that
    enters the case."""
    keep = {}
    for key, value in values.items():
        changed = away(config, key, value)
        if D_cohesion == 0.0:
            changed.pop("physics.delta_cohesion", None)
        if changed:
            keep[key] = value
    return tuple(sorted(keep.items()))


def points(config: dict) -> list[tuple[SweepCase, dict[str, Value]]]:
    """Every grid point of every sweep times the seeds, once each, sorted: the case that
    runs it and the point's value on each extra axis (the dataset's coordinates). Several
    points share a case where a value does not enter it (:func:`normalized`)."""
    extra = keys(config)
    order = {k: {v: i for i, v in enumerate(listed(config, k))} for k in extra}
    seen = set()
    for grid in config["sweeps"].values():
        lists = [
            grid["D_size"],
            grid["D_cohesion"],
            *(grid.get(k, [default_value(config, k)]) for k in extra),
        ]
        for ds, dc, *vals in product(*lists):
            for seed in config["seeds"]:
                seen.add(
                    (
                        float(ds),
                        float(dc),
                        int(seed),
                        tuple(order[k][v] for k, v in zip(extra, vals, strict=True)),
                    )
                )
    out = []
    for ds, dc, seed, idx in sorted(seen):
        at = {k: listed(config, k)[i] for k, i in zip(extra, idx, strict=True)}
        out.append((SweepCase(ds, dc, seed, normalized(config, dc, at)), at))
    return out


def cases(config: dict) -> list[SweepCase]:
    """The cases of a config: each once, sorted."""
    return sorted({c for c, _ in points(config)}, key=_order)


def _order(case: SweepCase) -> tuple:
    """Cases by (D_size, D_cohesion, seed), then their axis values (numbers as numbers)."""
    vals = tuple(
        (k, (0, v, "") if isinstance(v, (int, float)) and not isinstance(v, bool) else (1, 0, text(v)))
        for k, v in case.axes
    )
    return (case.D_size, case.D_cohesion, case.seed, vals)


def case_config(config: dict, case: Case) -> dict:
    """The config a case runs: its variant's with its axis values applied."""
    return apply(config, dict(getattr(case, "axes", ())))


def parse(config: dict, suffix: str) -> tuple[tuple[str, Value], ...]:
    """The axis values of a case-name suffix (``_pressure16.0``), the inverse of
    ``SweepCase.name``'s fragments; refuses a suffix the config's axes do not make."""
    out, rest = [], suffix
    for key in keys(config):
        name, values = key.split(".")[-1], listed(config, key)
        texts = {text(v): v for v in values}
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
            m = re.match(rf"_{re.escape(name)}([-+0-9.e]+?)(?=_[A-Za-z]|$)", rest)
            cast = int if isinstance(value_of(config, key), int) else float
            value = cast(m.group(1)) if m else None
        else:
            alts = "|".join(re.escape(t) for t in sorted(texts, key=len, reverse=True))
            m = re.match(rf"_{re.escape(name)}({alts})(?=_[A-Za-z]|$)", rest)
            value = texts[m.group(1)] if m else None
        if m:
            out.append((key, value))
            rest = rest[m.end() :]
    if rest:
        raise ValueError(f"case suffix {suffix!r}: not made of the axes {keys(config)}")
    return tuple(out)
