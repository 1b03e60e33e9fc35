"""Where a result came from: project and LAMMPS versions, parameter hashes, and the
fingerprint of the package code each workflow step runs."""

from __future__ import annotations

import ast
import functools
import hashlib
import json
import subprocess
from pathlib import Path

from .. import __version__

#: The package's root directory (src/forcechains).
PACKAGE = Path(__file__).parents[1]


def project_version() -> str:
    """``git describe`` of the project checkout, else the package version."""
    try:
        out = subprocess.run(
            ["git", "describe", "--always", "--dirty", "--tags"],
            cwd=Path(__file__).parent,
            capture_output=True,
            text=True,
            check=True,
        )
        return out.stdout.strip() or __version__
    except (OSError, subprocess.CalledProcessError):
        return __version__


def provenance(attrs: dict) -> dict:
    """What identifies where a per-case result came from (copied from its state)."""
    keys = ("project_version", "lammps_version", "params_hash", "D_size", "D_cohesion", "seed")
    return {k: (attrs[k].item() if hasattr(attrs[k], "item") else attrs[k]) for k in keys if k in attrs}


def params_hash(params: dict) -> str:
    """SHA-256 (16 hex digits) of a case's complete parameters (canonical JSON)."""
    return hashlib.sha256(json.dumps(params, sort_keys=True, default=str).encode()).hexdigest()[:16]


#: Each step's entry modules (dotted below the package); its fingerprint covers them and every
#: package module they import, transitively (``imports``), plus the LAMMPS templates where
#: simulate.lammps_input is among them. ``steps.py`` (the file-in/file-out wrappers) counts for
#: the analysis steps as a file, without following its imports, so that editing one kernel
#: re-runs only its own step.
STEP_ENTRIES = {
    "simulate": ("simulate.runner",),
    # one job per case: the state (extract), then the observables' one registry
    # (analyse/observables.py) for the force chains and g(r)
    "analyse": ("analyse.state", "analyse.observables"),
    # the docs summary (workflow/rules/docs.smk): editing its code re-writes the summary
    "summary": ("study.summary",),
}
WRAPPED = ("analyse",)
#: Modules whose content cannot change a result (versions, hashes, logging): not followed.
#: ``simulate.pair_plugin`` builds the plugin, which reaches a simulate job as an input file
#: (the ``pair_plugin`` rule's output): a new build re-runs the cases that load it, and only those.
NEUTRAL = ("infra.provenance", "infra.logs", "simulate.pair_plugin")
#: The templates simulate.lammps_input renders for a compression.
TEMPLATES = ("simulate/templates/compress.lmp.j2", "simulate/templates/interactions.lmp.j2")


def _file(name: str) -> Path:
    """The source file of package module ``name`` (dotted below the package)."""
    return PACKAGE.joinpath(*name.split(".")).with_suffix(".py")


def _imported(name: str, node: ast.ImportFrom) -> list[str]:
    """The package modules (dotted below the package) one ``from ... import`` of module
    ``name`` may name: ``from ..model.params import X``, ``from . import engine`` and
    ``from forcechains.model.params import X`` alike."""
    if node.level:
        base = name.split(".")[: -node.level]
    elif (node.module or "").startswith("forcechains."):
        base = []
    else:
        return []
    module = node.module or ""
    if not node.level:
        module = module.removeprefix("forcechains.")
    stem = [*base, *module.split(".")] if module else base
    found = [".".join(stem)] if stem else []
    return found + [".".join([*stem, a.name]) for a in node.names]


def imports(module: str) -> set[str]:
    """Package modules ``module`` imports, transitively, itself included (dotted names)."""
    seen: set[str] = set()
    todo = [module]
    while todo:
        name = todo.pop()
        if name in seen or name in NEUTRAL or not _file(name).exists():
            continue
        seen.add(name)
        for node in _import_nodes(_file(name).read_text()):
            todo += _imported(name, node)
    return seen


def step_files(step: str) -> list[Path]:
    """The package files the results of ``step`` depend on (besides its params)."""
    modules = set().union(*(imports(m) for m in STEP_ENTRIES[step]))
    files = [_file(m) for m in sorted(modules)]
    if step in WRAPPED:
        files.append(PACKAGE / "steps.py")
    if "simulate.lammps_input" in modules:
        files += [PACKAGE / t for t in TEMPLATES]
    return files


def code_fingerprint(step: str) -> str:
    """SHA-256 (16 hex digits) of the package files ``step`` depends on. Given to the
    rule as a param, so editing e.g. the LAMMPS template re-runs exactly the steps it
    affects (Snakemake's own code trigger sees only the rule's script)."""
    h = hashlib.sha256()
    for path in step_files(step):
        h.update(str(path.relative_to(PACKAGE)).encode())
        h.update(code_text(path))
    return h.hexdigest()[:16]


def code_text(path: Path) -> bytes:
    """What of a package file its step's results depend on: a Python module's syntax tree
    (``ast.dump``: code and docstrings; comments and layout left out, so a ``# pragma: no
    mutate`` or a reworded comment re-runs nothing); a template's bytes."""
    if path.suffix == ".py":
        return _syntax(path.read_text())
    return path.read_bytes()


# Parsing is the cost of a fingerprint (a DAG asks for one per job); these two remember it per
# source text, so an edited file is parsed again and an unchanged one not.
@functools.lru_cache(maxsize=1024)
def _import_nodes(text: str) -> tuple[ast.ImportFrom, ...]:
    """The ``from ... import`` statements of a module's source."""
    return tuple(n for n in ast.walk(ast.parse(text)) if isinstance(n, ast.ImportFrom))


@functools.lru_cache(maxsize=1024)
def _syntax(text: str) -> bytes:
    """A module's syntax tree (``ast.dump``) as bytes."""
    return ast.dump(ast.parse(text)).encode()
