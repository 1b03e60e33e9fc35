"""A bad config gets one message that names the key, the value and what is allowed (the
Standards' rule): each kind of refusal of ``config.validate``, read back word for word, its
allowed values taken from the schema itself."""

import copy
import math

import pytest
import yaml

from forcechains.config.build import SCHEMA
from forcechains.config.errors import ConfigError
from forcechains.config.validate import MAX_MEAN_OVERLAP, validate
from forcechains.model.params import radii

PROPS = yaml.safe_load(SCHEMA.read_text())["properties"]


def refusal(cfg: dict) -> str:
    with pytest.raises(ConfigError) as err:
        validate(copy.deepcopy(cfg), SCHEMA)
    return str(err.value)


def edited(cfg: dict, section: str, key: str, value) -> dict:
    out = copy.deepcopy(cfg)
    out[section][key] = value
    return out


def test_a_value_outside_its_type_bounds_or_choices_is_named_with_what_is_allowed(default_config):
    """Bounds, types, choices, list rules and non-finite numbers, each in its own words."""
    cfg = default_config
    assert refusal(edited(cfg, "physics", "pressure", -1.0)) == (
        "config key physics.pressure = -1.0: allowed is a value of type number > 0"
    )
    assert refusal(edited(cfg, "system", "rows", 2)) == (
        "config key system.rows = 2: allowed is a value of type integer >= 4 <= 1000"
    )
    assert refusal(edited(cfg, "system", "rows", "ten")) == (
        "config key system.rows = 'ten': allowed is a value of type integer >= 4 <= 1000"
    )
    stops = PROPS["protocol"]["properties"]["stop"]["enum"]
    assert refusal(edited(cfg, "protocol", "stop", "energy")) == (
        f"config key protocol.stop = 'energy': allowed is one of {stops}"
    )
    assert refusal(cfg | {"seeds": []}) == "config key seeds = []: allowed is a list of at least 1 value(s)"
    assert (
        refusal(cfg | {"seeds": [1, 1]})
        == "config key seeds = [1, 1]: allowed is a list without duplicate values"
    )
    assert refusal(edited(cfg, "physics", "K_rep", math.inf)) == (
        "config key physics.K_rep = inf: allowed is a finite number"
    )
    assert refusal(cfg | {"seeds": [1, math.nan]}) == "config key seeds[1] = nan: allowed is a finite number"


def test_an_unknown_or_missing_key_is_named_with_the_keys_allowed(default_config):
    """An unknown key lists the keys its section allows; a missing required key says so."""
    cfg = default_config
    allowed = sorted(PROPS["physics"]["properties"])
    assert refusal(edited(cfg, "physics", "friction", 0.3)) == (
        f"config key physics.friction is unknown: allowed keys in physics are {allowed}"
    )
    top = sorted(PROPS)
    assert (
        refusal(cfg | {"colour": "red"})
        == f"config key colour is unknown: allowed keys in <top level> are {top}"
    )
    dropped = copy.deepcopy(cfg)
    del dropped["physics"]["K_rep"]
    assert refusal(dropped) == "config key physics.K_rep is missing: it is required"
    dropped = copy.deepcopy(cfg)
    del dropped["seeds"]
    assert refusal(dropped) == "config key seeds is missing: it is required"


def test_an_unknown_named_protocol_lists_the_names(default_config):
    """``protocol: <name>`` names one of the presets; another name is refused with them."""
    from forcechains.model.presets import PRESETS

    assert refusal(default_config | {"protocol": "quick"}) == (
        "config key protocol = 'quick': allowed is a mapping of protocol settings "
        f"or one of the named protocols {sorted(PRESETS)}"
    )
    assert refusal(default_config | {"protocol": {"preset": "slow", "damping": 2.0}}).startswith(
        "config key protocol.preset = 'slow': allowed is a mapping"
    )


def test_the_pressure_bound_it_names_is_where_the_small_overlap_model_ends(default_config):
    """Outside the small-overlap contact model (mean lattice overlap P a / (sqrt(3) K_rep) above
    1 % of the smallest radius) the pressure is refused, naming both keys, the D_size and the
    largest pressure allowed; that pressure is accepted and 0.1 % more is not."""
    cfg = validate(copy.deepcopy(default_config), SCHEMA)  # numbers as numbers ("1.0e5" read)
    sizes = sorted({d for sw in cfg["sweeps"].values() for d in sw["D_size"]})
    K = cfg["physics"]["K_rep"]
    bound = {D: MAX_MEAN_OVERLAP * radii(D)[1] * math.sqrt(3) * K / (2 * radii(D)[0]) for D in sizes}
    worst = min(bound, key=bound.get)
    P = 1.001 * bound[worst]
    message = refusal(edited(cfg, "physics", "pressure", P))
    head = f"config key physics.pressure = {P!r} with physics.K_rep = {K!r}: at D_size = {worst}"
    assert message.startswith(head)
    assert message.endswith(f"allowed is pressure <= {bound[worst]:.4g}")
    validate(edited(cfg, "physics", "pressure", 0.999 * bound[worst]), SCHEMA)


@pytest.mark.parametrize(
    "schema, value, allowed",
    [
        ({"type": "number", "exclusiveMaximum": 1}, 2, "a value of type number < 1"),
        ({"exclusiveMaximum": 1}, 2, "< 1"),
        ({"type": "integer", "minimum": 0, "maximum": 5}, 7, "a value of type integer >= 0 <= 5"),
        ({"type": "integer"}, "x", "a value of type integer"),
        ({"enum": [1, 2]}, 3, "one of [1, 2]"),
        ({"required": ["a", "b"]}, {"a": 1}, "the keys ['a', 'b'] must all be present"),
        (
            {"properties": {"b": {}, "a": {}}, "additionalProperties": False},
            {"c": 1},
            "only the keys ['a', 'b']",
        ),
        ({"additionalProperties": False}, {"c": 1}, "only the keys []"),
        ({"minProperties": 1}, {}, "at least one entry"),
        ({"minItems": 2}, [1], "a list of at least 2 value(s)"),
        ({"uniqueItems": True}, [1, 1], "a list without duplicate values"),
        (False, 3, "False schema does not allow 3"),
        ({"pattern": "^a"}, "b", "'b' does not match '^a'"),
    ],
)
def test_each_schema_keyword_is_written_as_what_it_allows(schema, value, allowed):
    """errors.allowed_by writes what the failed keyword allows: the type and every bound,
    the choices, the keys required or known, the list's length and uniqueness; a keyword it
    has no words for (or a false schema) keeps jsonschema's message."""
    import jsonschema

    from forcechains.config.errors import allowed_by

    error = next(iter(jsonschema.Draft202012Validator(schema).iter_errors(value)))
    assert allowed_by(error) == allowed


def test_whole_floats_of_integer_keys_are_handed_on_as_ints(default_config):
    """JSON Schema takes 10.0 as an integer; validate hands it on as the int 10, in a section,
    in an integer list at the top and in a nested one; numbers of number keys stay floats."""
    cfg = copy.deepcopy(default_config)
    cfg["system"]["rows"] = 40.0
    cfg["seeds"] = [1.0, 2.0]
    cfg["order_reference"] = {"seeds": [3.0]}
    out = validate(cfg, SCHEMA)
    assert type(out["system"]["rows"]) is int and out["system"]["rows"] == 40
    assert [type(s) for s in out["seeds"]] == [int, int] and out["seeds"] == [1, 2]
    assert [type(s) for s in out["order_reference"]["seeds"]] == [int]
    assert type(out["physics"]["pressure"]) is float


def test_yaml_1_2_exponent_floats_are_read_as_numbers_and_nothing_else_is():
    """PyYAML (YAML 1.1) reads 1.0e5 or 1e-4 as strings; validate reads every such string as
    its number, in sections and lists, and leaves other strings as they are."""
    from forcechains.config.validate import _coerce_exponent_floats

    given = {"a": ["1.0e5", "1e-4", "-2E+3", ".5e1", "+3.e2"], "b": {"c": "7e0"}}
    assert _coerce_exponent_floats(given) == {"a": [1e5, 1e-4, -2e3, 5.0, 300.0], "b": {"c": 7.0}}
    for text in ("1e", "e5", "abc1e5", "1.0", "1e5x", "plate"):
        assert _coerce_exponent_floats(text) == text, text


def test_defaults_fill_what_a_section_leaves_out_as_copies_of_the_schemas(default_config):
    """A section left out gets its defaults, nested ones included; a section given keeps its
    values and gets only the defaults it lacks; each default is a copy (editing one leaves the
    schema, and the next config, as they were)."""

    def config():
        cfg = copy.deepcopy(default_config)
        cfg.pop("order_reference", None)
        cfg["analysis"] = {"rdf_r_max": 3.0}
        return cfg

    out = validate(config(), SCHEMA)
    reference = PROPS["order_reference"]["properties"]["D_size"]["default"]
    assert out["order_reference"]["D_size"] == reference
    assert out["analysis"]["rdf_r_max"] == 3.0
    assert out["analysis"]["claim_margin"] == PROPS["analysis"]["properties"]["claim_margin"]["default"]
    out["order_reference"]["D_size"].append(0.5)
    again = validate(config(), SCHEMA)
    assert again["order_reference"]["D_size"] == reference


def test_of_several_faults_the_shallowest_is_named(default_config):
    """The first fault by depth, then by path, is the one named: an unknown top-level key
    before a bad value inside a section."""
    cfg = edited(default_config, "physics", "pressure", -1.0) | {"colour": "red"}
    assert refusal(cfg).startswith("config key colour is unknown")


def test_integers_are_handed_on_as_ints_at_every_depth_of_any_schema():
    """_integers_as_int walks the schema: a key it lacks is skipped (the next still read),
    integer keys and integer lists become ints, entries of a mapping with free keys
    (additionalProperties) are walked with that schema and listed keys with their own; other
    numbers, and lists of no item type, stay as they are."""
    from forcechains.config.validate import _integers_as_int

    listed = {"absent": {"type": "integer"}, "n": {"type": "integer"}, "x": {"type": "number"}}
    listed |= {"any": {"type": "array"}, "fixed": {"type": "object", "properties": {"k": {"type": "number"}}}}
    schema = {
        "properties": listed,
        "additionalProperties": {
            "type": "object",
            "properties": {"k": {"type": "integer"}, "ks": {"type": "array", "items": {"type": "integer"}}},
        },
    }
    inst = {"n": 3.0, "x": 2.0, "any": [1.0], "fixed": {"k": 2.0}, "free": {"k": 2.0, "ks": [1.0, 2]}}
    _integers_as_int(inst, schema)
    assert inst == {"n": 3, "x": 2.0, "any": [1.0], "fixed": {"k": 2.0}, "free": {"k": 2, "ks": [1, 2]}}
    assert type(inst["fixed"]["k"]) is float and type(inst["any"][0]) is float, "a listed key: its own schema"
    assert [type(v) for v in (inst["n"], inst["x"], inst["free"]["k"], *inst["free"]["ks"])] == [
        int, float, int, int, int,
    ]  # fmt: skip


def test_the_largest_pressure_itself_is_inside_the_small_overlap_model(default_config):
    """The bound is inclusive: at D_size 1 the pressure whose mean overlap is exactly 1 % of
    R_B (K_rep 1e5: 708.566...) is accepted; the next float above it is not."""
    R_A, R_B = radii(1.0)
    K = 1.0e5
    P = MAX_MEAN_OVERLAP * R_B * math.sqrt(3) * K / (2 * R_A)
    assert P * 2 * R_A / (math.sqrt(3) * K) == MAX_MEAN_OVERLAP * R_B  # exactly on it in floats
    cfg = copy.deepcopy(default_config)
    cfg["physics"] |= {"K_rep": K, "pressure": P}
    cfg["sweeps"] = {"only": {"D_size": [1.0], "D_cohesion": [0.0]}}
    validate(copy.deepcopy(cfg), SCHEMA)
    cfg["physics"]["pressure"] = math.nextafter(P, math.inf)
    assert refusal(cfg).startswith("config key physics.pressure")


def test_check_axes_checks_each_points_lengths_unless_told_it_is_no_sweep(default_config):
    """check_axes refuses a point of a sweep's extra axes whose packing cannot fit g(r),
    naming every axis value of the point, joined by ", "; with sweep=False (a config read only
    for its parameters) the lengths are not checked."""
    from forcechains.config.validate import check_axes

    schema = yaml.safe_load(SCHEMA.read_text())
    cfg = validate(copy.deepcopy(default_config), SCHEMA)
    cfg["sweeps"] = {
        "x": {"D_size": [1.0], "D_cohesion": [0.0], "system.rows": [10], "physics.pressure": [2.0]}
    }
    with pytest.raises(ConfigError) as err:
        check_axes(cfg, schema)
    assert str(err.value).startswith(
        "at the sweep point physics.pressure = 2.0, system.rows = 10: config key analysis.rdf_r_max"
    )
    check_axes(cfg, schema, sweep=False)


def test_an_unknown_key_of_a_section_without_listed_keys_allows_none(tmp_path):
    """A schema object that refuses extra keys and lists none: the unknown key is named and
    the keys allowed are none."""
    tiny = tmp_path / "schema.yaml"
    tiny.write_text("type: object\nadditionalProperties: false\n")
    with pytest.raises(ConfigError) as err:
        validate({"c": 1}, tiny)
    assert str(err.value) == "config key c is unknown: allowed keys in <top level> are []"
