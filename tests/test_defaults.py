"""One source per default: the schema (workflow/schemas/config.schema.yaml) holds the default
of every config key, and no code holds one. Checked on the source text (``ast``; the Snakemake
files by a regex): (a) no function, method, lambda or class field of the package has a
parameter or field named like a schema leaf key (or one of its short names, ``ALIASES``) with
a default value other than ``None`` (``None`` is never a key's value here: it means "not
given" or "not read by this method"); no ``argparse`` option named like one has a default
other than ``None`` (a command line takes the schema's, ``build.default_config()``);
(b) no ``.get("<key>", <literal>)`` / ``.setdefault`` / ``getattr(x, "<key>", <literal>)``
with a literal other than ``None`` or NaN in src/, workflow/ or the Snakefile. A value the
code needs is passed from the validated config, or read from the state or dataset that
recorded it."""

from __future__ import annotations

import ast
import re

import pytest
import yaml

from tests.conftest import ROOT, SCHEMA

PACKAGE = ROOT / "src" / "forcechains"
#: Short names the code gives schema keys (parameter name -> the key).
ALIASES = {
    "min_size": "min_chain_size",
    "alpha": "claim_alpha",
    "margin": "claim_margin",
    "r_max": "rdf_r_max",
    "dr": "rdf_dr",
    "tolerance": "peters_tolerance",
    "min_length": "peters_min_length",
}
#: Explicit exceptions, (module path under src/forcechains, function or class, name): none.
EXCEPTIONS: set[tuple[str, str, str]] = set()


def leaf_keys(schema: dict | None = None) -> set[str]:
    """The names of the schema's settings: every property that is not itself a mapping of
    settings (a section), in every section (a variant's overrides are sections again)."""
    schema = schema or yaml.safe_load(SCHEMA.read_text())
    out: set[str] = set()

    def walk(node: dict) -> None:
        for key, sub in (node.get("properties") or {}).items():
            if key == "variants":
                continue
            if isinstance(sub, dict) and "properties" in sub:
                walk(sub)
            elif isinstance(sub, dict) and isinstance(sub.get("additionalProperties"), dict):
                walk(sub["additionalProperties"])
            else:
                out.add(key)

    walk(schema)
    return out


def checked_names() -> set[str]:
    return leaf_keys() | set(ALIASES)


def _is_none(node: ast.AST | None) -> bool:
    return node is None or (isinstance(node, ast.Constant) and node.value is None)


def _no_default(node: ast.AST | None) -> bool:
    """No default: nothing, None, or ``field(...)`` without ``default``/``default_factory``."""
    if _is_none(node):
        return True
    return (
        isinstance(node, ast.Call)
        and ast.unparse(node.func) in ("field", "dataclasses.field")
        and not {k.arg for k in node.keywords} & {"default", "default_factory"}
    )


def _is_missing_marker(node: ast.AST) -> bool:
    """None, or NaN (``np.nan``, ``math.nan``, ``float("nan")``): "not recorded"."""
    if _is_none(node):
        return True
    text = ast.unparse(node)
    return text in ("np.nan", "math.nan", "numpy.nan", "float('nan')", "NAN", "NaN")


def keyword_defaults(tree: ast.AST, names: set[str]) -> list[tuple[str, str, str]]:
    """(function or class, parameter or field, default) of every default named in ``names``."""
    found = []
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            a = node.args
            pos = a.posonlyargs + a.args
            pairs = list(zip(pos[len(pos) - len(a.defaults) :], a.defaults, strict=True))
            pairs += [(k, d) for k, d in zip(a.kwonlyargs, a.kw_defaults, strict=True) if d is not None]
            for arg, default in pairs:
                if arg.arg in names and not _is_none(default):
                    found.append((getattr(node, "name", "<lambda>"), arg.arg, ast.unparse(default)))
        elif isinstance(node, ast.ClassDef):
            for stmt in node.body:
                if (
                    isinstance(stmt, ast.AnnAssign)
                    and isinstance(stmt.target, ast.Name)
                    and stmt.target.id in names
                    and not _no_default(stmt.value)
                ):
                    found.append((node.name, stmt.target.id, ast.unparse(stmt.value)))
        elif (
            isinstance(node, ast.Call)
            and isinstance(node.func, ast.Attribute)
            and node.func.attr == "add_argument"
        ):
            flags = [a.value for a in node.args if isinstance(a, ast.Constant) and isinstance(a.value, str)]
            dest = [f.lstrip("-").replace("-", "_") for f in flags]
            default = next((k.value for k in node.keywords if k.arg == "default"), None)
            if any(d in names for d in dest) and not _is_none(default):
                found.append(("argparse", flags[0], ast.unparse(default)))
    return found


def get_defaults(tree: ast.AST, names: set[str]) -> list[str]:
    """``.get("<key>", x)``, ``.setdefault("<key>", x)``, ``.pop("<key>", x)`` and
    ``getattr(o, "<key>", x)`` with a literal ``x`` other than None or NaN."""
    found = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call) or len(node.args) < 2:
            continue
        if isinstance(node.func, ast.Attribute) and node.func.attr in ("get", "setdefault", "pop"):
            key, default = node.args[0], node.args[1]
        elif isinstance(node.func, ast.Name) and node.func.id == "getattr" and len(node.args) == 3:
            key, default = node.args[1], node.args[2]
        else:
            continue
        if not (isinstance(key, ast.Constant) and isinstance(key.value, str)):
            continue
        name = re.sub(r"^(protocol|system|physics|analysis|execution)_", "", key.value)
        literal = isinstance(default, (ast.Constant, ast.List, ast.Tuple, ast.Dict, ast.UnaryOp))
        if name in names and literal and not _is_missing_marker(default):
            found.append(ast.unparse(node))
    return found


#: ``.get("<key>", <default>)`` in Snakemake text: the default any literal but None.
SMK_GET = re.compile(r"""\.get\(\s*["']([A-Za-z_]+)["']\s*,\s*(?!None\s*\))([^)]+)\)""")


def smk_defaults(text: str, names: set[str]) -> list[str]:
    return [m.group(0) for m in SMK_GET.finditer(text) if m.group(1) in names]


def test_leaf_keys_are_the_schemas_settings():
    keys = leaf_keys()
    assert {"tie_tol", "min_chain_size", "edge_mean", "indenter", "stress_tol", "claim_alpha"} <= keys
    assert {"claim_margin", "damping", "timestep", "pressure", "hold", "start", "x"} <= keys
    assert not {"system", "protocol", "analysis", "execution", "study"} & keys


@pytest.mark.source
def test_no_code_default_for_a_config_key():
    names = checked_names()
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = str(path.relative_to(PACKAGE))
        for where, name, default in keyword_defaults(ast.parse(path.read_text()), names):
            if (rel, where, name) not in EXCEPTIONS:
                found.append(f"{rel}: {where}({name}={default})")
    assert not found, "defaults of config keys in code (the schema holds them):\n" + "\n".join(found)


@pytest.mark.source
def test_no_get_default_for_a_config_key():
    names = leaf_keys()
    found = []
    for path in sorted([*(ROOT / "src").rglob("*.py"), *(ROOT / "workflow").rglob("*.py")]):
        found += [f"{path.relative_to(ROOT)}: {g}" for g in get_defaults(ast.parse(path.read_text()), names)]
    for path in sorted([ROOT / "Snakefile", *(ROOT / "workflow").rglob("*.smk")]):
        found += [f"{path.relative_to(ROOT)}: {g}" for g in smk_defaults(path.read_text(), names)]
    assert not found, "fallback defaults of config keys (the schema holds them):\n" + "\n".join(found)


@pytest.mark.source
def test_the_checks_see_a_default():
    """The scans find each kind of default they look for (so a clean run means none)."""
    src = (
        "def f(x, *, tie_tol=1e-3, edge_mean=None):\n    return cfg.get('indenter', 'points')\n"
        "@dataclass\nclass P:\n    damping: float = 1.0\n    skin: float | None = None\n"
        "ap.add_argument('--alpha', type=float, default=0.05)\n"
        "g = lambda ds, min_size=4: getattr(ds, 'protocol_hold', 1.0)\n"
        "a = attrs.get('pressure', np.nan)\n"
    )
    tree = ast.parse(src)
    names = checked_names()
    assert sorted(n for _, n, _ in keyword_defaults(tree, names)) == [
        "--alpha",
        "damping",
        "min_size",
        "tie_tol",
    ]
    assert get_defaults(tree, leaf_keys()) == [
        "cfg.get('indenter', 'points')",
        "getattr(ds, 'protocol_hold', 1.0)",
    ]
    smk = 'x=config.get("study", {}).get("x", "variant"),\ny=config.get("benchmark", {}).get("twin")'
    assert smk_defaults(smk, leaf_keys()) == ['.get("x", "variant")']
