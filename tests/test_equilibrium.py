"""When a state counts as an equilibrium (``analyse.equilibrium``): each check at its bound,
alone, keeps the state from being one and is named by its own phrase; just inside every
bound it is one. A simulation that did not reach equilibrium is flagged, never used."""

from types import SimpleNamespace

import numpy as np
import pytest

from forcechains.analyse.equilibrium import MAX_OVERLAP, RECOMPUTE_TOL, is_converged, not_converged_reasons

TOL = 1e-4  # the stress-balance tolerance given
RUN = SimpleNamespace(done=1, settled=1, steps=5000, settle_steps=300)
PASSING = {
    "max_overlap": 0.9 * MAX_OVERLAP,
    "grains_above_indenter": 0,
    "grains_below_wall": 0,
    "indenter_tilt": 0.0,
    "indenter_x_drift": 0.9e-9,
    "stress_balance_residual": 0.9 * TOL,
    "stress_recompute_residual": 0.9 * RECOMPUTE_TOL,
}


def test_a_state_inside_every_bound_is_an_equilibrium():
    assert is_converged(RUN, PASSING, TOL) and not_converged_reasons(RUN, PASSING, TOL) == []


@pytest.mark.parametrize(
    "key, value, reason",
    [
        ("max_overlap", MAX_OVERLAP, f"largest overlap 0.05 of a radius exceeds {MAX_OVERLAP}"),
        ("grains_above_indenter", 2, "2 grains above the indenter, 0 below the wall"),
        ("grains_below_wall", 1, "0 grains above the indenter, 1 below the wall"),
        ("indenter_tilt", 1e-12, "indenter not flat (height spread 1e-12)"),
        ("indenter_x_drift", 1e-9, "indenter moved in x by 1e-09"),
        ("stress_balance_residual", TOL, f"stress balance residual 0.0001 >= {TOL}"),
        ("stress_recompute_residual", RECOMPUTE_TOL, "stress from forces differs from LAMMPS by 1e-08"),
    ],
)
def test_each_check_at_its_bound_alone_is_no_equilibrium_and_says_why(key, value, reason):
    checks = PASSING | {key: value}
    assert not is_converged(RUN, checks, TOL)
    assert not_converged_reasons(RUN, checks, TOL) == [reason]


@pytest.mark.parametrize(
    "field, reason",
    [
        ("done", "stop criterion not met in 5000 steps"),
        ("settled", "the unloaded stage did not settle in 300 steps"),
    ],
)
def test_a_run_that_did_not_stop_or_settle_is_no_equilibrium(field, reason):
    run = SimpleNamespace(**(vars(RUN) | {field: 0}))
    assert not is_converged(run, PASSING, TOL)
    assert not_converged_reasons(run, PASSING, TOL) == [reason]


def fixture_checks(fixtures, edit=None, **run_changes):
    """equilibrium_checks of the fixture's dumps (real LAMMPS, 6 x 6 under the plate), after
    ``edit(atoms)`` and with the run record's fields ``run_changes``."""
    import json
    from dataclasses import replace

    from forcechains.analyse.equilibrium import equilibrium_checks
    from forcechains.model.lattice import TYPE_INDENTER
    from forcechains.simulate.readers import read_atoms, read_pairs
    from forcechains.simulate.record import RunRecord
    from tests.conftest import FIXTURE_ATTRS

    _, atoms = read_atoms(fixtures / "small_atoms.dump")
    _, pairs = read_pairs(fixtures / "small_pairs.dump")
    atoms = edit(atoms) if edit else atoms
    gg = pairs[(pairs["type_i"] != TYPE_INDENTER) & (pairs["type_j"] != TYPE_INDENTER)]
    run = replace(RunRecord.read(fixtures / "small_run.json"), **run_changes)
    attrs = {**FIXTURE_ATTRS, "Lx": json.loads((fixtures / "small_packing.json").read_text())["Lx"]}
    return equilibrium_checks(atoms, pairs, gg, run, attrs), run, attrs


def test_grains_outside_the_box_are_counted_at_strict_bounds(fixtures):
    """A grain above the indenter (y > y_I) or below the wall (y < 0) is outside; one exactly
    at either bound is not."""
    from forcechains.model.lattice import TYPE_INDENTER

    def moved(y_of):
        def edit(atoms):
            atoms = atoms.copy()
            y_ind = float(atoms.loc[atoms["type"] == TYPE_INDENTER, "y"].mean())
            grains = atoms.index[atoms["type"] != TYPE_INDENTER]
            atoms.loc[grains[0], "y"], atoms.loc[grains[1], "y"] = y_of(y_ind)
            return atoms

        return edit

    at, _, _ = fixture_checks(fixtures, moved(lambda y_ind: (y_ind, 0.0)))
    assert (at["grains_above_indenter"], at["grains_below_wall"]) == (0, 0)
    out, _, _ = fixture_checks(fixtures, moved(lambda y_ind: (y_ind + 1e-9, -1e-9)))
    assert (out["grains_above_indenter"], out["grains_below_wall"]) == (1, 1)


def test_without_indenter_atoms_the_run_records_height_and_nothing_tilts(fixtures):
    """Dumps without the indenter's atoms (type 3): its height is the run record's, and it can
    neither tilt nor drift."""
    from forcechains.model.lattice import TYPE_INDENTER

    checks, run, _ = fixture_checks(fixtures, lambda a: a[a["type"] != TYPE_INDENTER])
    assert checks["y_indenter"] == run.y_indenter
    assert (checks["indenter_tilt"], checks["indenter_x_drift"]) == (0.0, 0.0)


def test_a_row_of_point_indenters_drifts_from_its_even_spacing(fixtures):
    """A point indenter of n atoms sits at x = (k + 1/2) L_x / n; the drift is the largest
    distance from there, the tilt the spread of heights."""
    import json

    import pandas as pd

    from forcechains.model.lattice import TYPE_INDENTER

    Lx = json.loads((fixtures / "small_packing.json").read_text())["Lx"]

    def points(shift):
        def edit(atoms):
            plate = atoms[atoms["type"] == TYPE_INDENTER].iloc[0]
            grains = atoms[atoms["type"] != TYPE_INDENTER]
            row = pd.DataFrame([plate] * 4).reset_index(drop=True)
            row["id"] = 100 + np.arange(4)
            row["x"] = (np.arange(4) + 0.5) * Lx / 4 + np.array([0.0, shift, 0.0, 0.0])
            row["y"] = plate["y"] + np.array([0.0, 0.0, 2 * shift, 0.0])
            return pd.concat([grains, row], ignore_index=True)

        return edit

    even, _, _ = fixture_checks(fixtures, points(0.0), indenter="points")
    assert even["indenter_x_drift"] == pytest.approx(0.0, abs=1e-12) and even["indenter_tilt"] == 0.0
    off, _, _ = fixture_checks(fixtures, points(1e-6), indenter="points")
    assert off["indenter_x_drift"] == pytest.approx(1e-6, rel=1e-6)
    assert off["indenter_tilt"] == pytest.approx(2e-6, rel=1e-6)


def test_no_grain_pair_has_no_overlap(fixtures):
    """The largest overlap of no grain pair is 0 (none overlaps)."""
    from forcechains.analyse.equilibrium import largest_overlap
    from forcechains.simulate.readers import read_atoms, read_pairs

    _, atoms = read_atoms(fixtures / "small_atoms.dump")
    _, pairs = read_pairs(fixtures / "small_pairs.dump")
    assert largest_overlap(atoms[atoms["type"] != 3], pairs.iloc[:0]) == 0.0
    assert 0.0 < largest_overlap(
        atoms[atoms["type"] != 3], pairs[(pairs["type_i"] != 3) & (pairs["type_j"] != 3)]
    )


def test_the_indenters_height_is_the_dumps_and_the_record_only_fills_in(fixtures):
    """With the indenter in the dump, its height is the dump's mean, whatever the run record
    says; the height the outside-grain counts and the stress balance use is that one."""
    from forcechains.model.lattice import TYPE_INDENTER
    from forcechains.simulate.readers import read_atoms

    _, atoms = read_atoms(fixtures / "small_atoms.dump")
    y_dump = float(atoms.loc[atoms["type"] == TYPE_INDENTER, "y"].mean())
    true, run, _ = fixture_checks(fixtures)
    wrong, _, _ = fixture_checks(fixtures, y_indenter=run.y_indenter + 0.5)
    assert true["y_indenter"] == wrong["y_indenter"] == y_dump
    assert wrong["stress_balance_residual"] == true["stress_balance_residual"]


def test_the_plates_contacts_enter_the_recomputed_virial_only_for_a_plate(fixtures):
    """The plate's contacts K_rep (R - gap)_+ are no pairs: the recomputed virial matches
    LAMMPS' (below RECOMPUTE_TOL) for the plate run, and misses them when the same dumps are
    read as a point indenter's, whose contacts are pairs."""
    plate, _, _ = fixture_checks(fixtures)
    point, _, _ = fixture_checks(fixtures, indenter="points")
    assert plate["stress_recompute_residual"] < RECOMPUTE_TOL < point["stress_recompute_residual"]


def test_the_recompute_residual_is_relative_to_the_largest_component_or_absolute(fixtures):
    """stress_residuals: max |S_recomputed - S_LAMMPS| over components, divided by LAMMPS'
    largest |S| component, or by 1 when LAMMPS' virial is zero everywhere."""
    import json

    from forcechains.analyse.equilibrium import stress_residuals
    from forcechains.analyse.stress import virial_stress
    from forcechains.simulate.readers import read_atoms, read_pairs
    from tests.conftest import FIXTURE_ATTRS

    _, atoms = read_atoms(fixtures / "small_atoms.dump")
    _, pairs = read_pairs(fixtures / "small_pairs.dump")
    attrs = {**FIXTURE_ATTRS, "Lx": json.loads((fixtures / "small_packing.json").read_text())["Lx"]}
    y = float(atoms.loc[atoms["type"] == 3, "y"].mean())
    zero = atoms.assign(S_xx=0.0, S_yy=0.0, S_xy=0.0)
    S = virial_stress(zero, pairs, attrs["Lx"], attrs["K_rep"], plate_y=y)
    recompute, _ = stress_residuals(zero, pairs, attrs["Lx"], attrs, y, y)
    assert recompute == max(float(np.abs(S[k]).max()) for k in ("xx", "yy", "xy")) > 0
