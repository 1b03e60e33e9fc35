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

from ..analyse.observables import BY_NAME, OBSERVABLES, reading_labels
from ..analyse.observables import SCALARS as OBS_SCALARS
from ..analyse.state import open_state

#: variable -> (description, units), scalar per case (``observables``, their one home)
SCALARS = {n: (BY_NAME[n].description, BY_NAME[n].units) for n in OBS_SCALARS}
#: The analysis reading that produced N_F (chains.json), recorded in forcechains.nc.
CHAIN_READING = ("edge_mean", "tie_tol", "min_chain_size", "peters_tolerance", "peters_min_length")
#: Observables that files written before they existed lack (NaN in the dataset).
OPTIONAL = ("settle_steps", "front_steps", "N_F_reading", "contact_number", "rattler_fraction")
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
    sweep's extra ``axes`` (``forcechains.config.axes``: each a dict of the coordinate's
    ``name``, ``config_key``, ``units``, ``description``, ``default``, the keys its values
    ``sets`` and optionally the ``values`` in their listed order): each is a dimension between
    D_cohesion and seed, and each record gives its values as ``record["axes"][name]``.
    """
    if not cases:
        raise AggregationError("no cases to aggregate")
    varied = {_attr_name(k) for a in axes for k in a.get("sets", a["config_key"]).split(", ") if k}
    keys = _shared_keys(cases, physics_keys, varied)
    out = _grid(cases, axes, _common_bins(cases))
    _describe(out, axes)
    _record_settings(out, cases, physics_keys, sorted(keys - varied), varied)
    out.attrs.update(attrs or {})
    return out


def _shared_keys(cases: Sequence[dict], physics_keys: Sequence[str], varied: set[str]) -> set[str]:
    """The attributes every case must share (physics, protocol, system), checked to agree
    except where an extra axis varies them."""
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
    return keys


def _common_bins(cases: Sequence[dict]) -> np.ndarray:
    """The g(r) bins every case shares."""
    r = np.asarray(cases[0]["r"])
    for c in cases:
        if not np.array_equal(np.asarray(c["r"]), r):
            raise AggregationError(f"case {c['name']}: g(r) bins differ from the first case's")
    return r


def _grid(cases: Sequence[dict], axes: Sequence[dict], r: np.ndarray) -> xr.Dataset:
    """The cases' values on the grid (D_size, D_cohesion, extra axes, seed): the SCALARS, N_F
    under each reading (where a case has them), converged, the reason and g(r)."""
    labels = reading_labels()
    names = [a["name"] for a in axes]
    coords = {
        "D_size": sorted({c["D_size"] for c in cases}),
        "D_cohesion": sorted({c["D_cohesion"] for c in cases}),
        **{a["name"]: _axis_values(a, [c["axes"][a["name"]] for c in cases]) for a in axes},
        "seed": sorted({c["seed"] for c in cases}),
    }
    shape = tuple(len(v) for v in coords.values())
    data = {k: np.full(shape, np.nan) for k in SCALARS}
    converged = np.full(shape, -1, dtype=np.int8)
    g_r = np.full((*shape, r.size), np.nan)
    nf_reading = np.full((*shape, len(labels)), np.nan)
    reasons = np.full(shape, "", dtype=object)
    for c in cases:
        values = (c["D_size"], c["D_cohesion"], *(c["axes"][n] for n in names), c["seed"])
        idx = tuple(v.index(x) for v, x in zip(coords.values(), values, strict=True))
        for k in SCALARS:
            data[k][idx] = c[k]
        converged[idx] = int(c["converged"])
        g_r[idx] = c["g_r"]
        by_reading = c.get("N_F_reading")
        nf_reading[idx] = [by_reading[k] for k in labels] if by_reading else np.nan
        reasons[idx] = c.get("reason", "")
    dims = tuple(coords)
    out = xr.Dataset({k: (dims, v) for k, v in data.items()}, coords={**coords, "r": r})
    if any(c.get("N_F_reading") for c in cases):
        out = out.assign_coords(reading=labels)
        out["N_F_reading"] = ((*dims, "reading"), nf_reading)
    out["converged"] = (dims, converged)
    out["not_converged_reason"] = (dims, reasons.astype(str))
    out["g_r"] = ((*dims, "r"), g_r)
    return out


def _describe(out: xr.Dataset, axes: Sequence[dict]) -> None:
    """Descriptions and units of the dataset's variables and coordinates."""
    if "N_F_reading" in out:
        o = BY_NAME["N_F_reading"]
        out["N_F_reading"].attrs.update(description=o.description, units=o.units)
        out["reading"].attrs.update(description="an analysis-only reading of N_F (readings.label)")
    for a in axes:
        out[a["name"]].attrs.update({k: v for k, v in a.items() if k not in ("name", "values")})
    for k, (desc, units) in SCALARS.items():
        out[k].attrs.update(description=desc, units=units)
    out["converged"].attrs.update(
        description="1 = equilibrium reached and checked, 0 = not converged, -1 = not run"
    )
    out["not_converged_reason"].attrs.update(description="why a case did not converge (empty where it did)")
    out["seed"].attrs.update(
        description="the case's seed: its A/B assignment (and an amorphous start's positions)"
    )
    out["g_r"].attrs.update(description=BY_NAME["g_r"].description, units=BY_NAME["g_r"].units)
    out["r"].attrs.update(description="centre distance", units="d")
    out["D_size"].attrs.update(description="size disorder: R_A,B = 0.5 (1 +- 0.1 D_size)", units="1")
    out["D_cohesion"].attrs.update(description="cohesion factor K_att / K_rep", units="1")


def _record_settings(
    out: xr.Dataset, cases: Sequence[dict], physics_keys: Sequence[str], shared: list[str], varied: set[str]
) -> None:
    """The dataset's attributes: the physics, the chain reading, the indenter and the protocol
    that every case shares (``shared``, checked by ``_shared_keys``), axes aside."""
    first = cases[0]["attrs"]
    for key in physics_keys:
        if key not in varied:  # an axis' values are its coordinate's
            out.attrs[key] = first[key]
    # which reading produced N_F (every case must agree), and which indenter model
    for key in CHAIN_READING:
        values = {str(c["reading"].get(key)) for c in cases if "reading" in c}
        if len(values) > 1:
            raise AggregationError(f"cases disagree on the chain reading {key}: {sorted(values)}")
        found = [c["reading"][key] for c in cases if key in c.get("reading", {})]
        if found:
            out.attrs[key] = found[0]
    if "edge_mean" in out.attrs:
        out["N_F"].attrs["edge_mean"] = out.attrs["edge_mean"]
    if "system_indenter" not in varied:
        out.attrs["indenter"] = str(first["indenter"])
    out.attrs.update({k: first[k] for k in shared if k.startswith("protocol_") and k in first})


def _axis_values(axis: dict, values: list) -> list:
    """An axis' coordinate: its numbers sorted, or its named values in their listed order."""
    if "values" not in axis or all(isinstance(v, (int, float)) for v in values):
        return sorted(set(values))
    return [v for v in axis["values"] if v in set(values)]


def _attr_name(key: str) -> str:
    """The state attribute of a dotted config key (build.case_attrs)."""
    section, _, setting = key.partition(".")
    return setting if section == "physics" else f"{section}_{setting}"


def load_case(state_file: str | Path, chains_file: str | Path, rdf_file: str | Path) -> dict:
    """Read one case's outputs into the record ``assemble`` takes: every observable from the
    file of the step that writes it (``observables``), the case's state attributes beside."""
    files = {"chains": json.loads(Path(chains_file).read_text())}
    st = open_state(state_file)
    with xr.open_dataset(rdf_file) as rd:
        a = dict(st.attrs)
        files["extract"] = a
        files["rdf"] = {**rd.attrs, "g_r": rd["g_r"].values}
        rec = {
            "name": Path(state_file).parent.name,
            "D_size": float(a["D_size"]),
            "D_cohesion": float(a["D_cohesion"]),
            "seed": int(a["seed"]),
            "converged": int(a["converged"]),
            "reason": a.get("not_converged_reason", ""),
            "r": rd["r"].values,
            "attrs": a,
        }
    for o in OBSERVABLES:
        source = files[o.step]
        if o.name not in source and o.name in OPTIONAL:
            rec[o.name] = None if o.dims else NAN
        elif o.dims:
            rec[o.name] = source[o.name]
        else:
            rec[o.name] = float(source[o.name])
    chains = files["chains"]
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
    ref = reference.isel(
        D_cohesion=0,
        drop=True,  # pragma: no mutate: isel
    ).rename(D_size="ref_D_size", seed="ref_seed")
    out = ds.copy()
    for name in REFERENCE_VARIABLES:
        var = ref[name]
        out[f"ref_{name}"] = var
        desc = var.attrs.get("description", name)
        out[f"ref_{name}"].attrs.update(
            var.attrs,  # pragma: no mutate: attrs
            description=f"amorphous reference: {desc}",
        )
    out["ref_D_size"].attrs.update(description="D_size of the amorphous reference's packings", units="1")
    out["ref_seed"].attrs.update(description="seed of an amorphous reference packing (A/B and positions)")
    out.attrs["reference_start"] = "amorphous"
    if "config_hash" in reference.attrs:
        out.attrs["reference_config_hash"] = reference.attrs["config_hash"]
    return out


def combine_variants(
    paths: Sequence[str | Path],
    names: Sequence[str],
    n_grains: Sequence[int],
    axis: dict | None = None,
) -> xr.Dataset:
    """Stack variant datasets along a ``variant`` dimension (coordinate ``n_grains``
    per variant), its coordinate's attributes ``axis`` (``config.variants.variant_axis``: the
    axis ``variant`` as an in-sweep one's). Variants may differ in any setting; attributes
    that differ are dropped."""
    parts = []
    for p in paths:
        with xr.open_dataset(p) as ds:
            parts.append(ds.load())
    out = xr.concat(
        parts, dim="variant", join="outer", combine_attrs="drop_conflicts", fill_value={"converged": -1}
    )
    out = out.assign_coords(variant=list(names), n_grains=("variant", list(n_grains)))
    out["n_grains"].attrs.update(description="grains per case in this variant", units="1")
    out["variant"].attrs.update(axis or {})
    return out
