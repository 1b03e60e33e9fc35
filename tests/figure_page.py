"""docs/figures.md from the figure rule's own table (``forcechains.study.figure_table``) for the
default config: each figure's label, what it shows, its report category, the axes it plots, the
files it reads and the settings it passes, so the list cannot drift from the rule
(tests/test_figure_table.py checks it).

    .venv/bin/python tests/figure_page.py > docs/figures.md
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path, PurePosixPath

from forcechains.config import build
from forcechains.config.variants import cases
from forcechains.study.figure_table import figure_table

ROOT = Path(__file__).resolve().parents[1]
CONFIG = "config/config.yaml"

HEADER = f"""# The figures a sweep draws

Generated from the figure rule's table (`forcechains.study.figure_table`) for `{CONFIG}` by
`.venv/bin/python tests/figure_page.py > docs/figures.md` (`tests/test_figure_table.py` fails
when it is stale). A figure is drawn when the config's cases vary the axes it plots; the
module's docstring states the rule. Each figure is written as PNG and PDF under
`results/figures/`.
"""


def _reads(inputs: dict) -> str:
    """Each named input as ``key: n × file`` (the files' base names), the dataset by its path."""
    parts = []
    for key, value in inputs.items():
        files = value if isinstance(value, list) else [value]
        names = Counter(PurePosixPath(f).name for f in files)
        cases = sorted({PurePosixPath(f).parent.name for f in files})
        where = f" of {', '.join(cases)}" if len(files) <= 2 and isinstance(value, list) else ""
        parts.append(f"`{key}`: " + ", ".join(f"{n} × `{name}`" for name, n in sorted(names.items())) + where)
    return "; ".join(parts) or "nothing (the law itself)"


def _settings(params: dict) -> str:
    return ", ".join(f"`{k}` = {v}" for k, v in params.items()) or "none"


def render(config_file: str = CONFIG) -> str:
    """The page: one row per figure of ``config_file``'s table, by file name."""
    config = build.load(ROOT / config_file)
    table = figure_table(config, cases(config))
    rows = [
        "| figure | label | shows | report category | axes | reads | settings |",
        "|---|---|---|---|---|---|---|",
    ]
    for stem, row in sorted(table.items()):
        cells = (
            f"`{stem}`",
            row["label"],
            row["shows"],
            row.get("category", "Paper figures"),
            ", ".join(row["axes"]) or "none",
            _reads(row["inputs"]),
            _settings(row["params"]),
        )
        rows.append("| " + " | ".join(cells) + " |")
    return HEADER + "\n" + "\n".join(rows) + "\n"


if __name__ == "__main__":
    print(render(), end="")
