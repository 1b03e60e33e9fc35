"""Equilibrium state of one case: dumps + run summary → ``state.nc`` (the data contract).

Sign conventions. ``sigma_*`` are per-particle stresses (LAMMPS ``stress/atom``
virial, pair + bottom-wall terms, divided by the disc area pi R^2) in LAMMPS'
convention, **tension positive**: a compressed grain has sigma_yy < 0. ``force`` is the
signed normal pair force, **repulsion positive**.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from ..infra.atomic import replacing
from ..model.contact import force as contact_force
from ..model.lattice import TYPE_INDENTER
from ..simulate.readers import ReadError, read_atoms, read_pairs
from ..simulate.record import RunRecord
from .stress import stress_balance_residual, virial_stress


def atomic_write_netcdf(ds: xr.Dataset, path: str | Path) -> None:
    """Write ``ds`` as netCDF4 to ``path`` atomically (``atomic.replacing``)."""
    with replacing(path) as tmp:
        ds.to_netcdf(tmp, engine="netcdf4")


#: Variables of state.nc: name -> (dimension, dtype, description, units).
VARIABLES = {
    "id": ("particle", np.int64, "LAMMPS atom id", "1"),
    "type": ("particle", np.int32, "grain class: 1 = A (large), 2 = B (small)", "1"),
    "radius": ("particle", float, "disc radius", "d"),
    "x": ("particle", float, "x position (periodic in x)", "d"),
    "y": ("particle", float, "y position above the bottom wall", "d"),
    "sigma_xx": ("particle", float, "per-particle stress xx = virial / (pi R^2); tension positive", "K_rep"),
    "sigma_yy": ("particle", float, "per-particle stress yy = virial / (pi R^2); tension positive", "K_rep"),
    "sigma_xy": ("particle", float, "per-particle stress xy = virial / (pi R^2); tension positive", "K_rep"),
    "pair_i": ("pair", np.int64, "id of the first grain of an interacting pair", "1"),
    "pair_j": ("pair", np.int64, "id of the second grain of an interacting pair", "1"),
    "distance": ("pair", float, "centre distance of the pair", "d"),
    "force": ("pair", float, "signed normal pair force; repulsion positive", "K_rep d"),
}
#: What every state.nc holds (the data contract; ``distance`` is extra).
STATE_VARIABLES = tuple(k for k in VARIABLES if k != "distance")
STATE_ATTRS = (
    "D_size",
    "D_cohesion",
    "seed",
    "K_rep",
    "pressure",
    "converged",
    "steps",
    "Lx",
    "y_indenter",
    "lattice_spacing",
)


def _described(ds: xr.Dataset) -> xr.Dataset:
    """Give every variable of ``ds`` its description and units from VARIABLES."""
    for name, (_, _, desc, units) in VARIABLES.items():
        ds[name].attrs.update(description=desc, units=units)
    return ds


def open_state(path: str | Path) -> xr.Dataset:
    """Load a state.nc, checking the contract: raises ReadError naming the file and
    every missing variable or attribute."""
    try:
        with xr.open_dataset(path) as ds:
            ds = ds.load()
    except (OSError, ValueError) as err:
        raise ReadError(f"{path}: not a readable netCDF state ({err})") from err
    missing = [v for v in STATE_VARIABLES if v not in ds]
    missing_attrs = [a for a in STATE_ATTRS if a not in ds.attrs]
    if missing or missing_attrs:
        raise ReadError(f"{path}: state lacks variables {missing} and attributes {missing_attrs}")
    return ds


#: What a state copies from the run record as it is (floats).
RUN_ATTRS = (
    "ke_per_particle",
    "indenter_load",
    "indenter_reaction",
    "wall_reaction",
    "wall_residual",
    "indenter_residual",
)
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


def failed_state(run: RunRecord, attrs: dict) -> xr.Dataset:
    """The state of a case whose simulation failed: no particles, no pairs, every
    measurement NaN, ``converged = 0``, ``failed = 1`` and LAMMPS' reason."""
    ds = _described(
        xr.Dataset({k: (dim, np.array([], dtype=dt)) for k, (dim, dt, _, _) in VARIABLES.items()})
    )
    ds.attrs.update(attrs)
    nan = float("nan")
    ds.attrs.update({k: nan for k in ("steps", "settle_steps", "front_steps", *RUN_ATTRS, *CHECK_ATTRS)})
    ds.attrs.update(
        wall_seconds=float(run.wall_seconds),
        converged=0,
        failed=1,
        not_converged_reason=f"simulation failed: {run.reason}",
        pair_forces_from_law=0,
        indenter=run.indenter,
    )
    return ds


def repair_pair_forces(pairs, atoms, attrs: dict, source) -> int:
    """Replace NaN pair forces by the contact law at the pair's distance; return how many.

    LAMMPS' ``harmonic/cut`` ``single()`` (used by ``compute pair/local``) computes
    2 k delta^2 / (r delta), which is 0/0 when a pair sits exactly on a cutoff to the
    last bit (delta = 0 while rsq < cutsq by rounding); its ``compute()``, which drives
    the dynamics, is unaffected. The law itself is tested equal to LAMMPS' forces.
    """
    nan = pairs["force"].isna().to_numpy()
    if not nan.any():
        return 0
    cohesive = float(attrs.get("D_cohesion", np.nan)) != 0.0
    need = ("K_rep", "D_cohesion", "delta_cohesion") if cohesive else ("K_rep", "D_cohesion")
    if missing := [k for k in need if k not in attrs]:
        raise ReadError(f"{source}: {nan.sum()} NaN pair forces and no {missing} to recompute them")
    radius = atoms.set_index("id")["radius"]
    K = float(attrs["K_rep"])
    delta = float(attrs["delta_cohesion"]) if cohesive else 0.0  # without cohesion r_cut = r_rep
    for row in np.flatnonzero(nan):
        i, j, r = pairs.iloc[row][["i", "j", "distance"]]
        pairs.iloc[row, pairs.columns.get_loc("force")] = float(
            contact_force(r, radius[int(i)], radius[int(j)], K, float(attrs["D_cohesion"]) * K, delta)
        )
    return int(nan.sum())


#: Recomputing sigma from the pair list must reproduce LAMMPS to this (relative).
RECOMPUTE_TOL = 1e-8
#: Largest overlap (R_i + R_j - r) / min(R_i, R_j) of a converged state: beyond it the
#: small-overlap contact model does not hold.
MAX_OVERLAP = 0.05


def build_state(
    atoms_dump: str | Path, pairs_dump: str | Path, run: RunRecord, attrs: dict, *, stress_tol: float
) -> xr.Dataset:
    """Assemble the per-case dataset.

    Parameters
    ----------
    atoms_dump, pairs_dump
        The equilibrium dumps written by the compression input.
    run
        The run record (``record.RunRecord``).
    attrs
        Case parameters, physics and protocol values to store as attributes.
    """
    step_a, atoms = read_atoms(atoms_dump)
    step_p, pairs = read_pairs(pairs_dump)
    if step_a != step_p:
        raise ReadError(f"{pairs_dump}: timestep {step_p} differs from {atoms_dump} ({step_a})")
    grains = atoms[atoms["type"] != TYPE_INDENTER]
    n_repaired = repair_pair_forces(pairs, atoms, attrs, pairs_dump)
    gg = pairs[(pairs["type_i"] != TYPE_INDENTER) & (pairs["type_j"] != TYPE_INDENTER)]
    Lx = float(attrs.get("Lx", np.nan))
    checks = equilibrium_checks(atoms, pairs, gg, run, attrs)
    ds = _described(_particles_and_pairs(grains, gg))
    ds.attrs.update(attrs)
    ds.attrs.update(
        stress_sign="tension positive (LAMMPS); compression gives sigma_yy < 0",
        force_sign="repulsion positive",
        steps=int(run.steps),
        settle_steps=int(run.settle_steps),
        front_steps=float(run.front_steps),
        **{k: float(getattr(run, k)) for k in RUN_ATTRS},
        **checks,
        indenter=run.indenter,
        Lx=Lx,
        stress_tol=stress_tol,
        wall_seconds=float(run.wall_seconds),
        pair_forces_from_law=n_repaired,
        converged=int(is_converged(run, checks, stress_tol)),
        failed=0,
        not_converged_reason="; ".join(not_converged_reasons(run, checks, stress_tol)),
    )
    return ds


def _particles_and_pairs(grains, gg) -> xr.Dataset:
    """The grains' and the grain pairs' variables of a state (VARIABLES), sigma = S / (pi R^2)."""
    area = np.pi * grains["radius"].to_numpy() ** 2
    return xr.Dataset(
        {
            "id": ("particle", grains["id"].to_numpy(np.int64)),
            "type": ("particle", grains["type"].to_numpy(np.int32)),
            "radius": ("particle", grains["radius"].to_numpy()),
            "x": ("particle", grains["x"].to_numpy()),
            "y": ("particle", grains["y"].to_numpy()),
            "sigma_xx": ("particle", grains["S_xx"].to_numpy() / area),
            "sigma_yy": ("particle", grains["S_yy"].to_numpy() / area),
            "sigma_xy": ("particle", grains["S_xy"].to_numpy() / area),
            "pair_i": ("pair", gg["i"].to_numpy(np.int64)),
            "pair_j": ("pair", gg["j"].to_numpy(np.int64)),
            "distance": ("pair", gg["distance"].to_numpy()),
            "force": ("pair", gg["force"].to_numpy()),
        }
    )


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
    S = virial_stress(atoms, pairs, Lx, float(attrs.get("K_rep", np.nan)), plate_y=plate_y)
    components = (("xx", "S_xx"), ("yy", "S_yy"), ("xy", "S_xy"))
    scale = max(float(np.abs(atoms[c]).max()) for _, c in components) or 1.0
    recompute = max(float(np.abs(S[k] - atoms[c]).max()) for k, c in components) / scale
    balance = stress_balance_residual(
        float(atoms["S_yy"].sum()), float(attrs.get("pressure", np.nan)), Lx, y_ind
    )
    return recompute, balance


def largest_overlap(grains, gg) -> float:
    """The largest overlap (R_i + R_j - r) / min(R_i, R_j) of the grain pairs, 0 at least."""
    radius = dict(zip(grains["id"].to_numpy(), grains["radius"].to_numpy(), strict=True))
    Ri = np.array([radius[int(i)] for i in gg["i"]])
    Rj = np.array([radius[int(j)] for j in gg["j"]])
    overlap = (Ri + Rj - gg["distance"].to_numpy()) / np.minimum(Ri, Rj) if len(gg) else np.zeros(1)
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
