"""The ranks benchmark run for real at tiny sizes: one compression per size, rank count and round
(1 and 2 ranks in alternation), and a table of the medians of its rows."""

from __future__ import annotations

import csv
import statistics

import pytest

from forcechains.bench import suite
from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.params import Case
from forcechains.simulate.runner import simulate_in

pytestmark = pytest.mark.lammps


def call(out, *argv) -> tuple[list[str], list[dict]]:
    assert suite.main(["ranks", *map(str, argv), "--out", str(out)]) == 0
    with out.with_suffix(".csv").open(newline="") as fh:
        return out.read_text().splitlines(), list(csv.DictReader(fh))


def test_capped_runs_alternate_the_rank_counts_and_the_table_is_their_medians(tmp_path):
    """``--sizes 4 6 --repeats 2 --max-steps 2000``: per size the rounds run 1 then 2 ranks, then
    2 then 1; each run stops at the cap; µs per step = seconds / steps; the table's columns are
    the medians per rank count and their ratio."""
    lines, rows = call(tmp_path / "ranks.md", "--sizes", 4, 6, "--repeats", 2, "--max-steps", 2000)
    assert list(rows[0]) == ["repeat", "discs", "ranks", "steps", "seconds", "us_per_step"]
    order = [(r["discs"], r["repeat"], r["ranks"]) for r in rows]
    assert order == [(d, k, n) for d in ("16", "36") for k, ns in (("1", "12"), ("2", "21")) for n in ns]
    for r in rows:
        assert r["steps"] == "2000"
        assert float(r["us_per_step"]) == pytest.approx(1e6 * float(r["seconds"]) / 2000, abs=0.6)
    assert (
        lines[4] == "D_size 1, D_cohesion 0, seed 1, the default protocol, each run to its stop or capped at"
    )
    assert lines[5] == "2,000 steps; 2 run(s) per size and rank count in alternation"
    table = [line for line in lines if line.startswith("| ") and line[2].isdigit()]
    assert len(table) == 2
    for line, discs in zip(table, ("16", "36"), strict=True):
        per = {
            n: statistics.median(
                float(r["us_per_step"]) for r in rows if (r["discs"], r["ranks"]) == (discs, n)
            )
            for n in ("1", "2")
        }
        assert line == f"| {discs} | {per['1']:.1f} | {per['2']:.1f} | {per['1'] / per['2']:.3f} |"


def test_uncapped_runs_go_to_the_default_protocols_stop(tmp_path):
    """Without ``--max-steps`` the cap is the default protocol's budget, and a run on one rank
    takes the steps the runner takes for the case on its own."""
    lines, rows = call(tmp_path / "ranks.md", "--sizes", 4, "--repeats", 1)
    budget = protocol_of("fast").max_steps
    assert lines[5] == f"{budget:,} steps; 1 run(s) per size and rank count in alternation"
    alone = simulate_in(
        tmp_path / "alone", system_of(4, 4), physics_of(), protocol_of("fast"), Case(1.0, 0.0, 1)
    )
    assert alone.done == 1 and alone.steps < budget
    assert [(r["ranks"], r["steps"]) for r in rows][0] == ("1", str(alone.steps))
    assert rows[1]["ranks"] == "2" and 0 < int(rows[1]["steps"]) < budget
