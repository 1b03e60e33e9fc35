"""The probe's LAMMPS input (``lammps_input.render_probe``): the production interactions on a
given configuration, then ``run 0`` (forces) or undamped NVE steps from set velocities."""

from __future__ import annotations

import pytest

from forcechains.config.build import physics_of
from forcechains.simulate.lammps_input import interaction_law, render_probe

R_A, R_B = 0.55, 0.45
PHYSICS = physics_of(K_rep=2.0e4)


def probe(**kw) -> list[str]:
    settings = dict(data_file="p.data", forces_dump="f.dump", timestep=0.002, thermo_every=7, skin=0.25)
    return render_probe(R_A, R_B, PHYSICS, 0.5, **(settings | {"indenter": "plate"} | kw)).splitlines()


def test_forces_only_is_run_0_then_the_dump_of_every_atom():
    """Without NVE steps: the data file read, the step and thermo period set, run 0, the dump.
    No velocity is set and no integrator fixed."""
    lines = probe()
    assert "read_data       p.data" in lines and "timestep        0.002" in lines
    assert "thermo          7" in lines and "fix             2d all enforce2d" in lines
    assert lines[-2:] == [
        "run             0",
        "write_dump      all custom f.dump id type x y vx vy fx fy modify format float %.17g",
    ]
    assert not [ln for ln in lines if ln.startswith(("velocity", "set ", "fix             nve"))]


def test_nve_steps_start_from_rest_and_the_given_velocities():
    """With NVE steps: all atoms at rest, then each velocity line set, NVE, the steps, the dump."""
    lines = probe(nve_steps=40, velocities=["3 vx 1.0", "4 vy -0.5"])
    start = lines.index("velocity        all set 0.0 0.0 0.0")
    assert lines[start:] == [
        "velocity        all set 0.0 0.0 0.0",
        "set             atom 3 vx 1.0",
        "set             atom 4 vy -0.5",
        "fix             nve all nve",
        "run             40",
        "write_dump      all custom f.dump id type x y vx vy fx fy modify format float %.17g",
    ]
    rest = probe(nve_steps=40)
    assert rest[rest.index("velocity        all set 0.0 0.0 0.0") + 1] == "fix             nve all nve"


@pytest.mark.parametrize("library", [None, "/opt/pair/liblinear.so"])
def test_the_interactions_are_the_production_law_walls_and_plate(library):
    """The contact law's lines as a compression states them (hybrid terms, or the plugin's).
    The skin, and the plate at the height of the given atom: K_rep / 2 and each class's radius."""
    lines = probe(indenter_id=37, pair_library=library)
    law = interaction_law(R_A, R_B, PHYSICS, 0.5, library)
    first = lines.index(law[0])
    assert lines[first : first + len(law)] == law and lines[first + len(law)] == "neighbor        0.25 bin"
    k = PHYSICS.K_rep / 2
    assert "variable        y_plate equal y[37]" in lines
    for name, r in (("A", R_A), ("B", R_B)):
        faces = f"ylo 0.0 {k} 1.0 {r} yhi v_y_plate {k} 1.0 {r} units box"
        assert f"fix             wall{name} {name} wall/harmonic {faces}" in lines


def test_a_row_of_points_has_no_plate_and_keeps_its_pairs():
    """Under points, only the wall: no plate variable, and only indenter-indenter pairs excluded."""
    lines = probe(indenter="points")
    assert not [ln for ln in lines if "y_plate" in ln]
    assert "neigh_modify    delay 0 every 1 check yes exclude type 3 3" in lines
    assert f"fix             wallA A wall/harmonic ylo 0.0 {PHYSICS.K_rep / 2} 1.0 {R_A} units box" in lines
