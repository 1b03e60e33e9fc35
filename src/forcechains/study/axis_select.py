"""Reading a dataset along its extra axes (``forcechains.config.axes``): which dimensions
are extra axes, and the dataset at each one's default, as the claims and the paper's
figures read it."""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
import xarray as xr


def extra_dims(ds: xr.Dataset) -> list[str]:
    """The dataset's extra-axis dimensions (coordinates with a ``config_key``)."""
    return [d for d in ds.dims if d in ds.coords and "config_key" in ds[d].attrs]


def is_numeric(coord: xr.DataArray) -> bool:
    """Whether an axis' values are numbers (a choice or a named set: text)."""
    return np.issubdtype(coord.dtype, np.number)


def at_default(ds: xr.Dataset, keep: Iterable[str] = ()) -> xr.Dataset:
    """``ds`` at the default of each extra axis but those in ``keep`` (the value nearest it
    where the sweep lacks a number, the first value where it lacks a choice), the selection
    noted in ``attrs["axes_selected"]``; ``ds`` itself without any."""
    notes = []
    for dim in [d for d in extra_dims(ds) if d not in keep]:
        coord = ds[dim]
        if is_numeric(coord):
            default = float(coord.attrs["default"])
            vals = coord.values.astype(float)
            pick = vals[int(np.argmin(np.abs(vals - default)))]
            near = f" (nearest the default {default:g})"
            notes.append(f"{dim} = {pick:g}" + (" (the default)" if pick == default else near))
        else:
            default = str(coord.attrs["default"])
            vals = [str(v) for v in coord.values]
            pick = default if default in vals else vals[0]
            notes.append(
                f"{dim} = {pick}"
                + (
                    " (the default)"
                    if pick == default
                    else f" (the first; the default {default} was not run)"
                )
            )
        ds = ds.sel({dim: pick}, drop=True)
    if notes:
        ds.attrs["axes_selected"] = "; ".join(notes)
    return ds
