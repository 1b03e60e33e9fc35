"""Compare two sweep datasets (results/forcechains.nc) variable by variable, bitwise: the
check that a change of code structure left every result as it was.

    .venv/bin/python benchmarks/compare_datasets.py OLD.nc NEW.nc

Prints each data variable as identical or with its largest difference; timings
(wall_seconds) differ between any two runs and are listed apart. Exit 1 if any other
variable differs.
"""

from __future__ import annotations

import sys

import numpy as np
import xarray as xr

TIMINGS = ("wall_seconds",)


def main(old: str, new: str) -> int:
    with xr.open_dataset(old) as a, xr.open_dataset(new) as b:
        only = sorted(set(a.data_vars) ^ set(b.data_vars))
        differ = []
        for v in sorted(set(a.data_vars) & set(b.data_vars)):
            x, y = a[v].values, b[v].values
            numeric = x.dtype.kind in "fiu" and y.dtype.kind in "fiu"
            same = x.shape == y.shape and (
                np.array_equal(x, y, equal_nan=True) if numeric else np.array_equal(x, y)
            )
            if same:
                print(f"identical  {v}")
                continue
            gap = (
                np.nanmax(np.abs(x.astype(float) - y.astype(float)))
                if numeric and x.shape == y.shape
                else "?"
            )
            print(f"{'timing' if v in TIMINGS else 'DIFFERS'}     {v}  (largest difference {gap})")
            if v not in TIMINGS:
                differ.append(v)
        for k in sorted(set(a.attrs) | set(b.attrs)):
            if a.attrs.get(k) != b.attrs.get(k):
                print(f"attribute  {k}: {a.attrs.get(k)!r} -> {b.attrs.get(k)!r}")
    if only:
        print(f"in one dataset only: {only}")
    return 1 if differ or only else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
