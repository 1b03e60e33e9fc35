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
from .equilibrium import CHECK_ATTRS, equilibrium_checks, is_converged, not_converged_reasons


def atomic_write_netcdf(ds: xr.Dataset, path: str | Path) -> None:
    """Write ``ds`` as netCDF4 to ``path`` atomically (``atomic.replacing``)."""
    with replacing(path) as tmp:
        ds.to_netcdf(tmp, engine="netcdf4")  # pragma: no mutate: default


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


def failed_state(run: RunRecord, attrs: dict) -> xr.Dataset:
    """The state of a case whose simulation failed: no particles, no pairs, every
    measurement NaN, ``converged = 0``, ``failed = 1`` and LAMMPS' reason."""
    ds = _described(
        xr.Dataset({k: (dim, np.array([], dtype=dt)) for k, (dim, dt, _, _) in VARIABLES.items()})
    )
    ds.attrs.update(attrs)
    nan = float("nan")  # pragma: no mutate: nan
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
    # pragma: no mutate start, cohesionless
    delta = float(attrs["delta_cohesion"]) if cohesive else 0.0  # without cohesion r_cut = r_rep
    # pragma: no mutate end
    for row in np.flatnonzero(nan):
        i, j, r = pairs.iloc[row][["i", "j", "distance"]]
        pairs.iloc[row, pairs.columns.get_loc("force")] = float(
            contact_force(r, radius[int(i)], radius[int(j)], K, float(attrs["D_cohesion"]) * K, delta)
        )
    return int(nan.sum())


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
            "id": ("particle", grains["id"].to_numpy(np.int64)),  # pragma: no mutate: dtype
            "type": ("particle", grains["type"].to_numpy(np.int32)),  # pragma: no mutate: dtype
            "radius": ("particle", grains["radius"].to_numpy()),
            "x": ("particle", grains["x"].to_numpy()),
            "y": ("particle", grains["y"].to_numpy()),
            "sigma_xx": ("particle", grains["S_xx"].to_numpy() / area),
            "sigma_yy": ("particle", grains["S_yy"].to_numpy() / area),
            "sigma_xy": ("particle", grains["S_xy"].to_numpy() / area),
            "pair_i": ("pair", gg["i"].to_numpy(np.int64)),  # pragma: no mutate: dtype
            "pair_j": ("pair", gg["j"].to_numpy(np.int64)),  # pragma: no mutate: dtype
            "distance": ("pair", gg["distance"].to_numpy()),
            "force": ("pair", gg["force"].to_numpy()),
        }
    )
