"""The docs' house style: sentences of at most 30 words (docs/glossary.md, "House style").

Checked: README.md, the pages of docs/ and every README.md under docs/ (the hand-written
pages). Not checked: the pages a command writes (docs/tests.md, docs/mutations.md,
docs/template_mutations.md, and the results and benchmark tables under docs/results/ and
docs/benchmarks/, each named with its command). In a page, tables, code blocks, headings and
HTML comments are not prose; inline code counts as one word, a link as its text. A word is
a token with a letter or a digit.

    .venv/bin/python tests/sentences.py [--root DIR] [--limit 30]   # lists the long ones
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: Most words a sentence may have.
LIMIT = 30
#: Pages a command writes, under docs/ but outside the hand-written set.
GENERATED = (
    "docs/tests.md",
    "docs/mutations.md",
    "docs/template_mutations.md",
    "docs/cli.md",
    "docs/figures.md",
    "docs/dataset.md",
)
#: Abbreviations whose full stop ends no sentence.
ABBREVIATIONS = (
    "e.g.", "i.e.", "et al.", "vs.", "cf.", "Fig.", "fig.", "Figs.", "Eq.", "eq.", "No.", "Phys.",
    "Rev.", "Comput.", "Commun.", "Appl.", "Mech.", "J.", "Sec.", "approx.",
)  # fmt: skip
BULLET = re.compile(r"^\s*(?:[-*+]|\d+\.)\s+")
SENTENCE_END = re.compile(r"(?<=[.!?])[*_)\"']*\s+(?=[\"'(*_`\[]*[A-Z0-9(])")


def pages(root: Path = ROOT) -> list[Path]:
    """The hand-written pages: README.md, docs/*.md and docs/**/README.md, less GENERATED."""
    docs = root / "docs"
    found = {root / "README.md", *docs.glob("*.md"), *docs.rglob("README.md")}
    return sorted(p for p in found if p.exists() and p.relative_to(root).as_posix() not in GENERATED)


def units(text: str) -> list[tuple[int, str]]:
    """The prose of a Markdown page as (first line number, text) units: paragraphs and list
    items, without tables, fenced code, headings or HTML comments."""
    out: list[tuple[int, str]] = []
    current: list[str] = []
    start = 0
    fenced = comment = False

    def flush() -> None:
        if current:
            out.append((start, " ".join(current)))
            current.clear()

    for n, line in enumerate(text.splitlines(), 1):
        stripped = line.strip()
        if stripped.startswith("```"):
            fenced = not fenced
            flush()
            continue
        if "<!--" in stripped:
            comment = "-->" not in stripped
            flush()
            continue
        if comment:
            comment = "-->" not in stripped
            continue
        if fenced or not stripped or stripped.startswith(("|", "#")):
            flush()
            continue
        if BULLET.match(line):
            flush()
            line = BULLET.sub("", line)
        if not current:
            start = n
        current.append(line.strip().removeprefix(">").strip())
    flush()
    return out


def plain(text: str) -> str:
    """A unit's text with inline code as one word, links as their text, emphasis dropped."""
    text = re.sub(r"`[^`]*`", "CODE", text)
    text = re.sub(r"!\[[^\]]*\]\([^)]*\)", "", text)
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    return text.replace("**", "").replace("\\|", "|")


def sentences(text: str) -> list[str]:
    """The sentences of one unit of prose."""
    protected = plain(text)
    for abbr in ABBREVIATIONS:
        protected = re.sub(rf"(?<![A-Za-z]){re.escape(abbr)}", abbr.replace(".", "\0"), protected)
    return [s.replace("\0", ".") for s in SENTENCE_END.split(protected) if s.strip()]


def words(sentence: str) -> int:
    """The words of a sentence: its tokens with a letter or a digit."""
    return sum(1 for token in sentence.split() if re.search(r"[A-Za-z0-9]", token))


def long_sentences(path: Path, limit: int = LIMIT) -> list[tuple[int, int, str]]:
    """(line, words, sentence) of every sentence of ``path`` over ``limit`` words."""
    found = []
    for line, unit in units(path.read_text()):
        found += [(line, words(s), s) for s in sentences(unit) if words(s) > limit]
    return found


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", type=Path, default=ROOT)
    ap.add_argument("--limit", type=int, default=LIMIT)
    args = ap.parse_args(argv)
    total = 0
    for page in pages(args.root):
        hits = long_sentences(page, args.limit)
        total += len(hits)
        for line, n, s in hits:
            print(f"{page.relative_to(args.root)}:{line}: {n} words: {s[:100]}")
    lines = sum(len(p.read_text().splitlines()) for p in pages(args.root))
    print(f"{total} sentences over {args.limit} words in {len(pages(args.root))} pages ({lines} lines)")
    return 1 if total else 0


if __name__ == "__main__":
    sys.exit(main())
