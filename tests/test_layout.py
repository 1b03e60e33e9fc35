"""The package's folders show the stages: small modules, imports only downward, no circle."""

import ast
from pathlib import Path

import pytest

from tests.conftest import ROOT

pytestmark = pytest.mark.source

PACKAGE = ROOT / "src" / "forcechains"
#: Most lines a module may have.
MAX_LINES = 300
#: The floor of each part of the package, from the ground up: a module may import only from
#: its own floor or below. ``forcechains`` is the package's own __init__ (the version).
#: ``bench`` (the benchmarks and the speed-against-error rule) and ``equivalence`` (``forcechains
#: same``) sit on top: they read the claims' statistics and datasets (study) and run the steps.
FLOORS = {
    "forcechains": 0,
    "infra": 0,
    "model": 1,
    "simulate": 2,
    "analyse": 3,
    "config": 3,
    "study": 4,
    "steps": 5,
    "cli": 5,
    "bench": 5,
    "equivalence": 5,
}


def modules(package: Path = PACKAGE) -> dict[str, Path]:
    """Every module of the package by its dotted name (a subpackage by its __init__)."""
    out = {}
    for path in sorted(package.rglob("*.py")):
        parts = ("forcechains", *path.relative_to(package).with_suffix("").parts)
        out[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return out


def imports(name: str, path: Path, known: set[str]) -> set[str]:
    """The package modules that module ``name`` imports, anywhere in it (inside functions too):
    relative imports and absolute ``forcechains`` ones; ``from P import m`` names module P.m
    where that is one, else P."""
    is_package = path.name == "__init__.py"
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.split(".")[0] == "forcechains"}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = name.split(".")
                base = base[: len(base) - node.level + (1 if is_package else 0)]
                module = ".".join([*base, *([node.module] if node.module else [])])
            elif (node.module or "").split(".")[0] == "forcechains":
                module = node.module
            else:
                continue
            for a in node.names:
                out.add(f"{module}.{a.name}" if f"{module}.{a.name}" in known else module)
    return out


def graph(package: Path = PACKAGE) -> dict[str, set[str]]:
    """Module -> the package modules it imports."""
    found = modules(package)
    return {name: imports(name, path, set(found)) & set(found) - {name} for name, path in found.items()}


def floor(module: str) -> int:
    parts = module.split(".")
    return FLOORS[parts[1]] if len(parts) > 1 else FLOORS[parts[0]]


def upward(g: dict[str, set[str]]) -> list[str]:
    return sorted(f"{a} -> {b}" for a, targets in g.items() for b in targets if floor(b) > floor(a))


def cycle(g: dict[str, set[str]]) -> list[str]:
    """One import circle of ``g`` (its modules, the first repeated at the end), or []."""
    state: dict[str, int] = {}  # 1: on the current path, 2: done
    path: list[str] = []

    def visit(m: str) -> list[str]:
        state[m] = 1
        path.append(m)
        for t in sorted(g.get(m, ())):
            if state.get(t) == 1:
                return path[path.index(t) :] + [t]
            if t not in state and (found := visit(t)):
                return found
        state[m] = 2
        path.pop()
        return []

    for m in sorted(g):
        if m not in state and (found := visit(m)):
            return found
    return []


def test_every_module_has_at_most_300_lines():
    """Rule (a): every module of src/forcechains has at most 300 lines (newlines, as `wc -l`
    counts them)."""
    counts = {str(p.relative_to(PACKAGE)): p.read_bytes().count(b"\n") for p in PACKAGE.rglob("*.py")}
    long = {name: n for name, n in sorted(counts.items()) if n > MAX_LINES}
    assert not long, f"modules over {MAX_LINES} lines: {long}"


def parts(package: Path = PACKAGE) -> set[str]:
    """The parts of the package as the file system has them: its subpackages (folders with an
    __init__.py), its top-level modules, and ``forcechains`` for its own __init__."""
    folders = {p.name for p in package.iterdir() if (p / "__init__.py").is_file()}
    return folders | {p.stem for p in package.glob("*.py") if p.stem != "__init__"} | {"forcechains"}


def test_every_part_of_the_package_has_a_floor():
    """The parts of src/forcechains on disk (subpackages and top-level modules) are exactly the
    keys of FLOORS, so that rule (b) judges every import and FLOORS names no part that is gone."""
    assert parts() == set(FLOORS)


def test_a_part_without_a_floor_is_found(tmp_path):
    """The floor check can fail: in a copy of the package, a new subpackage is a part that
    FLOORS does not name."""
    import shutil

    fake = tmp_path / "forcechains"
    shutil.copytree(PACKAGE, fake, ignore=shutil.ignore_patterns("__pycache__"))
    (fake / "extra").mkdir()
    (fake / "extra" / "__init__.py").write_text("")
    assert parts(fake) - set(FLOORS) == {"extra"}


def test_imports_go_only_to_the_same_floor_or_below():
    """Rule (b): every import of a package module (relative or ``forcechains.``, at the top
    or inside a function, parsed with ``ast``) points to a module on the same floor of FLOORS
    or a lower one: infra -> model -> simulate -> analyse, config -> study -> the top floor
    (steps, cli, bench, equivalence)."""
    assert upward(graph()) == []


def test_no_import_circle():
    """Rule (c): the graph of imports between the package's modules (inside functions too)
    has no circle."""
    assert cycle(graph()) == []


@pytest.mark.parametrize(
    ("module", "line", "added", "rule"),
    [
        ("model/params.py", "from ..study import figures\n", "forcechains.study.figures", "b"),
        ("infra/atomic.py", "import forcechains.analyse.state\n", "forcechains.analyse.state", "b"),
        # inside a function: record imports readers at its top, so this closes a circle
        ("simulate/readers.py", "    from .record import RunRecord\n", "forcechains.simulate.record", "c"),
    ],
)
def test_the_rules_catch_an_upward_import_and_a_circle(tmp_path, module, line, added, rule):
    """Rules (b) and (c) can fail: in a copy of the package, one added import that points
    upward (relative model -> study, absolute infra -> analyse) breaks rule (b), and one inside
    a function that closes a circle (readers -> record -> readers) breaks rule (c)."""
    import shutil

    fake = tmp_path / "forcechains"
    shutil.copytree(PACKAGE, fake, ignore=shutil.ignore_patterns("__pycache__"))
    target = fake / module
    text = target.read_text()
    if line.startswith("    "):  # first line of the module's first function
        head, sep, rest = text.partition("\ndef ")
        at = rest.index(":\n") + 2
        text = head + sep + rest[:at] + line + rest[at:]
    else:
        text += "\n" + line
    target.write_text(text)
    g = graph(fake)
    name = "forcechains." + module.removesuffix(".py").replace("/", ".")
    assert added in g[name]
    assert upward(g) == ([f"{name} -> {added}"] if rule == "b" else [])
    if rule == "c":
        assert set(cycle(g)) == {name, added}
