"""The paper's figures from the dataset (forcechains.study.dataset_figures, axis_figures): each
curve is the mean of the converged seeds, its band their 95 % t-interval, a case that did not
converge is a red mark left out of the mean, and the axes name what they show. Checked on small
hand-made datasets against numpy's mean and ``claim_statistics.t_interval``."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

from forcechains.model.contact import distances, force  # noqa: E402
from forcechains.model.params import radii  # noqa: E402
from forcechains.study import dataset_figures as dfig  # noqa: E402
from forcechains.study import definition_figures as defs  # noqa: E402
from forcechains.study.axis_figures import nf_vs_axis, observable_vs_disorder  # noqa: E402
from forcechains.study.claim_statistics import t_interval  # noqa: E402

DIMS = ("D_size", "D_cohesion", "seed")


def sweep(sizes, cohesions, n_seeds=3, seed=0) -> xr.Dataset:
    """N_F, psi6, psi6_global and g(r) of every case drawn at random, every case converged."""
    rng = np.random.default_rng(seed)
    shape = (len(sizes), len(cohesions), n_seeds)
    r = np.arange(0.05, 3.0, 0.1)
    return xr.Dataset(
        {
            "N_F": (DIMS, rng.uniform(0.2, 0.5, shape)),
            "psi6": (DIMS, rng.uniform(0.6, 1.0, shape)),
            "psi6_global": (DIMS, rng.uniform(0.0, 1.0, shape)),
            "converged": (DIMS, np.ones(shape, int)),
            "g_r": ((*DIMS, "r"), rng.uniform(0.0, 3.0, (*shape, r.size))),
        },
        coords={"D_size": sizes, "D_cohesion": cohesions, "seed": np.arange(1, n_seeds + 1), "r": r},
    )


def mean_of_converged(ds, var="N_F", **at):
    sub = ds.sel(**at)
    return float(sub[var].where(sub["converged"] == 1).mean("seed"))


def labelled(ax, label):
    """The scatter collections of ``ax`` with ``label``: their offsets."""
    return [c.get_offsets().tolist() for c in ax.collections if c.get_label() == label]


def band_at(ax, x):
    """(lowest, highest) y of the filled band at ``x`` (seaborn's errorbar band)."""
    bands = [c for c in ax.collections if isinstance(c, PolyCollection)]
    ys = [v[1] for c in bands for v in c.get_paths()[0].vertices if v[0] == x]
    return min(ys), max(ys)


def test_nf_against_disorder_is_the_mean_of_converged_cohesionless_seeds_with_their_t_interval():
    """Fig. 4.1: one point per D_size at D_cohesion 0, the mean N_F of its converged seeds, the band
    their t-interval; a case that ran and did not converge is a red cross at its value, one that
    failed (no value) a triangle at 0; cohesive cases do not enter; the axis is symlog from -0.001."""
    ds = sweep([0.0, 0.05, 1.0], [0.0, 0.5])
    ds["converged"].loc[{"D_size": 1.0, "D_cohesion": 0.0, "seed": 3}] = 0
    ds["N_F"].loc[{"D_size": 1.0, "D_cohesion": 0.0, "seed": 3}] = 0.9
    ds["converged"].loc[{"D_size": 0.05, "D_cohesion": 0.0, "seed": 2}] = 0
    ds["N_F"].loc[{"D_size": 0.05, "D_cohesion": 0.0, "seed": 2}] = np.nan
    ds["N_F"].loc[{"D_cohesion": 0.5}] = 10.0
    fig = dfig.nf_vs_disorder(ds)
    ax = fig.axes[0]
    (line,) = ax.lines[:1]
    assert line.get_label() == "converged"
    assert line.get_xdata().tolist() == [0.0, 0.05, 1.0]
    expected = [mean_of_converged(ds, D_size=s, D_cohesion=0.0) for s in (0.0, 0.05, 1.0)]
    np.testing.assert_allclose(line.get_ydata(), expected, rtol=1e-12)
    for s in (0.0, 0.05, 1.0):
        sub = ds.sel(D_size=s, D_cohesion=0.0)
        good = sub["N_F"].values[sub["converged"].values == 1]
        assert band_at(ax, s) == pytest.approx(t_interval(good), rel=1e-12)
    assert labelled(ax, "not converged (excluded)") == [[[1.0, 0.9]]]
    assert labelled(ax, "failed: no result (see dataset)") == [[[0.05, 0.0]]]
    assert ax.get_xscale() == "symlog" and ax.get_xlim()[0] == -0.001
    assert ax.get_xlabel().startswith(r"$D_\mathrm{size}$") and ax.get_ylabel().startswith("$N_F$")
    assert ax.get_title() == r"$D_\mathrm{cohesion} = 0$; 3 seeds: mean and 95 % t-interval"
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "converged",
        "not converged (excluded)",
        "failed: no result (see dataset)",
    ]
    plt.close(fig)


def test_one_seed_is_named_without_an_interval():
    """With one seed the title says "1 seed" and claims no interval."""
    fig = dfig.nf_vs_disorder(sweep([0.0, 1.0], [0.0], n_seeds=1))
    assert fig.axes[0].get_title() == r"$D_\mathrm{cohesion} = 0$; 1 seed"
    plt.close(fig)


@pytest.mark.parametrize(
    ("cohesions", "scale"), [([0.0, 0.001, 0.1, 1.0], "symlog"), ([0.0, 0.5, 1.0], "linear")]
)
def test_nf_against_cohesion_draws_one_curve_per_chosen_size(cohesions, scale):
    """Fig. 4.3: one curve per chosen D_size (the others left out), each the mean over converged
    seeds at every D_cohesion; the axis is symlog (linear up to the smallest nonzero value, to
    1.3 x the largest) when the nonzero values span more than 30x, linear otherwise."""
    ds = sweep([0.0, 0.1, 1.0], cohesions)
    ds["converged"].loc[{"D_size": 0.1, "D_cohesion": cohesions[1], "seed": 1}] = 0
    fig = dfig.nf_vs_cohesion(ds, [0.1, 1.0])
    ax = fig.axes[0]
    legend = ax.get_legend()
    assert legend.get_title().get_text() == r"$D_\mathrm{size}$"
    assert [t.get_text() for t in legend.get_texts()][:2] == ["0.1", "1"]
    curves = [ln for ln in ax.lines if len(ln.get_xdata())]  # not the legend's proxies
    for line, s in zip(curves, (0.1, 1.0), strict=True):
        assert line.get_xdata().tolist() == cohesions
        expected = [mean_of_converged(ds, D_size=s, D_cohesion=c) for c in cohesions]
        np.testing.assert_allclose(line.get_ydata(), expected, rtol=1e-12)
    bad = float(ds["N_F"].sel(D_size=0.1, D_cohesion=cohesions[1], seed=1))
    assert labelled(ax, "not converged (excluded)") == [[[cohesions[1], bad]]]
    assert ax.get_xscale() == scale
    if scale == "symlog":
        assert ax.xaxis.get_transform().linthresh == 0.001
        assert ax.get_xlim() == pytest.approx((0.0, 1.3))
    assert ax.get_xlabel() == r"$D_\mathrm{cohesion} = K_\mathrm{att}/K_\mathrm{rep}$"
    assert ax.get_ylabel() == "$N_F$" and ax.get_title() == "3 seeds: mean and 95 % t-interval"
    plt.close(fig)


def test_rdf_panels_are_the_mean_g_of_converged_seeds_against_r_over_the_largest_diameter():
    """Fig. 4.2: one panel per D_size (two columns, the spare panel hidden), g(r) of the
    cohesionless converged seeds averaged, r in units of the largest diameter 2 R_A; the hex
    lattice's peaks dotted; a panel with no converged case says so; the title counts the seeds
    and the excluded; the lowest panel of each column carries the x label."""
    ds = sweep([0.0, 0.1, 1.0], [0.0, 0.5])
    ds["converged"].loc[{"D_size": 0.0}] = 0
    ds["converged"].loc[{"D_size": 1.0, "D_cohesion": 0.0, "seed": 3}] = 0
    fig = dfig.rdf_panels(ds, [0.0, 0.1, 1.0])
    axes = fig.axes
    assert len(axes) == 4 and [ax.get_visible() for ax in axes] == [True, True, True, False]
    assert [t.get_text() for t in axes[0].texts] == ["no converged case"]
    for ax, s in zip(axes[1:3], (0.1, 1.0), strict=True):
        sub = ds.sel(D_size=s, D_cohesion=0.0)
        ok = sub["converged"].values == 1
        g = ax.lines[0]
        np.testing.assert_allclose(g.get_xdata(), ds["r"].values / (2 * max(radii(s))), rtol=1e-12)
        np.testing.assert_allclose(g.get_ydata(), sub["g_r"].values[ok].mean(axis=0), rtol=1e-12)
    for ax in axes[:3]:
        peaks = [ln.get_xdata()[0] for ln in ax.lines if ln.get_linestyle() == ":"]
        assert peaks == pytest.approx(dfig.HEX_PEAKS)
        assert ax.get_ylabel() == "g(r)"
    assert [ax.get_title() for ax in axes[:3]] == [
        r"$D_\mathrm{size} = 0$ (0 seeds, 3 not converged (excluded))",
        r"$D_\mathrm{size} = 0.1$ (3 seeds)",
        r"$D_\mathrm{size} = 1$ (2 seeds, 1 not converged (excluded))",
    ]
    assert axes[0].get_xlabel() == axes[3].get_xlabel() == ""
    assert axes[1].get_xlabel().startswith("$r/a$") and axes[2].get_xlabel().startswith("$r/a$")
    plt.close(fig)


def test_one_rdf_panel_fills_the_figure():
    """One D_size: one panel, one column, with the x label."""
    fig = dfig.rdf_panels(sweep([0.1], [0.0]), [0.1])
    assert len(fig.axes) == 1 and fig.axes[0].get_xlabel().startswith("$r/a$")
    assert fig.get_size_inches() == pytest.approx((5.0, 2.8))
    plt.close(fig)


@pytest.mark.parametrize("delta", [0.01, 0.1])
def test_the_contact_law_figure_is_contact_force_repulsion_positive(delta):
    """Fig. 2.1b: F(r) = contact.force for R = 0.5 and K = 1 on 1201 points from 3 ranges below
    r_rep to one above r_cut; positive (repulsion) inside r_rep, negative (cohesion) between r_rep
    and r_cut, 0 beyond; r_rep, r_mid and r_cut dotted and named; delta in the title."""
    fig = dfig.contact_law(delta)
    ax = fig.axes[0]
    r_rep, r_mid, r_cut = distances(0.5, 0.5, delta)
    law = ax.lines[0]
    r, f = law.get_xdata(), law.get_ydata()
    assert r.size == 1201
    assert (r[0], r[-1]) == pytest.approx((r_rep - 3 * (r_cut - r_rep), r_cut + (r_cut - r_rep)))
    np.testing.assert_array_equal(f, force(r, 0.5, 0.5, 1.0, 1.0, delta))
    assert (f[r < r_rep] > 0).all() and (f[(r > r_rep) & (r < r_cut)] < 0).all() and (f[r > r_cut] == 0).all()
    marks = [ln.get_xdata()[0] for ln in ax.lines if ln.get_linestyle() == ":"]
    assert marks == pytest.approx([r_rep, r_mid, r_cut])
    assert [t.get_text() for t in ax.texts] == [r"$r_\mathrm{rep}$", r"$r_\mathrm{mid}$", r"$r_\mathrm{cut}$"]
    assert ax.get_title().endswith(rf"$\delta = {delta:g}$")
    assert "repulsion > 0" in ax.get_ylabel() and "centre distance" in ax.get_xlabel()
    plt.close(fig)


def test_nf_against_order_puts_each_converged_cohesionless_case_at_its_order():
    """N_F against local |psi6| and global |<psi6>|: each converged cohesionless case a point at
    (order, N_F), a case that did not converge a red cross; without the global measure its panel
    is hidden."""
    ds = sweep([0.0, 1.0], [0.0, 0.5], n_seeds=2)
    ds["converged"].loc[{"D_size": 1.0, "D_cohesion": 0.0, "seed": 2}] = 0
    fig = dfig.nf_vs_order(ds)
    sub = ds.sel(D_cohesion=0.0)
    ok = sub["converged"].values.ravel() == 1
    nf = sub["N_F"].values.ravel()
    for ax, var in zip(fig.axes, ("psi6", "psi6_global"), strict=True):
        x = sub[var].values.ravel()
        hue = sorted(
            p for c in ax.collections if c.get_label() != "not converged" for p in c.get_offsets().tolist()
        )
        assert hue == sorted(np.column_stack([x[ok], nf[ok]]).tolist())
        assert labelled(ax, "not converged") == [[[x[~ok][0], nf[~ok][0]]]]
    assert fig.axes[0].get_ylabel() == "$N_F$"
    assert fig.axes[0].get_xlabel().startswith("local order") and fig.axes[1].get_xlabel().startswith(
        "global"
    )
    assert fig.get_suptitle() == r"$D_\mathrm{cohesion} = 0$; 2 seeds: mean and 95 % t-interval"
    plt.close(fig)
    fig = dfig.nf_vs_order(ds.drop_vars("psi6_global"))
    assert [ax.get_visible() for ax in fig.axes] == [True, False]
    plt.close(fig)


def size_study(n_seeds=3) -> xr.Dataset:
    """A size study: variants of 100, 400 and 1600 grains, two groups."""
    variants = ["n10", "n20", "n40"]
    rng = np.random.default_rng(4)
    dims = ("variant", "D_size", "D_cohesion", "seed")
    shape = (3, 2, 1, n_seeds)
    grains = np.broadcast_to(np.array([100, 400, 1600])[:, None, None, None], shape)
    return xr.Dataset(
        {
            "N_F": (dims, rng.uniform(0.2, 0.5, shape)),
            "converged": (dims, np.ones(shape, int)),
            "n_grains": (dims, grains.copy()),
        },
        coords={
            "variant": variants,
            "D_size": [0.1, 1.0],
            "D_cohesion": [0.0],
            "seed": np.arange(1, n_seeds + 1),
        },
    )


def test_a_size_study_draws_the_mean_and_the_seed_spread_against_grains():
    """The size study: per (D_size, D_cohesion) the mean N_F against grains per case (log axis,
    one tick per size), and beside it the seeds' standard deviation (ddof 1) on log axes; an
    unconverged case is left out and counted in the title."""
    ds = size_study()
    ds["converged"].loc[{"variant": "n40", "D_size": 1.0, "seed": 1}] = 0
    fig = dfig.study(ds, "n_grains", "size study")
    a1, a2 = fig.axes
    assert a1.get_title() == "size study: mean and 95 % t-interval over seeds; 1 not converged (excluded)"
    assert (a1.get_xscale(), a2.get_xscale(), a2.get_yscale()) == ("log", "log", "log")
    assert a1.get_xticks().tolist() == [100, 400, 1600] and a2.get_xlabel() == "grains per case"
    for s, mean_line, sd_line in zip((0.1, 1.0), a1.lines[:2], a2.lines[:2], strict=True):
        sub = ds.sel(D_size=s, D_cohesion=0.0)
        values = [
            sub["N_F"].sel(variant=v).values[sub["converged"].sel(variant=v).values == 1]
            for v in ds["variant"].values
        ]
        assert mean_line.get_xdata().tolist() == [100, 400, 1600]
        np.testing.assert_allclose(mean_line.get_ydata(), [v.mean() for v in values], rtol=1e-12)
        np.testing.assert_allclose(sd_line.get_ydata(), [v.std(ddof=1) for v in values], rtol=1e-12)
    assert [t.get_text() for t in a1.get_legend().get_texts()] == ["D_size 0.1, D_coh 0", "D_size 1, D_coh 0"]
    assert a1.get_ylabel() == "$N_F$" and a2.get_ylabel() == r"seed-to-seed std of $N_F$"
    plt.close(fig)


def test_a_variant_study_places_each_variant_on_its_own_tick():
    """Any other study: the variants as categories in their order, the mean N_F of each group's
    converged seeds at each, no unconverged note when all converged."""
    ds = size_study()
    fig = dfig.study(ds, "variant", "robustness")
    (ax,) = fig.axes
    assert [t.get_text() for t in ax.get_xticklabels()] == ["n10", "n20", "n40"]
    assert ax.get_title() == "robustness: mean and 95 % t-interval over seeds"
    means = sorted(float(y) for ln in ax.lines if len(ln.get_ydata()) == 3 for y in ln.get_ydata())
    expected = sorted(float(v) for v in ds["N_F"].mean("seed").values.ravel())
    assert means == pytest.approx(expected, rel=1e-12)
    plt.close(fig)


def pressure_sweep() -> xr.Dataset:
    """A sweep along the extra axis ``pressure`` (values 1, 4, 16; default 4) and ``rows``
    (values 10, 20; default 20), two groups, three seeds."""
    rng = np.random.default_rng(7)
    dims = ("D_size", "D_cohesion", "pressure", "rows", "seed")
    shape = (2, 1, 3, 2, 3)
    ds = xr.Dataset(
        {"N_F": (dims, rng.uniform(0.2, 0.5, shape)), "converged": (dims, np.ones(shape, int))},
        coords={
            "D_size": [0.1, 1.0],
            "D_cohesion": [0.0],
            "pressure": [1.0, 4.0, 16.0],
            "rows": [10, 20],
            "seed": [1, 2, 3],
        },
    )
    ds["pressure"].attrs = {"config_key": "physics.pressure", "units": "force / d", "default": 4.0}
    ds["rows"].attrs = {"config_key": "system.rows", "units": "", "default": 20}
    return ds


def test_nf_against_an_axis_is_the_mean_of_converged_seeds_with_the_other_axes_at_their_defaults():
    """N_F against one extra axis: one curve per (D_size, D_cohesion), each point the mean of the
    converged seeds at that value and at every other axis' default (rows 20, not 10); an
    unconverged case a red cross; ticks at the values, a log axis where they span over 10x; the
    title names the seeds and the default."""
    ds = pressure_sweep()
    ds["converged"].loc[{"D_size": 1.0, "pressure": 16.0, "rows": 20, "seed": 2}] = 0
    ds["N_F"].loc[{"rows": 10}] = 10.0
    fig = nf_vs_axis(ds, "pressure")
    ax = fig.axes[0]
    curves = [ln for ln in ax.lines if len(ln.get_xdata())]
    assert len(curves) == 2
    for line, s in zip(curves, (0.1, 1.0), strict=True):
        assert line.get_xdata().tolist() == [1.0, 4.0, 16.0]
        expected = [mean_of_converged(ds, D_size=s, D_cohesion=0.0, rows=20, pressure=p) for p in (1, 4, 16)]
        np.testing.assert_allclose(line.get_ydata(), expected, rtol=1e-12)
    bad = float(ds["N_F"].sel(D_size=1.0, D_cohesion=0.0, pressure=16.0, rows=20, seed=2))
    assert labelled(ax, "not converged (excluded)") == [[[16.0, bad]]]
    assert ax.get_xscale() == "log" and ax.get_xticks().tolist() == [1.0, 4.0, 16.0]
    assert [t.get_text() for t in ax.get_xticklabels()] == ["1", "4", "16"]
    assert ax.get_xlabel() == "physics.pressure [force / d]"
    assert ax.get_title() == "N_F against pressure (3 seeds: mean and 95 % t-interval; default 4)"
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "D_size 0.1, D_coh 0",
        "D_size 1, D_coh 0",
        "not converged (excluded)",
    ]
    plt.close(fig)
    fig = nf_vs_axis(ds, "rows")  # 10 to 20: a linear axis, no unit
    assert fig.axes[0].get_xscale() == "linear" and fig.axes[0].get_xlabel() == "rows"
    plt.close(fig)
    with pytest.raises(
        ValueError, match=r"N_F against 'seed': the dataset's extra axes are \['pressure', 'rows'\]"
    ):
        nf_vs_axis(ds, "seed")


def test_an_observable_against_disorder_draws_one_curve_per_cohesion_in_its_units():
    """An observable against D_size: one curve per D_cohesion ("D_coh <value>"), the mean over
    converged seeds; symlog from the smallest positive D_size when the sizes span over 10x; the
    y label carries the units, the title the description up to its first parenthesis."""
    ds = sweep([0.0, 0.01, 1.0], [0.0, 0.5])
    ds["z"] = ds["N_F"] * 6
    ds["z"].attrs = {"units": "contacts per grain", "description": "mean contact number (Z, rattlers in)"}
    ds["converged"].loc[{"D_size": 1.0, "D_cohesion": 0.5, "seed": 1}] = 0
    fig = observable_vs_disorder(ds, "z")
    ax = fig.axes[0]
    curves = [ln for ln in ax.lines if len(ln.get_xdata())]
    for line, c in zip(curves, (0.0, 0.5), strict=True):
        assert line.get_xdata().tolist() == [0.0, 0.01, 1.0]
        expected = [mean_of_converged(ds, "z", D_size=s, D_cohesion=c) for s in (0.0, 0.01, 1.0)]
        np.testing.assert_allclose(line.get_ydata(), expected, rtol=1e-12)
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["D_coh 0", "D_coh 0.5"]
    assert ax.get_xscale() == "symlog" and ax.xaxis.get_transform().linthresh == 0.01
    assert ax.get_ylabel() == "z [contacts per grain]" and ax.get_xlabel() == "D_size (size disorder)"
    assert ax.get_title() == "mean contact number (3 seeds)"
    plt.close(fig)
    del ds["z"].attrs["units"]
    fig = observable_vs_disorder(ds.sel(D_size=[0.0, 0.01]), "z")
    assert fig.axes[0].get_ylabel() == "z" and fig.axes[0].get_xscale() == "linear"
    plt.close(fig)
    with pytest.raises(ValueError, match="figure psi against D_size: the dataset has no variable 'psi'"):
        observable_vs_disorder(ds, "psi")


def test_the_rdf_panel_of_the_references_size_draws_its_converged_seeds_mean_g():
    """Fig. 4.2 with the amorphous reference: at its D_size a dashed curve, the mean g(r) of the
    reference's converged seeds (an unconverged one left out) at r over the same largest
    diameter, its legend counting them; two sizes sit side by side in two columns."""
    ds = sweep([0.1, 1.0], [0.0])
    rng = np.random.default_rng(3)
    ds = ds.assign_coords(ref_D_size=[1.0], ref_seed=[1, 2, 3])
    ds["ref_converged"] = (("ref_D_size", "ref_seed"), [[1, 1, 0]])
    ds["ref_g_r"] = (("ref_D_size", "ref_seed", "r"), rng.uniform(0, 3, (1, 3, ds.sizes["r"])))
    fig = dfig.rdf_panels(ds, [0.1, 1.0])
    small, large = fig.axes
    assert small.get_position().y0 == pytest.approx(large.get_position().y0)  # one row
    (ref,) = [ln for ln in large.lines if ln.get_label().startswith("amorphous")]
    assert ref.get_label() == "amorphous reference (2 seeds)" and ref.get_linestyle() == "--"
    np.testing.assert_allclose(ref.get_xdata(), ds["r"].values / (2 * max(radii(1.0))), rtol=1e-12)
    np.testing.assert_allclose(ref.get_ydata(), ds["ref_g_r"].values[0, :2].mean(axis=0), rtol=1e-12)
    assert not [ln for ln in small.lines if ln.get_label().startswith("amorphous")]
    plt.close(fig)


def test_the_axis_and_size_figures_band_each_point_with_its_seeds_t_interval():
    """N_F against an extra axis and against grains per case: the band at each point is the
    t-interval of its converged seeds (claim_statistics.t_interval), each point marked."""
    ds = pressure_sweep()
    fig = nf_vs_axis(ds, "pressure")
    ax = fig.axes[0]
    sub = ds.sel(D_size=0.1, D_cohesion=0.0, rows=20)
    bands = [c for c in ax.collections if isinstance(c, PolyCollection)]
    assert len(bands) == 2
    for p in (1.0, 4.0, 16.0):
        ys = [v[1] for v in bands[0].get_paths()[0].vertices if v[0] == p]
        assert (min(ys), max(ys)) == pytest.approx(t_interval(sub["N_F"].sel(pressure=p).values), rel=1e-12)
    assert [ln.get_marker() for ln in ax.lines if len(ln.get_xdata())] == ["o", "o"]
    plt.close(fig)
    study = size_study()
    fig = dfig.study(study, "n_grains", "size study")
    a1 = fig.axes[0]
    sub = study.sel(D_size=1.0, D_cohesion=0.0)
    bands = [c for c in a1.collections if isinstance(c, PolyCollection)]
    for v, n in zip(study["variant"].values, (100, 400, 1600), strict=True):
        ys = [y for x, y in bands[1].get_paths()[0].vertices if x == n]
        assert (min(ys), max(ys)) == pytest.approx(t_interval(sub["N_F"].sel(variant=v).values), rel=1e-12)
    assert a1.get_xlabel() == "grains per case" and fig.axes[1].get_legend() is None
    assert [t.get_text() for t in a1.get_xticklabels()] == ["100", "400", "1600"]
    plt.close(fig)


def test_the_order_figure_keys_sizes_once_and_names_the_references_sizes():
    """N_F against order: the D_size legend, under its title, on the local panel only; an
    unconverged case a red x; the reference's stars name its D_size."""
    ds = sweep([0.0, 1.0], [0.0], n_seeds=2)
    ds["converged"].loc[{"D_size": 1.0, "seed": 2}] = 0
    ds = ds.assign_coords(ref_D_size=[1.0], ref_seed=[1, 2])
    ds["ref_converged"] = (("ref_D_size", "ref_seed"), [[1, 1]])
    for var in ("N_F", "psi6", "psi6_global"):
        ds[f"ref_{var}"] = (("ref_D_size", "ref_seed"), [[0.5, 0.6]])
    fig = dfig.nf_vs_order(ds)
    local, whole = fig.axes
    texts = [t.get_text() for t in local.get_legend().get_texts()]
    assert texts[:3] == ["0", "1", "not converged"] and "amorphous reference (D_size 1)" in texts
    assert local.get_legend().get_title().get_text() == r"$D_\mathrm{size}$"
    assert whole.get_legend().get_title().get_text() == ""
    assert [t.get_text() for t in whole.get_legend().get_texts()] == [
        "not converged",
        "amorphous reference (D_size 1)",
    ]
    (cross,) = [c for c in local.collections if c.get_label() == "not converged"]
    assert tuple(cross.get_facecolor()[0]) == pytest.approx(matplotlib.colors.to_rgba("red"))
    plt.close(fig)


def readings_sweep(sizes, cohesions, n_seeds=3) -> xr.Dataset:
    """N_F under every compared definition (``N_F_reading``) of every case, at random."""
    from forcechains.analyse.readings import compared_definitions, label

    names = [label(r) for r in compared_definitions().values()]
    dims = ("D_size", "D_cohesion", "seed", "reading")
    shape = (len(sizes), len(cohesions), n_seeds)
    nf = np.random.default_rng(5).uniform(0.2, 0.5, (*shape, len(names)))
    return xr.Dataset(
        {"N_F_reading": (dims, nf), "converged": (dims[:3], np.ones(shape, int))},
        coords={
            "D_size": sizes,
            "D_cohesion": cohesions,
            "seed": np.arange(1, n_seeds + 1),
            "reading": names,
        },
    )


def test_nf_by_definition_is_each_definitions_mean_without_cohesion_and_against_it_at_the_largest_size():
    """N_F by definition: left, against D_size at D_cohesion 0 (cohesive cases left out), right,
    against D_cohesion at the largest D_size that has two or more (here 1, not 0.1, which has
    one); each curve the converged seeds' mean of one definition with its t-interval band; an
    unconverged case left out; symlog axes from -0.001 and from 0 to 1.3 x the largest."""
    from forcechains.analyse.readings import compared_definitions, label

    ds = readings_sweep([0.0, 0.1, 1.0], [0.0, 0.01, 1.0])
    ds["converged"].loc[{"D_size": 0.1, "D_cohesion": [0.01, 1.0]}] = -1  # not run: one cohesion
    ds["converged"].loc[{"D_size": 1.0, "D_cohesion": 0.0, "seed": 1}] = 0
    fig = defs.nf_by_definition(ds)
    left, right = fig.axes
    names = list(compared_definitions())
    for ax, x, at in ((left, "D_size", {"D_cohesion": 0.0}), (right, "D_cohesion", {"D_size": 1.0})):
        curves = [ln for ln in ax.lines if len(ln.get_xdata())]
        assert len(curves) == len(names)
        for line, name in zip(curves, names, strict=True):
            sub = ds.sel(reading=label(compared_definitions()[name]), **at)
            expected = sub["N_F_reading"].where(sub["converged"] == 1).mean("seed").dropna(x)
            assert line.get_xdata().tolist() == expected[x].values.tolist()
            np.testing.assert_allclose(line.get_ydata(), expected.values, rtol=1e-12)
    assert left.get_xscale() == "symlog" and left.get_xlim()[0] == -0.001
    assert right.get_xscale() == "symlog" and right.xaxis.get_transform().linthresh == 0.01
    assert right.get_xlim() == pytest.approx((0.0, 1.3))
    assert right.get_xlabel() == r"$D_\mathrm{cohesion}$ at $D_\mathrm{size} = 1$"
    assert (
        left.get_ylabel() == r"$N_F$ (fraction of grains in force chains)" and right.get_ylabel() == "$N_F$"
    )
    assert right.get_legend() is None
    assert fig.get_suptitle() == "N_F under each chain definition; 3 seed(s), mean and 95 % t-interval"
    plt.close(fig)
    fig = defs.nf_by_definition(ds.sel(D_cohesion=[0.0]))
    assert len(fig.axes) == 1  # no cohesion: one panel
    plt.close(fig)


def test_the_front_door_figure_leaves_out_cohesive_cases_and_bands_each_reading():
    """The README's figure: the paper's and the prototype's readings against D_size at
    D_cohesion 0 only, each point the converged seeds' mean with its t-interval band."""
    from forcechains.analyse.readings import compared_definitions, label

    ds = readings_sweep([0.0, 0.01, 1.0], [0.0, 0.5])
    ds["N_F_reading"].loc[{"D_cohesion": 0.5}] = 10.0
    fig = defs.nf_paper_and_prototype(ds)
    ax = fig.axes[0]
    curves = [ln for ln in ax.lines if len(ln.get_xdata())]
    bands = [c for c in ax.collections if isinstance(c, PolyCollection)]
    for line, band, name in zip(curves, bands, defs.PAPER_AND_PROTOTYPE, strict=True):
        sub = ds.sel(reading=label(compared_definitions()[name]), D_cohesion=0.0)["N_F_reading"]
        np.testing.assert_allclose(line.get_ydata(), sub.mean("seed").values, rtol=1e-12)
        ys = [v[1] for v in band.get_paths()[0].vertices if v[0] == 1.0]
        assert (min(ys), max(ys)) == pytest.approx(t_interval(sub.sel(D_size=1.0).values), rel=1e-12)
    assert ax.get_xscale() == "symlog" and ax.get_xlim()[0] == -0.001
    assert ax.get_title() == "N_F under two readings of the paper; 3 seed(s), mean and 95 % t-interval"
    plt.close(fig)
