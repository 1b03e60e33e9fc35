"""Sweep axes (forcechains.config.axes): the product, the case names, validation, the figures."""

import pytest

from forcechains.config import axes, axes_schema
from forcechains.config.build import SCHEMA, default_config, simulate_params
from forcechains.config.errors import ConfigError
from forcechains.config.variants import cases, read_yaml
from forcechains.study.figure_table import figure_table

PRESSURE = {"pressure": {"D_size": [1.0], "D_cohesion": [0.0], "physics.pressure": [1.0, 4.0, 16.0]}}


def test_the_cases_are_the_product_of_the_axes_and_the_seeds():
    c = default_config(
        sweeps={"p": {"D_size": [0.1, 1.0], "D_cohesion": [0.0, 0.5], "physics.pressure": [1.0, 4.0]}}
    )
    got = cases(c)
    assert len(got) == 2 * 2 * 2 * 3
    assert {(k.D_size, k.D_cohesion, k.seed, k.values.get("physics.pressure", 4.0)) for k in got} == {
        (d, dc, s, p) for d in (0.1, 1.0) for dc in (0.0, 0.5) for s in (1, 2, 3) for p in (1.0, 4.0)
    }


def test_a_case_at_the_default_is_the_plain_case_and_the_others_carry_a_reversible_suffix():
    c = default_config(sweeps=PRESSURE, seeds=[1])
    names = [k.name for k in cases(c)]
    assert names == [
        "Dsize1.0_Dcoh0.0_seed1",
        "Dsize1.0_Dcoh0.0_seed1_pressure1.0",
        "Dsize1.0_Dcoh0.0_seed1_pressure16.0",
    ]
    for k in cases(c):
        suffix = k.name.removeprefix("Dsize1.0_Dcoh0.0_seed1")
        assert axes.parse(c, suffix) == k.axes
        assert simulate_params(axes.case_config(c, k), k)["physics"]["pressure"] == k.values.get(
            "physics.pressure", 4.0
        )
    plain = cases(c)[0]
    assert axes.case_config(c, plain) is c  # the same params as without the axis
    assert simulate_params(axes.case_config(c, plain), plain) == simulate_params(
        default_config(seeds=[1]), plain
    )
    with pytest.raises(ValueError, match="not made of the axes"):
        axes.parse(c, "_rows10")


def test_the_default_sweep_keeps_its_cases_and_two_axes_name_in_a_fixed_order():
    assert all(not k.axes for k in cases(default_config()))
    c = default_config(
        sweeps={
            "s": {"D_size": [1.0], "D_cohesion": [0.5], "physics.pressure": [2.0], "system.rows": [16, 40]}
        },
        seeds=[1],
    )
    assert [k.name for k in cases(c)] == [
        "Dsize1.0_Dcoh0.5_seed1_pressure2.0",
        "Dsize1.0_Dcoh0.5_seed1_pressure2.0_rows16",
    ]
    assert axes.case_config(c, cases(c)[1])["system"]["rows"] == 16


def test_delta_cohesion_does_not_enter_a_cohesionless_case():
    c = default_config(
        sweeps={"d": {"D_size": [1.0], "D_cohesion": [0.0, 0.1], "physics.delta_cohesion": [0.005, 0.01]}},
        seeds=[1],
    )
    assert [k.name for k in cases(c)] == [
        "Dsize1.0_Dcoh0.0_seed1",
        "Dsize1.0_Dcoh0.1_seed1",
        "Dsize1.0_Dcoh0.1_seed1_delta_cohesion0.005",
    ]
    assert len(axes.points(c)) == 4  # the cohesionless case sits at both deltas of the dataset


@pytest.mark.parametrize(
    "axis, values, fragments",
    [
        ("physics.pressure", [1.0, -1.0], ["sweeps.s.physics.pressure[1] = -1.0", "type number > 0"]),
        ("physics.delta_cohesion", [0.9], ["physics.delta_cohesion[0] = 0.9", "<= 0.5"]),
        ("system.rows", [10, 10.5], ["system.rows[1] = 10.5", "type integer >= 4 <= 1000"]),
        ("physics.pressure", [True], ["physics.pressure[0] = True", "type number"]),
        (
            "system.start",
            [1],
            ["sweeps.s.system.start is not an axis", "amorphous reference", "physics.pressure"],
        ),
        ("system.indenter", ["wedge"], ["system.indenter[0] = 'wedge'", "one of ['plate', 'points']"]),
        ("protocol.settle", [1], ["protocol.settle[0] = 1", "type boolean"]),
        ("variant", {"v": {"analysis": {"tie_tol": 0.0}}}, ["sweeps.s.variant.v.analysis", "physics"]),
        ("variant", {"v": {"protocol": "slow"}}, ["variant.v.protocol = 'slow'", "['fast', 'paper']"]),
        ("variant", {"v": {"system.start": "amorphous"}}, ["variant.v.system.start is not an axis"]),
        ("variant", {"v": {"physics.pressure": -2.0}}, ["variant.v.physics.pressure = -2.0", "> 0"]),
        ("variant", {"v": {"physics": {"pressure": 1e6}}}, ["variant = 'v'", "small-overlap"]),
        (
            "physics.pressure",
            [1.0e6],
            ["physics.pressure = 1000000.0", "small-overlap", "allowed is pressure <="],
        ),
        ("physics.nothing", [1.0], ["physics.nothing is not an axis"]),
        ("foo.bar", [1.0], ["sweeps.s.foo.bar is unknown"]),
    ],
)
def test_a_bad_axis_gives_one_message_naming_key_value_and_what_is_allowed(axis, values, fragments):
    with pytest.raises(ConfigError) as err:
        default_config(sweeps={"s": {"D_size": [1.0], "D_cohesion": [0.0], axis: values}})
    for f in fragments:
        assert f in str(err.value), str(err.value)


def test_axis_keys_are_the_schemas_settings_but_the_start():
    schema = read_yaml(SCHEMA)
    keys = axes_schema.allowed_keys(schema)
    assert {
        "physics.pressure",
        "system.rows",
        "system.indenter",
        "protocol.method",
        "protocol.settle",
    } <= set(keys)
    assert "system.start" not in keys
    assert len(keys) == sum(len(schema["properties"][s]["properties"]) for s in axes.SECTIONS) - 1
    found = axes_schema.axes(default_config(sweeps=PRESSURE), schema)
    assert [(a.name, a.key, a.default, a.units) for a in found] == [
        ("pressure", "physics.pressure", 4.0, "force / d")
    ]


def test_the_figures_follow_the_axes_a_sweep_varies_not_its_name():
    default = default_config()
    table = figure_table(default, cases(default))
    assert sorted(table) == [
        "fig2_1_contact_law", "fig2_2_initial_packings", "fig2_3_stress_maps", "fig2_4_network",
        "fig4_1_nf_vs_disorder", "fig4_2_rdf", "fig4_3_nf_vs_cohesion", "fig4_4_stress_cdf",
        "fig_chain_sizes", "fig_chains_by_definition", "fig_contact_number_vs_disorder",
        "fig_nf_by_definition", "fig_nf_paper_and_prototype", "fig_nf_vs_order",
    ]  # fmt: skip
    assert all("axes" in row for row in table.values())
    renamed = default_config(sweeps={"a": default["sweeps"]["disorder"], "b": default["sweeps"]["cohesion"]})
    assert figure_table(renamed, cases(renamed)) == table
    p = default_config(sweeps=PRESSURE, seeds=[1])
    t = figure_table(p, cases(p))
    assert t["fig_nf_vs_pressure"]["params"] == {"axis": "pressure"}
    assert t["fig_nf_vs_pressure"]["axes"][0] == "pressure"
    assert "fig4_3_nf_vs_cohesion" not in t and "fig4_1_nf_vs_disorder" not in t
    assert t["fig2_3_stress_maps"]["inputs"]["states"] == ["results/cases/Dsize1.0_Dcoh0.0_seed1/state.nc"]


NAMED = {
    "s": {
        "D_size": [0.1],
        "D_cohesion": [0.0, 0.1],
        "system.indenter": ["plate", "points"],
        "variant": {
            "model": {},
            "damping_3": {"protocol": {"preset": "fast", "damping": 3.0}},
            "wide": {"physics.delta_cohesion": 0.02},
        },
    }
}


def test_named_values_are_values_of_an_axis_each_a_set_of_settings():
    """A choice (system.indenter) and a named set (variant) are axes like a number: the
    product of their values, the value at the config's own settings is the plain case, the
    suffix parses back, and a value's settings are those its case runs."""
    c = default_config(sweeps=NAMED, seeds=[1])
    got = cases(c)
    names = [k.name for k in got]
    assert names == [
        "Dsize0.1_Dcoh0.0_seed1",
        "Dsize0.1_Dcoh0.0_seed1_indenterpoints",
        "Dsize0.1_Dcoh0.0_seed1_indenterpoints_variantdamping_3",
        "Dsize0.1_Dcoh0.0_seed1_variantdamping_3",
        "Dsize0.1_Dcoh0.1_seed1",
        "Dsize0.1_Dcoh0.1_seed1_indenterpoints",
        "Dsize0.1_Dcoh0.1_seed1_indenterpoints_variantdamping_3",
        "Dsize0.1_Dcoh0.1_seed1_indenterpoints_variantwide",
        "Dsize0.1_Dcoh0.1_seed1_variantdamping_3",
        "Dsize0.1_Dcoh0.1_seed1_variantwide",
    ]  # "wide" sets only delta, which no cohesionless case reads
    assert len(axes.points(c)) == 2 * 2 * 3
    for k in got:
        assert axes.parse(c, k.name.split("seed1", 1)[1]) == k.axes
        run = simulate_params(axes.case_config(c, k), k)
        assert run["system"]["indenter"] == k.values.get("system.indenter", "plate")
        assert run["protocol"]["damping"] == (3.0 if k.values.get("variant") == "damping_3" else 1.0)
        if k.D_cohesion > 0:
            assert run["physics"]["delta_cohesion"] == (0.02 if k.values.get("variant") == "wide" else 0.01)
    assert c["sweeps"]["s"]["variant"]["wide"] == {"physics.delta_cohesion": 0.02}  # stored dotted
    assert axes.default_value(c, "variant") == "model"
    named = {a.name: a for a in axes_schema.axes(c, read_yaml(SCHEMA))}
    assert named["variant"].values == ("model", "damping_3", "wide")
    assert named["variant"].sets == ("physics.delta_cohesion", "protocol.damping")
    assert "damping_3: protocol.damping = 3.0" in named["variant"].description
    assert (named["indenter"].default, named["indenter"].numeric) == ("plate", False)


def test_a_variant_in_a_sweep_runs_what_the_same_top_level_variant_runs():
    """One concept: each variant of config/studies/robustness.yaml, given as a value of the in-sweep
    axis, makes every case's simulation params (system, case, physics, protocol) exactly those
    of the same case of the whole-sweep variant (results/variants/<name>/)."""
    from forcechains.config.build import DEFAULT_CONFIG, validated
    from forcechains.config.variants import layered, variant_configs

    study = layered(
        read_yaml(DEFAULT_CONFIG), read_yaml(SCHEMA.parents[2] / "config" / "studies" / "robustness.yaml")
    )
    whole = variant_configs(validated(study), SCHEMA)
    inline = {k: v for k, v in study.items() if k not in ("variants", "study", "docs")}
    inline["sweeps"] = {n: {**g, "variant": study["variants"]} for n, g in study["sweeps"].items()}
    inline = validated(inline)
    checked = 0
    for k in cases(inline):
        name = k.values.get("variant", axes.default_value(inline, "variant"))
        plain = axes.SweepCase(k.D_size, k.D_cohesion, k.seed)
        ref = whole[f"variants/{name}/"]
        mine = axes.case_config(inline, k)
        assert simulate_params(mine, k) == simulate_params(ref, plain), k.name
        checked += 1
    # the study dataset's variant coordinate describes the same axis as the in-sweep one
    from forcechains.config.variants import variant_axis

    top = variant_axis(validated(study), whole)
    (mine,) = [a for a in axes_schema.axes(inline, read_yaml(SCHEMA)) if a.key == axes.VARIANT]
    inline_attrs = axes_schema.coords_attrs(mine)
    assert (
        (top["default"], top["sets"])
        == (inline_attrs["default"], inline_attrs["sets"])
        == (
            "model",
            "physics.delta_cohesion, protocol.damping, system.indenter",
        )
    )
    model = cases(whole["variants/model/"])
    # every case of every variant, less the two delta variants' cohesionless ones (the plain cases)
    assert checked == len(model) * len(study["variants"]) - 2 * sum(k.D_cohesion == 0 for k in model)


def test_a_named_value_means_one_set_and_does_not_set_an_axis_of_its_sweep():
    with pytest.raises(ConfigError, match="sweeps.b.variant.v: allowed is the same settings in every sweep"):
        default_config(
            sweeps={
                "a": {"D_size": [1.0], "D_cohesion": [0.0], "variant": {"v": {"physics.pressure": 2.0}}},
                "b": {"D_size": [1.0], "D_cohesion": [0.0], "variant": {"v": {"physics.pressure": 3.0}}},
            }
        )
    with pytest.raises(ConfigError, match="variant.v sets physics.pressure, an axis of the sweep"):
        default_config(
            sweeps={
                "a": {
                    "D_size": [1.0],
                    "D_cohesion": [0.0],
                    "physics.pressure": [1.0],
                    "variant": {"v": {"physics": {"pressure": 2.0}}},
                }
            }
        )
    # a sweep without the axis sits at its default, named BASE where no value is the config's own
    c = default_config(
        sweeps={
            "a": {"D_size": [1.0], "D_cohesion": [0.0], "variant": {"soft": {"physics.K_rep": 5.0e4}}},
            "b": {"D_size": [0.5], "D_cohesion": [0.0]},
        },
        seeds=[1],
    )
    assert axes.listed(c, "variant") == [axes.BASE, "soft"]
    assert [k.name for k in cases(c)] == ["Dsize0.5_Dcoh0.0_seed1", "Dsize1.0_Dcoh0.0_seed1_variantsoft"]


BASE = {"D_size": [1.0], "D_cohesion": [0.0]}


@pytest.mark.parametrize(
    ("sweeps", "message"),
    [
        ({"s": BASE | {"physics.pressure": [True]}},
         "config key sweeps.s.physics.pressure[0] = True: allowed is a value of type number > 0"),
        ({"s": BASE | {"variant": {"v": {"pressure": 2.0}}}},
         "config key sweeps.s.variant.v.pressure = 2.0: allowed are settings of ['physics', 'system', "
         "'protocol'], nested (system: {indenter: points}) or dotted (system.indenter: points)"),
        ({"s": BASE | {"variant": {"v": {"physics": 3}}}},
         "config key sweeps.s.variant.v.physics = 3: allowed are settings of ['physics', 'system', "
         "'protocol'], nested (system: {indenter: points}) or dotted (system.indenter: points)"),
        ({"s": BASE | {"variant": {"v": {"physics.pressure": 2.0}}, "physics.pressure": [1.0]}},
         "config key sweeps.s.variant.v sets physics.pressure, an axis of the sweep: allowed is one of them"),
        ({"s": BASE | {"variant": {"v": {"physics.pressure": 2.0}}},
          "t": BASE | {"variant": {"v": {"physics.pressure": 3.0}}}},
         "config key sweeps.t.variant.v: allowed is the same settings in every sweep"),
        ({"s": BASE | {"variant": {"v": {"protocol": {"preset": "nope"}}}}},
         "config key sweeps.s.variant.v.protocol = 'nope': allowed is one of the named protocols "
         "['fast', 'paper']"),
    ],
)  # fmt: skip
def test_each_refused_axis_is_named_with_its_value_and_what_is_allowed_in_full(sweeps, message):
    with pytest.raises(ConfigError) as err:
        default_config(sweeps=sweeps)
    assert str(err.value) == message


def test_a_key_that_is_no_axis_setting_lists_every_allowed_key():
    with pytest.raises(ConfigError) as err:
        default_config(sweeps={"s": BASE | {"system.pressure": [1.0]}})
    allowed = axes_schema.allowed_keys(read_yaml(SCHEMA))
    assert (
        str(err.value)
        == f"config key sweeps.s.system.pressure is not an axis setting: allowed keys are {allowed}"
    )


def test_two_axes_of_one_name_are_refused():
    """The axis' name (the key's last part) names its coordinate, so two keys of one name cannot
    both be axes (no two settings of the shipped schema share one; here a schema that has both)."""
    import copy

    schema = copy.deepcopy(read_yaml(SCHEMA))
    schema["properties"]["system"]["properties"]["pressure"] = {"type": "number"}
    config = {
        "sweeps": {"s": BASE | {"physics.pressure": [1.0, 2.0]}, "t": BASE | {"system.pressure": [3.0]}}
    }
    with pytest.raises(ConfigError) as err:
        axes_schema.check(config, schema)
    assert str(err.value) == (
        "config key sweeps.t.system.pressure: its axis name is that of physics.pressure; "
        "allowed is one of them"
    )


def test_each_axis_is_described_with_its_schema_description_and_units():
    """A numeric key without its own units says where they are; a choice has none; a named set
    lists each value's settings away from the config's; the coordinate's attributes carry them,
    the default as a number for a number, as text otherwise."""
    c = default_config(
        sweeps={"s": BASE | {"protocol.thermostat": ["viscous", "langevin"],
                             "protocol.check_every": [100, 200],
                             "variant": {"model": {}, "d3": {"protocol": {"damping": 3.0}}}}}
    )  # fmt: skip
    schema = read_yaml(SCHEMA)
    found = {a.key: a for a in axes_schema.axes(c, schema)}
    props = schema["properties"]["protocol"]["properties"]
    every = found["protocol.check_every"]
    assert (every.units, every.description, every.sets) == (
        "see config/README.md", props["check_every"]["description"], ("protocol.check_every",)
    )  # fmt: skip
    assert axes_schema.coords_attrs(every) == {
        "description": props["check_every"]["description"], "units": "see config/README.md",
        "config_key": "protocol.check_every", "default": 100, "sets": "protocol.check_every",
    }  # fmt: skip
    thermostat = found["protocol.thermostat"]
    assert (thermostat.units, thermostat.description) == ("", props["thermostat"]["description"])
    variant = found["variant"]
    assert variant.description == (
        "named sets of settings (sweeps.<name>.variant), away from the config's: "
        "model: the config's own; d3: protocol.damping = 3.0"
    )
    assert axes_schema.coords_attrs(variant) == {
        "description": variant.description, "units": "", "config_key": "variant", "default": "model",
        "sets": "protocol.damping",
    }  # fmt: skip
