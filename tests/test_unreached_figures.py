"""The figures ``study.figures.draw`` makes by name that no other test draws through it.

The chains of one packing under two definitions, read from the fixture case's files (real
LAMMPS dumps); N_F per definition from a dataset file; and the figures of an extra axis and
of one observable, which ``draw`` picks by their settings before it looks at the name.
"""

from __future__ import annotations

import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from forcechains.steps import chains  # noqa: E402
from forcechains.study import definition_figures as defs  # noqa: E402
from forcechains.study import figures  # noqa: E402
from forcechains.study.dataset import assemble  # noqa: E402
from tests.test_dataset import PRESSURE, pressure_records  # noqa: E402
from tests.test_dataset_figures import readings_sweep  # noqa: E402

SETTINGS = {"peters_tolerance": 30.0, "peters_min_length": 3, "tie_tol": 1e-3}


def test_the_chains_by_definition_read_the_state_and_the_chains_steps_graph(fixture_state_file, tmp_path):
    """fig_chains_by_definition: the kept nodes of the graph file (node ids as integers) as the
    paper's chains, Peters' at the given tolerance; each panel's N_F is the chains step's."""
    out, graph = tmp_path / "chains.json", tmp_path / "chains.graphml"
    chains(fixture_state_file, out, graph, min_size=4, edge_mean="magnitude", **SETTINGS)
    found = json.loads(out.read_text())
    fig = figures.draw(
        "fig_chains_by_definition", {"states": [fixture_state_file], "graph": [graph]}, SETTINGS
    )
    assert [ax.get_title() for ax in fig.axes[:2]] == [
        f"paper: N_F = {found['N_F']:.3f}",
        f"Peters et al., 30 deg: N_F = {found['N_F_peters']:.3f}",
    ]
    assert fig.get_suptitle() == "D_size 1, D_cohesion 0.5, seed 7; 36 grains"
    assert found["N_F"] > 0 and found["N_F_peters"] > 0
    plt.close(fig)


def curves(fig) -> list[list[float]]:
    """The y values of every line of every panel, in order."""
    return [np.asarray(ln.get_ydata(), float).tolist() for ax in fig.axes for ln in ax.lines]


@pytest.mark.parametrize(
    ("name", "direct"),
    [
        ("fig_nf_by_definition", defs.nf_by_definition),
        ("fig_nf_paper_and_prototype", defs.nf_paper_and_prototype),
    ],
)
def test_n_f_by_definition_is_drawn_from_the_dataset_file(tmp_path, name, direct):
    """The figure by name from the dataset file is the figure of that dataset, line for line."""
    ds = readings_sweep([0.0, 0.1, 1.0], [0.0, 0.5])
    ds.to_netcdf(tmp_path / "forcechains.nc")
    fig = figures.draw(name, {"dataset": [str(tmp_path / "forcechains.nc")]}, {})
    same = direct(ds)
    assert curves(fig) == curves(same) and curves(fig)
    assert fig.axes[0].get_title() == same.axes[0].get_title()
    plt.close(fig)
    plt.close(same)


def pressure_sweep(path):
    """N_F over D_size 0.1 and 1, pressure 1, 4 and 16 (an extra axis, default 4), 2 seeds."""
    assemble(pressure_records((1, 2)), axes=[{**PRESSURE, "default": 4.0}]).to_netcdf(path)
    return {"dataset": [str(path)]}


def test_an_axis_setting_draws_n_f_against_that_axis_for_a_fig_nf_vs_name_only(tmp_path):
    """fig_nf_vs_<axis> with an axis: N_F against it (its config key and units on x).
    Another name with an axis setting is the named figure; N_F against D_size here."""
    inputs = pressure_sweep(tmp_path / "p.nc")
    fig = figures.draw("fig_nf_vs_pressure", inputs, {"axis": "pressure"})
    assert fig.axes[0].get_xlabel() == "physics.pressure [force / d]"
    plt.close(fig)
    named = figures.draw("fig4_1_nf_vs_disorder", inputs, {"axis": "pressure"})
    assert "pressure" not in named.axes[0].get_xlabel()
    plt.close(named)
    with pytest.raises(ValueError) as err:
        figures.draw("fig_nf_vs_pressure", inputs, {})
    assert str(err.value) == f"figure 'fig_nf_vs_pressure': unknown; allowed are {sorted(figures.FIGURES)}"


def test_an_observable_setting_draws_that_observable_against_disorder(tmp_path):
    """With an observable: its mean against D_size whatever the name; N_F here, 2 seeds."""
    inputs = pressure_sweep(tmp_path / "p.nc")
    fig = figures.draw("fig_N_F_vs_disorder", inputs, {"observable": "N_F"})
    ax = fig.axes[0]
    assert ax.get_xlabel() == "D_size (size disorder)" and ax.get_ylabel().startswith("N_F")
    assert ax.get_title().endswith(" (2 seeds)")
    plt.close(fig)
