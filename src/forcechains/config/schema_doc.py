"""config/README.md from the config schema: every key with its type, allowed values,
default and meaning, so that the reference cannot drift from what validation enforces.

    .venv/bin/python -m forcechains.config.schema_doc > config/README.md
"""

from __future__ import annotations

from pathlib import Path

import yaml

from ..model.presets import PRESETS
from .axes import allowed_keys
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
                "An extra axis is a numeric setting of `physics`, `system` or `protocol` by its dotted key, "
                "with its values, e.g. `sweeps: {pressure: {D_size: [1.0], D_cohesion: [0.0], "
                "physics.pressure: [1.0, 4.0, 16.0]}}`; each value is validated as that key is. A case "
                "at the key's own value is the case without the axis; elsewhere its directory gets the "
                "suffix `_<setting><value>` (`Dsize1.0_Dcoh0.0_seed1_pressure16.0`), and the dataset a "
                "dimension `<setting>`. Allowed keys: "
                + ", ".join(f"`{k}`" for k in allowed_keys(schema))
                + " (`system.start` and the named choices are not axes: compare them as `variants`).",
                "",
            ]
    return "\n".join(out).rstrip("\n") + "\n"


if __name__ == "__main__":
    print(render(), end="")
