"""The figure rule's readers (forcechains.study.figures): each figure drawn by name from the files
a case's steps wrote, here the committed fixtures real LAMMPS wrote (6 x 6, D_size 1,
D_cohesion 0.5) and the chains step run on them; a case that did not converge or whose chains
failed stays out; the files are saved atomically as PNG and PDF with their provenance."""

import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import xarray as xr  # noqa: E402
from matplotlib.collections import EllipseCollection, PathCollection  # noqa: E402

from forcechains.model.lattice import TYPE_INDENTER, read_packing  # noqa: E402
from forcechains.steps import chains  # noqa: E402
from forcechains.study import figures  # noqa: E402
from tests.conftest import analysis  # noqa: E402


@pytest.fixture
def chains_files(fixture_state_file, tmp_path):
    """chains.json and the graph the chains step writes from the fixture's state."""
    a = analysis()
    out, graph = tmp_path / "chains.json", tmp_path / "graph.graphml"
    settings = {k: a[k] for k in ("tie_tol", "edge_mean", "peters_tolerance", "peters_min_length")}
    chains(fixture_state_file, out, graph, min_size=a["min_chain_size"], **settings)
    return out, graph


def test_the_initial_packings_figure_reads_the_packings_data_and_geometry(fixtures):
    """fig2_2: the packing of make_packing's data file and geometry JSON, one disc per grain."""
    data, meta = fixtures / "small.data", fixtures / "small_packing.json"
    fig = figures.draw("fig2_2_initial_packings", {"data": [data], "meta": [meta]}, {"D_sizes": [1.0]})
    packing = read_packing(data, meta)
    (coll,) = [c for c in fig.axes[0].collections if isinstance(c, EllipseCollection)]
    grains = packing.type != TYPE_INDENTER
    assert coll.get_offsets().tolist() == np.column_stack([packing.x[grains], packing.y[grains]]).tolist()
    assert fig.axes[0].get_title().startswith(r"$D_\mathrm{size} = 1$: ")
    plt.close(fig)


def test_the_stress_maps_figure_reads_each_state(fixture_state_file, fixture_state):
    """fig2_3: each state's grains coloured by sigma_yy / P at the given pressure."""
    fig = figures.draw("fig2_3_stress_maps", {"states": [fixture_state_file]}, {"pressure": 4.0})
    (coll,) = [c for c in fig.axes[0].collections if isinstance(c, EllipseCollection)]
    np.testing.assert_array_equal(coll.get_array(), fixture_state["sigma_yy"].values / 4.0)
    plt.close(fig)


def test_the_network_figure_reads_the_state_and_the_chains_graph(fixture_state_file, chains_files):
    """fig2_4: the graph the chains step wrote (node ids as integers), every node of it before the
    cut and the kept ones after, each with its s."""
    import networkx as nx

    _, graph_file = chains_files
    graph = nx.read_graphml(graph_file, node_type=int)
    assert graph.number_of_nodes() > 0
    fig = figures.draw("fig2_4_network", {"states": [fixture_state_file], "graph": [graph_file]}, {})
    before, after = ([c for c in ax.collections if isinstance(c, PathCollection)][0] for ax in fig.axes[:2])
    assert sorted(before.get_array().tolist()) == sorted(d["s"] for _, d in graph.nodes(data=True))
    kept = sorted(d["s"] for _, d in graph.nodes(data=True) if d["kept"] == 1)
    assert sorted(after.get_array().tolist()) == kept
    plt.close(fig)


def test_the_stress_cdf_pools_the_converged_states_normalised_by_their_mean(fixture_state_file, tmp_path):
    """fig4_4: s = sigma_yy / <sigma_yy> of every converged state, pooled per (D_size,
    D_cohesion); a state that did not converge is left out."""
    with xr.open_dataset(fixture_state_file) as ds:
        st = ds.load()
    unconverged = tmp_path / "unconverged.nc"
    st.assign_attrs(converged=0).to_netcdf(unconverged)
    inputs = {"states": [fixture_state_file, fixture_state_file, unconverged]}
    fig = figures.draw("fig4_4_stress_cdf", inputs, {"n_seeds": 2})
    (line,) = [ln for ln in fig.axes[0].lines if ln.get_linestyle() == "-"]
    s = st["sigma_yy"].values / st["sigma_yy"].values.mean()
    np.testing.assert_allclose(line.get_xdata(), np.sort(np.concatenate([s, s])), rtol=1e-12)
    assert line.get_label() == r"$D_\mathrm{cohesion} = 0.5$"
    assert fig.axes[0].get_title() == r"$D_\mathrm{size} = 1$ (2 seeds pooled)"
    plt.close(fig)


def test_the_chain_sizes_figure_reads_every_chains_file_but_the_failed(chains_files, tmp_path):
    """fig_chain_sizes: the chain sizes of each chains.json pooled per (D_size, D_cohesion); a
    case whose chains failed is left out."""
    out, _ = chains_files
    record = json.loads(out.read_text())
    failed = tmp_path / "failed.json"
    failed.write_text(json.dumps({**record, "failed": "no state", "chain_sizes": [1000]}))
    fig = figures.draw("fig_chain_sizes", {"chains": [out, out, failed]}, {"title": "two seeds"})
    ax = fig.axes[0]
    sizes = record["chain_sizes"] * 2
    (line,) = ax.lines
    assert line.get_label() == f"0.5 ({len(sizes)} chains)"
    assert line.get_xdata().tolist() == sorted(set(sizes))
    assert ax.get_title() == r"$D_\mathrm{size} = 1$; two seeds"
    plt.close(fig)


def test_draw_refuses_an_unknown_figure_naming_the_known_ones():
    """An unknown name is refused with the list of the figures it can draw."""
    with pytest.raises(ValueError, match=r"figure 'fig9': unknown; allowed are \['fig2_1_contact_law', "):
        figures.draw("fig9", {}, {})


def test_a_saved_figure_is_a_png_and_a_pdf_with_its_provenance(tmp_path):
    """save: STEM.png and STEM.pdf, each carrying the provenance in its metadata, no temporary
    file left; the figure is closed."""
    from PIL import Image

    fig = figures.draw("fig2_1_contact_law", {}, {"delta_cohesion": 0.01})
    paths = figures.save(fig, tmp_path / "out" / "law", {"project_version": "1.2.3", "figure": "law"})
    assert paths == [tmp_path / "out" / "law.png", tmp_path / "out" / "law.pdf"]
    assert Image.open(paths[0]).info["Comment"] == "figure=law; project_version=1.2.3"
    assert b"figure=law; project_version=1.2.3" in paths[1].read_bytes()
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["law.pdf", "law.png"]
    assert not plt.fignum_exists(fig.number)


def test_a_dataset_figure_by_hand_carries_the_datasets_provenance(tmp_path, capsys):
    """``python -m forcechains.study.figures NAME --dataset D --out STEM.png``: the figure as
    the rule draws it, saved with the dataset's config hash and LAMMPS version; the paths
    printed."""
    from PIL import Image

    from tests.test_dataset_figures import sweep

    ds = sweep([0.0, 1.0], [0.0]).assign_attrs(config_hash="abc123", lammps_version="22Jul")
    ds.to_netcdf(tmp_path / "forcechains.nc")
    figures.main(
        [
            "fig4_1_nf_vs_disorder",
            "--dataset",
            str(tmp_path / "forcechains.nc"),
            "--out",
            str(tmp_path / "f.png"),
        ]
    )
    assert capsys.readouterr().out.split() == [str(tmp_path / "f.png"), str(tmp_path / "f.pdf")]
    comment = Image.open(tmp_path / "f.png").info["Comment"]
    assert "config_hash=abc123" in comment and "figure=fig4_1_nf_vs_disorder" in comment
    assert "lammps_version=22Jul" in comment


def test_the_figure_step_saves_what_the_rule_names_with_the_datasets_provenance(tmp_path):
    """``steps.make_figure`` (the figure rule's script): the named figure from its inputs, saved
    as the rule's PNG and a PDF beside it; a dataset figure carries the dataset's config hash
    and LAMMPS version, the contact law (no inputs) the project's version and its name."""
    from PIL import Image

    from forcechains.steps import make_figure
    from tests.test_dataset_figures import sweep

    ds = sweep([0.0, 1.0], [0.0]).assign_attrs(config_hash="abc123", lammps_version="22Jul")
    ds.to_netcdf(tmp_path / "forcechains.nc")
    paths = make_figure(
        "fig4_1_nf_vs_disorder", {"dataset": [str(tmp_path / "forcechains.nc")]}, tmp_path / "a.png", {}
    )
    assert paths == [tmp_path / "a.png", tmp_path / "a.pdf"]
    comment = Image.open(paths[0]).info["Comment"]
    assert "config_hash=abc123" in comment and "lammps_version=22Jul" in comment
    assert "figure=fig4_1_nf_vs_disorder" in comment and "project_version=" in comment
    law = make_figure("fig2_1_contact_law", {}, str(tmp_path / "law.png"), {"delta_cohesion": 0.01})
    assert law == [tmp_path / "law.png", tmp_path / "law.pdf"]
    info = Image.open(law[0]).info["Comment"]
    assert "figure=fig2_1_contact_law" in info and "config_hash" not in info
