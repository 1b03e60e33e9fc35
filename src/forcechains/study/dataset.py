"""All cases of a sweep in one xarray dataset, coords (D_size, D_cohesion, seed, r), and a
dimension per extra axis of the sweep (``forcechains.config.axes``) between D_cohesion and seed.

Grid points that were not run are NaN (and ``converged`` is -1 there: "not run"). A sweep
with an amorphous reference (``order_reference``) also holds the reference's cases as
``ref_*`` variables over (ref_D_size, ref_seed) (:func:`attach_reference`).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import xarray as xr

from ..analyse.state import open_state

#: variable -> (description, units), scalar per case
SCALARS = {
    "N_F": ("fraction of grains in force chains", "1"),
    "n_chains": ("number of force chains (components with >= min_chain_size nodes)", "1"),
    "largest_chain": ("nodes in the largest force chain", "1"),
    "fraction_tension": ("fraction of grains with normalized sigma_yy < 0 (tension)", "1"),
    "steps": ("LAMMPS steps run", "1"),
    "settle_steps": ("steps of the unloaded stage before the load (included in steps)", "1"),
    "wall_seconds": ("wall time of the LAMMPS run", "s"),
    "ke_per_particle": ("final kinetic energy per particle", "K_rep d^2"),
    "wall_residual": ("|wall reaction - P Lx| / (P Lx) at the end", "1"),
    "indenter_residual": ("|grain reaction on indenter - P Lx| / (P Lx) at the end", "1"),
    "contact_force_residual": ("largest contact-force residual on a grain (before the drag) / (P a)", "1"),
    "max_grain_speed": ("largest grain speed at the end", "d per time unit"),
    "y_indenter": ("final indenter height above the wall", "d"),
    "mean_sigma_yy": ("mean per-particle sigma_yy (tension positive)", "K_rep"),
    "stress_balance_residual": ("|sum S_yy / (Lx h) + P| / P over grains and indenter (virial theorem)", "1"),
    "stress_recompute_residual": ("max relative difference of sigma from the pair list vs LAMMPS", "1"),
    "indenter_x_drift": ("largest x displacement of an indenter particle", "d"),
    "indenter_tilt": ("spread of indenter particle heights", "d"),
    "grains_outside": ("grains above the indenter or below the wall at the end", "1"),
    "max_overlap": ("largest pair overlap / smaller radius", "1"),
    "failed": ("1 = the simulation failed (no state), 0 = it ran", "1"),
    "psi6": ("mean hexatic order |psi_6| of interior grains (1 = triangular lattice)", "1"),
    "psi6_global": (
        "global hexatic order |<psi_6>|: modulus of the mean psi_6,i of interior grains "
        "(1 = triangular lattice, ~0 without a common orientation)",
        "1",
    ),
    "g_first_min": (
        "g(r) at its first minimum: mean g over 1.2 <= r <= 1.45 d (0 in any triangular lattice)",
        "1",
    ),
}


#: SCALARS read from chains.json, and those load_case derives; the rest are state attributes.
CHAIN_SCALARS = ("N_F", "n_chains", "largest_chain", "fraction_tension")
DERIVED_SCALARS = ("mean_sigma_yy", "psi6", "psi6_global", "g_first_min", "grains_outside", "failed")
#: The analysis reading that produced N_F (chains.json), recorded in forcechains.nc.
CHAIN_READING = ("edge_mean", "tie_tol", "min_chain_size")
STATE_SCALARS = tuple(k for k in SCALARS if k not in CHAIN_SCALARS + DERIVED_SCALARS)
#: State attributes that states written before they existed lack (NaN in the dataset).
OPTIONAL_STATE_SCALARS = ("settle_steps",)
NAN = float("nan")


class AggregationError(ValueError):
    """Cases that cannot be combined into one dataset."""


def assemble(
    cases: Sequence[dict],
    *,
    physics_keys: Sequence[str] = ("K_rep", "pressure"),
    attrs: dict | None = None,
    axes: Sequence[dict] = (),
) -> xr.Dataset:
    """Combine per-case records into one dataset.

    Each record is a dict with keys ``D_size, D_cohesion, seed, converged``, the
    SCALARS, ``r`` and ``g_r`` (arrays), and ``attrs`` (the case's state attributes).
    Cases must agree on every ``physics_keys`` attribute, except the settings of the
    sweep's extra ``axes`` (``forcechains.config.axes``: each a dict of the coordinate's ``name``,
    ``config_key``, ``units``, ``description``, ``default``): each is a dimension between
    D_cohesion and seed, and each record gives its values as ``record["axes"][name]``.
    """
    if not cases:
        raise AggregationError("no cases to aggregate")
    varied = {_attr_name(a["config_key"]) for a in axes}
    keys = set(physics_keys) | {
        k for c in cases for k in c["attrs"] if k.startswith(("protocol_", "system_"))
    }
    for key in sorted(keys - varied):
        values = {str(c["attrs"].get(key)) for c in cases}
        if len(values) > 1:
            raise AggregationError(f"cases disagree on {key}: {sorted(values)}; run them as separate sweeps")
    cohesive = {str(c["attrs"].get("delta_cohesion")) for c in cases if c["D_cohesion"] > 0}
    if len(cohesive) > 1 and "delta_cohesion" not in varied:
        raise AggregationError(f"cohesive cases disagree on delta_cohesion: {sorted(cohesive)}")
    r = np.asarray(cases[0]["r"])
    for c in cases:
        if not np.array_equal(np.asarray(c["r"]), r):
            raise AggregationError(f"case {c['name']}: g(r) bins differ from the first case's")
    ds_vals = sorted({c["D_size"] for c in cases})
    dc_vals = sorted({c["D_cohesion"] for c in cases})
    seeds = sorted({c["seed"] for c in cases})
    names = [a["name"] for a in axes]
    axis_vals = [sorted({c["axes"][n] for c in cases}) for n in names]
    shape = (len(ds_vals), len(dc_vals), *map(len, axis_vals), len(seeds))
    data = {k: np.full(shape, np.nan) for k in SCALARS}
    converged = np.full(shape, -1, dtype=np.int8)
    g_r = np.full((*shape, r.size), np.nan)
    reasons = np.full(shape, "", dtype=object)
    for c in cases:
        at = tuple(v.index(c["axes"][n]) for n, v in zip(names, axis_vals, strict=True))
        idx = (ds_vals.index(c["D_size"]), dc_vals.index(c["D_cohesion"]), *at, seeds.index(c["seed"]))
        for k in SCALARS:
            data[k][idx] = c[k]
        converged[idx] = int(c["converged"])
        g_r[idx] = c["g_r"]
        reasons[idx] = c.get("reason", "")
    dims = ("D_size", "D_cohesion", *names, "seed")
    extra = dict(zip(names, axis_vals, strict=True))
    out = xr.Dataset(
        {k: (dims, v) for k, v in data.items()},
        coords={"D_size": ds_vals, "D_cohesion": dc_vals, **extra, "seed": seeds, "r": r},
    )
    for a in axes:
        out[a["name"]].attrs.update({k: v for k, v in a.items() if k != "name"})
    for k, (desc, units) in SCALARS.items():
        out[k].attrs.update(description=desc, units=units)
    out["converged"] = (dims, converged)
    out["converged"].attrs.update(
        description="1 = equilibrium reached and checked, 0 = not converged, -1 = not run"
    )
    out["not_converged_reason"] = (dims, reasons.astype(str))
    out["g_r"] = ((*dims, "r"), g_r)
    out["g_r"].attrs.update(description="radial distribution function of grain centres", units="1")
    out["r"].attrs.update(description="centre distance", units="d")
    out["D_size"].attrs.update(description="size disorder: R_A,B = 0.5 (1 +- 0.1 D_size)", units="1")
    out["D_cohesion"].attrs.update(description="cohesion factor K_att / K_rep", units="1")
    first = cases[0]["attrs"]
    for key in physics_keys:
        if key not in varied:  # an axis' values are its coordinate's
            out.attrs[key] = first[key]
    # which reading produced N_F (every case must agree), and which indenter model
    for key in CHAIN_READING:
        values = {str(c["reading"].get(key)) for c in cases if "reading" in c}
        if len(values) > 1:
            raise AggregationError(f"cases disagree on the chain reading {key}: {sorted(values)}")
        if values:
            out.attrs[key] = next(c["reading"][key] for c in cases if "reading" in c)
    if "edge_mean" in out.attrs:
        out["N_F"].attrs["edge_mean"] = out.attrs["edge_mean"]
    out.attrs["indenter"] = str(first.get("indenter", "points"))
    out.attrs.update(attrs or {})
    return out


def _attr_name(key: str) -> str:
    """The state attribute of a dotted config key (build.case_attrs)."""
    section, _, setting = key.partition(".")
    return setting if section == "physics" else f"{section}_{setting}"


def load_case(state_file: str | Path, chains_file: str | Path, rdf_file: str | Path) -> dict:
    """Read one case's outputs into the record ``assemble`` takes."""
    chains = json.loads(Path(chains_file).read_text())
    st = open_state(state_file)
    with xr.open_dataset(rdf_file) as rd:
        a = dict(st.attrs)
        rec = {
            "name": Path(state_file).parent.name,
            "D_size": float(a["D_size"]),
            "D_cohesion": float(a["D_cohesion"]),
            "seed": int(a["seed"]),
            "converged": int(a["converged"]),
            "reason": a.get("not_converged_reason", ""),
            "r": rd["r"].values,
            "g_r": rd["g_r"].values,
            "mean_sigma_yy": float(st["sigma_yy"].mean()),
            "psi6": float(rd.attrs["psi6"]),
            "psi6_global": float(rd.attrs["psi6_global"]),
            "g_first_min": float(rd.attrs["g_first_min"]),
            "attrs": a,
        }
    for k in STATE_SCALARS:
        rec[k] = float(a[k]) if k in a or k not in OPTIONAL_STATE_SCALARS else NAN
    rec["grains_outside"] = float(a["grains_above_indenter"] + a["grains_below_wall"])
    rec["failed"] = float(a.get("failed", 0))
    for k in CHAIN_SCALARS:
        rec[k] = float(chains[k])
    rec["reading"] = {k: chains[k] for k in CHAIN_READING if k in chains}
    return rec


#: What the sweep's dataset keeps of its amorphous reference's, as ``ref_<name>``.
REFERENCE_VARIABLES = ("converged", "psi6", "psi6_global", "g_first_min", "N_F", "steps", "y_indenter", "g_r")


def attach_reference(ds: xr.Dataset, reference: xr.Dataset) -> xr.Dataset:
    """``ds`` with its amorphous reference's cases (the dataset :func:`assemble` made of them,
    all at D_cohesion 0) as ``ref_<name>`` variables over (ref_D_size, ref_seed[, r]) for
    every name of REFERENCE_VARIABLES; ``ds`` itself is not changed."""
    if not np.array_equal(reference["r"].values, ds["r"].values):
        raise AggregationError("the amorphous reference's g(r) bins differ from the sweep's")
    if list(reference["D_cohesion"].values) != [0.0]:
        raise AggregationError(
            f"the amorphous reference has D_cohesion {list(reference['D_cohesion'].values)}: allowed is [0.0]"
        )
    ref = reference.isel(D_cohesion=0, drop=True).rename(D_size="ref_D_size", seed="ref_seed")
    out = ds.copy()
    for name in REFERENCE_VARIABLES:
        var = ref[name]
        out[f"ref_{name}"] = var
        desc = var.attrs.get("description", name)
        out[f"ref_{name}"].attrs.update(var.attrs, description=f"amorphous reference: {desc}")
    out["ref_D_size"].attrs.update(description="D_size of the amorphous reference's packings", units="1")
    out["ref_seed"].attrs.update(description="seed of an amorphous reference packing (A/B and positions)")
    out.attrs["reference_start"] = "amorphous"
    if "config_hash" in reference.attrs:
        out.attrs["reference_config_hash"] = reference.attrs["config_hash"]
    return out


def combine_variants(
    paths: Sequence[str | Path], names: Sequence[str], n_grains: Sequence[int]
) -> xr.Dataset:
    """Stack variant datasets along a ``variant`` dimension (coordinate ``n_grains``
    per variant). Variants may differ in any setting; attributes that differ are dropped."""
    parts = []
    for p in paths:
        with xr.open_dataset(p) as ds:
            parts.append(ds.load())
    out = xr.concat(
        parts, dim="variant", join="outer", combine_attrs="drop_conflicts", fill_value={"converged": -1}
    )
    out = out.assign_coords(variant=list(names), n_grains=("variant", list(n_grains)))
    out["n_grains"].attrs.update(description="grains per case in this variant", units="1")
    return out
