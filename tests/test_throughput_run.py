"""The throughput benchmark run for real at a tiny size (6 x 6 sites, 20 steps, 2 rounds): every
number of its page follows from the timing rows of its CSV, and each run does all its steps."""

from __future__ import annotations

import csv
import statistics
from dataclasses import replace

import pytest

from forcechains.bench import suite
from forcechains.bench.lammps_text import SECTIONS, fix_ids
from forcechains.bench.throughput import CASES
from forcechains.bench.throughput_runs import fmt
from forcechains.bench.throughput_sections import FILES
from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model.lattice import build_packing
from forcechains.simulate.lammps_input import render
from tests.page_tables import body

pytestmark = pytest.mark.lammps

SIZE, STEPS, ROUNDS, SEED = 6, 20, 2, 7


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    """The benchmark's page (lines) and CSV rows, made by the suite's command line."""
    out = tmp_path_factory.mktemp("throughput") / "throughput.md"
    argv = ["throughput", "--size", SIZE, "--steps", STEPS, "--repeats", ROUNDS, "--seed", SEED, "--out", out]
    assert suite.main([str(a) for a in argv]) == 0
    with out.with_suffix(".csv").open(newline="") as fh:
        return out.read_text().splitlines(), list(csv.DictReader(fh))


def loops(rows, section, case, variant, key="loop_seconds") -> list[float]:
    return [
        float(r[key]) for r in rows if (r["section"], r["case"], r["variant"]) == (section, case, variant)
    ]


def med(rows, *args) -> float:
    return statistics.median(loops(rows, *args))


CASE_NAMES = [replace(c, seed=SEED).name for c in CASES]


def test_every_run_does_all_its_steps_and_its_row_carries_its_throughput(page):
    """Each timing row: the lattice's grains, all STEPS steps (status ok), every round, and
    particle-steps per second = grains x steps / loop seconds."""
    _, rows = page
    assert len(rows) == ROUNDS * (4 + 4 * 7 + 8)
    assert {r["status"] for r in rows} == {"ok"} and {r["steps"] for r in rows} == {str(STEPS)}
    assert {r["n_grains"] for r in rows} == {str(SIZE * SIZE)}
    assert {r["case"] for r in rows} == set(CASE_NAMES)
    for r in rows:
        assert float(r["Mps_per_s"]) == pytest.approx(SIZE * SIZE * STEPS / float(r["loop_seconds"]) / 1e6)
        shares = [float(r[f"{s}_pct"]) for s in SECTIONS]
        assert all(0 <= p <= 100 for p in shares) and 0 < sum(shares) <= 100.5
    by = {}
    for r in rows:
        by.setdefault((r["section"], r["case"], r["variant"]), []).append(r["round"])
    assert all(sorted(v) == [str(k) for k in range(1, ROUNDS + 1)] for v in by.values())


def test_the_header_names_the_size_the_steps_the_rounds_and_the_seed(page):
    """The page says what it ran: the lattice and its grains, the steps, the rounds and the
    seed asked for, and the CPU steal meanwhile."""
    lines, _ = page
    assert lines[0] == "# Throughput of the production input"
    assert f"run; {SIZE} x {SIZE} sites ({SIZE * SIZE} grains), {STEPS} steps per" in lines
    assert f"run, {ROUNDS} round(s) of every alternation, seed {SEED}. Seconds are LAMMPS' loop" in lines
    assert lines[-3].startswith("CPU steal during the benchmark (/proc/stat): ")
    assert lines[-3].endswith(" %; 1-minute load average")


def test_the_production_table_is_the_medians_of_its_rows(page):
    """Section 1: one row per case in order; loop seconds, throughput and each section's
    share are the medians of that case's production rows."""
    lines, rows = page
    table = body(lines, "## 1. Production input")
    assert [t[0] for t in table] == CASE_NAMES
    for t, name in zip(table, CASE_NAMES, strict=True):
        loop = med(rows, "1 production", name, "production")
        assert t[1] == str(SIZE * SIZE) and sum(int(s) for s in t[2].split(" + ")) == STEPS
        assert t[3:5] == [fmt(loop), fmt(SIZE * SIZE * STEPS / loop / 1e6)]
        shares = [fmt(med(rows, "1 production", name, "production", f"{s}_pct")) for s in SECTIONS]
        assert t[5:] == shares


def bare_input(name: str) -> str:
    """The bare input of case ``name`` as the benchmark renders it."""
    case = next(replace(c, seed=SEED) for c in CASES if replace(c, seed=SEED).name == name)
    protocol = replace(protocol_of("fast"), max_steps=STEPS, force_tol=0.0)
    pack = build_packing(system_of(SIZE, SIZE), case.D_size, case.seed)
    return render(case, pack, physics_of(), protocol, checks=False, **FILES)


def test_each_fixs_saving_is_the_bare_inputs_time_less_the_variants(page):
    """Section 2: per case the bare input, the production input and the bare input without
    each of its fixes (with the fix's style); saving = bare - variant, production's = its
    extra cost; per step and per particle-step divide it by steps and steps x grains."""
    lines, rows = page
    for name in CASE_NAMES:
        text = bare_input(name)
        styles = {ln.split()[1]: ln.split()[3] for ln in text.splitlines() if ln.split()[:1] == ["fix"]}
        table = body(lines, f"**{name}** ({SIZE * SIZE} grains)")
        variants = ["bare", "production", *(f"without {f}" for f in fix_ids(text))]
        assert [t[0] for t in table] == [*variants, "neighbour-list builds (bare)"]
        bare = med(rows, "2 fixes", name, "bare")
        for t, variant in zip(table, variants, strict=False):
            loop = med(rows, "2 fixes", name, variant)
            saving = loop - bare if variant == "production" else bare - loop
            assert t[1] == styles.get(variant.removeprefix("without "), "")
            assert t[2:] == [
                fmt(loop),
                fmt(saving),
                fmt(100 * saving / bare),
                fmt(1e6 * saving / STEPS),
                fmt(1e9 * saving / (STEPS * SIZE * SIZE)),
            ]
        builds = med(rows, "2 fixes", name, "bare", "neigh_builds")
        assert table[-1] == ["neighbour-list builds (bare)", "", fmt(builds), "", "", "", ""]


def test_side_by_side_compares_each_pair_together_against_alone(page):
    """Section 3: the pairs (case 1, 2) and (3, 4); slowdown = together / alone; both cases'
    particle-steps over the sum of the alone times and over the longer together time."""
    lines, rows = page
    table = body(lines, "## 3. Two compressions side by side")
    assert len(table) == 6
    for k, (a, b) in enumerate([CASE_NAMES[:2], CASE_NAMES[2:]]):
        alone = {c: med(rows, "3 side by side", c, "alone") for c in (a, b)}
        both = {
            a: med(rows, "3 side by side", a, f"with {b}"),
            b: med(rows, "3 side by side", b, f"with {a}"),
        }
        one, two, summary = table[3 * k : 3 * k + 3]
        for row, c, other in ((one, a, b), (two, b, a)):
            assert row == [c, other, fmt(alone[c]), fmt(both[c]), fmt(both[c] / alone[c])]
        work = 2 * SIZE * SIZE * STEPS / 1e6
        seq, par = work / (alone[a] + alone[b]), work / max(both.values())
        assert summary == [
            "both, M particle-steps/s",
            "",
            f"{fmt(seq)} one after the other",
            f"{fmt(par)} at once",
            "",
        ]
