"""Whether two sweep datasets hold the same results, variable by variable.

    .venv/bin/forcechains same dataset BEFORE.nc AFTER.nc

Used to show that a refactor keeps every result: each variable of BEFORE must be in AFTER
with the same dimensions, coordinates and values (NaN equal to NaN, bit for bit otherwise);
variables only AFTER has are listed as new, not as differences. Timing variables (wall
seconds) differ between any two runs and are reported apart; so are the attributes that
differ (the provenance among them). A variable that differs is listed with its largest
difference. Exit status 1 if any result differs or is missing.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import xarray as xr

#: Variables that measure the run, not the physics: they differ between any two runs.
TIMING = ("wall_seconds",)


def same_values(a: xr.DataArray, b: xr.DataArray) -> bool:
    """Whether two variables have the same dimensions, coordinates and values (NaN = NaN)."""
    if a.dims != b.dims or not all(np.array_equal(a[d].values, b[d].values) for d in a.dims if d in a.coords):
        return False
    va, vb = a.values, b.values
    return va.shape == vb.shape and bool(
        np.array_equal(va, vb, equal_nan=va.dtype.kind == "f" and vb.dtype.kind == "f")
    )


def compare(before: xr.Dataset, after: xr.Dataset) -> dict[str, list[str]]:
    """{"same", "different", "missing", "new", "timing"}: variable names by outcome."""
    out: dict[str, list[str]] = {k: [] for k in ("same", "different", "missing", "new", "timing")}
    for name in before.data_vars:
        if name in TIMING:
            out["timing"].append(str(name))
        elif name not in after:
            out["missing"].append(str(name))
        else:
            out["same" if same_values(before[name], after[name]) else "different"].append(str(name))
    out["new"] = sorted(str(n) for n in after.data_vars if n not in before.data_vars)
    return out


def largest_difference(a: xr.DataArray, b: xr.DataArray) -> str:
    """The largest absolute difference of two numeric variables of one shape, else "?"."""
    x, y = a.values, b.values
    if x.shape != y.shape or x.dtype.kind not in "fiu" or y.dtype.kind not in "fiu":
        return "?"
    with np.errstate(invalid="ignore"):
        return f"{np.nanmax(np.abs(x.astype(float) - y.astype(float))):.3g}"


def attribute_changes(before: xr.Dataset, after: xr.Dataset) -> list[str]:
    """One line per dataset attribute whose value differs (or that one of them lacks)."""
    keys = sorted(set(before.attrs) | set(after.attrs))
    return [
        f"{k}: {before.attrs.get(k)!r} -> {after.attrs.get(k)!r}"
        for k in keys
        if before.attrs.get(k) != after.attrs.get(k)
    ]


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("before", type=Path, help="the dataset made before the change")
    p.add_argument("after", type=Path, help="the dataset made after it")


def main(args: argparse.Namespace) -> int:
    """Print the comparison of ``args.before`` and ``args.after``; 1 if a result differs."""
    with xr.open_dataset(args.before) as a, xr.open_dataset(args.after) as b:
        before, after = a.load(), b.load()
    result = compare(before, after)
    for key, names in result.items():
        print(f"{key} ({len(names)}): {', '.join(names) or '-'}")
    for name in result["different"]:
        print(f"  {name}: largest difference {largest_difference(before[name], after[name])}")
    for line in attribute_changes(before, after):
        print(f"attribute {line}")
    return 1 if result["different"] or result["missing"] else 0
