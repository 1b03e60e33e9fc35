"""The pure helpers of benchmarks/fire_diagnosis.py (no LAMMPS): the held plate's input and
the minimisation statistics read from a log."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
import fire_diagnosis as fd  # noqa: E402

from forcechains.config.build import physics_of, protocol_of, system_of  # noqa: E402
from forcechains.model.lattice import build_packing  # noqa: E402
from forcechains.model.params import Case  # noqa: E402
from forcechains.simulate.lammps_input import render  # noqa: E402


def fire_input() -> str:
    case = Case(1.0, 0.0, 31)
    packing = build_packing(system_of(6, 6), case.D_size, case.seed)
    protocol = protocol_of({"preset": "fast", "method": "fire", "force_tol": 2e-3, "max_steps": 100})
    return render(case, packing, physics_of(), protocol, **fd.FILES)


def test_held_plate_replaces_only_the_plates_load_by_a_zero_force():
    """The plate's addforce (load plus the walls' reaction) becomes a setforce of 0 in place;
    every other line stays; an input without it is refused."""
    text = fire_input()
    held = fd.held_plate(text)
    old, new = text.splitlines(), held.splitlines()
    diff = [(a, b) for a, b in zip(old, new, strict=True) if a != b]
    assert len(diff) == 1
    assert diff[0][0].startswith("fix             ind_y indenter addforce") and diff[0][1] == fd.HELD.strip()
    with pytest.raises(ValueError, match="addforce"):
        fd.held_plate(held)


def test_fire_stats_reads_the_last_minimisation():
    """Iterations and stopping criterion of the last ``minimize`` in the log."""
    log = (
        "  Stopping criterion = max iterations\n  Iterations, force evaluations = 10 12\n"
        "  Stopping criterion = force tolerance\n  Iterations, force evaluations = 221 234\n"
    )
    assert fd.fire_stats(log) == {"stop": "force tolerance", "iterations": 221}
    assert fd.fire_stats("no minimisation") == {"stop": "", "iterations": 0}
