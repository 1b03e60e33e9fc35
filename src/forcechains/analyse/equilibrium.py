"""The checks that make a state an equilibrium: the run's force residual and speed, the
indenter's height, tilt and drift, grains outside the box, the stress balance against the
load, the stress recomputed from the pair forces against LAMMPS', the largest overlap; and
from them whether the state is converged, or the reasons it is not."""

from __future__ import annotations

import numpy as np

from ..model.lattice import TYPE_INDENTER
from ..simulate.record import RunRecord
from .stress import stress_balance_residual, virial_stress

#: The checks of an equilibrium a state records (NaN where the simulation failed).
CHECK_ATTRS = (
    "contact_force_residual",
    "max_grain_speed",
    "y_indenter",
    "indenter_tilt",
    "indenter_x_drift",
    "stress_balance_residual",
    "stress_recompute_residual",
    "grains_above_indenter",
    "grains_below_wall",
    "max_overlap",
)
#: Recomputing sigma from the pair list must reproduce LAMMPS to this (relative).
RECOMPUTE_TOL = 1e-8
#: Largest overlap (R_i + R_j - r) / min(R_i, R_j) of a converged state: beyond it the
#: small-overlap contact model does not hold.
MAX_OVERLAP = 0.05


def equilibrium_checks(atoms, pairs, gg, run: RunRecord, attrs: dict) -> dict:
    """The checks of an equilibrium (CHECK_ATTRS, in that order): the run's force residual and
    speed, the indenter's height, tilt and drift, grains outside the box, the stress balance
    and recompute residuals, the largest overlap of a grain pair ``gg``."""
    grains = atoms[atoms["type"] != TYPE_INDENTER]
    indenter = atoms[atoms["type"] == TYPE_INDENTER]
    Lx = float(attrs.get("Lx", np.nan))
    y_ind = float(indenter["y"].mean()) if len(indenter) else float(run.y_indenter)
    y_grain = grains["y"].to_numpy()
    n_ind = len(indenter)
    x0 = (np.arange(n_ind) + 0.5) * (Lx / max(n_ind, 1))
    plate_y = y_ind if run.indenter == "plate" else None
    recompute, balance = stress_residuals(atoms, pairs, Lx, attrs, y_ind, plate_y)
    checks = dict(
        contact_force_residual=float(run.fmax_rel),
        max_grain_speed=float(run.max_grain_speed),
        y_indenter=y_ind,
        indenter_tilt=float(np.ptp(indenter["y"])) if n_ind else 0.0,
        indenter_x_drift=float(np.abs(indenter["x"].to_numpy() - x0).max()) if n_ind else 0.0,
        stress_balance_residual=balance,
        stress_recompute_residual=recompute,
        grains_above_indenter=int(np.count_nonzero(y_grain > y_ind)),
        grains_below_wall=int(np.count_nonzero(y_grain < 0.0)),
        max_overlap=largest_overlap(grains, gg),
    )
    assert tuple(checks) == CHECK_ATTRS
    return checks


def stress_residuals(
    atoms, pairs, Lx: float, attrs: dict, y_ind: float, plate_y: float | None
) -> tuple[float, float]:
    """(how far the virial recomputed from the pairs is from LAMMPS', relative to the largest
    component; the stress balance residual against the applied pressure)."""
    # pragma: no mutate start, required
    S = virial_stress(atoms, pairs, Lx, float(attrs.get("K_rep", np.nan)), plate_y=plate_y)
    # pragma: no mutate end
    components = (("xx", "S_xx"), ("yy", "S_yy"), ("xy", "S_xy"))
    scale = max(float(np.abs(atoms[c]).max()) for _, c in components) or 1.0
    recompute = max(float(np.abs(S[k] - atoms[c]).max()) for k, c in components) / scale
    balance = stress_balance_residual(
        float(atoms["S_yy"].sum()), float(attrs.get("pressure", np.nan)), Lx, y_ind
    )
    return recompute, balance


def largest_overlap(grains, gg) -> float:
    """The largest overlap (R_i + R_j - r) / min(R_i, R_j) of the grain pairs, 0 at least."""
    # pragma: no mutate start, strict
    radius = dict(zip(grains["id"].to_numpy(), grains["radius"].to_numpy(), strict=True))
    # pragma: no mutate end
    Ri = np.array([radius[int(i)] for i in gg["i"]])
    Rj = np.array([radius[int(j)] for j in gg["j"]])
    # pragma: no mutate start, zeros
    overlap = (Ri + Rj - gg["distance"].to_numpy()) / np.minimum(Ri, Rj) if len(gg) else np.zeros(1)
    # pragma: no mutate end
    return float(max(overlap.max(), 0.0))


def is_converged(run: RunRecord, checks: dict, stress_tol: float) -> bool:
    """Whether the state is an equilibrium: the run stopped and settled, and every check passes."""
    return (
        checks["max_overlap"] < MAX_OVERLAP
        and bool(run.done)
        and bool(run.settled)
        and checks["grains_above_indenter"] == 0
        and checks["grains_below_wall"] == 0
        and checks["indenter_tilt"] == 0.0
        and checks["indenter_x_drift"] < 1e-9
        and checks["stress_balance_residual"] < stress_tol
        and checks["stress_recompute_residual"] < RECOMPUTE_TOL
    )


def not_converged_reasons(run: RunRecord, checks: dict, stress_tol: float) -> list[str]:
    """What keeps the state from being an equilibrium, one phrase per failed check."""
    n_above, n_below = checks["grains_above_indenter"], checks["grains_below_wall"]
    tilt, drift = checks["indenter_tilt"], checks["indenter_x_drift"]
    balance, recompute = checks["stress_balance_residual"], checks["stress_recompute_residual"]
    max_overlap = checks["max_overlap"]
    reasons = []
    if not run.done:
        reasons.append(f"stop criterion not met in {run.steps} steps")
    if not run.settled:
        reasons.append(f"the unloaded stage did not settle in {run.settle_steps} steps")
    if n_above or n_below:
        reasons.append(f"{n_above} grains above the indenter, {n_below} below the wall")
    if tilt:
        reasons.append(f"indenter not flat (height spread {tilt:.3g})")
    if drift >= 1e-9:
        reasons.append(f"indenter moved in x by {drift:.3g}")
    if not balance < stress_tol:
        reasons.append(f"stress balance residual {balance:.3g} >= {stress_tol}")
    if not max_overlap < MAX_OVERLAP:
        reasons.append(f"largest overlap {max_overlap:.3g} of a radius exceeds {MAX_OVERLAP}")
    if not recompute < RECOMPUTE_TOL:
        reasons.append(f"stress from forces differs from LAMMPS by {recompute:.3g}")
    return reasons
