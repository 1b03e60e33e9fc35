"""How config/README.md states what a key allows (``config.schema_doc``): a choice lists its
values, a number its type and bounds in short form, a list the type of its items, a key with
several types names each, a block (object) nothing; a key's row says required, its default or
"—", and its meaning."""

from __future__ import annotations

from forcechains.config.schema_doc import _allowed, _section


def test_a_number_states_its_type_and_bounds_in_short_form():
    """Bounds in the format 'g': 1e-05, not 0.00001; 1000000 as 1e+06."""
    assert (
        _allowed({"type": "number", "exclusiveMinimum": 0.00001, "maximum": 1000000})
        == "number > 1e-05 <= 1e+06"
    )
    assert _allowed({"type": "integer", "minimum": 2}) == "integer >= 2"
    assert _allowed({"minimum": 0}) == ">= 0"  # no type: the bounds alone


def test_choices_several_types_lists_and_blocks():
    """An enum lists its values in backticks; a list of types is "a or b"; a list names its
    items' type (and their own allowed values), "values" when untyped; a block allows nothing
    to state."""
    assert _allowed({"enum": ["plate", "points"]}) == "`plate`, `points`"
    assert _allowed({"type": ["number", "string"], "minimum": 0}) == "number or string >= 0"
    assert (
        _allowed({"type": "array", "items": {"type": "number", "minimum": 0}}) == "list of number number >= 0"
    )
    assert _allowed({"type": "array", "items": {"enum": ["a", "b"]}}) == "list of values `a`, `b`"
    assert _allowed({"type": "array"}) == "list of values"
    assert _allowed({"type": "array", "items": {"type": "object"}}) == "list of object"
    assert _allowed({"type": "object", "minimum": 1}) == ""
    assert _allowed({}) == ""


def test_a_sections_rows_say_required_default_or_none_and_the_meaning():
    """The block's heading and description, then per key: its allowed values, "required" when
    the block requires it, its default in backticks, else "—"; a key without a description has
    an empty meaning; pipes in a description are escaped, its white space folded."""
    spec = {
        "description": "The  system\n block.",
        "required": ["rows"],
        "properties": {
            "rows": {"type": "integer", "minimum": 4, "description": "rows of | sites"},
            "start": {"enum": ["lattice", "amorphous"], "default": "lattice"},
            "note": {"type": "string"},
        },
    }
    assert _section("system", spec) == [
        "### `system`",
        "",
        "The system block.",
        "",
        "| key | allowed | default | meaning |",
        "|---|---|---|---|",
        "| `rows` | integer >= 4 | required | rows of \\| sites |",
        "| `start` | `lattice`, `amorphous` | `lattice` |  |",
        "| `note` | string | — |  |",
        "",
    ]
    assert _section("empty", {}) == ["### `empty`", ""]
