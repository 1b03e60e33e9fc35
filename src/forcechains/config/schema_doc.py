"""config/README.md from the config schema: every key with its type, allowed values,
default and meaning, so that the reference cannot drift from what validation enforces.

    .venv/bin/python -m forcechains.config.schema_doc > config/README.md
"""

from __future__ import annotations

from pathlib import Path

import yaml

from ..model.presets import PRESETS
from .axes_schema import allowed_keys
from .build import SCHEMA
from .errors import bounds

HEADER = """# Configuration reference

Generated from `workflow/schemas/config.schema.yaml` by
`.venv/bin/python -m forcechains.config.schema_doc > config/README.md` (a test checks that the two
agree). A config is validated before any job is scheduled; a bad value stops the run with a
message naming the key, the value and what is allowed. Keys without a default are required.
Units are the paper's reduced units (docs/model.md): length d = 1, mass 1 per grain, force in
K_rep d.

The configs here: `config.yaml` (the default sweep), `paper.yaml` (the paper's study at
its size, with the default protocol), and study configs with `variants` (`indenter.yaml`,
`size_default.yaml`, `sensitivity.yaml`, `robustness.yaml`, `benchmark.yaml`, `size.yaml`),
each a whole sweep per variant.
"""


def _allowed(spec: dict) -> str:
    if "enum" in spec:
        return ", ".join(f"`{v}`" for v in spec["enum"])
    parts = bounds(spec, "g")
    kind = spec.get("type", "")
    if isinstance(kind, list):
        kind = " or ".join(kind)
    if kind == "array":
        items = spec.get("items", {})
        kind = f"list of {items.get('type', 'values')}" + (f" {_allowed(items)}" if _allowed(items) else "")
        return kind
    return " ".join([kind, *parts]).strip() if kind not in ("object",) else ""


def _cell(text: object) -> str:
    return " ".join(str(text).split()).replace("|", "\\|")


def _section(name: str, spec: dict) -> list[str]:
    lines = [f"## `{name}`", ""]
    if spec.get("description"):
        lines += [_cell(spec["description"]), ""]
    props = spec.get("properties")
    if not props:
        return lines
    required = set(spec.get("required", []))
    lines += ["| key | allowed | default | meaning |", "|---|---|---|---|"]
    for key, sub in props.items():
        default = "required" if key in required else f"`{sub['default']}`" if "default" in sub else "—"
        lines.append(
            f"| `{key}` | {_cell(_allowed(sub))} | {default} | {_cell(sub.get('description', ''))} |"
        )
    return [*lines, ""]


def render(schema_path: str | Path = SCHEMA) -> str:
    """The Markdown reference of the schema at ``schema_path``."""
    schema = yaml.safe_load(Path(schema_path).read_text())
    out = [HEADER]
    for name, spec in schema["properties"].items():
        out += _section(name, spec)
        if name == "protocol":
            out += [
                "Named protocols (`protocol: <name>`, or `protocol: {preset: <name>, ...}` to override):",
                "",
            ]
            out += [f"- `{n}`: " + ", ".join(f"{k} {v}" for k, v in p.items()) for n, p in PRESETS.items()]
            out += [""]
        if name == "sweeps":
            out += [
                "Each sweep is a grid `D_size × D_cohesion` (× any extra axes); the cases are the union "
                "over sweeps × seeds.",
                "",
                "An extra axis is a name and a list of values, each value a named set of settings of "
                "`physics`, `system` or `protocol` (forcechains.config.axes). A dotted key with its values "
                "is the shorthand where a value names itself: `physics.pressure: [1.0, 4.0, 16.0]`, "
                "`system.indenter: [plate, points]`; each value is validated as that key is. "
                "`variant: {name: settings}` names them by hand: `variant: {damping_3: {protocol: "
                "{preset: fast, damping: 3.0}}, points: {system.indenter: points}}`. A case at the config's "
                "own settings is the case without the axis; elsewhere its directory gets the suffix "
                "`_<name><value>` (`Dsize1.0_Dcoh0.0_seed1_pressure16.0`, `..._variantdamping_3`), and "
                "the dataset a dimension `<name>`. The top-level `variants` is the same axis `variant` "
                "given to every sweep, each value run as a whole sweep in its own folder. Allowed keys: "
                + ", ".join(f"`{k}`" for k in allowed_keys(schema))
                + " (`system.start` is refused: the amorphous reference is built from it).",
                "",
            ]
    return "\n".join(out).rstrip("\n") + "\n"


if __name__ == "__main__":
    print(render(), end="")
