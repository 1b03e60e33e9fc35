"""Sweep axes (forcechains.config.axes): the product, the case names, validation, the figures."""

import pytest

from forcechains.config import axes
from forcechains.config.build import SCHEMA, default_config, packing_params, simulate_params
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
    assert packing_params(axes.case_config(c, plain), plain) == packing_params(
        default_config(seeds=[1]), plain
    )
    with pytest.raises(ValueError, match="not made of the axes"):
        axes.parse(c, "_rows10")


def test_the_default_sweep_keeps_its_cases_and_two_axes_name_in_a_fixed_order():
    assert all(not k.axes for k in cases(default_config()))
    c = default_config(
        sweeps={
            "s": {"D_size": [1.0], "D_cohesion": [0.5], "physics.pressure": [2.0], "system.rows": [10, 40]}
        },
        seeds=[1],
    )
    assert [k.name for k in cases(c)] == [
        "Dsize1.0_Dcoh0.5_seed1_pressure2.0",
        "Dsize1.0_Dcoh0.5_seed1_pressure2.0_rows10",
    ]
    assert axes.case_config(c, cases(c)[1])["system"]["rows"] == 10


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
        ("system.indenter", ["points"], ["system.indenter is not an axis", "variants"]),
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


def test_axis_keys_are_the_schemas_numeric_settings():
    keys = axes.allowed_keys(read_yaml(SCHEMA))
    assert {"physics.pressure", "physics.delta_cohesion", "system.rows", "protocol.damping"} <= set(keys)
    assert not {"system.start", "system.indenter", "protocol.method", "protocol.settle"} & set(keys)
    found = axes.axes(default_config(sweeps=PRESSURE), read_yaml(SCHEMA))
    assert [(a.name, a.key, a.default, a.units) for a in found] == [
        ("pressure", "physics.pressure", 4.0, "force / d")
    ]


def test_the_figures_follow_the_axes_a_sweep_varies_not_its_name():
    default = default_config()
    table = figure_table(default, cases(default))
    assert sorted(table) == [
        "fig2_1_contact_law", "fig2_2_initial_packings", "fig2_3_stress_maps", "fig2_4_network",
        "fig4_1_nf_vs_disorder", "fig4_2_rdf", "fig4_3_nf_vs_cohesion", "fig4_4_stress_cdf",
        "fig_chain_sizes", "fig_contact_number_vs_disorder", "fig_nf_vs_order",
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
