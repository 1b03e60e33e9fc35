"""The pair style plugin's benchmark run for real at a tiny size (6 x 6 sites, 20 steps, 2
rounds): both laws equal the package's to round-off on every branch, their trajectories agree,
and every number of the speed table follows from the timing rows of its CSV."""

from __future__ import annotations

import csv
import statistics

import pytest

from forcechains.bench import suite
from forcechains.bench.pair_plugin import CASES
from forcechains.bench.throughput_runs import fmt
from tests.page_tables import body

pytestmark = pytest.mark.lammps

SIZE, STEPS, ROUNDS = 6, 20, 2
NAMES = [c.name for c in CASES]


def run(out, *extra) -> tuple[list[str], list[dict]]:
    """The page (lines) and the CSV rows of the benchmark's command line."""
    argv = ["pair_plugin", "--size", SIZE, "--steps", STEPS, "--repeats", ROUNDS, *extra, "--out", out]
    assert suite.main([str(a) for a in argv]) == 0
    with out.with_suffix(".csv").open(newline="") as fh:
        return out.read_text().splitlines(), list(csv.DictReader(fh))


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    return run(tmp_path_factory.mktemp("plugin") / "pair_plugin.md", "--traj-steps", STEPS)


def test_both_laws_are_the_packages_law_to_round_off_on_every_branch(page):
    """Section 1: for each D_size and D_cohesion, the harmonic/cut terms (and, with cohesion,
    the plugin) give the law's force to 1e-9 relative and its energy to 1e-11; the plugin's
    one pass gives the force to 1e-15 relative, as exactly as a double can."""
    lines, _ = page
    table = body(lines, "## 1. Forces and energies against the law")
    laws = [("0.0", ["harmonic/cut terms"])] + [(d, ["harmonic/cut terms", "plugin"]) for d in ("0.1", "1.0")]
    expected = [[s, d, law] for s in ("1.0", "0.1") for d, names in laws for law in names]
    assert [t[:3] for t in table] == expected
    for t in table:
        pairs, rel_f, abs_f, rel_u, abs_u = int(t[3]), *map(float, t[4:])
        # three type pairs, each on 41 points of every branch and 15 at its breakpoints; pairs
        # beyond the cut-off have no force and compute pair/local lists none
        assert 3 * 41 < pairs <= 3 * (41 + 15)
        assert rel_f < (1e-15 if t[2] == "plugin" else 1e-9) and abs_f < 1e-10
        assert rel_u < 1e-11 and abs_u < 1e-11


def test_the_plugins_trajectory_is_the_references_to_round_off(page):
    """Section 2: after STEPS steps from the lattice every grain is where the reference put
    it to 1e-12 diameters, under the plugin and under the reference's round-off twin; and the
    grains did move (the largest y move is not 0)."""
    lines, _ = page
    table = body(lines, "## 2. Trajectories")
    laws = {"hybrid": ["plugin vs hybrid", "twin (skin 0.6) vs hybrid"], "dry": ["plugin vs harmonic/cut"]}
    expected = [(c.name, law) for c in CASES for law in laws["hybrid" if c.D_cohesion > 0 else "dry"]]
    assert [(t[0], t[3]) for t in table] == expected
    for t in table:
        assert t[1:3] == [str(SIZE * SIZE), str(STEPS)]
        assert float(t[4]) < 1e-12 and float(t[5]) < 1e-12 and float(t[6]) > 0


def med(rows, case, variant, key="loop_seconds") -> float:
    return statistics.median(float(r[key]) for r in rows if (r["case"], r["variant"]) == (case, variant))


def test_the_speed_table_and_its_ratios_are_the_medians_of_its_rows(page):
    """Section 3: each case's bare input under its reference law and the plugin, every round a
    row of the CSV; the table's loop times, ratio and Pair shares are their medians, and the
    cost of a cohesive step against a cohesionless one follows from the same medians."""
    lines, rows = page
    refs = {c.name: "hybrid" if c.D_cohesion > 0 else "harmonic/cut" for c in CASES}
    assert len(rows) == len(CASES) * 2 * ROUNDS
    assert {(r["section"], r["status"], r["steps"], r["n_grains"]) for r in rows} == {
        ("3 speed", "ok", str(STEPS), str(SIZE * SIZE))
    }
    assert {(r["case"], r["variant"]) for r in rows} == {(n, v) for n in NAMES for v in (refs[n], "plugin")}
    table = body(lines, "## 3. Speed")
    assert [t[:2] for t in table] == [[n, refs[n]] for n in NAMES]
    for t in table:
        ref, plug = med(rows, t[0], t[1]), med(rows, t[0], "plugin")
        pair = [fmt(med(rows, t[0], v, "Pair_pct")) for v in (t[1], "plugin")]
        assert t[2:] == [fmt(ref), fmt(plug), fmt(plug / ref), *pair]
    assert (
        f"The bare inputs of {STEPS} steps from the lattice, the laws in alternation, {ROUNDS} rounds;"
        in lines
    )
    for size in ("1.0", "0.1"):
        coh, dry = f"Dsize{size}_Dcoh0.1_seed101", f"Dsize{size}_Dcoh0.0_seed101"
        before = med(rows, coh, "hybrid") / med(rows, dry, "harmonic/cut")
        after = med(rows, coh, "plugin") / med(rows, dry, "harmonic/cut")
        assert (
            f"- D_size {size}: a cohesive step costs {fmt(before)}× a cohesionless one with the hybrid,"
            f" {fmt(after)}× with the plugin."
        ) in lines


def test_the_header_names_the_machine_the_size_and_the_plugins_build(page):
    """The page says what it ran on: the lattice, the seed, the plugin's compiler and flags, and
    the CPU steal meanwhile (a shared machine's timings compare only beside it)."""
    lines, _ = page
    assert lines[0] == "# The pair style plugin against the hybrid/overlay"
    assert lines[4].startswith("Run on ") and lines[4].endswith(", one MPI rank")
    assert lines[5] == f"per run; {SIZE} x {SIZE} sites, seed 101 (no sweep uses it); plugin built by"
    compiler, *flags = lines[6].strip("`.").removesuffix(" ...").split()
    assert compiler.endswith("++") and flags[:4] == ["-O2", "-std=c++17", "-fPIC", "-shared"]
    assert lines[-2].startswith("CPU steal during the benchmark (/proc/stat): ")
    assert lines[-1].endswith("at the end. Timing rows: `pair_plugin.csv`.")


def test_speed_only_of_one_group_times_that_group_alone(tmp_path):
    """``--speed-only --groups 1.0:0.0``: section 3 only, that case only, and no cohesive
    against cohesionless line (it needs both of one D_size)."""
    lines, rows = run(tmp_path / "one.md", "--speed-only", "--groups", "1.0:0.0")
    assert "## 1. Forces and energies against the law" not in lines and "## 2. Trajectories" not in lines
    assert [t[:2] for t in body(lines, "## 3. Speed")] == [["Dsize1.0_Dcoh0.0_seed101", "harmonic/cut"]]
    assert {r["case"] for r in rows} == {"Dsize1.0_Dcoh0.0_seed101"} and len(rows) == 2 * ROUNDS
    assert not any(line.startswith("- D_size") for line in lines)
