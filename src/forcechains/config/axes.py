"""The axes of a sweep: one definition of what a sweep varies.

A sweep (``sweeps.<name>`` in the config) is a grid over axes: always ``D_size`` and
``D_cohesion``, and any numeric setting of ``physics``, ``system`` or ``protocol`` named by
its dotted key, e.g. ``physics.pressure: [1.0, 4.0, 16.0]``. The cases are the product of
each sweep's axes and the seeds (the union over sweeps). An extra axis has

- a name, the key's last part (``pressure``): the case-name fragment, the dataset dimension
  and the figure ``fig_nf_vs_<name>``;
- a default, the value of its key in the sweep's (variant's) config: a case at the default
  is the case without the axis, so its name, directory and params are exactly those of the
  same case of a sweep without the axis, and a case elsewhere gets the fragment
  ``_<name><value>`` (``Dsize1.0_Dcoh0.0_seed1_pressure16.0``);
- units and a description (the dataset coordinate's attributes, the figure's axis label).

A value that does not enter a case is dropped from it: ``physics.delta_cohesion`` at
D_cohesion 0 (``build.case_physics``), so a cohesionless case runs once for every delta.

Only numeric keys are axes; ``system.start`` is refused too (the amorphous reference is
built from it). A switch or a named model choice (``system.indenter``, ``protocol.method``,
``protocol.stop``) is compared as ``variants`` instead. The claims and the paper's figures
read a dataset at each extra axis' default (:func:`at_default`).
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable
from dataclasses import dataclass
from itertools import product

import jsonschema
import numpy as np

from ..model.params import Case, fmt
from .errors import ConfigError, _allowed

#: The sections whose settings may be axes.
SECTIONS = ("physics", "system", "protocol")
#: The two axes every sweep has: name -> (units, description) (also the dataset's).
CASE_AXES = {
    "D_size": ("1", "size disorder: R_A,B = 0.5 (1 +- 0.1 D_size)"),
    "D_cohesion": ("1", "cohesion factor K_att / K_rep"),
}
#: Keys that are refused as axes although numeric-free or present, with the reason.
REFUSED = {"system.start": "the amorphous reference of the order claims is built from it"}
#: Units of the settings an axis may vary (reduced units: d = 1, unit grain mass);
#: a key not listed here gets its schema description and units "see config/README.md".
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


class AxisError(ValueError):
    """An axis the schema does not allow (config.ConfigError re-raises the message)."""


@dataclass(frozen=True)
class Axis:
    """An extra axis of a config: its dotted key, and the default of that key there."""

    key: str
    default: float
    units: str
    description: str

    @property
    def name(self) -> str:
        return self.key.split(".")[-1]

    def fragment(self, value: float) -> str:
        """The case-name fragment of a value away from the default."""
        return f"_{self.name}{_text(value)}"


@dataclass(frozen=True)
class SweepCase(Case):
    """A case with the values of its extra axes away from their defaults, as sorted
    ``(dotted key, value)`` pairs; without them it is the plain (D_size, D_cohesion, seed)
    case, named as before."""

    axes: tuple[tuple[str, float], ...] = ()

    @property
    def name(self) -> str:
        return super().name + "".join(f"_{k.split('.')[-1]}{_text(v)}" for k, v in self.axes)

    @property
    def values(self) -> dict[str, float]:
        return dict(self.axes)


def _text(value: float) -> str:
    return str(value) if isinstance(value, int) and not isinstance(value, bool) else fmt(value)


def keys(config: dict) -> list[str]:
    """The dotted keys every sweep of ``config`` lists beside D_size and D_cohesion, sorted."""
    return sorted({k for sw in config["sweeps"].values() for k in sw if "." in k})


def _spec(schema: dict, key: str) -> dict | None:
    section, _, setting = key.partition(".")
    if section not in SECTIONS:
        return None
    return schema["properties"][section].get("properties", {}).get(setting)


def allowed_keys(schema: dict) -> list[str]:
    """The dotted keys an axis may name: the numeric settings of SECTIONS, less REFUSED."""
    out = []
    for section in SECTIONS:
        for setting, spec in schema["properties"][section].get("properties", {}).items():
            key = f"{section}.{setting}"
            if spec.get("type") in ("number", "integer") and key not in REFUSED:
                out.append(key)
    return sorted(out)


def axes(config: dict, schema: dict) -> list[Axis]:
    """The extra axes of a validated config, with their defaults (the config's values)."""
    out = []
    for key in keys(config):
        section, _, setting = key.partition(".")
        spec = _spec(schema, key) or {}
        out.append(
            Axis(
                key,
                config[section][setting],
                UNITS.get(key, "see config/README.md"),
                spec.get("description", key),
            )
        )
    return out


def check(config: dict, schema: dict) -> None:
    """Refuse an axis the schema does not allow, in the style of config.validate: its key
    must be an allowed key (:func:`allowed_keys`), its name unique, and each value valid for
    that key (the schema's own definition); values are made int or float as the key's type."""
    allowed = allowed_keys(schema)
    names: dict[str, str] = {}
    for sweep, grid in config["sweeps"].items():
        for key in (k for k in grid if "." in k):
            where = f"sweeps.{sweep}.{key}"
            if key not in allowed:
                why = f" ({REFUSED[key]})" if key in REFUSED else ""
                raise ConfigError(
                    f"config key {where} is not an axis{why}: allowed axis keys are {allowed} "
                    "(a named model choice is compared as variants)"
                )
            other = names.setdefault(key.split(".")[-1], key)
            if other != key:
                raise ConfigError(
                    f"config key {where}: its axis name is that of {other}; allowed is one of them"
                )
            spec = _spec(schema, key)
            for i, value in enumerate(grid[key]):
                err = jsonschema.exceptions.best_match(
                    jsonschema.Draft202012Validator(spec).iter_errors(value)
                )
                if err is not None or isinstance(value, bool):
                    text = _allowed(err) if err is not None else f"a value of type {spec['type']}"
                    raise ConfigError(f"config key {where}[{i}] = {value!r}: allowed is {text}")
            cast = int if spec["type"] == "integer" else float
            grid[key] = [cast(v) for v in grid[key]]


def apply(config: dict, values: dict[str, float]) -> dict:
    """``config`` with the axis values set (``config`` itself where there are none, so a case
    at every default has exactly the params it had without the axes)."""
    if not values:
        return config
    out = json.loads(json.dumps(config))
    for key, value in values.items():
        section, _, setting = key.partition(".")
        out[section][setting] = value
    return out


def normalized(config: dict, D_cohesion: float, values: dict[str, float]) -> tuple[tuple[str, float], ...]:
    """The values a case keeps: those away from the config's own, and entering the case."""
    keep = {}
    for key, value in values.items():
        section, _, setting = key.partition(".")
        if value == config[section][setting]:
            continue
        if key == "physics.delta_cohesion" and D_cohesion == 0.0:
            continue
        keep[key] = value
    return tuple(sorted(keep.items()))


def points(config: dict) -> list[tuple[SweepCase, dict[str, float]]]:
    """Every grid point of every sweep times the seeds, once each, sorted: the case that
    runs it and the point's value on each extra axis (the dataset's coordinates). Several
    points share a case where a value does not enter it (:func:`normalized`)."""
    extra = keys(config)
    default = {k: config[k.split(".")[0]][k.split(".")[1]] for k in extra}
    seen = set()
    for grid in config["sweeps"].values():
        lists = [grid["D_size"], grid["D_cohesion"], *(grid.get(k, [default[k]]) for k in extra)]
        for ds, dc, *vals in product(*lists):
            for seed in config["seeds"]:
                seen.add((float(ds), float(dc), int(seed), tuple(vals)))
    out = []
    for ds, dc, seed, vals in sorted(seen):
        at = dict(zip(extra, vals, strict=True))
        out.append((SweepCase(ds, dc, seed, normalized(config, dc, at)), at))
    return out


def cases(config: dict) -> list[SweepCase]:
    """The cases of a config: each once, sorted (``config.cases``)."""
    return sorted({c for c, _ in points(config)}, key=lambda c: (c.D_size, c.D_cohesion, c.seed, c.axes))


def case_config(config: dict, case: Case) -> dict:
    """The config a case runs: its variant's with its axis values applied."""
    return apply(config, dict(getattr(case, "axes", ())))


def parse(config: dict, suffix: str) -> tuple[tuple[str, float], ...]:
    """The axis values of a case-name suffix (``_pressure16.0``), the inverse of
    ``SweepCase.name``'s fragments; refuses a suffix the config's axes do not make."""
    out, rest = [], suffix
    for key in keys(config):
        name = key.split(".")[-1]
        m = re.match(rf"_{re.escape(name)}([-+0-9.e]+?)(?=_[A-Za-z]|$)", rest)
        if m:
            section, _, setting = key.partition(".")
            cast = int if isinstance(config[section][setting], int) else float
            out.append((key, cast(m.group(1))))
            rest = rest[m.end() :]
    if rest:
        raise ValueError(f"case suffix {suffix!r}: not made of the axes {keys(config)}")
    return tuple(out)


# ---------------------------------------------------------------------------------------
# Datasets: a dimension per extra axis; reading a dataset at the defaults


def coords_attrs(axis: Axis) -> dict:
    """The attributes of an extra axis' dataset coordinate."""
    return {
        "description": axis.description,
        "units": axis.units,
        "config_key": axis.key,
        "default": axis.default,
    }


def extra_dims(ds) -> list[str]:
    """The dataset's extra-axis dimensions (coordinates with a ``config_key``)."""
    return [d for d in ds.dims if d in ds.coords and "config_key" in ds[d].attrs]


def at_default(ds, keep: Iterable[str] = ()):
    """``ds`` at the default of each extra axis but those in ``keep`` (the value nearest it
    where the sweep lacks it), the selection noted in ``attrs["axes_selected"]``; ``ds``
    itself without any."""
    notes = []
    for dim in [d for d in extra_dims(ds) if d not in keep]:
        default = float(ds[dim].attrs["default"])
        vals = ds[dim].values.astype(float)
        pick = vals[int(np.argmin(np.abs(vals - default)))]
        notes.append(
            f"{dim} = {pick:g}"
            + (" (the default)" if pick == default else f" (nearest the default {default:g})")
        )
        ds = ds.sel({dim: pick}, drop=True)
    if notes:
        ds.attrs["axes_selected"] = "; ".join(notes)
    return ds
