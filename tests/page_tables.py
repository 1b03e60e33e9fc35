"""Reading a benchmark's Markdown page back in tests: the cells of a table's body rows."""

from __future__ import annotations


def body(lines: list[str], after: str) -> list[list[str]]:
    """The cells of the body rows of the first table after the line ``after`` (cells hold no
    " | "; a header cell may hold a pipe, as it is skipped)."""
    head = next(i for i in range(lines.index(after), len(lines)) if lines[i].startswith("|---"))
    rows = []
    for line in lines[head + 1 :]:
        if not line.startswith("| "):
            break
        rows.append([c.strip() for c in line[2:-2].split(" | ")])
    return rows
