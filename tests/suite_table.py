"""docs/tests.md from the tests themselves: every test with the law its docstring states,
grouped by module and by what it runs (real LAMMPS, Snakemake, SLURM), so the table cannot
drift from the suite (tests/test_suite_docs.py checks it).

    .venv/bin/python tests/suite_table.py > docs/tests.md
"""

from __future__ import annotations

import ast
from pathlib import Path

TESTS = Path(__file__).resolve().parent
HEADER = """# What the tests prove

Generated from the tests' docstrings by `.venv/bin/python tests/suite_table.py > docs/tests.md`
(`tests/test_suite_docs.py` fails when it is stale). `make test` runs all of them; CI runs
`make test` after bringing up a one-node SLURM cluster. Markers: **lammps** runs the real
LAMMPS binary on small systems, **pipeline** runs the whole workflow through Snakemake on
`tests/configs/tiny.yaml`, **slurm** through a SLURM cluster. Every test that runs LAMMPS states
the law it checks and its tolerance. Whether the suite catches real bugs is measured by mutmut
over the package ([`mutations.md`](mutations.md)) and by hand-written mutants of the templates
([`template_mutations.md`](template_mutations.md)).
"""


def _markers(decorators: list[ast.expr]) -> set[str]:
    out = set()
    for d in decorators:
        text = ast.unparse(d)
        for m in ("lammps", "pipeline", "slurm"):
            if f"mark.{m}" in text:
                out.add(m)
    return out


def module_tests(path: Path) -> tuple[str, list[tuple[str, set[str], str]]]:
    """(module docstring, [(test name, markers, docstring)]) of one test module."""
    tree = ast.parse(path.read_text())
    module_marks: set[str] = set()
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "pytestmark" for t in node.targets):
            value = node.value
            items = value.elts if isinstance(value, (ast.List, ast.Tuple)) else [value]
            module_marks |= _markers(items)
    out = []
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name.startswith("test_"):
            doc = " ".join((ast.get_docstring(node) or "").split())
            out.append((node.name, module_marks | _markers(node.decorator_list), doc))
    return " ".join((ast.get_docstring(tree) or "").split()), out


def render() -> str:
    lines = [HEADER]
    for path in sorted(TESTS.glob("test_*.py")):
        module_doc, tests = module_tests(path)
        lines += [f"## `{path.name}`", ""]
        if module_doc:
            lines += [module_doc, ""]
        lines += ["| test | runs | what it checks |", "|---|---|---|"]
        for name, marks, doc in tests:
            runs = ", ".join(sorted(marks)) or "Python"
            text = doc.replace("|", "\\|") or "(see the test's name)"
            lines.append(f"| `{name}` | {runs} | {text} |")
        lines.append("")
    return "\n".join(lines).rstrip("\n") + "\n"


if __name__ == "__main__":
    print(render(), end="")
