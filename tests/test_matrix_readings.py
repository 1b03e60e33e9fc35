"""The matrix's readings beyond the first twelve (matrix.py docstring): the branch split, the
prototype's node threshold, component cut and pair rows, each on the model's reading, and the
prototype's readings together."""

import numpy as np
import pytest
import xarray as xr

from forcechains.analyse.readings import (
    MORE_READINGS,
    PROTOTYPE_MIN_SIZE,
    all_readings,
    label,
    nf_under,
    prototype_rows,
    readings,
)
from forcechains.analyse.stress import resplit_sigma_yy
from tests.conftest import model_chains

KW = dict(min_size=4, tie_tol=1e-3)


def test_the_twelve_come_first_unchanged_then_each_more_reading_on_the_model():
    """The first twelve readings and their labels are the existing ones (the model's first);
    each further one differs from the model's reading in the choices it names; labels are
    unique. The prototype's notebook cut (<= 3 removed) is the model's min_size 4, so it has
    no row of its own."""
    rs = all_readings()
    assert rs[:12] == readings()
    assert label(rs[0]) == "magnitude, boundary included, sigma"
    assert len(rs) == 12 + len(MORE_READINGS) and len({label(r) for r in rs}) == len(rs)
    for r, more in zip(rs[12:], MORE_READINGS, strict=True):
        assert r == rs[0] | more
    assert {"min_size": 4} not in MORE_READINGS and PROTOTYPE_MIN_SIZE == 26
    assert "components of <= 25 removed" in label(rs[0] | {"min_size": 26})


def test_each_more_reading_is_the_kernel_with_that_choice(fixture_state):
    """On a state LAMMPS wrote: the branch reading judges nodes by the resplit sigma_yy; the
    percentile reading, the cut and the pair rows are force_chains with that option."""
    st = fixture_state
    ids, sigma = st["id"].values, st["sigma_yy"].values
    pairs = tuple(st[v].values for v in ("pair_i", "pair_j", "force"))
    model = readings()[0]
    where = (st[v].values for v in ("radius", "x", "y"))
    branch = resplit_sigma_yy(ids, *where, sigma, *pairs, float(st.attrs["Lx"]), "branch")
    assert not np.allclose(branch, sigma)  # D_size 1: unequal radii
    assert (
        nf_under(st, model | {"split": "branch"}, **KW, min_length=3)
        == model_chains(ids, branch, *pairs, **KW).N_F
    )
    p60 = model_chains(ids, sigma, *pairs, node_threshold="percentile60", **KW)
    assert nf_under(st, model | {"node_threshold": "percentile60"}, **KW, min_length=3) == p60.N_F
    cut = model_chains(ids, sigma, *pairs, min_size=26, tie_tol=1e-3).N_F
    assert nf_under(st, model | {"min_size": 26}, **KW, min_length=3) == cut
    rows = prototype_rows(st)
    every = model_chains(ids, sigma, *rows, pair_rows="all", **KW).N_F
    assert nf_under(st, model | {"pair_rows": "prototype"}, **KW, min_length=3) == every


def grid_state(gap):
    """Four grains of radius 0.5 in a row at spacing 1 (in contact, F = 10), periodic in
    x with Lx = 4 (grain 4 touches grain 1 across the boundary), and grain 5 above grain 1
    at centre distance 1 + gap."""
    x = np.array([0.5, 1.5, 2.5, 3.5, 0.5])
    y = np.array([0.5, 0.5, 0.5, 0.5, 1.5 + gap])
    ds = xr.Dataset(
        {
            "id": ("particle", np.arange(1, 6)),
            "radius": ("particle", np.full(5, 0.5)),
            "x": ("particle", x),
            "y": ("particle", y),
            "pair_i": ("pair", np.array([1, 2, 3, 4])),
            "pair_j": ("pair", np.array([2, 3, 4, 1])),
            "force": ("pair", np.full(4, 10.0)),
        },
        attrs={"Lx": 4.0},
    )
    return ds


@pytest.mark.parametrize(("gap", "extra"), [(0.05, 1), (0.15, 0)])
def test_prototype_rows_add_every_pair_within_1_1_r_rep_with_zero_force(gap, extra):
    """The state's pairs stay as they are (the periodic one included, not doubled); a
    neighbour 5 % beyond contact joins with F = 0, one 15 % beyond does not; the two
    diagonal neighbours of grain 5 (distance > 1.1) neither."""
    pi, pj, f = prototype_rows(grid_state(gap))
    assert list(pi[:4]) == [1, 2, 3, 4] and list(f[:4]) == [10.0] * 4
    assert len(f) == 4 + extra and np.all(f[4:] == 0.0)
    if extra:
        assert {int(pi[4]), int(pj[4])} == {1, 5}


def test_chains_under_each_reading_are_the_kernel_on_that_readings_inputs(fixture_state):
    """chains_under of every reading of the paper's definition is force_chains on the inputs
    the reading names (the node stress, resplit by branch and times pi R^2 for the virial;
    boundary rows excluded; the prototype's pair rows; its node threshold and cut): the same
    normalised stresses, chain graph and N_F. Readings that change the inputs do change them."""
    from forcechains.analyse.chains import force_chains
    from forcechains.analyse.readings import MODEL, boundary_rows, chains_under

    st = fixture_state
    ids, sigma = st["id"].values, st["sigma_yy"].values
    where = tuple(st[v].values for v in ("radius", "x", "y"))
    pairs = tuple(st[v].values for v in ("pair_i", "pair_j", "force"))
    seen = {}
    for reading in all_readings():
        if reading.get("definition") == "peters":
            continue
        r = MODEL | reading
        stress = sigma
        if r["split"] == "branch":
            stress = resplit_sigma_yy(ids, *where, sigma, *pairs, float(st.attrs["Lx"]), "branch")
        if r["stress"] == "virial":
            stress = stress * np.pi * st["radius"].values ** 2
        rows = prototype_rows(st) if r["pair_rows"] == "prototype" else pairs
        want = force_chains(
            ids, stress, *rows, min_size=r["min_size"] or 4, tie_tol=1e-3, edge_mean=r["edge_mean"],
            exclude=boundary_rows(st) if r["boundary_rows"] == "excluded" else (),
            node_threshold=r["node_threshold"],
            pair_rows="all" if r["pair_rows"] == "prototype" else "nonzero",
        )  # fmt: skip
        got = chains_under(st, reading, **KW, min_length=3)
        assert np.array_equal(got.normalized_stress, want.normalized_stress), label(reading)
        assert sorted(got.graph.edges) == sorted(want.graph.edges), label(reading)
        assert got.N_F == want.N_F and got.n_nodes_before == want.n_nodes_before, label(reading)
        seen[label(reading)] = (got.normalized_stress, sorted(got.graph.nodes), got.graph.number_of_edges())
    model = seen[label(readings()[0])]
    for more in ({"split": "branch"}, {"stress": "virial"}):
        assert not np.allclose(seen[label(readings()[0] | more)][0], model[0]), more
    assert seen[label(readings()[0] | {"boundary_rows": "excluded"})][1] != model[1]


def test_the_prototype_pair_rows_reach_the_chains_through_chains_under():
    """Four grains in a periodic row and a fifth 5 % beyond contact above grain 1: the
    prototype's zero-force row lowers the edge mean, so the weaker contact (F = 8 against 10)
    becomes an edge under the prototype's pair rows and not under the model's."""
    from forcechains.analyse.readings import MODEL, chains_under

    st = grid_state(0.05).assign(
        force=("pair", np.array([10.0, 10.0, 8.0, 10.0])),
        sigma_yy=("particle", np.array([-2.0, -2.0, -2.0, -2.0, -0.1])),
    )
    model = chains_under(st, dict(MODEL), **KW, min_length=3)
    prototype = chains_under(st, MODEL | {"pair_rows": "prototype"}, **KW, min_length=3)
    assert sorted(model.graph.edges) == [(1, 2), (1, 4), (2, 3)]
    assert sorted(prototype.graph.edges) == [(1, 2), (1, 4), (2, 3), (3, 4)]
    # the model's rows are the nonzero ones: a zero-force row of the state's own is no row of it
    zero = st.drop_dims("pair").assign(
        pair_i=("pair", np.array([1, 2, 3, 4, 1])),
        pair_j=("pair", np.array([2, 3, 4, 1, 5])),
        force=("pair", np.array([10.0, 10.0, 8.0, 10.0, 0.0])),
    )
    assert sorted(chains_under(zero, dict(MODEL), **KW, min_length=3).graph.edges) == [(1, 2), (1, 4), (2, 3)]


def test_the_compared_definitions_are_the_stated_reading_the_prototype_and_peters():
    """The definitions the results compare, by name: the model's reading (a copy), the
    prototype's node threshold and cut on it, Peters et al. at 30, 45 and 60 degrees; each is
    a row of the claims matrix (its label is a reading's)."""
    from forcechains.analyse.readings import MODEL, compared_definitions

    defs = compared_definitions()
    assert list(defs) == [
        "paper (stated reading)", "authors' prototype",
        "Peters et al., 30 deg", "Peters et al., 45 deg", "Peters et al., 60 deg",
    ]  # fmt: skip
    assert defs["paper (stated reading)"] == MODEL and defs["paper (stated reading)"] is not MODEL
    assert defs["authors' prototype"] == MODEL | {"node_threshold": "percentile60", "min_size": 26}
    for t in (30, 45, 60):
        assert defs[f"Peters et al., {t} deg"] == MODEL | {"definition": "peters", "tolerance": float(t)}
    rows = {label(r) for r in all_readings()}
    assert all(label(r) in rows for r in defs.values())
