"""The figure rule's table (``forcechains.study.figure_table``): which figures a sweep draws, the
files each reads and the settings it passes, by the rules its docstring states; docs/figures.md."""

from collections import Counter

import pytest

from forcechains.config import layout
from forcechains.config.build import default_config
from forcechains.config.variants import cases
from forcechains.study import figure_table as ft
from tests import figure_page

#: What each figure reads, by input name, and the case file behind each (the dataset figures
#: read ``layout.dataset()``): the names the figure step's readers take (``study.figures``).
READS = {
    "fig2_2_initial_packings": {"data": "initial.data", "meta": "packing.json"},
    "fig2_3_stress_maps": {"states": "state.nc"},
    "fig2_4_network": {"states": "state.nc", "graph": "chains.graphml"},
    "fig_chains_by_definition": {"states": "state.nc", "graph": "chains.graphml"},
    "fig_chain_sizes": {"chains": "chains.json"},
    "fig4_4_stress_cdf": {"states": "state.nc"},
}
SWEEP = {
    "disorder": {"D_size": [0.0, 0.05, 0.2, 0.8], "D_cohesion": [0.0]},
    "cohesion": {"D_size": [0.2, 0.8], "D_cohesion": [0.0, 0.1, 1.0]},
}


def table(**config):
    c = default_config(**config)
    return c, ft.figure_table(c, cases(c))


def files(value) -> list[str]:
    return value if isinstance(value, list) else [value]


def test_nearest_is_the_closest_value_and_the_smaller_of_a_tie():
    assert ft.nearest([0.05, 0.2, 0.8], 0.1) == 0.05
    assert ft.nearest([-1.0, 0.9], 1.0) == 0.9
    assert ft.nearest([3, 1], 2) == ft.nearest([1, 3], 2) == 1


def test_case_file_is_the_plain_case_s_file_in_the_layout():
    assert ft.case_file(0.1, 0.5, 2, "state.nc") == layout.case_file("", "Dsize0.1_Dcoh0.5_seed2", "state.nc")


@pytest.mark.parametrize("sweeps", [None, SWEEP])
def test_every_figure_reads_files_the_case_rules_write_under_the_names_its_reader_takes(sweeps):
    """Every input is the dataset or a file the simulate/analyse rules write for a plain case of
    the config (one of every extra axis' default), under the input names the figure's reader
    takes; inputs paired by index (data with meta, states with graph) are one case's."""
    c, t = table(**({"sweeps": sweeps} if sweeps else {}))
    names = {k.name for k in cases(c) if not k.axes}
    for stem, row in t.items():
        if stem == "fig2_1_contact_law":
            assert row["inputs"] == {}
            continue
        want = READS.get(stem, {"dataset": None})
        assert set(row["inputs"]) == set(want), stem
        for key, file in want.items():
            if file is None:
                assert row["inputs"][key] == layout.dataset()
                continue
            got = files(row["inputs"][key])
            assert got and all(p.endswith("/" + file) for p in got), (stem, key)
            assert {p.split("/")[-2] for p in got} <= names
            assert got == [layout.case_file("", p.split("/")[-2], file) for p in got]
        dirs = [[p.split("/")[-2] for p in files(v)] for v in row["inputs"].values()]
        assert all(d == dirs[0] for d in dirs), stem


def test_pictures_are_the_first_seeds_cohesionless_cases_nearest_0_1_and_1():
    """Figs. 2.2-2.3 show the first seed's cohesionless cases at the D_size nearest 0.1 and 1
    (here 0.05 and 0.8), fig. 2.4 and the definitions' picture the one nearest 1."""
    c, t = table(sweeps=SWEEP, seeds=[5, 3])
    picture = ["Dsize0.05_Dcoh0.0_seed3", "Dsize0.8_Dcoh0.0_seed3"]
    assert t["fig2_2_initial_packings"]["params"] == {"D_sizes": [0.05, 0.8]}
    for stem, key in (("fig2_2_initial_packings", "data"), ("fig2_2_initial_packings", "meta"),
                      ("fig2_3_stress_maps", "states")):  # fmt: skip
        assert [p.split("/")[-2] for p in t[stem]["inputs"][key]] == picture
    for stem in ("fig2_4_network", "fig_chains_by_definition"):
        assert t[stem]["inputs"] == {
            "states": [ft.case_file(0.8, 0.0, 3, "state.nc")],
            "graph": [ft.case_file(0.8, 0.0, 3, "chains.graphml")],
        }
    assert t["fig2_3_stress_maps"]["params"] == {"pressure": c["physics"]["pressure"]}
    assert t["fig_chains_by_definition"]["params"] == {
        k: c["analysis"][k] for k in ("peters_tolerance", "peters_min_length", "tie_tol")
    }


def test_distributions_pool_every_seed_and_cohesion_at_the_cohesion_sizes_nearest_0_1_and_1():
    """Fig. 4.4 and the chain sizes read every seed's every D_cohesion at the D_size (of those
    with two D_cohesion or more: 0.2, 0.8) nearest 0.1 and 1; both say how many seeds."""
    c, t = table(sweeps=SWEEP, seeds=[5, 3])
    want = {(d, dc, s) for d in (0.2, 0.8) for dc in (0.0, 0.1, 1.0) for s in (3, 5)}
    for stem, key, file in (("fig4_4_stress_cdf", "states", "state.nc"),
                            ("fig_chain_sizes", "chains", "chains.json")):  # fmt: skip
        got = t[stem]["inputs"][key]
        assert Counter(got) == Counter(ft.case_file(*k, file) for k in want)
    assert t["fig4_4_stress_cdf"]["params"] == {"n_seeds": 2}
    assert t["fig_chain_sizes"]["params"] == {"title": "all chains of 2 seed(s) pooled per group"}
    assert t["fig4_3_nf_vs_cohesion"]["params"] == {"D_sizes": [0.2, 0.8]}


def test_rdf_panels_are_the_papers_d_sizes_swept_else_every_cohesionless_d_size():
    """Fig. 4.2 shows the paper's panels (0, 0.005, 0.01, 0.05, 0.1, 1) the sweep has, else
    every cohesionless D_size; the dataset figures need two cohesionless D_size or more."""
    _, t = table(sweeps=SWEEP)
    assert t["fig4_2_rdf"]["params"] == {"D_sizes": [0.0, 0.05]}
    _, t = table(sweeps={"d": {"D_size": [0.3, 0.7], "D_cohesion": [0.0]}})
    assert t["fig4_2_rdf"]["params"] == {"D_sizes": [0.3, 0.7]}
    assert "fig4_3_nf_vs_cohesion" not in t and "fig_chain_sizes" not in t and "fig4_4_stress_cdf" not in t
    _, t = table(sweeps={"one": {"D_size": [0.3], "D_cohesion": [0.0, 0.5]}})
    dataset = {"fig4_1_nf_vs_disorder", "fig4_2_rdf", "fig_nf_by_definition", "fig_nf_paper_and_prototype"}
    assert not dataset & set(t) and "fig_contact_number_vs_disorder" not in t
    assert t["fig4_3_nf_vs_cohesion"]["params"] == {"D_sizes": [0.3]}
    assert "fig2_2_initial_packings" in t and "fig_nf_vs_order" in t


def test_without_a_cohesionless_case_no_picture_is_drawn():
    _, t = table(sweeps={"c": {"D_size": [0.3], "D_cohesion": [0.1, 0.5]}})
    assert sorted(t) == [
        "fig2_1_contact_law",
        "fig4_3_nf_vs_cohesion",
        "fig4_4_stress_cdf",
        "fig_chain_sizes",
    ]


def test_only_plain_cases_count_and_an_axis_varied_draws_n_f_against_it():
    """Cases off an extra axis' default leave the paper's figures as the plain cases make them;
    an axis with two values or more gets N_F against it, with its name as the setting."""
    base = {"D_size": [0.1, 1.0], "D_cohesion": [0.0, 0.5]}
    _, plain = table(sweeps={"s": base})
    _, varied = table(sweeps={"s": base | {"physics.pressure": [4.0, 8.0]}})
    extra = varied.pop("fig_nf_vs_pressure")
    assert varied == plain
    assert extra == dict(
        label="beyond the paper",
        shows="N_F against pressure",
        axes=("pressure", "D_size", "D_cohesion"),
        inputs={"dataset": layout.dataset()},
        params={"axis": "pressure"},
        category="Sweep axes",
    )
    _, single = table(sweeps={"s": base | {"physics.pressure": [8.0]}})
    assert "fig_nf_vs_pressure" not in single
    _, variants = table(
        sweeps={"s": base | {"variant": {"model": {}, "wide": {"physics.delta_cohesion": 0.02}}}}
    )
    assert variants["fig_nf_vs_variant"]["params"] == {"axis": "variant"}


def test_the_contact_law_figure_takes_the_configs_cohesive_range():
    c, t = table()
    assert t["fig2_1_contact_law"] == dict(
        label="Fig. 2.1b",
        shows="the contact law",
        axes=(),
        inputs={},
        params={"delta_cohesion": c["physics"]["delta_cohesion"]},
    )


def test_labels_are_the_papers_figure_numbers_and_the_rest_is_beyond_the_paper():
    """A figure named ``fig<a>_<b>_...`` is the paper's Fig. a.b (2.1b, the law's panel),
    in the report's "Paper figures"; every other is "beyond the paper", with a category."""
    _, t = table()
    for stem, row in t.items():
        parts = stem.split("_")
        if parts[0][3:].isdigit():
            assert row["label"].startswith(f"Fig. {parts[0][3:]}.{parts[1]}"), stem
            assert "category" not in row
        else:
            assert row["label"] == "beyond the paper" and row["category"], stem


def test_docs_figures_md_is_generated_from_the_default_configs_table():
    """docs/figures.md equals what tests/figure_page.py makes of the default config's table."""
    assert (figure_page.ROOT / "docs" / "figures.md").read_text() == figure_page.render()
