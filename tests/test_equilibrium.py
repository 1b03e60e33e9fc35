"""When a state counts as an equilibrium (``analyse.equilibrium``): each check at its bound,
alone, keeps the state from being one and is named by its own phrase; just inside every
bound it is one. A simulation that did not reach equilibrium is flagged, never used."""

from types import SimpleNamespace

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
