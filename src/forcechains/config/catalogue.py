"""The shipped configs as config/README.md lists them, made from each config's header comment:
its first sentence says what the config runs, its ``Run:`` line how to run it.

The default sweep is ``config/config.yaml`` (Snakemake's default configfile); studies sit in
``config/studies/``, benchmarks of protocols and wall time in ``config/benchmarks/``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

#: The folders of config/, in the order the README lists them, with their headings.
FOLDERS = {
    "": "The default sweep",
    "studies": "Studies: what the results rest on",
    "benchmarks": "Benchmarks: protocols and wall time",
}
#: The end of a sentence: a full stop followed by white space or the end of the text.
SENTENCE_END = re.compile(r"\.(\s|$)")


@dataclass(frozen=True)
class Entry:
    """One config: its path under config/, what it runs and how to run it."""

    path: str
    what: str
    run: str


def header(path: Path) -> list[str]:
    """The config's leading comment lines, without their ``#``."""
    lines = []
    for line in path.read_text().splitlines():
        if not line.startswith("#"):
            break
        lines.append(line[1:].strip())
    return lines


def entry(path: Path, root: Path) -> Entry:
    """What a config's header says: its first sentence and its ``Run:`` line. Raises
    ``ValueError`` naming the file when either is missing."""
    lines = header(path)
    runs = [line.removeprefix("Run:").strip() for line in lines if line.startswith("Run:")]
    prose = " ".join(line for line in lines if line and not line.startswith("Run:"))
    end = SENTENCE_END.search(prose)
    name = path.relative_to(root).as_posix()
    if not runs or end is None:
        raise ValueError(
            f"{name}: its header comment must open with a sentence saying what it runs and hold a "
            "'# Run: <command>' line"
        )
    return Entry(name, prose[: end.start() + 1], runs[0])


def entries(config_dir: Path) -> list[Entry]:
    """Every config under ``config_dir``, folder by folder (``FOLDERS``), by name."""
    root = config_dir.parent
    stray = [
        p for p in config_dir.rglob("*.yaml") if p.parent.relative_to(config_dir).as_posix() not in FOLDERS
    ]
    stray = [p for p in stray if p.parent != config_dir]
    if stray:
        raise ValueError(
            f"{sorted(map(str, stray))}: a config belongs in config/ or one of {sorted(FOLDERS)[1:]}"
        )
    out = []
    for folder in FOLDERS:
        out += [entry(p, root) for p in sorted((config_dir / folder).glob("*.yaml"))]
    return out


def render(config_dir: Path) -> list[str]:
    """The Markdown list of the configs: one table per folder (config, what it runs, run)."""
    found = entries(config_dir)
    lines = [
        "## The configs",
        "",
        f"{len(found)} configs, each listed from its header comment.",
        "",
    ]
    for folder, title in FOLDERS.items():
        rows = [e for e in found if Path(e.path).parent == Path("config", folder)]
        lines += [f"### {title}", "", "| config | what it runs | run |", "|---|---|---|"]
        lines += [
            f"| [`{e.path}`]({Path(e.path).relative_to('config')}) | {e.what} | {e.run} |" for e in rows
        ]
        lines += [""]
    return lines
