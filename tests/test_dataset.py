"""Dataset assembly: grid, NaN where not run, refusal to mix physics."""

import numpy as np
import pytest

from forcechains.study.dataset import SCALARS, AggregationError, assemble


def record(ds, dc, seed, nf, converged=1, K=1e5):
    rec = {k: 0.0 for k in SCALARS}
    rec.update(
        name=f"{ds}-{dc}-{seed}",
        D_size=ds,
        D_cohesion=dc,
        seed=seed,
        N_F=nf,
        converged=converged,
        r=np.array([0.5, 1.5]),
        g_r=np.array([0.0, 1.0]),
        attrs={"K_rep": K, "pressure": 4.0, "indenter": "plate"},
    )
    return rec


def test_grid_and_nan_for_missing():
    out = assemble(
        [record(0.0, 0.0, 1, 0.0), record(1.0, 0.5, 1, 0.3), record(1.0, 0.0, 2, 0.4, converged=0)]
    )
    assert out.sizes == {"D_size": 2, "D_cohesion": 2, "seed": 2, "r": 2}
    assert out["N_F"].sel(D_size=1.0, D_cohesion=0.5, seed=1) == 0.3
    assert np.isnan(out["N_F"].sel(D_size=0.0, D_cohesion=0.5, seed=1))
    assert out["converged"].sel(D_size=0.0, D_cohesion=0.5, seed=1) == -1
    assert out["converged"].sel(D_size=1.0, D_cohesion=0.0, seed=2) == 0
    assert out["N_F"].attrs["units"] == "1" and "description" in out["g_r"].attrs


def test_refuses_mixed_physics():
    with pytest.raises(AggregationError, match="K_rep"):
        assemble([record(0.0, 0.0, 1, 0.0), record(1.0, 0.0, 1, 0.1, K=2e5)])
    with pytest.raises(AggregationError, match="no cases"):
        assemble([])


def test_refuses_mixed_protocol_and_cohesive_range():
    a, b = record(0.0, 0.0, 1, 0.0), record(1.0, 0.0, 1, 0.1)
    a["attrs"]["protocol_timestep"], b["attrs"]["protocol_timestep"] = 5e-4, 1e-4
    with pytest.raises(AggregationError, match="protocol_timestep"):
        assemble([a, b])
    c, d = record(1.0, 0.5, 1, 0.1), record(1.0, 1.0, 1, 0.1)
    c["attrs"]["delta_cohesion"], d["attrs"]["delta_cohesion"] = 0.01, 0.02
    with pytest.raises(AggregationError, match="delta_cohesion"):
        assemble([c, d])
    e = record(0.0, 0.0, 1, 0.0)
    e["attrs"]["delta_cohesion"] = 0.02  # irrelevant without cohesion: accepted
    assemble([e, c])


def test_state_missing_a_variable_is_named(fixture_state_file, tmp_path):
    """A state.nc without sigma_yy is refused by the chains step, which names the file and
    the variable and writes nothing."""
    import xarray as xr

    from forcechains.simulate.readers import ReadError
    from forcechains.steps import chains

    with xr.open_dataset(fixture_state_file) as ds:
        ds.load().drop_vars("sigma_yy").to_netcdf(tmp_path / "broken.nc")
    with pytest.raises(ReadError, match=r"broken.nc: state lacks variables \['sigma_yy'\]"):
        chains(
            tmp_path / "broken.nc",
            tmp_path / "c.json",
            tmp_path / "g.graphml",
            min_size=4,
            tie_tol=1e-3,
            edge_mean="magnitude",
            peters_tolerance=45.0,
            peters_min_length=3,
        )
    assert not (tmp_path / "c.json").exists()
    (tmp_path / "garbage.nc").write_text("not netcdf")
    with pytest.raises(ReadError, match="garbage.nc: not a readable netCDF"):
        chains(
            tmp_path / "garbage.nc",
            tmp_path / "c.json",
            tmp_path / "g.graphml",
            min_size=4,
            tie_tol=1e-3,
            edge_mean="magnitude",
            peters_tolerance=45.0,
            peters_min_length=3,
        )


def test_the_reading_that_produced_N_F_is_recorded_and_never_mixed():
    """forcechains.nc says which edge reading (and tie margin, chain size) produced N_F,
    on the dataset and on N_F itself; cases of different readings are refused."""
    reading = {
        "edge_mean": "magnitude",
        "tie_tol": 1e-3,
        "min_chain_size": 4,
        "peters_tolerance": 45.0,
        "peters_min_length": 3,
    }
    a, b = record(0.0, 0.0, 1, 0.0), record(1.0, 0.0, 1, 0.4)
    a["reading"], b["reading"] = dict(reading), dict(reading)
    out = assemble([a, b])
    assert out.attrs["edge_mean"] == "magnitude" and out["N_F"].attrs["edge_mean"] == "magnitude"
    assert out.attrs["tie_tol"] == 1e-3 and out.attrs["min_chain_size"] == 4
    assert out.attrs["peters_tolerance"] == 45.0 and out.attrs["peters_min_length"] == 3
    b["reading"]["peters_tolerance"] = 30.0
    with pytest.raises(AggregationError, match=r"peters_tolerance: \['30.0', '45.0'\]"):
        assemble([a, b])
    b["reading"]["peters_tolerance"] = 45.0
    b["reading"]["edge_mean"] = "signed"
    with pytest.raises(AggregationError, match=r"edge_mean: \['magnitude', 'signed'\]"):
        assemble([a, b])
    del a["reading"]["peters_tolerance"], b["reading"]["peters_tolerance"]
    b["reading"]["edge_mean"] = "magnitude"
    assert "peters_tolerance" not in assemble([a, b]).attrs  # files made before the key: not recorded


def test_the_amorphous_reference_enters_as_ref_variables_and_leaves_the_sweep_alone():
    """attach_reference: the reference's cases (its own dataset) become ref_<name> variables
    over (ref_D_size, ref_seed[, r]) with their units and a description naming the reference;
    every variable of the sweep stays as it was; a reference with other g(r) bins or with
    cohesion is refused."""
    from forcechains.study.dataset import REFERENCE_VARIABLES, attach_reference

    sweep = assemble([record(0.0, 0.0, 1, 0.0), record(1.0, 0.0, 1, 0.4), record(1.0, 0.0, 2, 0.41)])
    refs = [record(1.0, 0.0, s, 0.39) for s in (1, 2, 3)]
    for k, rec in enumerate(refs):
        rec.update(psi6=0.64 + 0.01 * k, psi6_global=0.06, g_first_min=0.36)
    ref = assemble(refs)
    out = attach_reference(sweep, ref)
    for name in REFERENCE_VARIABLES:
        assert f"ref_{name}" in out
    assert out["ref_psi6"].dims == ("ref_D_size", "ref_seed")
    assert out["ref_g_r"].dims == ("ref_D_size", "ref_seed", "r")
    assert list(out["ref_seed"].values) == [1, 2, 3] and list(out["ref_D_size"].values) == [1.0]
    assert out["ref_psi6"].sel(ref_D_size=1.0, ref_seed=2) == pytest.approx(0.65)
    assert out["ref_psi6"].attrs["description"].startswith("amorphous reference: ")
    assert out["ref_psi6_global"].attrs["units"] == "1"
    for name in sweep.data_vars:
        assert out[name].equals(sweep[name]), name
    assert "ref_psi6" not in sweep
    other_bins = [dict(r, r=np.array([0.5, 2.5])) for r in refs]
    with pytest.raises(AggregationError, match="bins"):
        attach_reference(sweep, assemble(other_bins))
    with pytest.raises(AggregationError, match="D_cohesion"):
        attach_reference(sweep, assemble([*refs, record(1.0, 0.5, 1, 0.3)]))


def test_the_rdf_step_records_local_and_global_order_and_the_first_minimum(fixture_state_file, tmp_path):
    """rdf.nc carries psi6 (local), psi6_global and g_first_min of the case; load_case puts
    them in its record."""
    import xarray as xr

    from forcechains.analyse.order import order_parameters
    from forcechains.analyse.rdf import first_minimum
    from forcechains.analyse.state import open_state
    from forcechains.steps import radial_distribution

    radial_distribution(fixture_state_file, tmp_path / "rdf.nc", r_max=2.0, dr=0.05)
    st = open_state(fixture_state_file)
    local, glob = order_parameters(st["x"].values, st["y"].values, st.attrs["Lx"], st.attrs["y_indenter"])
    with xr.open_dataset(tmp_path / "rdf.nc") as rd:
        assert rd.attrs["psi6"] == local and rd.attrs["psi6_global"] == glob
        assert rd.attrs["g_first_min"] == first_minimum(rd["r"].values, rd["g_r"].values)


def test_an_extra_axis_is_a_dimension_with_its_units_and_the_claims_read_its_default():
    """A pressure sweep (forcechains.config.axes): a `pressure` dimension between D_cohesion and seed
    with the axis' units, config key and default; the cases may differ in pressure, which is
    then no dataset attribute; at_default selects the default (or the nearest value)."""
    from forcechains.study.axis_select import at_default, extra_dims
    from tests.test_claims import check

    axis = {"name": "pressure", "config_key": "physics.pressure", "units": "force / d", "description": "load"}
    recs = []
    for p, nf in ((1.0, 0.2), (4.0, 0.3), (16.0, 0.4)):
        for seed in (1, 2):
            r = record(1.0, 0.0, seed, nf + 0.01 * seed)
            r["attrs"] = {"K_rep": 1e5, "pressure": p, "indenter": "plate"}
            recs.append({**r, "axes": {"pressure": p}})
    out = assemble(recs, axes=[{**axis, "default": 4.0}])
    assert out["N_F"].dims == ("D_size", "D_cohesion", "pressure", "seed")
    assert list(out["pressure"].values) == [1.0, 4.0, 16.0]
    assert out["pressure"].attrs["units"] == "force / d" and "pressure" not in out.attrs
    assert extra_dims(out) == ["pressure"]
    sel = at_default(out)
    assert "pressure" not in sel.dims and sel.attrs["axes_selected"] == "pressure = 4 (the default)"
    assert float(sel["N_F"].sel(D_size=1.0, D_cohesion=0.0, seed=2)) == pytest.approx(0.32)
    assert {c.name for c in check(out)} == {c.name for c in check(sel)}
    off = assemble(recs, axes=[{**axis, "default": 5.0}])
    assert at_default(off).attrs["axes_selected"] == "pressure = 4 (nearest the default 5)"
    with pytest.raises(AggregationError, match="pressure"):  # without the axis: mixed physics
        assemble([{k: v for k, v in r.items() if k != "axes"} for r in recs])


#: An extra axis of the tests' sweeps: the load.
PRESSURE = {"name": "pressure", "config_key": "physics.pressure", "units": "force / d", "description": "load"}


def pressure_records(seeds) -> list[dict]:
    """Case records over D_size 0.1 and 1 at pressure 1, 4 and 16 (the extra axis PRESSURE),
    N_F = 0.1 pressure + 0.01 seed."""
    return [
        {
            **record(d, 0.0, s, 0.1 * p + 0.01 * s),
            "attrs": {"K_rep": 1e5, "pressure": p, "indenter": "plate"},
            "axes": {"pressure": p},
        }
        for d in (0.1, 1.0)
        for p in (1.0, 4.0, 16.0)
        for s in seeds
    ]


def test_the_nf_against_an_axis_figure_names_the_axis_and_its_units():
    from forcechains.study.axis_figures import nf_vs_axis

    fig = nf_vs_axis(assemble(pressure_records((1, 2, 3)), axes=[{**PRESSURE, "default": 4.0}]), "pressure")
    ax = fig.axes[0]
    assert ax.get_xlabel() == "physics.pressure [force / d]" and ax.get_xscale() == "log"
    assert len(ax.get_legend().get_texts()) == 2
    with pytest.raises(ValueError, match="extra axes"):
        nf_vs_axis(assemble(pressure_records((1, 2, 3)), axes=[{**PRESSURE, "default": 4.0}]), "rows")


def test_the_axis_summary_table_has_a_row_per_value_and_names_its_command():
    from forcechains.study.axis_summary import summary

    axis = {"name": "pressure", "config_key": "physics.pressure", "units": "force / d", "description": "load"}
    recs = [
        {
            **record(1.0, 0.0, s, 0.1 * p + 0.01 * s),
            "attrs": {"K_rep": 1e5, "pressure": p, "indenter": "plate"},
            "axes": {"pressure": p},
        }
        for p in (1.0, 4.0, 16.0)
        for s in (1, 2, 3)
    ]
    text = summary(assemble(recs, axes=[{**axis, "default": 4.0}]), "pressure", "snakemake --cores 2")
    rows = [ln for ln in text.splitlines() if ln.startswith("| 1 |")]
    assert len(rows) == 3 and "| 16 | 3/3 | 1.620 ± 0.010 |" in rows[2], rows
    assert "Made by `snakemake --cores 2`" in text and "physics.pressure" in text


def test_a_named_axis_is_a_text_dimension_in_its_listed_order_and_the_claims_read_its_default(tmp_path):
    """A choice (indenter) and a named set (variant) are dimensions whose coordinates are the
    values' names, in the order the config lists them (not sorted); the settings they vary are
    no dataset attribute; the netCDF file keeps them; at_default reads the default, or the
    first value where the default was not run; the N_F figure puts them on a categorical x."""
    import matplotlib.pyplot as plt
    import xarray as xr

    from forcechains.study.axis_figures import nf_vs_axis
    from forcechains.study.axis_select import at_default

    ind = {
        "name": "indenter",
        "config_key": "system.indenter",
        "units": "",
        "description": "indenter",
        "default": "plate",
        "sets": "system.indenter",
        "values": ["plate", "points"],
    }
    var = {
        "name": "variant",
        "config_key": "variant",
        "units": "",
        "description": "named sets",
        "default": "model",
        "sets": "protocol.damping",
        "values": ["model", "damping_3", "damping_0.1"],
    }
    recs = []
    for i, indenter in enumerate(("points", "plate")):
        for j, (v, damping) in enumerate((("damping_3", 3.0), ("model", 1.0), ("damping_0.1", 0.1))):
            for seed in (1, 2):
                r = record(1.0, 0.0, seed, 0.1 * i + 0.01 * j + 0.001 * seed)
                r["attrs"] = {"K_rep": 1e5, "pressure": 4.0, "indenter": indenter,
                              "system_indenter": indenter, "protocol_damping": damping}  # fmt: skip
                recs.append({**r, "axes": {"indenter": indenter, "variant": v}})
    out = assemble(recs, axes=[ind, var])
    assert out["N_F"].dims == ("D_size", "D_cohesion", "indenter", "variant", "seed")
    assert list(out["variant"].values) == ["model", "damping_3", "damping_0.1"]
    assert list(out["indenter"].values) == ["plate", "points"]
    assert "indenter" not in out.attrs and "protocol_damping" not in out.attrs
    assert "values" not in out["variant"].attrs and out["variant"].attrs["sets"] == "protocol.damping"
    path = tmp_path / "named.nc"
    out.to_netcdf(path)
    with xr.open_dataset(path) as back:
        assert list(back["variant"].values) == ["model", "damping_3", "damping_0.1"]
        sel = at_default(back.load())
    assert sel.attrs["axes_selected"] == "indenter = plate (the default); variant = model (the default)"
    assert float(sel["N_F"].sel(D_size=1.0, D_cohesion=0.0, seed=2)) == pytest.approx(0.1 + 0.01 + 0.002)
    no_model = out.sel(variant=["damping_3", "damping_0.1"])
    assert (
        "variant = damping_3 (the first; the default model was not run)"
        in at_default(no_model).attrs["axes_selected"]
    )
    fig = nf_vs_axis(out, "variant")
    ax = fig.axes[0]
    assert [t.get_text() for t in ax.get_xticklabels()] == ["model", "damping_3", "damping_0.1"]
    assert "variant" in ax.get_xlabel() and "default model" in ax.get_title()
    # at the default indenter (plate), the curve's points are N_F's seed means in listed order
    y = ax.get_lines()[0].get_ydata()
    assert y == pytest.approx([0.1 + 0.01 + 0.0015, 0.1 + 0.0015, 0.1 + 0.02 + 0.0015])
    plt.close(fig)


def test_each_reference_variable_keeps_its_attributes_and_the_dataset_names_its_reference():
    """attach_reference's metadata: each ref_<name> keeps its variable's attributes (units)
    under the description 'amorphous reference: <its description, else its name>', has no
    D_cohesion left, and the reference's coordinates say what they are; the dataset records
    the amorphous start and the reference's config hash when the reference has one. Bins that
    differ are refused in words."""
    from forcechains.study.dataset import REFERENCE_VARIABLES, attach_reference

    sweep = assemble([record(0.0, 0.0, 1, 0.0), record(1.0, 0.0, 1, 0.4)])
    ref = assemble([record(1.0, 0.0, s, 0.39) for s in (1, 2)])
    ref["psi6"].attrs = {"units": "1", "description": "local order"}
    ref["steps"].attrs = {"units": "steps"}
    ref["D_size"].attrs = {}
    out = attach_reference(sweep, ref)
    assert out["ref_psi6"].attrs == {"units": "1", "description": "amorphous reference: local order"}
    assert out["ref_steps"].attrs == {"units": "steps", "description": "amorphous reference: steps"}
    for name in REFERENCE_VARIABLES:
        assert "D_cohesion" not in out[f"ref_{name}"].coords, name
    assert out["ref_D_size"].attrs == {
        "description": "D_size of the amorphous reference's packings",
        "units": "1",
    }
    assert (
        out["ref_seed"].attrs["description"] == "seed of an amorphous reference packing (A/B and positions)"
    )
    assert out.attrs["reference_start"] == "amorphous" and "reference_config_hash" not in out.attrs
    ref.attrs["config_hash"] = "abc123"
    assert attach_reference(sweep, ref).attrs["reference_config_hash"] == "abc123"
    ref["r"] = ref["r"] + 0.25
    with pytest.raises(AggregationError) as err:
        attach_reference(sweep, ref)
    assert str(err.value) == "the amorphous reference's g(r) bins differ from the sweep's"
