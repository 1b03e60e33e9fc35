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
from forcechains.study import axis_summary, figures, matrix, summary, verdict_table

#: The checkout the package was imported from: defaults below it are shown relative to it.
ROOT = Path(forcechains.__file__).resolve().parents[2]

HEADER = """# The command line: every option

Generated from the parsers by `.venv/bin/python tests/cli_table.py > docs/cli.md`
(`tests/test_suite_docs.py` fails when it is stale). `forcechains chains` reads a user's own
LAMMPS dumps; `forcechains same` checks that a change of code keeps what a run made; the
benchmark suite regenerates the tables of `docs/benchmarks/`. The study's own commands follow:
the summary pages, the claims matrix, the README's verdict table, an axis' table, a figure by
hand. Each command's `--help` lists the same options.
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


def _kind(action: argparse.Action) -> str:
    if action.nargs == 0:
        return "flag"
    return getattr(action.type, "__name__", "str") if action.type else "str"


#: argparse's own groups, whose titles say nothing of the command.
PLAIN_GROUPS = ("positional arguments", "options")


def options(parser: argparse.ArgumentParser) -> list[str]:
    """A parser's own options (not --help, not its subcommands), one table per argument group,
    a named group under its title and description."""
    out = []
    for group in parser._action_groups:
        actions = [
            a
            for a in group._group_actions
            if not isinstance(a, argparse._HelpAction | argparse._SubParsersAction)
        ]
        if not actions:
            continue
        if group.title not in PLAIN_GROUPS:
            out += [f"**{group.title}**" + (f": {_cell(group.description)}" if group.description else ""), ""]
        out += ["| option | type | default | what it sets |", "|---|---|---|---|"]
        out += [f"| {_name(a)} | {_kind(a)} | {_default(a)} | {_cell(a.help or '')} |" for a in actions]
        out += [""]
    return out


def subcommands(parser: argparse.ArgumentParser) -> tuple[dict[str, argparse.ArgumentParser], list[str]]:
    """A parser's subcommands by name, in the order they were added, and their table (each
    name with its help; whether one is required)."""
    found = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    if not found:
        return {}, []
    helps = {a.dest: a.help for a in found[0]._choices_actions}
    need = "One of these is required:" if found[0].required else "Optionally one of these:"
    table = ["| command | what it does |", "|---|---|"]
    table += [f"| `{name}` | {_cell(helps.get(name) or '')} |" for name in found[0].choices]
    return dict(found[0].choices), [need, "", *table, ""]


def section(parser: argparse.ArgumentParser, level: int = 2) -> list[str]:
    """A command's heading (its prog), its description's first paragraph, its options, its
    subcommands' table, then their sections one level down."""
    first = (parser.description or "").split("\n\n")[0]
    children, table = subcommands(parser)
    out = ["#" * level + f" `{parser.prog}`", "", _cell(first), "", *options(parser), *table]
    for child in children.values():
        out += section(child, level + 1)
    return out


def render() -> str:
    """The whole of docs/cli.md."""
    lines = [HEADER, *section(cli.parser()), *section(suite.parser())]
    for module in (summary, matrix, verdict_table, axis_summary, figures):
        lines += section(module.parser())
    return "\n".join(lines).rstrip("\n") + "\n"


if __name__ == "__main__":
    sys.stdout.write(render())
