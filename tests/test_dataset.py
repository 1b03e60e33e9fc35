"""Dataset assembly: grid, NaN where not run, refusal to mix physics."""

import numpy as np
import pytest

from forcechains.dataset import SCALARS, AggregationError, assemble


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
        attrs={"K_rep": K, "pressure": 4.0},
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

    from forcechains.readers import ReadError
    from forcechains.steps import chains

    with xr.open_dataset(fixture_state_file) as ds:
        ds.load().drop_vars("sigma_yy").to_netcdf(tmp_path / "broken.nc")
    with pytest.raises(ReadError, match=r"broken.nc: state lacks variables \['sigma_yy'\]"):
        chains(tmp_path / "broken.nc", tmp_path / "c.json", tmp_path / "g.graphml", min_size=4, tie_tol=1e-3)
    assert not (tmp_path / "c.json").exists()
    (tmp_path / "garbage.nc").write_text("not netcdf")
    with pytest.raises(ReadError, match="garbage.nc: not a readable netCDF"):
        chains(tmp_path / "garbage.nc", tmp_path / "c.json", tmp_path / "g.graphml", min_size=4, tie_tol=1e-3)


def test_the_reading_that_produced_N_F_is_recorded_and_never_mixed():
    """forcechains.nc says which edge reading (and tie margin, chain size) produced N_F,
    on the dataset and on N_F itself; cases of different readings are refused."""
    reading = {"edge_mean": "magnitude", "tie_tol": 1e-3, "min_chain_size": 4}
    a, b = record(0.0, 0.0, 1, 0.0), record(1.0, 0.0, 1, 0.4)
    a["reading"], b["reading"] = dict(reading), dict(reading)
    out = assemble([a, b])
    assert out.attrs["edge_mean"] == "magnitude" and out["N_F"].attrs["edge_mean"] == "magnitude"
    assert out.attrs["tie_tol"] == 1e-3 and out.attrs["min_chain_size"] == 4
    b["reading"]["edge_mean"] = "signed"
    with pytest.raises(AggregationError, match=r"edge_mean: \['magnitude', 'signed'\]"):
        assemble([a, b])
