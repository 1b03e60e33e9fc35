"""The pure helpers of benchmarks/atom_order.py (no LAMMPS): the "before" input it times the
production input against, the idle fixes it adds, and the lepton form of the law."""

from __future__ import annotations

import math
import re
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
import atom_order as ao  # noqa: E402

from forcechains.config.build import physics_of, protocol_of, system_of  # noqa: E402
from forcechains.model import contact  # noqa: E402
from forcechains.model.lattice import build_packing  # noqa: E402
from forcechains.model.params import Case  # noqa: E402
from forcechains.simulate.lammps_input import render  # noqa: E402

CASE = Case(1.0, 0.1, 101)
PACKING = build_packing(system_of(6, 6), CASE.D_size, CASE.seed)


def production() -> str:
    from dataclasses import replace

    protocol = replace(protocol_of("fast"), max_steps=300, force_tol=0.0)
    return render(CASE, PACKING, physics_of(), protocol, **ao.FILES)


def commands(text: str) -> list[str]:
    return [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]


def test_before_restores_exactly_the_three_changes():
    """The "before" input is the production input with LAMMPS' spatial sort back (no ``sort 0``),
    ``enforce2d`` right after the damping fix, the plate's energy term on its addforce, and
    the id-ordered data file; every other command line is unchanged and in order."""
    text = production()
    old = ao.before(text, "id_order.data")
    assert ao.SORT_OFF not in old and "read_data       id_order.data" in old
    lines = commands(old)
    k = next(i for i, ln in enumerate(lines) if ln.startswith("fix             damp"))
    assert lines[k + 1] == ao.ENFORCE_2D.strip()
    assert ao.ADDFORCE + " energy v_plate_energy" in old
    assert any(ln.startswith("variable        plate_energy atom") for ln in lines)
    changed = {ao.ENFORCE_2D.strip(), ao.ADDFORCE + " energy v_plate_energy", "read_data       id_order.data"}
    back = [ln for ln in lines if ln not in changed and not ln.startswith("variable        plate_energy")]
    new = [
        ln for ln in commands(text) if ln not in (ao.SORT_OFF.strip(), ao.ADDFORCE, "read_data       in.data")
    ]
    assert back == new
    with pytest.raises(ValueError, match="enforce2d"):
        ao.before(old.replace("read_data       id_order.data", "read_data       in.data") + ao.SORT_OFF, "x")


def test_id_ordered_data_lists_the_same_atoms_by_id():
    """The id-ordered data file holds the same atom lines as the type-ordered one, by id."""
    text = ao.id_ordered_data(PACKING)
    body = text.split("Atoms # atomic\n\n")[1].split("\n")
    ids = [int(ln.split()[0]) for ln in body if ln.strip()]
    assert ids == list(range(1, PACKING.x.size + 1))


@pytest.mark.parametrize("kind", ["wallA", "wall_grains", "store", "addforce"])
def test_idle_fixes_add_copies_that_move_nothing(kind):
    """Four copies of the fix, placed before the integrator (walls, store) or before the
    drag (addforce); a wall sits 50 d below the box, an addforce adds 0."""
    text = ao.with_idle_fixes(production(), kind, 4, 5.0e4)
    idle = [ln for ln in commands(text) if re.match(r"fix +idle\d", ln)]
    assert len(idle) == 4
    if kind.startswith("wall"):
        assert all("wall/harmonic ylo -50.0" in ln for ln in idle)
    if kind == "addforce":
        assert "variable        zero_force equal 0.0*(" in text
    anchor = "fix             damp" if kind == "addforce" else "fix             nve"
    assert text.index(idle[-1]) < text.index(anchor)


def test_lepton_energy_is_the_sum_of_the_harmonic_cut_ramps():
    """The lepton expression of each grain type pair, evaluated in Python, has the law's
    force: -dE/dr (central difference off the kinks) equals contact.force to 1e-6 relative."""
    from dataclasses import replace

    protocol = replace(protocol_of("fast"), max_steps=300, force_tol=0.0)
    text = ao.lepton_block(render(CASE, PACKING, physics_of(), protocol, checks=False, **ao.FILES))
    coeffs = {
        tuple(ln.split()[1:3]): ln.split('"')[1] for ln in text.splitlines() if ln.startswith("pair_coeff")
    }
    physics, radius = physics_of(), {"1": PACKING.R_A, "2": PACKING.R_B}
    delta = physics.cohesive_range(CASE.D_cohesion)
    for (i, j), expr in coeffs.items():
        if "3" in (i, j):
            continue
        energy = expr.replace("^", "**")

        def E(r, e=energy):
            return eval(e, {"step": lambda x: 1.0 if x >= 0 else 0.0, "r": r})  # noqa: S307

        r_rep, r_mid, r_cut = contact.distances(radius[i], radius[j], delta)
        for r in np.linspace(0.99 * r_rep, 1.01 * r_cut, 23):
            if min(abs(r - b) for b in (r_rep, r_mid, r_cut)) < 1e-6:
                continue
            h = 1e-7
            f = -(E(r + h) - E(r - h)) / (2 * h)
            law = float(
                contact.force(r, radius[i], radius[j], physics.K_rep, CASE.D_cohesion * physics.K_rep, delta)
            )
            assert math.isclose(f, law, rel_tol=1e-6, abs_tol=1e-4), (i, j, r, f, law)
