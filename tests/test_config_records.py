"""What a config records and how it names things: a case's state attributes, the study's
``variant`` coordinate, the docs summary's refusals, an axis value's text, an axis' values in
order, cases in order (``config.build``, ``config.variants``, ``config.layout``, ``config.axes``)."""

import pytest

from forcechains.config import axes, layout
from forcechains.config.build import DEFAULT_CONFIG, SCHEMA, case_attrs, default_config, validated
from forcechains.config.errors import ConfigError
from forcechains.config.variants import cases, layered, read_yaml, variant_axis, variant_configs
from forcechains.model.protocol import read_keys
from tests.conftest import ROOT


def test_a_cases_attributes_are_the_case_its_physics_the_protocol_its_stop_reads_and_its_system():
    """state.nc's attributes: D_size, D_cohesion, seed; K_rep and pressure, delta_cohesion only
    for a cohesive case; protocol_<key> for each key the stop reads (a switch as 0 / 1, netCDF
    has no boolean); system_<key> for every system setting; nothing else."""
    c = default_config()
    cohesive = next(k for k in cases(c) if k.D_cohesion > 0)
    plain = next(k for k in cases(c) if k.D_cohesion == 0)
    p = c["protocol"]
    for case in (cohesive, plain):
        got = case_attrs(c, case)
        want = {"D_size": case.D_size, "D_cohesion": case.D_cohesion, "seed": case.seed,
                "K_rep": c["physics"]["K_rep"], "pressure": c["physics"]["pressure"]}  # fmt: skip
        if case.D_cohesion > 0:
            want["delta_cohesion"] = c["physics"]["delta_cohesion"]
        want |= {f"protocol_{k}": int(p[k]) if isinstance(p[k], bool) else p[k] for k in read_keys(p["stop"])}
        want |= {f"system_{k}": v for k, v in c["system"].items()}
        assert got == want and list(got) == sorted(got)
        assert type(got["protocol_settle"]) is int


def test_a_studys_variant_coordinate_describes_each_variant_away_from_the_config():
    study = validated(layered(read_yaml(DEFAULT_CONFIG), read_yaml(ROOT / "config/studies/robustness.yaml")))
    assert variant_axis(study, variant_configs(study, SCHEMA)) == {
        "description": "named sets of settings (variants), away from the config's: model: the config's own; "
        "damping_0.1: protocol.damping = 0.1; damping_3: protocol.damping = 3.0; delta_0.005: "
        "physics.delta_cohesion = 0.005; delta_0.02: physics.delta_cohesion = 0.02; indenter_points: "
        "system.indenter = points",
        "units": "",
        "config_key": "variants",
        "default": "model",
        "sets": "physics.delta_cohesion, protocol.damping, system.indenter",
    }


@pytest.mark.parametrize(
    ("summary", "variants", "message"),
    [
        ("sweep", {"a": {}}, "config key docs.summary = 'sweep': allowed is a config without variants; a "
         "study config names its summary (indenter, size, stages, robustness) or none"),
        ("indenter", {"plate": {}}, "config key docs.summary = 'indenter': allowed is a config with the "
         "variants ['plate', 'points']; it has ['plate']"),
        ("robustness", {"a": {}}, "config key docs.summary = 'robustness': allowed is a config with two "
         "variants or more; it has ['a']"),
    ],
)  # fmt: skip
def test_a_docs_summary_that_does_not_fit_the_config_is_refused_in_full(summary, variants, message):
    with pytest.raises(ConfigError) as err:
        layout.check_docs({"docs": {"summary": summary}, "variants": variants})
    assert str(err.value) == message
    fits = {"docs": {"summary": summary}, "variants": {"plate": {}, "points": {}}}
    layout.check_docs(fits if summary != "sweep" else {"docs": {"summary": "sweep"}})


def test_a_study_figure_is_a_figure_named_study_name():
    assert layout.study_figure("indenter") == layout.figure("study_indenter", "png")
    assert layout.study_figure("indenter", "pdf") == layout.figure("study_indenter", "pdf")
    assert layout.cases_dir() == layout.cases_dir("")


def test_an_axis_value_is_spelt_as_case_names_spell_it():
    assert [axes.text(v) for v in (True, False, 3, "points", 0.1, 4.0)] == [
        "true", "false", "3", "points", "0.1", "4.0"
    ]  # fmt: skip


def test_an_axis_lists_its_default_first_only_where_a_sweep_leaves_it_out():
    base = {"D_size": [1.0], "D_cohesion": [0.0]}
    every = default_config(
        sweeps={"a": base | {"physics.pressure": [8.0, 2.0]}, "b": base | {"physics.pressure": [2.0]}}
    )
    assert axes.listed(every, "physics.pressure") == [8.0, 2.0]
    some = default_config(sweeps={"a": base | {"physics.pressure": [8.0, 2.0]}, "b": base})
    assert axes.listed(some, "physics.pressure") == [4.0, 8.0, 2.0]


def test_cases_are_ordered_by_the_numbers_of_their_axes_and_names_after_numbers():
    """Numeric axis values in numeric order (8 before 16), not as text; a named value's cases
    after the plain case's."""
    base = {"D_size": [1.0], "D_cohesion": [0.0]}
    c = default_config(sweeps={"s": base | {"physics.pressure": [16.0, 8.0]}}, seeds=[1])
    assert [dict(k.axes).get("physics.pressure") for k in cases(c)] == [8.0, 16.0]
    n = default_config(sweeps={"s": base | {"system.indenter": ["points", "plate"]}}, seeds=[1])
    assert [dict(k.axes).get("system.indenter") for k in cases(n)] == [None, "points"]
