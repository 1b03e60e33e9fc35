"""docs/cli.md from the parsers themselves: every command of ``forcechains`` and of the benchmark
suite (``python -m forcechains.bench``), each option with its default, its choices and its help,
so the reference cannot drift from the code (tests/test_suite_docs.py checks it).

    .venv/bin/python tests/cli_table.py > docs/cli.md
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import forcechains
from forcechains import cli
from forcechains.bench import suite

#: The checkout the package was imported from: defaults below it are shown relative to it.
ROOT = Path(forcechains.__file__).resolve().parents[2]

HEADER = """# The command line: every option

Generated from the parsers by `.venv/bin/python tests/cli_table.py > docs/cli.md`
(`tests/test_suite_docs.py` fails when it is stale). `forcechains chains` reads a user's own
LAMMPS dumps; `forcechains same` checks that a change of code keeps what a run made; the
benchmark suite regenerates the tables of `docs/benchmarks/`. `.venv/bin/forcechains ... --help`
prints the same text.
"""


def _cell(text: object) -> str:
    return " ".join(str(text).split()).replace("|", "\\|")


def _name(action: argparse.Action) -> str:
    if not action.option_strings:
        return f"`{action.metavar or action.dest}`"
    flag = ", ".join(action.option_strings)
    if action.nargs == 0:
        return f"`{flag}`"
    meta = action.metavar or (
        "{" + ",".join(map(str, action.choices)) + "}" if action.choices else action.dest.upper()
    )
    meta = " ".join(meta) if isinstance(meta, tuple) else meta
    many = " ..." if action.nargs in ("*", "+") else ""
    return f"`{flag} {meta}{many}`"


def _default(action: argparse.Action) -> str:
    if action.required:
        return "required"
    if action.nargs == 0 or action.default in (None, argparse.SUPPRESS):
        return ""
    default = action.default
    if isinstance(default, Path) and default.is_absolute() and default.is_relative_to(ROOT):
        default = default.relative_to(ROOT)
    return f"`{default}`"


def options(parser: argparse.ArgumentParser) -> list[str]:
    """The table of a parser's own options (not --help, not its subcommands)."""
    rows = [
        f"| {_name(a)} | {_default(a)} | {_cell(a.help or '')} |"
        for a in parser._actions
        if not isinstance(a, argparse._HelpAction | argparse._SubParsersAction)
    ]
    return ["| option | default | what it sets |", "|---|---|---|", *rows] if rows else []


def subcommands(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    """A parser's subcommands by name, in the order they were added."""
    found = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return dict(found[0].choices) if found else {}


def section(title: str, parser: argparse.ArgumentParser, level: int = 2) -> list[str]:
    """A command's heading, its description's first paragraph, its options, then its
    subcommands' sections one level down."""
    first = (parser.description or "").split("\n\n")[0]
    out = ["#" * level + f" `{title}`", "", _cell(first), "", *options(parser)]
    out += [""] if out[-1] else []
    for name, child in subcommands(parser).items():
        out += section(f"{title} {name}", child, level + 1)
    return out


def render() -> str:
    """The whole of docs/cli.md."""
    lines = [HEADER, *section("forcechains", cli.parser()), *section(suite.PROG, suite.parser())]
    return "\n".join(lines).rstrip("\n") + "\n"


if __name__ == "__main__":
    sys.stdout.write(render())
