"""A packing read from any pair of LAMMPS dumps, for the force-chain analysis
(``forcechains chains``): one per-atom dump (``ITEM: ATOMS`` names the columns) and one
local dump of pairs (``compute pair/local``).

The result has the variables and the ``Lx`` attribute of a ``state.nc`` (``state.VARIABLES``),
so the chains of every definition are computed by the same code as the pipeline's. Columns
are found by name; the defaults are the pipeline's own (``readers.ATOM_COLUMNS``,
``PAIR_COLUMNS``). Units and signs as LAMMPS prints them:

- the stress columns are the per-atom virial of ``compute stress/atom`` (stress x area in
  2D, tension positive), divided here by the disc area pi R^2 as the pipeline does;
  ``stress="stress"`` takes them as stresses already;
- the pair force is signed, repulsion positive (``compute pair/local ... force``);
- x is periodic when the box says so (``pp``), with Lx = xhi - xlo; otherwise no image is
  taken (Lx = ``NON_PERIODIC``, larger than any separation); a box periodic in y too gets
  the attribute Ly = yhi - ylo (the Peters chains' branch vectors take its image).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from ..simulate.readers import (
    ATOM_COLUMNS,
    PAIR_COLUMNS,
    ReadError,
    read_atoms_table,
    read_box,
    read_local_dump,
)

#: The column options (``forcechains chains --id ...``) and the pipeline's dump name of each.
_ATOM_NAMES = {v: k for k, v in ATOM_COLUMNS.items()}
_PAIR_NAMES = {v: k for k, v in PAIR_COLUMNS.items()}
ATOM_OPTIONS = {
    "id": _ATOM_NAMES["id"],
    "type": _ATOM_NAMES["type"],
    "x": _ATOM_NAMES["x"],
    "y": _ATOM_NAMES["y"],
    "radius": _ATOM_NAMES["radius"],
    "sxx": _ATOM_NAMES["S_xx"],
    "syy": _ATOM_NAMES["S_yy"],
    "sxy": _ATOM_NAMES["S_xy"],
}
PAIR_OPTIONS = {"pair_i": _PAIR_NAMES["i"], "pair_j": _PAIR_NAMES["j"], "force": _PAIR_NAMES["force"]}
#: What the stress columns hold.
STRESS_KINDS = ("virial", "stress")
#: Lx of a box that is not periodic in x: minimum_image then leaves every separation as it is.
NON_PERIODIC = float(np.finfo(float).max)


def _columns(path: Path, table, options: dict[str, str], columns: dict[str, str]) -> dict[str, np.ndarray]:
    """The named columns of a dump table, by option; refuses a missing one by its option."""
    out = {}
    for option in options:
        name = columns.get(option, options[option])
        if name not in table.columns:
            flag = "--" + option.replace("_", "-")
            raise ReadError(f"{path}: no column {name!r} ({flag}); the columns found: {list(table.columns)}")
        out[option] = table[name].to_numpy()
    return out


def _read(atoms: Path, pairs: Path, columns: dict[str, str]) -> tuple[int, dict, dict, list, np.ndarray]:
    """(timestep, atom columns, pair columns, box flags, box bounds) of the two dumps."""
    step, table = read_atoms_table(atoms)
    a = _columns(atoms, table, ATOM_OPTIONS, columns)
    flags, bounds = read_box(atoms)
    step_p, ptable = read_local_dump(pairs)
    if step_p != step:
        raise ReadError(f"{pairs}: timestep {step_p} differs from {atoms} ({step})")
    return step, a, _columns(pairs, ptable, PAIR_OPTIONS, columns), flags, bounds


def _check_ids(atoms: Path, pairs: Path, ids: np.ndarray, pi: np.ndarray, pj: np.ndarray) -> None:
    """Refuse repeated atom ids and a pair naming an id the atoms dump lacks."""
    if np.unique(ids).size != ids.size:
        raise ReadError(f"{atoms}: atom ids repeat (more than one snapshot in the file?)")
    unknown = ~np.isin(pi, ids) | ~np.isin(pj, ids)
    if unknown.any():
        row = int(np.flatnonzero(unknown)[0])
        missing = pi[row] if not np.isin(pi[row], ids) else pj[row]
        raise ReadError(f"{pairs}: pair row {row + 1} names atom id {missing}, which is not in {atoms}")


def _grain_rows(
    atoms: Path, ids: np.ndarray, types: np.ndarray, radius: np.ndarray, exclude: tuple
) -> np.ndarray:
    """Rows of the grains (types not in ``exclude``) in the order of their ids; refuses none
    left and a grain without a positive radius (a wall or indenter atom not excluded)."""
    rows = np.flatnonzero(~np.isin(types, exclude))
    if not rows.size:
        raise ReadError(f"{atoms}: no grain left once types {list(exclude)} are excluded")
    rows = rows[np.argsort(ids[rows], kind="stable")]  # pragma: no mutate: order
    if not (radius[rows] > 0).all():
        bad = rows[np.flatnonzero(~(radius[rows] > 0))[0]]
        raise ReadError(
            f"{atoms}: atom id {ids[bad]} has radius {radius[bad]:g}, not a grain: exclude its type "
            "(--exclude-types; the pipeline's indenter is type 3)"
        )
    return rows


def packing_from_dumps(
    atoms: str | Path,
    pairs: str | Path,
    *,
    columns: dict[str, str] | None = None,
    exclude_types: tuple[int, ...] = (),
    stress: str = "virial",
) -> xr.Dataset:
    """The grains and grain pairs of two LAMMPS dumps as a state-like dataset.

    Parameters
    ----------
    atoms, pairs
        The per-atom dump and the local dump of pairs (one snapshot each).
    columns
        Column names by option (``ATOM_OPTIONS``, ``PAIR_OPTIONS``); absent ones take the default.
    exclude_types
        Atom types that are not grains (walls, an indenter): they and their pairs are left out.
    stress
        ``virial`` (stress x area, divided by pi R^2) or ``stress`` (used as is).
    """
    if stress not in STRESS_KINDS:
        raise ValueError(f"stress = {stress!r}: allowed are {list(STRESS_KINDS)}")
    atoms, pairs = Path(atoms), Path(pairs)
    step, a, p, flags, bounds = _read(atoms, pairs, columns or {})
    ids, types = a["id"].astype(np.int64), a["type"].astype(np.int64)  # pragma: no mutate: dtype
    pi, pj = p["pair_i"].astype(np.int64), p["pair_j"].astype(np.int64)
    _check_ids(atoms, pairs, ids, pi, pj)
    g = _grain_rows(atoms, ids, types, a["radius"], tuple(exclude_types))
    keep = np.isin(pi, ids[g]) & np.isin(pj, ids[g])
    radius = a["radius"][g]
    area = np.pi * radius**2 if stress == "virial" else np.ones_like(radius)
    periodic = flags[0] == "pp"
    period_y = {"Ly": float(bounds[1, 1] - bounds[1, 0])} if flags[1] == "pp" else {}
    ds = xr.Dataset(
        {
            "id": ("particle", ids[g]),
            "type": ("particle", types[g].astype(np.int32)),
            "radius": ("particle", radius),
            "x": ("particle", a["x"][g]),
            "y": ("particle", a["y"][g]),
            **{f"sigma_{k[1:]}": ("particle", a[k][g] / area) for k in ("sxx", "syy", "sxy")},
            "pair_i": ("pair", pi[keep]),
            "pair_j": ("pair", pj[keep]),
            "force": ("pair", p["force"][keep]),
        }
    )
    ds.attrs.update(
        Lx=float(bounds[0, 1] - bounds[0, 0]) if periodic else NON_PERIODIC,
        periodic_x=int(periodic),
        timestep=int(step),
        atoms=str(atoms),
        pairs=str(pairs),
        **period_y,
    )
    return ds
