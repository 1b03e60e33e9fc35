"""Which stages the LAMMPS input of a case holds (``simulate.lammps_input.render``): the unloaded
stage where asked and the run starts from its data (not a checkpoint, not the lattice shortcut),
the held stop where ``hold`` > 0 and there are dynamics, and how many checks the hold spans."""

from dataclasses import replace

import pytest

from forcechains.config.build import physics_of, system_of
from forcechains.model.lattice import build_packing
from forcechains.model.params import Case
from forcechains.simulate.lammps_input import hold_checks, render
from tests.conftest import protocol

SETTLE = "fix             settle_window"
HOLD = "fix             hold all ave/time"


def text(proto, **kw):
    packing = build_packing(system_of(6, 6), 0.1, 1)
    files = dict(data_file="in.data", atoms_dump="a.dump", pairs_dump="p.dump", summary_file="s.json")
    return render(Case(0.1, 0.1, 1), packing, physics_of(), proto, **files, **kw)


@pytest.mark.parametrize("max_steps", [1, 1000])
def test_a_run_with_dynamics_has_its_unloaded_stage_and_its_held_stop(max_steps):
    t = text(protocol(settle=True, hold=1.0, max_steps=max_steps))
    assert SETTLE in t and HOLD in t and "file settle.json" in t


def test_the_lattice_shortcut_one_evaluation_has_neither_stage():
    """max_steps 0 (the shortcut's one evaluation at its equilibrium): no unloaded stage, no hold."""
    t = text(protocol(settle=True, hold=1.0, max_steps=0, checkpoint_every=0))
    assert SETTLE not in t and HOLD not in t


def test_a_resumed_run_skips_the_unloaded_stage_and_a_zero_hold_stops_at_the_first_check():
    t = text(protocol(settle=True, hold=1.0), restart_file="ckpt.100")
    assert SETTLE not in t and HOLD in t
    t = text(protocol(settle=True, hold=0.0))
    assert SETTLE in t and HOLD not in t
    assert SETTLE not in text(protocol(settle=False, hold=1.0))
    assert "file elsewhere.json" in text(protocol(settle=True), settle_file="elsewhere.json")


def test_the_hold_spans_hold_damping_times_in_checks():
    """Checks 1 + ceil(hold x damping / (check_every x timestep)) (a span of exactly k checks
    needs no extra one); hold 0: the first check decides."""
    p = protocol(hold=1.0, damping=2.0, check_every=100, timestep=1e-3)
    assert hold_checks(p) == 1 + 20
    assert hold_checks(replace(p, hold=1.05)) == 1 + 21
    assert hold_checks(replace(p, damping=0.5)) == 1 + 5
    assert hold_checks(replace(p, hold=0.0)) == 1
