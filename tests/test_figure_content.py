"""What the chain-definition figures show (forcechains.study.definition_figures): the panel
of N_F against D_cohesion sits at the largest D_size swept with two or more cohesions; every
curve is marked at its points and banded by its seeds' t-interval (``claim_statistics``);
the axes are symlog at the stated thresholds and carry their exact labels; the README's figure
shades the paper's constant span under its curves and keys it at the lower right; each figure
is laid out by matplotlib's constrained engine at the size ``study/look.py`` gives; and a node
of the chains step's graph with no "kept" mark counts as kept."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import networkx as nx  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from matplotlib.colors import to_rgba  # noqa: E402
from matplotlib.layout_engine import ConstrainedLayoutEngine  # noqa: E402
from matplotlib.legend import Legend  # noqa: E402

from forcechains.analyse.readings import compared_definitions, label  # noqa: E402
from forcechains.study import definition_figures as defs  # noqa: E402
from forcechains.study import look  # noqa: E402
from forcechains.study.claim_statistics import t_interval  # noqa: E402
from tests.test_dataset_figures import readings_sweep  # noqa: E402

NF_LABEL = r"$N_F$ (fraction of grains in force chains)"
SIZE_LABEL = r"$D_\mathrm{size}$ (symlog axis); $D_\mathrm{cohesion} = 0$"


def curves(ax) -> list:
    """The drawn lines of ``ax`` (not the legend's empty proxies)."""
    return [ln for ln in ax.lines if len(ln.get_xdata())]


def bands(ax) -> list:
    """The filled bands of ``ax`` (seaborn's errorbar bands), one per curve."""
    return [c for c in ax.collections if isinstance(c, PolyCollection)]


def band_at(band, x) -> tuple[float, float]:
    """(lowest, highest) y of ``band`` at ``x``."""
    ys = [v[1] for v in band.get_paths()[0].vertices if v[0] == x]
    return min(ys), max(ys)


def seeds(ds, name, **at) -> np.ndarray:
    """The converged seeds' N_F of definition ``name`` at ``at``."""
    sub = ds.sel(reading=label(compared_definitions()[name]), **at)
    return sub["N_F_reading"].values[sub["converged"].values == 1]


def assert_marked_and_banded(ax, ds, x, xs, **at):
    """One curve per definition, each marked "o" at every point of ``xs`` (values of ``x``),
    its band at each the t-interval of that point's converged seeds."""
    names = list(compared_definitions())
    assert len(curves(ax)) == len(bands(ax)) == len(names)
    for line, band, name in zip(curves(ax), bands(ax), names, strict=True):
        assert line.get_marker() == "o"
        assert line.get_xdata().tolist() == xs
        for v in xs:
            assert band_at(band, v) == pytest.approx(t_interval(seeds(ds, name, **{x: v}, **at)), rel=1e-12)


def test_the_cohesion_panel_is_the_largest_size_swept_with_two_or_more_cohesions():
    """D_size 1 ran only without cohesion, so the right panel is D_size 0.5, the largest size
    with two or more cohesions (not 1, nor the second listed, 0.1): its label names 0.5 and its
    curves are 0.5's seeds. A reader compares the definitions under cohesion there."""
    ds = readings_sweep([0.0, 0.1, 0.5, 1.0], [0.0, 0.01, 0.1])
    ds["converged"].loc[{"D_size": 1.0, "D_cohesion": [0.01, 0.1]}] = -1  # not run
    fig = defs.nf_by_definition(ds)
    left, right = fig.axes
    assert right.get_xlabel() == r"$D_\mathrm{cohesion}$ at $D_\mathrm{size} = 0.5$"
    assert_marked_and_banded(right, ds, "D_cohesion", [0.0, 0.01, 0.1], D_size=0.5)
    assert_marked_and_banded(left, ds, "D_size", [0.0, 0.1, 0.5, 1.0], D_cohesion=0.0)
    plt.close(fig)


def test_the_definition_panels_are_symlog_at_their_thresholds_and_labelled():
    """Left: symlog linear up to D_size 0.01, labelled with D_size and D_cohesion = 0 and N_F as
    the fraction of grains in chains; right: symlog linear up to the smallest positive cohesion
    (0.02 here), that span drawn at half a decade (linscale 0.5), so D_cohesion 0 stays in view
    next to the decades above it."""
    ds = readings_sweep([0.0, 0.1, 1.0], [0.0, 0.02, 1.0])
    fig = defs.nf_by_definition(ds)
    left, right = fig.axes
    assert left.get_xscale() == "symlog" and left.xaxis.get_transform().linthresh == 0.01
    assert left.get_xlabel() == SIZE_LABEL and left.get_ylabel() == NF_LABEL
    assert right.get_xscale() == "symlog"
    assert right.xaxis.get_transform().linthresh == 0.02 and right.xaxis.get_transform().linscale == 0.5
    plt.close(fig)


def test_the_definition_figure_is_constrained_at_one_panel_width_per_panel():
    """Two panels are twice ``look.DEFINITION_PANEL``'s width at its height, one panel (no
    cohesion swept) once; both laid out by the constrained engine, so no label is cut off."""
    ds = readings_sweep([0.0, 0.1, 1.0], [0.0, 0.5])
    width, height = look.DEFINITION_PANEL
    for sweep, panels in ((ds, 2), (ds.sel(D_cohesion=[0.0]), 1)):
        fig = defs.nf_by_definition(sweep)
        assert len(fig.axes) == panels
        assert fig.get_size_inches() == pytest.approx((width * panels, height))
        assert isinstance(fig.get_layout_engine(), ConstrainedLayoutEngine)
        plt.close(fig)


def test_the_front_door_figure_shades_the_papers_span_under_its_marked_curves():
    """The README's figure: the span where the paper calls N_F constant shaded in grey 0.92 at
    zorder 0, under every curve and band, keyed "the paper: N_F constant here"; each reading's
    curve marked "o" at every D_size; the legend at the lower right, clear of the curves."""
    ds = readings_sweep([0.0, 0.01, 0.1, 1.0], [0.0, 0.5])
    fig = defs.nf_paper_and_prototype(ds)
    ax = fig.axes[0]
    (span,) = ax.patches
    assert span.get_label() == "the paper: N_F constant here"
    assert span.get_facecolor() == pytest.approx(to_rgba("0.92"))
    assert span.get_zorder() == 0
    drawn = [*curves(ax), *bands(ax)]
    assert len(drawn) == 4 and all(span.get_zorder() < a.get_zorder() for a in drawn)
    assert [ln.get_marker() for ln in curves(ax)] == ["o", "o"]
    assert all(ln.get_xdata().tolist() == [0.0, 0.01, 0.1, 1.0] for ln in curves(ax))
    legend = ax.get_legend()
    assert legend._loc == Legend.codes["lower right"]
    assert [t.get_text() for t in legend.get_texts()] == [span.get_label(), *defs.PAPER_AND_PROTOTYPE]
    plt.close(fig)


def test_the_front_door_figure_is_symlog_labelled_and_constrained_at_its_size():
    """The README's figure: symlog linear up to D_size 0.01, its x label D_size at D_cohesion 0,
    its y label N_F as the fraction of grains in chains; ``look.FRONT_PANEL``'s size, laid out
    by the constrained engine."""
    fig = defs.nf_paper_and_prototype(readings_sweep([0.0, 0.05, 1.0], [0.0]))
    ax = fig.axes[0]
    assert ax.get_xscale() == "symlog" and ax.xaxis.get_transform().linthresh == 0.01
    assert ax.get_xlabel() == SIZE_LABEL and ax.get_ylabel() == NF_LABEL
    assert fig.get_size_inches() == pytest.approx(look.FRONT_PANEL["figsize"])
    assert isinstance(fig.get_layout_engine(), ConstrainedLayoutEngine)
    plt.close(fig)


def test_a_node_without_a_kept_mark_counts_as_kept_in_the_papers_chains():
    """The paper's panel keeps every node of the chains step's graph but those marked kept = 0:
    of 5 grains, nodes 1 (kept 1), 2 and 4 (no mark) stay and 3 (kept 0) goes, N_F = 3/5. A
    graph written without marks is the paper's chains whole."""
    n = 5
    state = xr.Dataset(
        {
            "id": ("particle", np.arange(1, n + 1)),
            "x": ("particle", np.zeros(n)),
            "y": ("particle", np.arange(n, dtype=float)),
            "radius": ("particle", np.full(n, 0.5)),
            "sigma_xx": ("particle", np.full(n, -1.0)),
            "sigma_yy": ("particle", np.full(n, -10.0)),
            "sigma_xy": ("particle", np.zeros(n)),
            "pair_i": ("pair", [1, 2, 3, 4]),
            "pair_j": ("pair", [2, 3, 4, 5]),
            "force": ("pair", [5.0, 5.0, 5.0, 5.0]),
        },
        attrs={"Lx": 10.0, "D_size": 1.0, "D_cohesion": 0.0, "seed": 1},
    )
    graph = nx.Graph([(1, 2), (2, 3), (3, 4)])
    nx.set_node_attributes(graph, {1: 1, 3: 0}, "kept")
    settings = {"peters_tolerance": 45.0, "peters_min_length": 3, "tie_tol": 1e-3}
    fig = defs.chains_by_definition(state, graph, settings)
    assert fig.axes[0].get_title() == f"paper: N_F = {3 / n:.3f}"
    assert fig.axes[1].get_title().startswith("Peters et al., 45 deg: N_F = ")
    plt.close(fig)
