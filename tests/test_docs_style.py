"""The docs' front door and house style: the README shows the paper study's verdicts as its
committed claims matrix states them and stays short; hand-written pages keep sentences of at
most 30 words; every section of docs/model.md the code and docs cite exists; nothing cites
the spec outside the repository; the glossary defines the project's own terms."""

import re
from pathlib import Path

import pytest

from tests.conftest import ROOT
from tests.sentences import LIMIT, long_sentences, pages, sentences, units, words

#: Most lines the README may have (the front door, read top to bottom).
README_LINES = 120
#: Terms the docs use that the glossary must define (as a bold term).
TERMS = (
    "reading", "stated reading", "prototype reading", "round-off twin", "floor", "paired rule",
    "plateau", "zero", "rise", "decrease", "cohesion", "tension", "order", "disorder", "N_F",
    "D_size", "D_cohesion", "δ_cohesion", "amorphous reference", "unloaded stage", "margin",
    "held stop, snapshot stop", "case", "group", "sweep", "study", "protocol", "reference",
    "steps × particles", "creeping packings", "rattler", "claims matrix", "Peters chains",
)  # fmt: skip
#: Files whose text may cite docs/model.md sections: docs, code, configs, workflow.
CITING = ("*.md", "*.py", "*.yaml", "*.smk", "Snakefile", "Makefile")


def test_hand_written_pages_have_no_sentence_over_30_words():
    """Every sentence of README.md, docs/*.md and docs/**/README.md (tests/sentences.py:
    tables, code, headings not prose) has at most 30 words; the generated tables are not
    checked."""
    found = {p.relative_to(ROOT).as_posix(): long_sentences(p) for p in pages()}
    assert {p: hits for p, hits in found.items() if hits} == {}
    assert "README.md" in found and "docs/glossary.md" in found and "docs/tests.md" not in found


def test_the_checker_counts_prose_only():
    """The checker splits sentences at a full stop before a capital, not after e.g. or et al.,
    counts inline code as one word and a link as its text, and skips tables, code blocks,
    headings and comments."""
    text = "\n".join(
        [
            "# A heading of many many many words that is no sentence at all in any way",
            "",
            "First one, e.g. this, by Peters et al. here. Second `a b c d` [one two](x/y.md).",
            "- A bullet ends its unit",
            "  and goes on here.",
            "",
            "| a | table | row |",
            "```",
            "code is not prose",
            "```",
            "<!-- a comment -->",
        ]
    )
    found = [s for _, unit in units(text) for s in sentences(unit)]
    assert found == [
        "First one, e.g. this, by Peters et al. here.",
        "Second CODE one two.",
        "A bullet ends its unit and goes on here.",
    ]
    assert [words(s) for s in found] == [9, 4, 9]
    assert words("a = b ± c — d") == 4 and LIMIT == 30


def test_the_readme_is_short_and_its_verdicts_are_the_committed_claims_matrix():
    """README.md has at most 120 lines, and its verdict table is what
    forcechains.study.verdict_table makes of docs/results/paper/claims_matrix.csv (make docs
    rewrites it); the figure it shows is committed."""
    from forcechains.study.verdict_table import BEGIN, END, verdict_table, with_table

    readme = (ROOT / "README.md").read_text()
    assert len(readme.splitlines()) <= README_LINES
    assert with_table(readme, verdict_table(ROOT / "docs/results/paper/claims_matrix.csv")) == readme
    table = readme.split(BEGIN)[1].split(END)[0]
    # the row of the decrease: a paired difference with its standard error under each reading
    row = (
        r"\| N_F decreases beyond D_size = 0\.1 \(0\.1 → 1\) \| does not hold "
        r"\| [+-]\d\.\d{3} ± \d\.\d{3} \| holds \|"
    )
    assert re.search(row, table), table
    figure = re.search(r"!\[[^\]]*\]\(([^)]+)\)", readme).group(1)
    assert figure == "docs/results/paper/figures/fig_nf_paper_and_prototype.png" and (ROOT / figure).exists()


def test_a_stale_verdict_table_is_caught():
    """with_table replaces exactly the text between the markers: a README whose table
    differs from the matrix's is rewritten, and one without the markers is refused."""
    from forcechains.study.verdict_table import BEGIN, END, with_table

    stale = f"head\n{BEGIN}\n| old |\n{END}\ntail\n"
    assert with_table(stale, "| new |") == f"head\n{BEGIN}\n| new |\n{END}\ntail\n"
    with pytest.raises(ValueError, match="expected one"):
        with_table("no markers\n", "| new |")


#: Top-level folders of what runs write (mutmut's copy of the tree, runs, results): not the repository's text.
WRITTEN = ("mutants", "runs", "results", "logs")


def skipped(rel: Path) -> bool:
    """Whether a file below the root is not the repository's own text: hidden, written by a
    run, or this test file (which names what it looks for)."""
    hidden = any(part.startswith(".") for part in rel.parts)
    return hidden or rel.parts[0] in WRITTEN or rel == Path("tests/test_docs_style.py")


def cited_sections() -> dict[str, set[str]]:
    """Section names cited as docs/model.md, "Name" (or model.md "Name") in the repository's
    docs, code, configs and workflow, with the files that cite them."""
    cite = re.compile(r"model\.md`?,?\s+\"([^\"]+)\"")
    found: dict[str, set[str]] = {}
    for pattern in CITING:
        for path in ROOT.rglob(pattern):
            rel = path.relative_to(ROOT)
            if skipped(rel):
                continue
            # one line of text, comment markers of continued lines dropped
            text = re.sub(r"\s#:?(?=\s)", " ", " ".join(path.read_text(errors="replace").split()))
            for name in cite.findall(" ".join(text.split())):
                found.setdefault(name, set()).add(rel.as_posix())
    return found


@pytest.mark.source
def test_every_cited_section_of_the_model_exists():
    """Every section of docs/model.md that a doc, docstring, config or rule cites by name is a
    heading of docs/model.md (the spec's sections live there, in the project's words)."""
    headings = {
        re.sub(r"\s*\(.*\)$", "", h.strip("# ").strip())
        for h in (ROOT / "docs/model.md").read_text().splitlines()
        if h.startswith("#")
    }
    cited = cited_sections()
    assert {"Loading", "Claims", "Packing order", "Measurements", "Pair list"} <= set(cited)
    assert {name: files for name, files in cited.items() if name not in headings} == {}


def test_nothing_cites_the_spec_outside_the_repository():
    """No doc, code, config or rule names the spec file, which lives outside the repository;
    the sections of docs/model.md say what it fixed, in the project's words."""
    found = []
    for pattern in CITING:
        for path in ROOT.rglob(pattern):
            rel = path.relative_to(ROOT)
            if skipped(rel):
                continue
            found += [
                f"{rel}:{n}" for n, line in enumerate(path.read_text().splitlines(), 1) if "SPEC" in line
            ]
    assert found == []


def test_the_glossary_defines_the_project_terms():
    """docs/glossary.md defines each of the project's own terms the docs rely on, as a bold
    term opening a list item."""
    text = (ROOT / "docs/glossary.md").read_text()
    defined = set(re.findall(r"^- \*\*([^*]+)\*\*", text, re.M))
    assert set(TERMS) - defined == set()
