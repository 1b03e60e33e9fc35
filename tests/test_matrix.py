"""The robustness matrix's readings on a state real LAMMPS wrote (fixture: 6 x 6, D_size 1,
D_cohesion 0.5, point-row indenter, at equilibrium)."""

import numpy as np

from forcechains.chains import force_chains
from forcechains.matrix import boundary_rows, label, nf_under, readings, to_markdown


def test_readings_are_every_combination_the_model_first():
    """3 edge criteria x boundary rows in/out x sigma/virial = 12 readings; the first is the
    model's (magnitude, boundary rows included, sigma)."""
    rs = readings()
    assert len(rs) == 12 and len({label(r) for r in rs}) == 12
    assert rs[0] == {"edge_mean": "magnitude", "boundary_rows": "included", "stress": "sigma"}


def test_each_reading_is_the_kernel_with_that_choice(fixture_state):
    state = fixture_state
    """The model's reading is chains.force_chains as the pipeline calls it; excluding the
    boundary rows equals force_chains with those ids excluded (never more nodes); the virial
    reading judges nodes by sigma_yy pi R^2."""
    args = (state["id"].values, state["sigma_yy"].values, state["pair_i"].values, state["pair_j"].values)
    kw = dict(min_size=4, tie_tol=1e-3)
    model = dict(edge_mean="magnitude", boundary_rows="included", stress="sigma")
    assert nf_under(state, model, **kw) == force_chains(*args, state["force"].values, **kw).N_F
    out = dict(model, boundary_rows="excluded")
    ids = boundary_rows(state)
    assert 0 < ids.size < state.sizes["particle"]
    expected = force_chains(*args, state["force"].values, exclude=ids, **kw).N_F
    assert nf_under(state, out, **kw) == expected <= nf_under(state, model, **kw)
    virial = state["sigma_yy"].values * np.pi * state["radius"].values ** 2
    v = force_chains(args[0], virial, args[2], args[3], state["force"].values, **kw).N_F
    assert nf_under(state, dict(model, stress="virial"), **kw) == v


def test_markdown_marks_a_claim_that_changes_with_the_reading():
    """A claim whose verdict differs between readings is marked in the last row."""
    import pandas as pd

    rows = []
    for r, v in (("a", "holds"), ("b", "does not hold")):
        rows += [
            {"claim": "x", "statement": "x falls", "reading": r, "verdict": v},
            {"claim": "y", "statement": "|y| rises", "reading": r, "verdict": "holds"},
        ]
    md = to_markdown(pd.DataFrame(rows), 0.05, 0.02, "f.nc")
    assert md.splitlines()[-1] == "| *same verdict under every reading* | **no** | yes |"
    assert "\\|y\\|" in md


def test_a_study_gives_the_claims_of_each_variant():
    """The claims of each variant of a study, from its own data: a variant in which N_F
    rises with cohesion makes that claim fail there and only there."""
    import xarray as xr

    from forcechains.matrix import variant_matrix
    from tests.test_claims import PAPER, dataset

    rising = {**PAPER, "nf_coh": {0.1: [0.4, 0.45, 0.5], 1.0: [0.25, 0.3, 0.35]}}
    study = xr.concat([dataset(**PAPER), dataset(**rising)], dim="variant").assign_coords(
        variant=["model", "rising"]
    )
    table = variant_matrix(study, alpha=0.05, margin=0.02).set_index(["reading", "claim"])["verdict"]
    assert table["model", "cohesion"] == "holds" and table["rising", "cohesion"] == "does not hold"
    assert table["model", "decrease"] == table["rising", "decrease"] == "holds"
