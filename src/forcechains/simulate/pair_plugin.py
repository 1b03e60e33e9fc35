"""Build and find the ``linear/cohesive`` pair style: the contact law in one neighbour loop.

The C++ source is ``simulate/plugin/`` (the law: ``pair_linear_cohesive.h``). It is compiled
against the headers of the installed LAMMPS wheel into a shared library that an input loads
with ``plugin load``. :func:`build` writes the library and a manifest (``build.json``) into a
directory; :func:`library` reads that manifest back. Without a C++ compiler the manifest says
so, and the inputs keep the ``hybrid/overlay`` of ``harmonic/cut`` terms (docs/model.md), the
same law summed in three passes.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path

from ..infra.atomic import write_text_atomic
from . import engine

#: The C++ sources, in the package.
SOURCE_DIR = Path(__file__).with_name("plugin")
SOURCES = ("pair_linear_cohesive.cpp", "pair_linear_cohesive.h", "lammpsplugin.h")
#: The style's name in an input, and the files :func:`build` writes.
STYLE = "linear/cohesive"
LIBRARY = "pair_linear_cohesive.so"
MANIFEST = "build.json"
#: Compilers tried in this order when ``CXX`` is not set.
COMPILERS = ("g++", "c++", "clang++")


def wanted(pair_style: str, D_cohesion: float) -> bool:
    """Whether a case's input states its law with the plugin: under ``protocol.pair_style``
    plugin, and only with cohesion. Without it the law is one ``harmonic/cut`` term, faster
    over a run's length (1.06x and 1.13x: docs/benchmarks/pair_plugin_dense*.md)."""
    return pair_style == "plugin" and D_cohesion > 0


class PluginError(RuntimeError):
    """The plugin was asked for and cannot be built, loaded or trusted."""


@dataclass(frozen=True)
class Build:
    """What :func:`build` made. ``library`` is the library's file name in the build directory,
    None when no compiler was found (``reason``)."""

    library: str | None
    reason: str
    compiler: str | None
    command: list[str]
    source_digest: str
    lammps_version: str


def source_digest() -> str:
    """SHA-256 of the plugin's sources: a build is valid only for the sources it compiled."""
    h = hashlib.sha256()
    for name in SOURCES:
        h.update(name.encode() + b"\0" + (SOURCE_DIR / name).read_bytes())
    return h.hexdigest()


def find_compiler() -> str | None:
    """The C++ compiler: ``CXX`` if set (an empty ``CXX`` means none), else the first of
    :data:`COMPILERS` on PATH, else None."""
    if "CXX" in os.environ:
        cxx = os.environ["CXX"].strip()
        return shutil.which(cxx) if cxx else None
    return next((found for name in COMPILERS if (found := shutil.which(name))), None)


def lammps_root() -> Path:
    """The installed ``lammps`` package (its ``include/lammps`` holds the class headers)."""
    import lammps  # the wheel's Python module; only its location is needed

    return Path(lammps.__file__).parent


def compile_command(cxx: str, output: Path) -> list[str]:
    """g++-style command line: the wheel's headers and MPI's, its LAMMPS_SMALLBIG integer sizes."""
    root = lammps_root()
    return [
        cxx,
        "-O2",
        "-std=c++17",
        "-fPIC",
        "-shared",
        "-DLAMMPS_SMALLBIG",
        f"-I{root / 'include' / 'lammps'}",
        f"-I{Path(sys.prefix) / 'include'}",
        str(SOURCE_DIR / "pair_linear_cohesive.cpp"),
        "-o",
        str(output),
    ]


def check_loads(path: Path) -> None:
    """Load the library in the LAMMPS binary and evaluate one pair: raises PluginError if
    LAMMPS refuses it (a library built for other headers)."""
    with tempfile.TemporaryDirectory(prefix="forcechains-plugin-") as tmp:
        work = Path(tmp)
        (work / "in.lmp").write_text(
            "units lj\ndimension 2\nboundary p p p\natom_style atomic\nregion box block 0 4 0 4 -0.5 0.5\n"
            "create_box 1 box\ncreate_atoms 1 single 1 1 0\ncreate_atoms 1 single 1.9 1 0\nmass 1 1\n"
            f"plugin load {path}\npair_style {STYLE}\npair_coeff 1 1 1.0 0.5 1.0 1.1\nrun 0\n"
        )
        try:
            engine.run("in.lmp", "log.lammps", cwd=work, label="pair plugin check")
        except engine.SimulationError as err:
            raise PluginError(f"LAMMPS cannot use the pair style plugin {path}: {err}") from err


def build(out_dir: str | Path, cxx: str | None | bool = True) -> Build:
    """Compile the plugin into ``out_dir`` and write its manifest there; return the build.

    ``cxx``: the compiler, or True to find one (:func:`find_compiler`), or None/False for
    none. Without a compiler nothing is compiled, and the manifest says the inputs fall back
    to the hybrid/overlay law. A compiler that fails, or a library LAMMPS refuses, raises
    PluginError: a build that was possible is never silently replaced."""
    out = Path(out_dir).resolve()  # LAMMPS loads it from its own working directory
    out.mkdir(parents=True, exist_ok=True)
    compiler = find_compiler() if cxx is True else (cxx or None)
    digest, version = source_digest(), engine.lammps_version()
    if compiler is None:
        made = Build(None, "no C++ compiler found (CXX, g++, c++, clang++)", None, [], digest, version)
    else:
        scratch = out / f".{LIBRARY}.tmp"
        cmd = compile_command(compiler, scratch)
        done = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if done.returncode != 0:
            scratch.unlink(missing_ok=True)
            raise PluginError(f"{' '.join(cmd)} failed ({done.returncode}):\n{done.stderr[-2000:]}")
        check_loads(scratch)
        os.replace(scratch, out / LIBRARY)
        made = Build(LIBRARY, "built", compiler, cmd, digest, version)
    write_text_atomic(json.dumps(asdict(made), indent=1) + "\n", out / MANIFEST)
    return made


def library(build_dir: str | Path) -> str | None:
    """The absolute path of the library a build directory holds (an input loads it from
    LAMMPS' working directory), or None if its build found no compiler.

    Raises PluginError if the directory has no manifest, or if the sources or the LAMMPS
    binary changed since the build (rebuild: the DAG's ``pair_plugin`` rule does)."""
    manifest = Path(build_dir) / MANIFEST
    if not manifest.exists():
        raise PluginError(f"{manifest}: no plugin build here (run forcechains.simulate.pair_plugin.build)")
    made = Build(**json.loads(manifest.read_text()))
    if made.source_digest != source_digest():
        raise PluginError(f"{manifest}: built from other sources than {SOURCE_DIR}; rebuild it")
    running = engine.lammps_version()
    if made.lammps_version != running:
        raise PluginError(
            f"{manifest}: built for LAMMPS {made.lammps_version!r}, running {running!r}; rebuild it"
        )
    if made.library is None:
        return None
    path = (Path(build_dir) / made.library).resolve()
    if not path.exists():
        raise PluginError(f"{manifest}: its library {path} is gone; rebuild it")
    return str(path)
