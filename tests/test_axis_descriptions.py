"""How a sweep's extra axes describe themselves (``config.axes_schema``): each axis' default,
units, description, values and the keys it sets, as the dataset's coordinate records them; a
variant axis names what each of its values changes; a named protocol is resolved in full."""

from __future__ import annotations

import pytest

from forcechains.config.axes_schema import _named_protocol, axes, coords_attrs
from forcechains.config.build import SCHEMA, default_config
from forcechains.config.errors import ConfigError
from forcechains.config.variants import read_yaml
from forcechains.model.presets import PRESETS

SCHEMA_DOC = read_yaml(SCHEMA)


def sweep(**extra) -> dict:
    return default_config(sweeps={"s": {"D_size": [1.0], "D_cohesion": [0.0], **extra}})


def test_a_number_axis_has_its_units_its_description_and_the_configs_value_as_default():
    """physics.pressure: "force / d" (UNITS), the schema's description, the config's own
    pressure as its default, its listed values, and it sets its own key; a number without
    listed units points to config/README.md; a choice has none."""
    (a,) = axes(sweep(**{"physics.pressure": [1.0, 16.0]}), SCHEMA_DOC)
    description = SCHEMA_DOC["properties"]["physics"]["properties"]["pressure"]["description"]
    assert (a.key, a.default, a.units, a.description) == ("physics.pressure", 4.0, "force / d", description)
    assert (a.values, a.sets) == ((1.0, 16.0), ("physics.pressure",))
    assert coords_attrs(a) == {
        "description": description, "units": "force / d", "config_key": "physics.pressure",
        "default": 4.0, "sets": "physics.pressure",
    }  # fmt: skip
    (hold,) = axes(sweep(**{"protocol.hold": [1.0, 2.0]}), SCHEMA_DOC)
    assert hold.units == "see config/README.md"
    (ind,) = axes(sweep(**{"system.indenter": ["plate", "points"]}), SCHEMA_DOC)
    assert ind.units == "" and coords_attrs(ind)["default"] == "plate"


def test_a_variant_axis_names_what_each_value_changes_and_every_key_it_sets():
    """variant: each value with the settings it changes away from the config ("the config's
    own" for none), the union of their keys sorted as the keys it sets, no units."""
    variants = {"own": {}, "loose": {"physics": {"pressure": 16.0}, "system.indenter": "points"}}
    (a,) = axes(sweep(variant=variants), SCHEMA_DOC)
    assert (a.key, a.units, a.values) == ("variant", "", ("own", "loose"))
    assert a.sets == ("physics.pressure", "system.indenter")
    assert a.description == (
        "named sets of settings (sweeps.<name>.variant), away from the config's: own: the config's own;"
        " loose: physics.pressure = 16.0, system.indenter = points"
    )
    assert coords_attrs(a)["sets"] == "physics.pressure, system.indenter"


def test_a_named_protocol_is_every_setting_of_its_preset_and_its_overrides():
    """A variant's protocol by name (or a preset with overrides): the schema's defaults, the
    preset's values over them, the overrides over both, each as a dotted key; an unknown name is
    refused listing the named protocols."""
    full = _named_protocol(SCHEMA_DOC, "w", {"preset": "paper", "hold": 7.0})
    props = SCHEMA_DOC["properties"]["protocol"]["properties"]
    assert set(full) == {f"protocol.{k}" for k in props if "default" in props[k]} | {
        f"protocol.{k}" for k in PRESETS["paper"]
    } | {"protocol.hold"}
    assert full["protocol.hold"] == 7.0
    assert all(full[f"protocol.{k}"] == v for k, v in PRESETS["paper"].items() if k != "hold")
    plain = _named_protocol(SCHEMA_DOC, "w", "paper")
    assert plain == {**full, "protocol.hold": PRESETS["paper"].get("hold", props["hold"]["default"])}
    with pytest.raises(ConfigError) as err:
        _named_protocol(SCHEMA_DOC, "sweeps.s.variant.v.protocol", {"preset": "slow"})
    where = "config key sweeps.s.variant.v.protocol = 'slow'"
    assert str(err.value) == f"{where}: allowed is one of the named protocols {sorted(PRESETS)}"
