"""The benchmark suite: the measurements a user reruns, behind one entry point with one output
convention.

    .venv/bin/python -m forcechains.bench --list
    .venv/bin/python -m forcechains.bench NAME [options] [--out FILE]

Each benchmark is a module of this package with ``add_arguments(parser)`` (its options) and
``run(args) -> Report``; ``args.out`` is the Markdown file it writes (default
``docs/benchmarks/NAME.md``), so that a benchmark that keeps the rows of earlier calls finds
them beside it. The suite writes every report the same way:

- ``FILE`` (Markdown): the title, then a line naming the command that regenerates it and the
  commit (``git describe``) it ran at, then the benchmark's text;
- ``FILE`` with ``.csv``: the report's rows, where it has any;
- ``FILE`` with another suffix for each further file (a JSON record, a figure).
"""

from __future__ import annotations

import argparse
import csv
import importlib
import io
import shlex
import sys
from dataclasses import dataclass, field
from datetime import date
from pathlib import Path

from ..infra.provenance import project_version

#: name -> the module that holds the benchmark (below forcechains.bench)
BENCHMARKS = {
    "timed_run": "timed_run",
    "phases": "phases",
    "makespan": "makespan",
    "cost_growth": "cost_growth",
    "ranks": "ranks",
    "throughput": "throughput",
    "job_share": "job_share",
    "start_order": "start_order",
    "pair_plugin": "pair_plugin",
    "study_gain": "study_gain",
    "roundoff": "roundoff",
    "suite_time": "suite_time",
}
PROG = "python -m forcechains.bench"


@dataclass
class Report:
    """What a benchmark hands the suite: a title, its Markdown text, the records of its CSV
    (optional, in ``columns`` order if given) and further files by suffix (text or bytes)."""

    title: str
    lines: list[str]
    records: list[dict] = field(default_factory=list)
    columns: tuple[str, ...] = ()
    files: dict[str, str | bytes] = field(default_factory=dict)


def module(name: str):
    """The module of benchmark ``name``."""
    return importlib.import_module(f"{__package__}.{BENCHMARKS[name]}")


def parser() -> argparse.ArgumentParser:
    """The suite's command line: one subcommand per benchmark, each with ``--out``."""
    top = argparse.ArgumentParser(prog=PROG, description=" ".join(__doc__.split("\n\n")[0].split()))
    top.add_argument("--list", action="store_true", help="name every benchmark and what it measures")
    sub = top.add_subparsers(dest="benchmark", metavar="NAME")
    for name in BENCHMARKS:
        m = module(name)
        p = sub.add_parser(name, help=m.__doc__.splitlines()[0], description=m.__doc__)
        p.formatter_class = argparse.RawDescriptionHelpFormatter
        m.add_arguments(p)
        default = getattr(m, "OUT", f"docs/benchmarks/{name}.md")
        p.add_argument("--out", type=Path, default=Path(default), help=f"Markdown file (default: {default})")
    return top


def write_csv(rows: list[dict], path: Path, columns: tuple[str, ...] = ()) -> None:
    """Rows (dicts with the same keys) as CSV, header first, in ``columns`` order if given."""
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(columns or rows[0]))
        w.writeheader()
        w.writerows(rows)


def read_csv(path: Path) -> list[dict]:
    """The rows of a CSV the suite wrote (strings), none if it does not exist."""
    if not path.exists():
        return []
    with path.open(newline="") as fh:
        return list(csv.DictReader(fh))


def header(report: Report, command: str, commit: str, day: str) -> list[str]:
    """The first lines of every report: its title and how to make it again."""
    return [f"# {report.title}", "", f"Made by `{command}` at commit {commit} on {day}.", ""]


def write(report: Report, out: Path, command: str, commit: str) -> list[Path]:
    """Write ``report`` by the suite's convention (module docstring); the files written."""
    out.parent.mkdir(parents=True, exist_ok=True)
    text = header(report, command, commit, date.today().isoformat()) + report.lines
    out.write_text("\n".join(text).rstrip("\n") + "\n")
    written = [out]
    if report.records:
        write_csv(report.records, out.with_suffix(".csv"), report.columns)
        written.append(out.with_suffix(".csv"))
    for suffix, content in report.files.items():
        path = out.with_suffix(suffix)
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            path.write_text(content)
        written.append(path)
    return written


def command_line(argv: list[str]) -> str:
    """The command that makes a report again, as the user typed its arguments."""
    return " ".join([PROG, *map(shlex.quote, argv)])


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    args = parser().parse_args(argv)
    if args.list or not args.benchmark:
        out = io.StringIO()
        for name in BENCHMARKS:
            print(f"{name:12s} {module(name).__doc__.splitlines()[0]}", file=out)
        print(out.getvalue(), end="")
        return 0
    report = module(args.benchmark).run(args)
    for path in write(report, args.out, command_line(argv), project_version()):
        print(path)
    return 0
