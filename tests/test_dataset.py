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
