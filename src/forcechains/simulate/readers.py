"""Readers for what LAMMPS writes: custom per-atom dumps, local dumps, the run summary,
and thermo blocks of the log. Each raises :class:`ReadError` naming the file and what
is wrong, never returns a partial result."""

from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np
import pandas as pd


class ReadError(ValueError):
    """A LAMMPS output file is missing, truncated or malformed."""


def _read_dump(
    path: str | Path, count_item: str, columns_item: str, nan_ok: tuple[str, ...] = ()
) -> tuple[int, pd.DataFrame]:
    path = Path(path)
    if not path.exists():
        raise ReadError(f"{path}: file does not exist")
    lines = path.read_text().splitlines()
    try:
        step = int(lines[lines.index("ITEM: TIMESTEP") + 1])
        n = int(lines[lines.index(f"ITEM: {count_item}") + 1])
        header = next(k for k, ln in enumerate(lines) if ln.startswith(f"ITEM: {columns_item} "))
    except (ValueError, IndexError, StopIteration) as err:
        raise ReadError(f"{path}: not a LAMMPS dump with {count_item} and {columns_item} ({err})") from err
    names = lines[header].split()[2:]
    body = lines[header + 1 :]
    if len(body) != n:
        raise ReadError(f"{path}: header announces {n} rows but {len(body)} follow (truncated?)")
    if n == 0:
        return step, pd.DataFrame({c: np.array([], dtype=float) for c in names})
    try:
        table = pd.read_csv(
            io.StringIO("\n".join(body)),
            sep=r"\s+",
            header=None,
            names=names,
            dtype=str,
            keep_default_na=False,
        )
    except (pd.errors.ParserError, ValueError) as err:
        raise ReadError(f"{path}: unreadable rows ({err})") from err
    if table.shape != (n, len(names)):
        raise ReadError(f"{path}: expected {n} rows of {len(names)} columns, got {table.shape}")
    numeric = table.apply(pd.to_numeric, errors="coerce")
    values = numeric.to_numpy(dtype=float)
    bad = ~np.isfinite(values)
    # literal "nan"/"-nan" tolerated where the caller repairs it (a column the dump lacks is the
    # caller's to refuse, naming it)
    for col in (c for c in nan_ok if c in names):
        k = names.index(col)
        text = table[col].astype(str).str.strip().str.lower()
        bad[:, k] &= ~text.isin(["nan", "-nan", "+nan"]).to_numpy()
    if bad.any():
        row, col = np.argwhere(bad)[0]
        raise ReadError(f"{path}: non-finite or non-numeric value in row {row + 1}, column {names[col]!r}")
    return step, numeric


def read_atoms_table(path: str | Path) -> tuple[int, pd.DataFrame]:
    """Per-atom dump → (timestep, table with the dump's columns in its order, all floats)."""
    return _read_dump(path, "NUMBER OF ATOMS", "ATOMS")


def read_box(path: str | Path) -> tuple[list[str], np.ndarray]:
    """A dump's box: its boundary flags per dimension (``pp`` = periodic) and its bounds,
    shape (dims, 2), lo and hi (an orthogonal box; a triclinic one is refused)."""
    path = Path(path)
    lines = path.read_text().splitlines() if path.exists() else []
    head = next((k for k, ln in enumerate(lines) if ln.startswith("ITEM: BOX BOUNDS")), None)
    if head is None:
        raise ReadError(f"{path}: no 'ITEM: BOX BOUNDS' (not a LAMMPS dump?)")
    flags = lines[head].split()[3:]
    if any(f in ("xy", "xz", "yz") for f in flags):
        raise ReadError(f"{path}: a triclinic box ({lines[head]}); only orthogonal boxes are read")
    try:
        bounds = np.array([[float(v) for v in lines[head + 1 + k].split()[:2]] for k in range(len(flags))])
    except (ValueError, IndexError) as err:
        raise ReadError(f"{path}: unreadable box bounds after {lines[head]!r} ({err})") from err
    return flags, bounds


def read_atoms_dump(path: str | Path) -> tuple[int, pd.DataFrame]:
    """Per-atom dump → (timestep, table with the dump's columns, sorted by id)."""
    step, table = read_atoms_table(path)
    if "id" not in table:
        raise ReadError(f"{path}: no 'id' column")
    table["id"] = table["id"].astype(np.int64)
    table["type"] = table["type"].astype(np.int32)
    return step, table.sort_values("id").reset_index(drop=True)


def read_local_dump(path: str | Path, nan_ok: tuple[str, ...] = ()) -> tuple[int, pd.DataFrame]:
    """Local (pair) dump → (timestep, table with the dump's columns). Columns in
    ``nan_ok`` may hold NaN (every other non-finite value is refused)."""
    return _read_dump(path, "NUMBER OF ENTRIES", "ENTRIES", nan_ok)


#: The compression input's dump columns (templates/compress.lmp.j2) as LAMMPS names them,
#: and the names they go by from the reader on. S_* are per-atom virial stress x area
#: (LAMMPS ``stress/atom``, tension positive); pair ``force`` is signed, repulsion positive.
ATOM_COLUMNS = {
    "id": "id",
    "type": "type",
    "v_radius": "radius",
    "x": "x",
    "y": "y",
    "c_st[1]": "S_xx",
    "c_st[2]": "S_yy",
    "c_st[4]": "S_xy",
}
PAIR_COLUMNS = {
    "c_pa[1]": "i",
    "c_pa[2]": "j",
    "c_pa[3]": "type_i",
    "c_pa[4]": "type_j",
    "c_pl[1]": "distance",
    "c_pl[2]": "force",
}


def _named(path: str | Path, table: pd.DataFrame, columns: dict[str, str]) -> pd.DataFrame:
    if missing := sorted(set(columns) - set(table.columns)):
        raise ReadError(f"{path}: missing columns {missing}")
    return table[list(columns)].rename(columns=columns)


def read_atoms(path: str | Path) -> tuple[int, pd.DataFrame]:
    """The compression's per-atom dump → (timestep, table with ``ATOM_COLUMNS``' names)."""
    step, table = read_atoms_dump(path)
    return step, _named(path, table, ATOM_COLUMNS)


def read_pairs(path: str | Path) -> tuple[int, pd.DataFrame]:
    """The compression's pair dump → (timestep, table with ``PAIR_COLUMNS``' names). The
    force may be NaN (``state.repair_pair_forces``); ids and types are integers."""
    step, table = read_local_dump(path, nan_ok=("c_pl[2]",))
    table = _named(path, table, PAIR_COLUMNS)
    for c in ("i", "j", "type_i", "type_j"):
        table[c] = table[c].astype(np.int64)
    return step, table


SUMMARY_KEYS = (
    "steps",
    "ke_per_particle",
    "wall_reaction",
    "indenter_reaction",
    "indenter_load",
    "y_indenter",
    "wall_residual",
    "indenter_residual",
    "done",
)


def read_summary(path: str | Path) -> dict:
    """The JSON line the LAMMPS input prints after the run."""
    path = Path(path)
    try:
        summary = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as err:
        raise ReadError(f"{path}: not a readable run summary ({err})") from err
    missing = [k for k in SUMMARY_KEYS if k not in summary]
    if missing:
        raise ReadError(f"{path}: run summary lacks {missing}")
    return summary


#: The bottom wall carries the load "within" this (|wall - P Lx| / P Lx) when the compaction
#: front has arrived: the end of the compaction phase (issue 26).
FRONT_TOL = 0.01


def front_step(thermo: pd.DataFrame, after: int = 0, resumed_from: int = 0) -> float:
    """The compaction front's arrival: the first thermo step past ``after`` (the unloaded
    stage's steps) at which the bottom wall carries the load within ``FRONT_TOL``, to the
    thermo resolution. NaN when it never did, or when a run resumed from step
    ``resumed_from`` > 0 had it already at its first line (the arrival predates the log)."""
    loaded = thermo[thermo["Step"] > after]
    hit = loaded[loaded["v_wall_res"] < FRONT_TOL]
    if hit.empty or (resumed_from > 0 and hit.index[0] == loaded.index[0]):
        return float("nan")  # pragma: no mutate: nan
    return float(hit["Step"].iloc[0])


def read_thermo(path: str | Path) -> pd.DataFrame:
    """All thermo blocks of a LAMMPS log, concatenated (duplicate steps dropped)."""
    path = Path(path)
    lines = path.read_text().splitlines()
    blocks, k = [], 0
    while k < len(lines):
        if lines[k].split()[:1] == ["Step"]:
            names = lines[k].split()
            rows = []
            k += 1
            while k < len(lines) and not lines[k].startswith("Loop time"):
                parts = lines[k].split()
                if len(parts) == len(names):
                    try:
                        rows.append([float(p) for p in parts])
                    except ValueError:
                        break
                k += 1
            blocks.append(pd.DataFrame(rows, columns=names))
        k += 1
    if not blocks:
        raise ReadError(f"{path}: no thermo output found")
    return pd.concat(blocks).drop_duplicates("Step", keep="last").reset_index(drop=True)
