"""The pure helpers of the throughput benchmark (``forcechains.bench``: ``lammps_text``,
``law_table``; no LAMMPS): the fix-removal transform, the log's timing-breakdown parser and
the law-table writer; and, marked ``lammps``, the forces
LAMMPS computes with the table and with the production hybrid/overlay against the law."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from forcechains.bench import lammps_text as lt
from forcechains.bench import law_table as laws
from forcechains.bench.throughput_sections import FILES
from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model import contact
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


@pytest.mark.parametrize("refine", [1, 3])
@pytest.mark.parametrize("radii", [(0.55, 0.55), (0.55, 0.45), (0.4975, 0.4975)])
def test_law_table_has_knots_on_the_breakpoints_and_the_law_at_every_knot(refine, radii):
    """The table section: N knots uniform in r^2 from rlo to rhi = r_cut (as LAMMPS' RSQ
    computes them), r_rep and r_mid on knots to rounding, the first knot at or below
    0.98 r_rep; the force column is contact.force at the listed r exactly, the energy column
    contact.energy; the same N for every pair of radii."""
    physics = physics_of()
    delta = physics.cohesive_range(0.1)
    K_att = 0.1 * physics.K_rep
    n, i_rep, i_mid, i_cut = laws.table_grid(delta, refine)
    assert i_cut == n - 1 and 0 < i_rep < i_mid < i_cut
    assert (i_mid - i_rep, i_cut - i_mid) == (401 * refine, 403 * refine)
    text = laws.law_table(*radii, physics.K_rep, K_att, delta, n, i_rep, "T")
    lines = text.splitlines()
    assert lines[0] == "T"
    head = lines[1].split()
    assert head[:3] == ["N", str(n), "RSQ"]
    rlo, rhi = float(head[3]), float(head[4])
    rows = np.array([[float(x) for x in ln.split()] for ln in lines[3 : 3 + n]])
    assert rows.shape == (n, 4) and rows[:, 0].tolist() == list(range(1, n + 1))
    r = rows[:, 1]
    np.testing.assert_array_equal(r, np.sqrt(rlo * rlo + (rhi * rhi - rlo * rlo) * np.arange(n) / (n - 1)))
    r_rep, r_mid, r_cut = contact.distances(*radii, delta)
    assert rhi == r_cut and r[0] <= 0.98 * r_rep
    assert r[i_rep] == pytest.approx(r_rep, rel=1e-14)
    assert r[i_mid] == pytest.approx(r_mid, rel=1e-14)
    np.testing.assert_array_equal(rows[:, 3], contact.force(r, *radii, physics.K_rep, K_att, delta))
    np.testing.assert_array_equal(rows[:, 2], contact.energy(r, *radii, physics.K_rep, K_att, delta))


def test_with_table_replaces_every_pair_line_by_the_table():
    """The table variant: one ``pair_style table linear N`` where the pair style was, one
    ``pair_coeff`` per type pair naming its section, every other line unchanged."""
    text = bare_input()
    variant = laws.with_table(text, 2389, "law.table")
    pair_lines = [ln for ln in commands(variant) if ln.split()[0] in ("pair_style", "pair_coeff")]
    assert pair_lines[0].split() == ["pair_style", "table", "linear", "2389"]
    assert [ln.split()[1:] for ln in pair_lines[1:]] == [
        [i, j, "law.table", f"T{i}{j}"]
        for i, j in (("1", "1"), ("1", "2"), ("1", "3"), ("2", "2"), ("2", "3"), ("3", "3"))
    ]
    rest = [ln for ln in commands(text) if ln.split()[0] not in ("pair_style", "pair_coeff")]
    assert [ln for ln in commands(variant) if ln.split()[0] not in ("pair_style", "pair_coeff")] == rest


@pytest.mark.lammps
def test_lammps_forces_of_the_table_and_the_hybrid_against_the_law(tmp_path):
    """In LAMMPS (``run 0`` on isolated pairs of every grain type pair, D_size 1, D_cohesion 0.1):
    the production hybrid/overlay gives contact.force to 1e-9 (relative, off the breakpoints;
    absolute 1e-9 K_rep delta r_rep everywhere); the table gives it to 1e-9 at its knots
    (breakpoints included) but not between them, where LAMMPS interpolates F/r linearly in
    r^2: there its error at refine 1 is above 1e-9 and below 1e-4."""
    physics = physics_of()
    R_A, R_B = 0.55, 0.45
    delta = physics.cohesive_range(0.1)
    scale = physics.K_rep * delta * (R_A + R_B)
    hybrid = laws.force_errors(
        laws.probe_forces(tmp_path, R_A, R_B, laws.hybrid_block(bare_input()), physics, 0.1)
    )
    assert hybrid["rel"] < 1e-9 and hybrid["abs"] < 1e-9 * scale
    n, text = laws.law_tables(R_A, R_B, physics, 0.1, 1)
    (tmp_path / "law.table").write_text(text)
    block = laws.with_table("pair_style\n", n, "law.table")
    between = laws.force_errors(laws.probe_forces(tmp_path, R_A, R_B, block, physics, 0.1))
    assert 1e-9 < between["rel"] < 1e-4
    _, i_rep, i_mid, _ = laws.table_grid(delta, 1)
    knots = {}
    for name in ("T11", "T12", "T22"):
        section = text[text.index(f"\n{name}\n") :]
        r = [float(ln.split()[1]) for ln in section.splitlines()[4 : 4 + n]]
        knots[name[1:]] = [r[k] for k in (1, i_rep - 7, i_rep, i_rep + 5, i_mid - 1, i_mid, i_mid + 3, n - 2)]
    at_knots = laws.probe_forces(tmp_path, R_A, R_B, block, physics, 0.1, at=knots)
    assert len(at_knots) == 24
    for pair, r, f, law, _ in at_knots:
        assert abs(f - law) <= 1e-9 * max(abs(law), scale * 1e-3), (pair, r, f, law)
