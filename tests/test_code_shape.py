"""The package's code stays readable: no function over 60 lines, and no private name (leading
underscore) imported from another module, in every module of src/forcechains (read with ast).

A function's length counts every line from its ``def`` to its last line: signature, docstring,
comments and blank lines inside, decorators not. A nested function counts on its own and in
its parent. A private name crosses modules when ``from x import _name`` names it, or when an
imported module is read as ``module._name``; dunder names (``__version__``) are not private."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

pytestmark = pytest.mark.source

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "forcechains"
MAX_LINES = 60

#: Functions allowed over MAX_LINES: none. A long function must be split, not listed; a
#: listed function that fits, or is gone, fails the test, and nothing outside simulate/ may be
#: listed.
LONG_ALLOWED: set[str] = set()


def modules() -> list[Path]:
    return sorted(PACKAGE.rglob("*.py"))


def functions(tree: ast.AST):
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            yield node


def function_lengths() -> dict[str, int]:
    """``path::name`` (path below the package) -> the function's lines, for every function
    of every module (a name defined twice in one module keeps its longest)."""
    out: dict[str, int] = {}
    for path in modules():
        rel = path.relative_to(PACKAGE).as_posix()
        for node in functions(ast.parse(path.read_text())):
            key = f"{rel}::{node.name}"
            out[key] = max(out.get(key, 0), node.end_lineno - node.lineno + 1)
    return out


def _private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def private_imports(source: str) -> list[tuple[int, str]]:
    """(line, what) for every private name that ``source`` imports from another module."""
    tree = ast.parse(source)
    found, bound = [], set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            module = "." * node.level + (node.module or "")
            for alias in node.names:
                if _private(alias.name):
                    found.append((node.lineno, f"from {module} import {alias.name}"))
                bound.add(alias.asname or alias.name)
        elif isinstance(node, ast.Import):
            bound |= {(a.asname or a.name).split(".")[0] for a in node.names}
            found += [
                (node.lineno, f"import {a.name}") for a in node.names if any(map(_private, a.name.split(".")))
            ]
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and _private(node.attr):
            if isinstance(node.value, ast.Name) and node.value.id in bound:
                found.append((node.lineno, f"{node.value.id}.{node.attr}"))
    return sorted(found)


def test_no_function_is_longer_than_60_lines():
    """Every function of src/forcechains fits in 60 lines (def to last line), except those of
    the commented allow-list, which lies in simulate/ and only shrinks."""
    lengths = function_lengths()
    long = {k: n for k, n in lengths.items() if n > MAX_LINES and k not in LONG_ALLOWED}
    assert not long, "functions over 60 lines: " + ", ".join(f"{k} ({n})" for k, n in sorted(long.items()))
    stale = sorted(k for k in LONG_ALLOWED if lengths.get(k, 0) <= MAX_LINES)
    assert not stale, f"allowed as long but now fits or is gone (delete from LONG_ALLOWED): {stale}"
    assert all(k.startswith("simulate/") for k in LONG_ALLOWED)


def test_no_private_name_is_imported_from_another_module():
    """No module of src/forcechains imports a name with a leading underscore from another
    module, by ``from ... import _name`` or as ``module._name``."""
    offenders = [
        f"{path.relative_to(PACKAGE)}:{line} {what}"
        for path in modules()
        for line, what in private_imports(path.read_text())
    ]
    assert not offenders, "private names across modules: " + "; ".join(offenders)


def test_the_checks_find_what_they_forbid():
    """The two checks catch their cases: a 61-line function counts 61 lines; ``from .x import
    _y``, ``import m`` then ``m._z`` and ``import pkg._mod`` are found; a dunder name, a private
    name of the module's own and an attribute of a local object are not."""
    body = "\n".join(f"    x = {k}" for k in range(59))
    tree = ast.parse(f"def f():\n{body}\n    return x\n")
    assert [n.end_lineno - n.lineno + 1 for n in functions(tree)] == [61]
    source = (
        "from .x import _y, ok\nimport m\nimport pkg._mod\nfrom a import __version__\n"
        "def _own():\n    return m._z, m.fine, _own, obj._attr\n"
    )
    assert [w for _, w in private_imports(source)] == ["from .x import _y", "import pkg._mod", "m._z"]
