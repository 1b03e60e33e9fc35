"""The pure helpers of the throughput benchmark (``forcechains.bench.lammps_text``; no LAMMPS):
the fix-removal transform and the log's timing-breakdown parser."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from forcechains.bench import lammps_text as lt
from forcechains.bench.throughput_sections import FILES
from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.lattice import build_packing
from forcechains.model.params import Case
from forcechains.simulate.lammps_input import render

FIXTURES = Path(__file__).parent / "fixtures"


def bare_input() -> str:
    """The bare input of a 6 x 6 cohesive case, as the benchmark renders it."""
    from dataclasses import replace

    case = Case(1.0, 0.1, 101)
    packing = build_packing(system_of(6, 6), case.D_size, case.seed)
    protocol = replace(protocol_of("fast"), max_steps=300, force_tol=0.0)
    return render(case, packing, physics_of(), protocol, checks=False, **FILES)


def commands(text: str) -> list[str]:
    return [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]


def test_fix_ids_lists_the_bare_inputs_fixes_in_order():
    """The bare input's fixes: the walls (each class's carries the bottom and the plate face),
    integrator, the plate's load, drag (damped dynamics has no enforce2d: no force has a z
    component; under viscous drag the contact force is computed at the checks, not stored)."""
    assert lt.fix_ids(bare_input()) == ["wallA", "wallB", "nve", "ind_y", "damp"]


@pytest.mark.parametrize("fix", lt.fix_ids(bare_input()))
def test_without_fix_lacks_exactly_that_fix_and_its_references(fix):
    """The variant has no ``fix``, ``fix_modify`` or ``unfix`` line of the fix and no ``f_ID``
    anywhere; every other command line of the input is there unchanged and in order, except
    variables whose ``f_ID`` values became 0 (and nothing else in them changed)."""
    text = bare_input()
    variant = lt.without_fix(text, fix)
    ref = re.compile(rf"\bf_{re.escape(fix)}\b")
    kept = commands(variant)
    for line in kept:
        assert line.split()[:2] not in (["fix", fix], ["fix_modify", fix], ["unfix", fix])
        assert not ref.search(line), line
    expected = []
    for line in commands(text):
        words = line.split()
        if words[0] in ("fix", "fix_modify", "unfix") and words[1] == fix:
            continue
        if ref.search(line):
            assert words[0] == "variable", line  # in the bare input only variables use fix values
            line = re.sub(rf"\bf_{re.escape(fix)}\b(\[\d+\])?", "0", line)
        expected.append(line)
    assert kept == expected


def test_without_fix_follows_the_users_of_what_it_removes():
    """A fix read by another fix (ave/time) and by a thermo column: the reader goes, and so do
    its own readers (a compute of it, its thermo column); a variable keeps a 0 in its place."""
    text = (
        "fix             a all nve\n"
        "fix             avg all ave/time 10 1 10 f_a[1]\n"
        "compute         m all reduce max f_avg\n"
        "variable        v equal f_a[2]+1\n"
        "fix_modify      a energy yes\n"
        "thermo_style    custom step f_a c_m v_v\n"
        "run             10\n"
        "unfix           a\n"
    )
    assert lt.without_fix(text, "a") == (
        "variable        v equal 0+1\nthermo_style    custom step v_v\nrun             10\n"
    )


def test_parse_log_sums_the_runs_with_steps_and_their_breakdown():
    """tests/fixtures/small_log.lammps: the unloaded stage and the loaded one (their steps as
    the fixture's run record has them), the two ``run 0`` left out; loop and section seconds
    summed over both (each stage's "Loop time" and section rows, read line by line), the
    neighbour-list builds summed, percentages of the summed loop time; the unloaded stage
    alone gives back LAMMPS' own %total column."""
    import json

    text = (FIXTURES / "small_log.lammps").read_text()
    run = json.loads((FIXTURES / "small_run.json").read_text())
    log = lt.parse_log(text)
    assert log["runs"] == [run["settle_steps"], run["steps"] - run["settle_steps"]]
    assert log["steps"] == run["steps"]
    loops = re.findall(r"^Loop time of (\S+) on 1 procs for [1-9]\d* steps", text, re.M)
    assert len(loops) == 2 and log["loop"] == pytest.approx(sum(map(float, loops)), rel=1e-12)
    for name in ("Pair", "Other"):  # columns min | avg | max | %varavg | %total (Other: avg only)
        avg = [float(r.split("|")[1]) for r in re.findall(rf"^{name}\s*\|(.*)$", text, re.M)]
        assert len(avg) == 2 and log["seconds"][name] == pytest.approx(sum(avg), rel=1e-12)
    builds = re.findall(r"^Neighbor list builds = (\d+)", text, re.M)
    assert log["neigh_builds"] == sum(map(int, builds))
    assert sum(log["percent"].values()) == pytest.approx(100, abs=0.05)
    first_chunk = text[: text.index('print           """{"settle_steps"')]
    first = lt.parse_log(first_chunk)
    assert first["steps"] == run["settle_steps"]
    for name in lt.SECTIONS:
        lammps_pct = float(re.search(rf"^{name}\s*\|.*\|\s*(\S+)\s*$", first_chunk, re.M)[1])
        assert first["percent"][name] == pytest.approx(lammps_pct, abs=0.006)


def test_a_timing_row_carries_the_logs_throughput_and_flags_a_short_run():
    """``throughput_runs.row`` of the fixture's log: its steps, loop seconds and builds, the
    throughput n_grains x steps / loop seconds in millions per second, each section's share;
    a run of other than the wanted steps says so in its status; a failure keeps only its keys."""
    from forcechains.bench import throughput_runs as tr

    log = lt.parse_log((FIXTURES / "small_log.lammps").read_text())
    r = tr.row("s", "c", "v", 2, 36, log["steps"], log)
    assert list(r) == list(tr.ROW_KEYS)
    assert (r["section"], r["case"], r["variant"], r["round"], r["n_grains"]) == ("s", "c", "v", 2, 36)
    assert (r["steps"], r["loop_seconds"], r["neigh_builds"], r["status"]) == (
        log["steps"], log["loop"], log["neigh_builds"], "ok"
    )  # fmt: skip
    assert r["Mps_per_s"] == pytest.approx(36 * log["steps"] / log["loop"] / 1e6, rel=1e-12)
    assert all(r[f"{s}_pct"] == log["percent"][s] for s in lt.SECTIONS)
    short = tr.row("s", "c", "v", 0, 36, log["steps"] + 5, log)
    assert short["status"] == f"ran {log['steps']} steps, not {log['steps'] + 5}"
    failed = tr.row("s", "c", "v", 0, 36, 100, None, status="failed: lost atoms")
    assert failed["status"] == "failed: lost atoms" and failed["steps"] == failed["Mps_per_s"] == ""


def test_medians_formats_and_tables_of_the_throughput_pages():
    """Medians over parsed logs (NaN for none), a number to its significant digits ("–" where
    missing), a Markdown table with one row per body row."""
    import math

    from forcechains.bench import throughput_runs as tr

    logs = [{"loop": 3.0, "percent": {"Pair": 50.0}}, {"loop": 1.0, "percent": {"Pair": 70.0}},
            {"loop": 2.0, "percent": {"Pair": 60.0}}]  # fmt: skip
    assert tr.med(logs) == 2.0 and tr.med_pct(logs, "Pair") == 60.0
    assert math.isnan(tr.med([])) and math.isnan(tr.med_pct([], "Pair"))
    assert tr.med([{"x": 4.0}], "x") == 4.0
    assert tr.fmt(3.14159) == "3.14" and tr.fmt(3.14159, 2) == "3.1" and tr.fmt(12345.0) == "1.23e+04"
    assert tr.fmt(None) == tr.fmt(math.nan) == "–"
    assert tr.table(["a", "b"], [[1, 2], ["x", None]]) == [
        "| a | b |",
        "|---|---|",
        "| 1 | 2 |",
        "| x | None |",
    ]
