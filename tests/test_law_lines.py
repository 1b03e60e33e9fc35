"""The contact law as LAMMPS lines (``simulate.lammps_input``) and the order of a sweep's cases
(``config.axes``), checked against the law and the rules they state."""

from __future__ import annotations

import pytest

from forcechains.config.axes import SweepCase, _order
from forcechains.config.build import physics_of
from forcechains.model.contact import distances
from forcechains.simulate.lammps_input import _environment, pair_coefficients, plugin_law_lines

R_A, R_B = 0.55, 0.45


def test_without_cohesion_one_harmonic_term_needs_no_sub_style_name():
    """No cohesion: one repulsive ramp per pair, plain ``I J K/2 r0`` lines; with cohesion the
    law takes three ramps, each line naming its sub-style ``harmonic/cut m``."""
    physics = physics_of()
    n, lines = pair_coefficients(R_A, R_B, physics, 0.0)
    assert n == 1 and lines[0] == f"1 1 {physics.K_rep / 2!r} {2 * R_A!r}"
    assert not any("harmonic/cut" in line for line in lines)
    n, lines = pair_coefficients(R_A, R_B, physics, 0.5)
    assert n == 3 and [line.split()[2:4] for line in lines[:3]] == [
        ["harmonic/cut", str(m)] for m in (1, 2, 3)
    ]


@pytest.mark.parametrize("D_cohesion", [0.0, 0.5])
def test_the_plugins_lines_carry_the_laws_distances(D_cohesion):
    """Each grain pair: K_rep, K_att = D_cohesion K_rep, r_rep and r_cut of ``contact.distances``
    at the cohesive range; without cohesion r_cut = r_rep (no attractive branch at all)."""
    physics = physics_of()
    lines = plugin_law_lines(R_A, R_B, physics, D_cohesion, "lib.so")
    assert lines[:2] == ["plugin          load lib.so", "pair_style      linear/cohesive"]
    delta = physics.cohesive_range(D_cohesion) if D_cohesion else 0.0
    for line, (ri, rj) in zip(lines[2:5], ((R_A, R_A), (R_A, R_B), (R_B, R_B)), strict=True):
        r_rep, _, r_cut = distances(ri, rj, delta)
        values = [float(v) for v in line.split()[3:]]
        assert values == [physics.K_rep, D_cohesion * physics.K_rep, r_rep, r_cut]
        assert (r_cut == r_rep) == (D_cohesion == 0.0)


def test_a_rendered_input_ends_with_its_last_lines_newline():
    """Templates keep their trailing newline: an input ends with one, as LAMMPS reads a file."""
    text = _environment().from_string("run 0\n").render()
    assert text == "run 0\n"


def test_cases_order_numbers_as_numbers_before_named_values():
    """Same (D_size, D_cohesion, seed): an axis' numbers sort as numbers (2 before 10), every
    number before every named value, named values (and switches) by their text."""
    cases = [SweepCase(1.0, 0.0, 1, axes=(("x", v),)) for v in ("points", 10.0, True, 2.0, "plate")]
    ordered = [c.axes[0][1] for c in sorted(cases, key=_order)]
    assert ordered == [2.0, 10.0, "plate", "points", True]
    assert sorted([SweepCase(1.0, 0.0, 2), SweepCase(0.1, 0.5, 3)], key=_order)[0].D_size == 0.1
