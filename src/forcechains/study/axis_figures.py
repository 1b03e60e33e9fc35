"""N_F against an extra axis of a sweep (``forcechains.config.axes``): figure ``fig_nf_vs_<name>``.

One curve per (D_size, D_cohesion) of the dataset, the mean over converged seeds with a
95 % t-interval (``claim_statistics.t_interval``), every other extra axis at its default; the x axis
is labelled with the axis' config key and units (its coordinate's attributes) and drawn
logarithmic where its positive values span more than a factor 10.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import seaborn as sns  # noqa: E402
import xarray as xr  # noqa: E402

from . import look  # noqa: E402
from .axis_select import at_default, extra_dims, is_numeric  # noqa: E402
from .claim_statistics import t_interval  # noqa: E402


def load_at_default(path) -> xr.Dataset:
    """A dataset file at each extra axis' default (``axis_select.at_default``), as the paper's
    figures read it."""
    with xr.open_dataset(path) as ds:
        return at_default(ds.load())


def nf_vs_axis(ds: xr.Dataset, axis: str) -> plt.Figure:
    """N_F against the extra axis ``axis`` (a dimension of ``ds``)."""
    if axis not in extra_dims(ds):
        raise ValueError(f"figure N_F against {axis!r}: the dataset's extra axes are {extra_dims(ds)}")
    coord = ds[axis]
    # the other extra axes at their defaults (as the claims read them)
    sub = at_default(ds[["N_F", "converged"]], keep=(axis,))
    df = sub.to_dataframe().reset_index()
    df = df[df["converged"] >= 0]
    good = df[df["converged"] == 1].copy()
    # pragma: no mutate start, strict
    good["group"] = [
        f"D_size {a:g}, D_coh {b:g}" for a, b in zip(good["D_size"], good["D_cohesion"], strict=True)
    ]
    # pragma: no mutate end
    numeric = is_numeric(coord)
    # a named value (a choice, a variant) sits at its position in the listed order
    where = (lambda v: v) if numeric else {str(v): i for i, v in enumerate(coord.values)}.get
    for frame in (df, good):
        frame["x"] = [where(v) for v in frame[axis]]
    fig, ax = plt.subplots(**look.WIDE_PANEL)
    sns.lineplot(data=good, x="x", y="N_F", hue="group", marker="o", errorbar=t_interval, ax=ax)
    bad = df[df["converged"] == 0]
    if len(bad):
        ax.scatter(
            bad["x"], bad["N_F"], marker="x", color="red", **look.MARK, label="not converged (excluded)"
        )
    positive = coord.values[coord.values > 0].astype(float) if numeric else np.array([])
    if positive.size and positive.max() / positive.min() > 10:
        ax.set_xscale("log")
    ticks = coord.values if numeric else range(coord.size)
    ax.set_xticks(list(ticks), [f"{v:g}" if numeric else str(v) for v in coord.values])
    ax.minorticks_off()
    units = coord.attrs.get("units", "")
    ax.set_xlabel(f"{coord.attrs.get('config_key', axis)} [{units}]" if units else axis)
    ax.set_ylabel(r"$N_F$ (fraction of grains in force chains)")
    n = ds.sizes["seed"]
    note = f"{n} seed{'s' if n > 1 else ''}" + (": mean and 95 % t-interval" if n > 1 else "")
    default = coord.attrs.get("default")
    extra = f"; default {default:g}" if numeric else f"; default {default}"
    ax.set_title(f"N_F against {axis} ({note}{extra})", **look.TITLE)
    ax.legend(**look.SMALL)
    fig.tight_layout()
    return fig


def observable_vs_disorder(ds: xr.Dataset, name: str) -> plt.Figure:
    """A per-case observable (``observables``, one with ``figure`` set) against D_size, one
    curve per D_cohesion: the mean over converged seeds with a 95 % t-interval."""
    if name not in ds:
        raise ValueError(f"figure {name} against D_size: the dataset has no variable {name!r}")
    df = at_default(ds[[name, "converged"]]).to_dataframe().reset_index()
    good = df[df["converged"] == 1].copy()
    good["D_cohesion"] = [f"D_coh {v:g}" for v in good["D_cohesion"]]
    fig, ax = plt.subplots(**look.WIDE_PANEL)
    sns.lineplot(data=good, x="D_size", y=name, hue="D_cohesion", marker="o", errorbar=t_interval, ax=ax)
    positive = ds["D_size"].values[ds["D_size"].values > 0]
    if positive.size > 1 and positive.max() / positive.min() > 10:
        ax.set_xscale("symlog", linthresh=float(positive.min()))
    units = ds[name].attrs.get("units", "")
    ax.set_ylabel(f"{name} [{units}]" if units else name)
    ax.set_xlabel("D_size (size disorder)")
    n = ds.sizes["seed"]
    title = str(ds[name].attrs.get("description", name)).split(" (")[0]
    ax.set_title(f"{title} ({n} seed{'s' if n > 1 else ''})", **look.SMALL_TITLE)
    ax.legend(**look.SMALL)
    fig.tight_layout()
    return fig
