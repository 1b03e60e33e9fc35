"""Figure kernels: true radii, and colour scales that put zero stress at white."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402

from forcechains.study.case_pictures import discs, stress_map  # noqa: E402


def state(sigma):
    n = len(sigma)
    return xr.Dataset(
        {
            "x": ("particle", np.arange(n) + 0.5),
            "y": ("particle", np.full(n, 0.5)),
            "radius": ("particle", np.full(n, 0.5)),
            "sigma_yy": ("particle", np.asarray(sigma, float)),
        },
        attrs={"y_indenter": 1.0, "Lx": float(n)},
    )


def test_discs_are_drawn_at_their_radius():
    """A disc of radius 0.5 covers the same pixels as a matplotlib Circle of radius 0.5."""
    from matplotlib.patches import Circle

    fig, ax = plt.subplots(figsize=(4, 4))
    ax.set_xlim(-1, 3)
    ax.set_ylim(-1, 3)
    ax.set_aspect("equal")
    discs(ax, [0.0], [0.0], [0.5], colors=["red"])
    ax.add_patch(Circle((2, 0), 0.5, color="blue"))
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba()).astype(int)
    red = ((img[..., 0] > 200) & (img[..., 2] < 50)).sum()
    blue = ((img[..., 2] > 200) & (img[..., 0] < 50)).sum()
    assert abs(red - blue) < 0.06 * blue


def test_stress_colour_scale_has_zero_at_white():
    fig, ax = plt.subplots()
    coll = stress_map(ax, state([-4.0, -8.0, -2.0]), pressure=4.0)
    assert coll.norm.vmax == 0.0 and coll.get_cmap().name == "Blues_r"  # compression only
    fig, ax = plt.subplots()
    coll = stress_map(ax, state([-4.0, 8.0, -2.0]), pressure=4.0)
    assert coll.get_cmap().name == "RdBu_r" and coll.norm.vcenter == 0.0  # tension shown in red


def test_chain_size_distribution_is_the_fraction_of_chains_at_least_n():
    """P(size >= n) over the pooled chains: sizes 4, 4, 10, 100 give 1, 1/2, 1/4 at n = 4, 10,
    100 (constant on (4, 10] and (10, 100]), one panel per D_size, one curve per D_cohesion."""
    from forcechains.study.figures import chain_sizes

    fig = chain_sizes({1.0: {0.0: [100, 4, 10, 4], 0.5: [5, 6]}, 0.1: {0.0: [7]}}, "t")
    assert len(fig.axes) == 2
    line = fig.axes[1].lines[0]  # D_size 1, D_cohesion 0
    assert list(line.get_xdata()) == [4, 10, 100]
    assert list(line.get_ydata()) == [1.0, 0.5, 0.25]
    assert line.get_drawstyle() == "steps-pre"


def test_order_figures_show_the_amorphous_reference():
    """N_F against local and global order marks the amorphous reference's packings (black
    stars); the g(r) panel at the reference's D_size draws its mean g(r) dashed."""
    import xarray as xr

    from forcechains.study.dataset_figures import nf_vs_order, rdf_panels

    r = np.arange(0.01, 3.0, 0.02)
    dims = ("D_size", "D_cohesion", "seed")
    ds = xr.Dataset(
        {
            "N_F": (dims, np.full((2, 1, 2), 0.4)),
            "psi6": (dims, [[[1.0, 1.0]], [[0.69, 0.7]]]),
            "psi6_global": (dims, [[[1.0, 1.0]], [[0.45, 0.5]]]),
            "converged": (dims, np.ones((2, 1, 2), int)),
            "g_r": ((*dims, "r"), np.ones((2, 1, 2, r.size))),
            "ref_converged": (("ref_D_size", "ref_seed"), [[1, 1, 1]]),
            "ref_N_F": (("ref_D_size", "ref_seed"), [[0.39, 0.4, 0.41]]),
            "ref_psi6": (("ref_D_size", "ref_seed"), [[0.63, 0.64, 0.65]]),
            "ref_psi6_global": (("ref_D_size", "ref_seed"), [[0.05, 0.06, 0.07]]),
            "ref_g_r": (("ref_D_size", "ref_seed", "r"), np.ones((1, 3, r.size))),
        },
        coords={
            "D_size": [0.1, 1.0],
            "D_cohesion": [0.0],
            "seed": [1, 2],
            "r": r,
            "ref_D_size": [1.0],
            "ref_seed": [1, 2, 3],
        },
    )
    fig = nf_vs_order(ds)
    for ax in fig.axes[:2]:
        stars = [c for c in ax.collections if c.get_label().startswith("amorphous reference")]
        assert len(stars) == 1 and len(stars[0].get_offsets()) == 3
    panels = rdf_panels(ds, [0.1, 1.0]).axes
    assert [ln.get_label() for ln in panels[1].lines if ln.get_label().startswith("amorphous")] == [
        "amorphous reference (3 seeds)"
    ]
    assert not [ln for ln in panels[0].lines if ln.get_label().startswith("amorphous")]


def test_the_front_door_figure_draws_the_paper_and_the_prototype_reading_only():
    """The README's figure: N_F against D_size at D_cohesion 0, one curve for the paper's
    stated reading and one for the authors' prototype (the other definitions left out), each
    through every D_size, the span the paper calls constant (first D_size > 0 up to 0.1) shaded."""
    from forcechains.analyse.readings import compared_definitions, label
    from forcechains.study.definition_figures import PAPER_AND_PROTOTYPE, nf_paper_and_prototype

    names = [label(r) for r in compared_definitions().values()]
    dims = ("D_size", "D_cohesion", "seed", "reading")
    sizes = [0.0, 0.005, 0.1, 1.0]
    nf = np.random.default_rng(2).uniform(0.3, 0.4, (4, 2, 3, len(names)))
    ds = xr.Dataset(
        {"N_F_reading": (dims, nf), "converged": (dims[:3], np.ones((4, 2, 3), int))},
        coords={"D_size": sizes, "D_cohesion": [0.0, 0.5], "seed": [1, 2, 3], "reading": names},
    )
    fig = nf_paper_and_prototype(ds)
    ax = fig.axes[0]
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert legend[1:] == list(PAPER_AND_PROTOTYPE) and "constant" in legend[0]
    curves = [ln for ln in ax.get_lines() if len(ln.get_xdata()) == len(sizes)]
    assert len(curves) == 2 and all(list(c.get_xdata()) == sizes for c in curves)
    (span,) = ax.patches
    assert (span.get_x(), span.get_x() + span.get_width()) == pytest.approx((0.005, 0.1))
    plt.close(fig)


def test_definition_figures_draw_one_curve_per_definition_and_both_networks():
    """N_F by definition: one line per definition on each panel (D_size, and D_cohesion where
    the sweep has cohesion); the packing picture: one panel per definition, the paper's the
    kept nodes of its graph, Peters' computed from the state."""
    import networkx as nx

    from forcechains.analyse.readings import compared_definitions, label
    from forcechains.study.definition_figures import chains_by_definition, nf_by_definition

    names = [label(r) for r in compared_definitions().values()]
    dims = ("D_size", "D_cohesion", "seed", "reading")
    nf = np.random.default_rng(1).uniform(0.3, 0.4, (2, 2, 2, len(names)))
    ds = xr.Dataset(
        {"N_F_reading": (dims, nf), "converged": (dims[:3], np.ones((2, 2, 2), int))},
        coords={"D_size": [0.1, 1.0], "D_cohesion": [0.0, 0.5], "seed": [1, 2], "reading": names},
    )
    fig = nf_by_definition(ds)
    assert len(fig.axes) == 2
    assert [t.get_text() for t in fig.axes[0].get_legend().get_texts()] == list(compared_definitions())
    for ax in fig.axes:
        assert len([ln for ln in ax.get_lines() if len(ln.get_xdata()) == 2]) == len(names)
    plt.close(fig)
    n = 5
    st = xr.Dataset(
        {
            "id": ("particle", np.arange(1, n + 1)),
            "x": ("particle", np.zeros(n)),
            "y": ("particle", np.arange(n, dtype=float)),
            "radius": ("particle", np.full(n, 0.5)),
            "sigma_xx": ("particle", [-1.0, -1.0, -1.0, -0.1, -0.1]),
            "sigma_yy": ("particle", [-10.0, -10.0, -10.0, -0.1, -0.1]),
            "sigma_xy": ("particle", np.zeros(n)),
            "pair_i": ("pair", [1, 2, 3, 4]),
            "pair_j": ("pair", [2, 3, 4, 5]),
            "force": ("pair", [5.0, 5.0, 5.0, 5.0]),
        },
        attrs={"Lx": 10.0, "D_size": 1.0, "D_cohesion": 0.0, "seed": 1},
    )
    graph = nx.Graph([(1, 2), (2, 3)])
    nx.set_node_attributes(graph, {1: 1, 2: 1, 3: 0}, "kept")
    fig = chains_by_definition(st, graph, {"peters_tolerance": 45.0, "peters_min_length": 3, "tie_tol": 1e-3})
    titles = [ax.get_title() for ax in fig.axes]
    assert titles == ["paper: N_F = 0.400", "Peters et al., 45 deg: N_F = 0.600"]
    plt.close(fig)
