"""Whether two sweep datasets hold the same results, variable by variable.

    .venv/bin/python -m forcechains.study.same_dataset BEFORE.nc AFTER.nc

Used to show that a refactor keeps every result: each variable of BEFORE must be in AFTER
with the same dimensions, coordinates and values (NaN equal to NaN); variables only AFTER has
are listed as new, not as differences. Timing variables (wall seconds) and the provenance
attributes are expected to differ between runs and are reported apart. Exit status 1 if any
result differs or is missing.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np
import xarray as xr

#: Variables that measure the run, not the physics: they differ between any two runs.
TIMING = ("wall_seconds",)


def compare(before: xr.Dataset, after: xr.Dataset) -> dict[str, list[str]]:
    """{"same", "different", "missing", "new", "timing"}: variable names by outcome."""
    out: dict[str, list[str]] = {k: [] for k in ("same", "different", "missing", "new", "timing")}
    for name in before.data_vars:
        if name in TIMING:
            out["timing"].append(str(name))
        elif name not in after:
            out["missing"].append(str(name))
        else:
            a, b = before[name], after[name]
            same = a.dims == b.dims and all(
                np.array_equal(a[d].values, b[d].values) for d in a.dims if d in a.coords
            )
            if same:
                va, vb = a.values, b.values
                same = va.shape == vb.shape and bool(
                    np.array_equal(va, vb, equal_nan=va.dtype.kind == "f" and vb.dtype.kind == "f")
                )
            out["same" if same else "different"].append(str(name))
    out["new"] = sorted(str(n) for n in after.data_vars if n not in before.data_vars)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        prog="python -m forcechains.study.same_dataset", description=__doc__.splitlines()[0]
    )
    ap.add_argument("before")
    ap.add_argument("after")
    args = ap.parse_args(argv)
    with xr.open_dataset(args.before) as a, xr.open_dataset(args.after) as b:
        result = compare(a.load(), b.load())
    for key, names in result.items():
        print(f"{key} ({len(names)}): {', '.join(names) or '-'}")
    return 1 if result["different"] or result["missing"] else 0


if __name__ == "__main__":
    sys.exit(main())
