"""Every per-case observable, declared once: its name, units, description, the step that
writes it and the function that computes it.

Steps (``STEPS``) and the file each writes per case:

- ``extract``: ``state.nc`` attributes (the run's diagnostics, measured by LAMMPS and the
  state builder; ``compute`` is None, the attribute is the value);
- ``chains``: ``chains.json`` (the force network and the stress of the state);
- ``rdf``: ``rdf.nc`` (the packing's structure: scalars as attributes, g(r) as a variable).

The chains and rdf steps evaluate their observables here (:func:`evaluate`); the dataset
(``dataset.load_case``) reads each from its step's file, the claims matrix and the docs read
the dataset. Nothing recomputes an observable elsewhere.

An observable with ``dims`` is an array over them: ``g_r`` over ``r`` (d), ``N_F_reading``
over ``reading`` (the labels of ``readings.all_readings``, the model's first). An
observable with ``figure`` set gets a figure against D_size (``figure_table``).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .case import Case
from .rdf import bin_centres, first_minimum
from .readings import all_readings, label, nf_under

#: The steps that write observables, in the order a case runs them.
STEPS = ("extract", "chains", "rdf")
NAN = float("nan")


@dataclass(frozen=True)
class Observable:
    """A per-case observable: ``compute(case)`` (None: the state attribute of its name);
    the value of a failed case is NaN unless ``on_failed`` computes it anyway."""

    name: str
    description: str
    units: str
    step: str
    compute: Callable[[Case], object] | None = None
    dims: tuple[str, ...] = ()
    figure: bool = False
    on_failed: bool = False


def _attr(name: str, description: str, units: str) -> Observable:
    return Observable(name, description, units, "extract")  # pragma: no mutate: import


def _readings(case: Case) -> dict[str, float]:
    s = case.settings
    return {
        label(r): nf_under(
            case.state, r, min_size=s.min_size, tie_tol=s.tie_tol, min_length=s.peters_min_length
        )
        for r in all_readings()
    }


def _mean(values: list) -> float:
    return float(np.mean(values)) if values else NAN


def reading_labels() -> list[str]:
    """The coordinate of ``N_F_reading``: the readings' labels, the model's first."""
    return [label(r) for r in all_readings()]


OBSERVABLES = (
    Observable("N_F", "fraction of grains in force chains", "1", "chains", lambda c: c.chains.N_F),
    Observable(
        "n_chains",
        "number of force chains (components with >= min_chain_size nodes)",
        "1",
        "chains",
        lambda c: c.chains.n_chains,
    ),
    Observable(
        "largest_chain",
        "nodes in the largest force chain",
        "1",
        "chains",
        lambda c: max(c.chains.chain_sizes, default=0),
    ),
    Observable(
        "fraction_tension",
        "fraction of grains with normalized sigma_yy < 0 (tension)",
        "1",
        "chains",
        lambda c: int(np.count_nonzero(c.chains.normalized_stress < 0)) / int(c.state.sizes["particle"]),
    ),
    Observable(
        "N_F_peters",
        "fraction of grains in Peters et al. (2005) chains (analysis.peters_tolerance, peters_min_length)",
        "1",
        "chains",
        lambda c: c.peters.N_F,
    ),
    Observable("n_chains_peters", "number of Peters chains", "1", "chains", lambda c: c.peters.n_chains),
    Observable(
        "chain_length_peters",
        "mean number of grains in a Peters chain (NaN without chains)",
        "1",
        "chains",
        lambda c: _mean(c.peters.chain_sizes),
    ),
    Observable(
        "largest_chain_peters",
        "grains in the largest Peters chain",
        "1",
        "chains",
        lambda c: max(c.peters.chain_sizes, default=0),
    ),
    Observable(
        "chain_angle_peters",
        "mean angle between a Peters chain's long axis and the load axis y (NaN without chains)",
        "deg",
        "chains",
        lambda c: _mean(c.peters.orientations),
    ),
    _attr("steps", "LAMMPS steps run", "1"),
    _attr("settle_steps", "steps of the unloaded stage before the load (included in steps)", "1"),
    _attr(
        "front_steps",
        "step at which the bottom wall first carries the load within 1 %: the compaction front's"
        " arrival (thermo resolution; NaN if never); steps - front_steps is the approach to the stop",
        "1",
    ),
    _attr("wall_seconds", "wall time of the LAMMPS run", "s"),
    _attr("ke_per_particle", "final kinetic energy per particle", "K_rep d^2"),
    _attr("wall_residual", "|wall reaction - P Lx| / (P Lx) at the end", "1"),
    _attr("indenter_residual", "|grain reaction on indenter - P Lx| / (P Lx) at the end", "1"),
    _attr(
        "contact_force_residual", "largest contact-force residual on a grain (before the drag) / (P a)", "1"
    ),
    _attr("max_grain_speed", "largest grain speed at the end", "d per time unit"),
    _attr("y_indenter", "final indenter height above the wall", "d"),
    Observable(
        "mean_sigma_yy",
        "mean per-particle sigma_yy (tension positive)",
        "K_rep",
        "chains",
        lambda c: float(c.state["sigma_yy"].mean()),
    ),
    _attr(
        "stress_balance_residual",
        "|sum S_yy / (Lx h) + P| / P over grains and indenter (virial theorem)",
        "1",
    ),
    _attr("stress_recompute_residual", "max relative difference of sigma from the pair list vs LAMMPS", "1"),
    _attr("indenter_x_drift", "largest x displacement of an indenter particle", "d"),
    _attr("indenter_tilt", "spread of indenter particle heights", "d"),
    Observable(
        "grains_outside",
        "grains above the indenter or below the wall at the end",
        "1",
        "chains",
        lambda c: float(c.state.attrs["grains_above_indenter"] + c.state.attrs["grains_below_wall"]),
        on_failed=True,
    ),
    _attr("max_overlap", "largest pair overlap / smaller radius", "1"),
    Observable(
        "failed",
        "1 = the simulation failed (no state), 0 = it ran",
        "1",
        "chains",
        lambda c: float(c.failed),
        on_failed=True,
    ),
    Observable(
        "psi6",
        "mean hexatic order |psi_6| of interior grains (1 = triangular lattice)",
        "1",
        "rdf",
        lambda c: c.order[0],
    ),
    Observable(
        "psi6_global",
        "global hexatic order |<psi_6>|: modulus of the mean psi_6,i of interior grains "
        "(1 = triangular lattice, ~0 without a common orientation)",
        "1",
        "rdf",
        lambda c: c.order[1],
    ),
    Observable(
        "g_first_min",
        "g(r) at its first minimum: mean g over 1.2 <= r <= 1.45 d (0 in any triangular lattice)",
        "1",
        "rdf",
        lambda c: first_minimum(*c.rdf),
    ),
    Observable(
        "g_r",
        "radial distribution function of grain centres",
        "1",
        "rdf",
        lambda c: c.rdf[1],
        dims=("r",),
    ),
    Observable(
        "N_F_reading",
        "fraction of grains in force chains under each analysis-only reading (readings)",
        "1",
        "chains",
        _readings,
        dims=("reading",),
    ),
    Observable(
        "contact_number",
        "mean contact number of the non-rattler grains (rattlers, < 3 contacts, removed "
        "iteratively; wall and indenter contacts counted)",
        "1",
        "chains",
        lambda c: c.contacts[0],
        figure=True,
    ),
    Observable(
        "rattler_fraction",
        "fraction of grains removed as rattlers (fewer than 3 contacts, iteratively)",
        "1",
        "chains",
        lambda c: c.contacts[1],
    ),
)
BY_NAME = {o.name: o for o in OBSERVABLES}
#: The scalar observables (the dataset's per-case variables).
SCALARS = tuple(o.name for o in OBSERVABLES if not o.dims)


def of_step(step: str) -> tuple[Observable, ...]:
    """The observables ``step`` writes."""
    if step not in STEPS:
        raise ValueError(f"step = {step!r}: allowed are {list(STEPS)}")
    return tuple(o for o in OBSERVABLES if o.step == step)


def evaluate(step: str, case: Case) -> dict[str, object]:
    """The values of the observables of ``step`` for ``case`` (NaN, or NaN-filled arrays,
    where the case failed, except the ``on_failed`` ones)."""
    out: dict[str, object] = {}
    for o in of_step(step):
        if o.compute is None:
            raise ValueError(f"observable {o.name!r} is a state attribute: the extract step writes it")
        if case.failed and not o.on_failed:
            out[o.name] = _nan_like(o, case)
        else:
            out[o.name] = o.compute(case)
    return out


def _nan_like(o: Observable, case: Case) -> object:
    if o.dims == ("r",):
        return np.full(bin_centres(case.settings.r_max, case.settings.dr).size, NAN)
    if o.dims == ("reading",):
        return dict.fromkeys(reading_labels(), NAN)
    return NAN
