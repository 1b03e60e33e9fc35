"""What the figures against one axis show (forcechains.study.axis_figures): N_F against an
extra axis and an observable against D_size, each curve marked "o" and banded by its seeds'
t-interval (``claim_statistics.t_interval``); a log (or symlog) x axis exactly when the positive
values span more than a factor 10 (and, against D_size, when there are two or more); the axis
named by its config key and units or by its bare name; titles that say "1 seed" or "n seeds:
mean and 95 % t-interval"; an unconverged case a red "x" cross; a named value at its place."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402
from matplotlib.colors import to_rgba  # noqa: E402
from matplotlib.markers import MarkerStyle  # noqa: E402

from forcechains.study.axis_figures import nf_vs_axis, observable_vs_disorder  # noqa: E402
from forcechains.study.claim_statistics import t_interval  # noqa: E402
from tests.test_dataset_figures import sweep  # noqa: E402
from tests.test_figure_content import band_at, bands, curves  # noqa: E402

NF_LABEL = r"$N_F$ (fraction of grains in force chains)"


def axis_sweep(values, attrs, n_seeds=3) -> xr.Dataset:
    """N_F at random over D_size 0.1 and 1 (no cohesion) and the extra axis ``load`` at
    ``values`` (its coordinate's ``attrs``), every case converged."""
    dims = ("D_size", "D_cohesion", "load", "seed")
    shape = (2, 1, len(values), n_seeds)
    ds = xr.Dataset(
        {
            "N_F": (dims, np.random.default_rng(11).uniform(0.2, 0.5, shape)),
            "converged": (dims, np.ones(shape, int)),
        },
        coords={"D_size": [0.1, 1.0], "D_cohesion": [0.0], "load": values, "seed": np.arange(1, n_seeds + 1)},
    )
    ds["load"].attrs = attrs
    return ds


LOAD = {"config_key": "physics.load", "default": 2.0}


@pytest.mark.parametrize(
    ("values", "scale"),
    [([0.0, 1.0, 10.0], "linear"), ([0.0, 1.0, 10.5], "log"), ([1.0, 2.0, 4.0], "linear")],
)
def test_an_axis_is_logarithmic_only_when_its_positive_values_span_over_ten(values, scale):
    """Log x exactly when the positive values span more than 10x: 1 to 10 (0 is not positive)
    stays linear, 1 to 10.5 is log, 1 to 4 linear. A reader reads the spacing of the points as
    their ratio only on a log axis."""
    fig = nf_vs_axis(axis_sweep(values, {**LOAD, "units": "force / d"}), "load")
    assert fig.axes[0].get_xscale() == scale
    plt.close(fig)


@pytest.mark.parametrize(("n_seeds", "note"), [(1, "1 seed"), (2, "2 seeds: mean and 95 % t-interval")])
def test_an_axis_without_units_is_named_bare_and_the_title_counts_the_seeds(n_seeds, note):
    """An axis without units is labelled by its bare name ("load", no "[...]"); the title says
    "1 seed" with no interval for one seed, "2 seeds: mean and 95 % t-interval" for two; the
    y label is N_F as the fraction of grains in chains."""
    fig = nf_vs_axis(axis_sweep([1.0, 2.0, 4.0], LOAD, n_seeds), "load")
    ax = fig.axes[0]
    assert ax.get_xlabel() == "load"
    assert ax.get_ylabel() == NF_LABEL
    assert ax.get_title() == f"N_F against load ({note}; default 2)"
    plt.close(fig)


def test_an_unconverged_case_on_an_axis_is_a_red_x_cross():
    """A case that did not converge is drawn as matplotlib's thin "x" (not the filled "X", nor
    the curves' dots) in red at its value, so it reads as excluded from the mean."""
    ds = axis_sweep([1.0, 2.0, 4.0], LOAD)
    ds["converged"].loc[{"D_size": 1.0, "load": 4.0, "seed": 2}] = 0
    fig = nf_vs_axis(ds, "load")
    (cross,) = [c for c in fig.axes[0].collections if c.get_label() == "not converged (excluded)"]
    x = MarkerStyle("x")
    np.testing.assert_array_equal(
        cross.get_paths()[0].vertices, x.get_path().transformed(x.get_transform()).vertices
    )
    assert tuple(cross.get_facecolor()[0]) == pytest.approx(to_rgba("red"))
    assert tuple(cross.get_edgecolor()[0]) == pytest.approx(to_rgba("red"))
    assert cross.get_offsets().tolist() == [
        [4.0, float(ds["N_F"].sel(D_size=1.0, D_cohesion=0.0, load=4.0, seed=2))]
    ]
    plt.close(fig)


def test_a_named_axis_puts_each_value_at_its_place_in_the_listed_order():
    """An axis of named values (an indenter's shape) puts the i-th listed value at x = i, its
    tick named by it, in the listed order (not sorted, nor in the order the converged cases
    come): plate, cone, ball at 0, 1, 2 even where no seed of plate converged (D_size 0.1, its
    crosses at 0), so a reader finds each value at one place on every curve."""
    attrs = {"config_key": "physics.indenter", "default": "plate"}
    ds = axis_sweep(np.array(["plate", "cone", "ball"], dtype=object), attrs)
    ds["converged"].loc[{"D_size": 0.1, "load": "plate"}] = 0
    fig = nf_vs_axis(ds, "load")
    ax = fig.axes[0]
    assert [ln.get_xdata().tolist() for ln in curves(ax)] == [[1, 2], [0, 1, 2]]
    (crosses,) = [c for c in ax.collections if c.get_label() == "not converged (excluded)"]
    assert crosses.get_offsets()[:, 0].tolist() == [0, 0, 0]
    assert [t.get_text() for t in ax.get_xticklabels()] == ["plate", "cone", "ball"]
    assert ax.get_title() == "N_F against load (3 seeds: mean and 95 % t-interval; default plate)"
    plt.close(fig)


def test_an_observable_is_marked_and_banded_by_its_seeds_t_interval():
    """Against D_size, each cohesion's curve is marked "o" at every D_size and its band there is
    the t-interval of that case's converged seeds: the spread a reader weighs a difference by."""
    ds = sweep([0.0, 0.1, 1.0], [0.0, 0.5])
    ds["converged"].loc[{"D_size": 0.1, "D_cohesion": 0.5, "seed": 1}] = 0
    fig = observable_vs_disorder(ds, "psi6")
    ax = fig.axes[0]
    assert len(curves(ax)) == len(bands(ax)) == 2
    for line, band, c in zip(curves(ax), bands(ax), (0.0, 0.5), strict=True):
        assert line.get_marker() == "o"
        for s in (0.0, 0.1, 1.0):
            sub = ds.sel(D_size=s, D_cohesion=c)
            good = sub["psi6"].values[sub["converged"].values == 1]
            assert band_at(band, s) == pytest.approx(t_interval(good), rel=1e-12)
    plt.close(fig)


@pytest.mark.parametrize(
    ("sizes", "scale"),
    [([0.0, 0.5, 1.0], "linear"), ([0.0, 0.1, 1.0], "linear"), ([0.0, 0.1, 1.05], "symlog")],
)
def test_an_observable_is_symlog_only_when_two_or_more_positive_sizes_span_over_ten(sizes, scale):
    """Symlog x (linear up to the smallest positive D_size) only when the positive sizes span
    more than 10x: 0.5 to 1 and 0.1 to 1 (exactly 10) stay linear, 0.1 to 1.05 is symlog."""
    fig = observable_vs_disorder(sweep(sizes, [0.0]), "psi6")
    ax = fig.axes[0]
    assert ax.get_xscale() == scale
    if scale == "symlog":
        assert ax.xaxis.get_transform().linthresh == sizes[1]
    plt.close(fig)


def test_an_observable_without_a_description_is_titled_by_its_name_and_one_seed():
    """With no description the title is the variable's name, and one seed is "1 seed"."""
    fig = observable_vs_disorder(sweep([0.0, 1.0], [0.0], n_seeds=1), "psi6")
    assert fig.axes[0].get_title() == "psi6 (1 seed)"
    plt.close(fig)
