"""state.nc from real LAMMPS dumps, checked against physical law (fixture: 6 x 6,
D_size = 1, D_cohesion = 0.5, under the plate, at equilibrium: tests/fixtures/make_fixtures.py)."""

import numpy as np
import pytest

from forcechains.analyse.state import build_state
from forcechains.model.contact import force
from forcechains.simulate.record import RunRecord
from tests.conftest import analysis

K = 1.0e5


@pytest.fixture
def state(fixture_state):
    return fixture_state


def test_contract(state):
    assert state.sizes["particle"] == 36
    for v in (
        "id",
        "type",
        "radius",
        "x",
        "y",
        "sigma_xx",
        "sigma_yy",
        "sigma_xy",
        "pair_i",
        "pair_j",
        "force",
    ):
        assert v in state
    for a in ("D_size", "D_cohesion", "seed", "K_rep", "pressure", "delta_cohesion", "steps"):
        assert a in state.attrs
    assert state.attrs["converged"] == 1
    assert set(np.unique(state["type"])) == {1, 2}
    assert "tension positive" in state["sigma_yy"].attrs["description"]


def test_stress_and_overlap_are_the_dump_s_by_hand(state, fixtures):
    """Each grain's sigma_xx, sigma_yy, sigma_xy is LAMMPS' S of that component (c_st[1],
    c_st[2], c_st[4] of the dump) over the disc's area pi R^2, and max_overlap is the largest
    (R_i + R_j - r) / min(R_i, R_j) over the grain pairs, recomputed here pair by pair."""
    from forcechains.simulate.readers import read_atoms

    _, atoms = read_atoms(fixtures / "small_atoms.dump")
    grains = atoms[atoms["type"] != 3].set_index("id").loc[state["id"].values]
    area = np.pi * grains["radius"].to_numpy() ** 2
    for k in ("xx", "yy", "xy"):
        assert np.array_equal(state[f"sigma_{k}"].values, grains[f"S_{k}"].to_numpy() / area), k
    R = dict(zip(state["id"].values, state["radius"].values, strict=True))
    overlaps = [
        (R[int(i)] + R[int(j)] - r) / min(R[int(i)], R[int(j)])
        for i, j, r in zip(
            state["pair_i"].values, state["pair_j"].values, state["distance"].values, strict=True
        )
    ]
    assert state.attrs["max_overlap"] == pytest.approx(max(overlaps), rel=1e-12)
    assert 0 < state.attrs["max_overlap"] < 0.05


def test_overlap_is_relative_to_the_smaller_disc(fixtures, tmp_path):
    """max_overlap measures (R_i + R_j - r) / min(R_i, R_j), the small-overlap model's
    validity: an A-B pair (R 0.55 and 0.45) listed 0.01 closer than contact reads
    0.01 / 0.45 = 0.0222 (by the larger disc it would be 0.0182)."""
    lines = (fixtures / "small_pairs.dump").read_text().splitlines()
    k = next(n for n in range(9, len(lines)) if sorted(lines[n].split()[2:4]) == ["1", "2"])
    parts = lines[k].split()
    lines[k] = " ".join(parts[:4] + [repr(1.0 - 0.01), parts[5]])
    bad = tmp_path / "pairs.dump"
    bad.write_text("\n".join(lines) + "\n")
    run = RunRecord.read(fixtures / "small_run.json")
    ds = build_state(
        fixtures / "small_atoms.dump", bad, run, fixture_attrs(fixtures), stress_tol=analysis()["stress_tol"]
    )
    assert ds.attrs["max_overlap"] == pytest.approx(0.01 / 0.45, rel=1e-9)


def test_the_pair_list_is_grain_pairs_only(fixtures, tmp_path):
    """The state's pairs are grain-grain pairs (docs/model.md, "Pair list"): a pair with the
    indenter's atom (as a point row has), appended to the fixture's dump, is not among them."""
    lines = (fixtures / "small_pairs.dump").read_text().splitlines()
    n = int(lines[3])
    lines[3] = str(n + 1)
    lines.append("36 37 1 3 0.5 1.0")  # grain 36 and the plate's atom (id 37, type 3)
    bad = tmp_path / "pairs.dump"
    bad.write_text("\n".join(lines) + "\n")
    run = RunRecord.read(fixtures / "small_run.json")
    ds = build_state(
        fixtures / "small_atoms.dump", bad, run, fixture_attrs(fixtures), stress_tol=analysis()["stress_tol"]
    )
    assert ds.sizes["pair"] == n
    assert 37 not in set(ds["pair_i"].values) | set(ds["pair_j"].values)


def test_engine_force_is_the_law(state):
    """Every grain-grain pair force LAMMPS applied equals the law of docs/model.md at its distance."""
    r = dict(zip(state["id"].values, state["radius"].values, strict=True))
    Ri = np.array([r[i] for i in state["pair_i"].values])
    Rj = np.array([r[j] for j in state["pair_j"].values])
    law = np.array(
        [force(d, a, b, K, 0.5 * K, 0.01) for d, a, b in zip(state["distance"].values, Ri, Rj, strict=True)]
    ).ravel()
    f = state["force"].values
    assert np.abs(f - law).max() <= 1e-9 * np.abs(f).max()
    assert (f < 0).any(), "cohesive fixture should have attractive pairs"


def test_every_grain_in_static_balance(fixtures):
    """Newton's first law, grain by grain: the net force on every grain, summed from the
    pair list LAMMPS wrote (F along the minimum-image centre line, repulsion positive), the
    bottom wall's contact K_rep (R - y)+ up and the plate's K_rep (R - (y_p - y))+ down,
    recomputed from the positions, is below the fixture's stop 1e-5 P a; the wall's and the
    plate's reactions, summed over grains, are each the load P L_x (to its balance 1e-6). The
    plate has no pair in the list: it acts on the grains only as a flat wall."""
    import json

    from forcechains.analyse.periodic import minimum_image
    from forcechains.simulate.readers import read_atoms, read_pairs

    _, atoms = read_atoms(fixtures / "small_atoms.dump")
    _, pairs = read_pairs(fixtures / "small_pairs.dump")
    meta = json.loads((fixtures / "small_packing.json").read_text())
    index = {int(i): k for k, i in enumerate(atoms["id"])}
    i, j = pairs["i"].map(index).to_numpy(), pairs["j"].map(index).to_numpy()
    x, y, R = (atoms[c].to_numpy() for c in ("x", "y", "radius"))
    dx, dy = minimum_image(x[i] - x[j], meta["Lx"]), y[i] - y[j]
    r = np.hypot(dx, dy)
    F = pairs["force"].to_numpy()
    fx, fy = np.zeros(len(atoms)), np.zeros(len(atoms))
    for k, sign in ((i, 1.0), (j, -1.0)):
        np.add.at(fx, k, sign * F * dx / r)
        np.add.at(fy, k, sign * F * dy / r)
    grain = atoms["type"].to_numpy() != 3
    (y_p,) = y[~grain]
    wall = np.where(grain, K * np.clip(R - y, 0.0, None), 0.0)
    plate = np.where(grain, K * np.clip(R - (y_p - y), 0.0, None), 0.0)
    fy += wall - plate
    load_per_column = 4.0 * meta["a"]
    assert np.hypot(fx, fy)[grain].max() < 1e-5 * load_per_column
    assert wall.sum() == pytest.approx(4.0 * meta["Lx"], rel=1e-6)
    assert plate.sum() == pytest.approx(4.0 * meta["Lx"], rel=1e-6)
    assert not ((pairs["type_i"] == 3) | (pairs["type_j"] == 3)).any()


def test_mean_stress_matches_load(state):
    """Virial theorem at static equilibrium (docs/model.md, "Measurements"): with every
    boundary contact counted in full, the grains' sigma_yy pi R^2 (LAMMPS' stress/atom,
    tension positive) sum to -P L_x h, h the plate's height above the wall, to 1e-5 (the
    fixture is balanced to 1e-6). Half a plate contact would leave the sum short by about
    P L_x R / 2 = 5 % of it (R ~ 0.5 of h ~ 5.6)."""
    area = np.pi * state["radius"].values ** 2
    total = float(np.sum(state["sigma_yy"].values * area))
    load, h = state.attrs["indenter_load"], state.attrs["y_indenter"]
    assert load == pytest.approx(4.0 * state.attrs["Lx"], rel=1e-12)
    assert total == pytest.approx(-load * h, rel=1e-5)


def test_stress_from_forces_counts_both_boundaries_in_full(fixtures):
    """stress.virial_stress, the Python layer's stress, on the fixture's equilibrium under
    the plate: recomputed from the pair list, the wall and the plate (each in full), every
    grain's S_xx, S_yy, S_xy equals LAMMPS' stress/atom to 1e-8 of the largest, and the
    recomputed S_yy sum to -P L_x h to 1e-5. A wall or plate contact counted half (as LAMMPS
    gives a pair) fails both: the boundary rows' S_yy lose F (R - F / K_rep) / 2 each."""
    import json

    from forcechains.analyse.stress import stress_balance_residual, virial_stress
    from forcechains.simulate.readers import read_atoms, read_pairs

    _, atoms = read_atoms(fixtures / "small_atoms.dump")
    _, pairs = read_pairs(fixtures / "small_pairs.dump")
    meta = json.loads((fixtures / "small_packing.json").read_text())
    plate = atoms["type"].to_numpy() == 3
    (y_p,) = atoms["y"].to_numpy()[plate]
    S = virial_stress(atoms, pairs, meta["Lx"], K, plate_y=float(y_p))
    scale = max(float(np.abs(atoms[c]).max()) for c in ("S_xx", "S_yy", "S_xy"))
    for k in ("xx", "yy", "xy"):
        assert np.abs(S[k] - atoms[f"S_{k}"].to_numpy()).max() < 1e-8 * scale, k
    assert S["yy"][plate] == 0.0  # the plate's atom takes no share
    load = 4.0 * meta["Lx"]
    assert S["yy"].sum() == pytest.approx(-load * y_p, rel=1e-5)
    assert stress_balance_residual(S["yy"].sum(), 4.0, meta["Lx"], float(y_p)) < 1e-5


def test_corrupted_pair_dump_is_refused(fixtures, tmp_path):
    from forcechains.simulate.readers import ReadError

    bad = tmp_path / "pairs.dump"
    bad.write_text((fixtures / "small_pairs.dump").read_text().replace("ENTRIES c_pa[1]", "ENTRIES c_px[1]"))
    run = RunRecord.read(fixtures / "small_run.json")
    with pytest.raises(ReadError, match="missing columns"):
        build_state(fixtures / "small_atoms.dump", bad, run, {}, stress_tol=analysis()["stress_tol"])


def test_nan_pair_force_is_recomputed_from_the_law(fixtures, tmp_path):
    """LAMMPS' harmonic/cut single() returns 0/0 for a pair exactly on a cutoff; such a
    NaN is replaced by the law at the pair's distance and counted, nothing else."""
    lines = (fixtures / "small_pairs.dump").read_text().splitlines()
    row = 9 + 3  # a grain-grain pair
    parts = lines[row].split()
    assert parts[2] != "3" and parts[3] != "3"
    original = float(parts[5])
    lines[row] = " ".join(parts[:5] + ["-nan"])
    bad = tmp_path / "pairs.dump"
    bad.write_text("\n".join(lines) + "\n")
    run = RunRecord.read(fixtures / "small_run.json")
    attrs = {"K_rep": K, "D_cohesion": 0.5, "delta_cohesion": 0.01}
    ds = build_state(fixtures / "small_atoms.dump", bad, run, attrs, stress_tol=analysis()["stress_tol"])
    assert ds.attrs["pair_forces_from_law"] == 1
    same = (ds["pair_i"] == int(parts[0])).values & (ds["pair_j"] == int(parts[1])).values
    k = int(np.flatnonzero(same)[0])
    assert ds["force"].values[k] == pytest.approx(original, rel=1e-9, abs=1e-9)
    lines[row] = " ".join(parts[:5] + ["inf"])
    bad.write_text("\n".join(lines) + "\n")
    from forcechains.simulate.readers import ReadError

    with pytest.raises(ReadError, match="non-finite"):
        build_state(fixtures / "small_atoms.dump", bad, run, attrs, stress_tol=analysis()["stress_tol"])


def fixture_attrs(fixtures) -> dict:
    """The attributes steps.extract gives build_state for the fixture (its case and L_x)."""
    import json

    from tests.conftest import FIXTURE_ATTRS

    return {**FIXTURE_ATTRS, "Lx": json.loads((fixtures / "small_packing.json").read_text())["Lx"]}


def test_a_state_off_the_stress_balance_is_not_converged(fixtures):
    """A state is accepted as equilibrium only if sum S_yy = -P L_x h within stress_tol
    (1e-3; docs/model.md): the fixture read as if the load were P = 4.2 instead of 4 is
    off by 0.2 / 4.2 = 4.8 %, and nothing else is wrong with it. It is flagged not converged
    and says why; read at P = 4 it converges."""
    run = RunRecord.read(fixtures / "small_run.json")
    dumps = (fixtures / "small_atoms.dump", fixtures / "small_pairs.dump")
    ok = build_state(*dumps, run, fixture_attrs(fixtures), stress_tol=analysis()["stress_tol"])
    assert ok.attrs["converged"] == 1 and ok.attrs["stress_balance_residual"] < 1e-5
    off = build_state(
        *dumps, run, {**fixture_attrs(fixtures), "pressure": 4.2}, stress_tol=analysis()["stress_tol"]
    )
    assert off.attrs["stress_balance_residual"] == pytest.approx(0.2 / 4.2, rel=1e-4)
    assert off.attrs["converged"] == 0
    assert off.attrs["not_converged_reason"].startswith("stress balance residual 0.0476")


def test_a_state_whose_forces_do_not_give_its_stress_is_not_converged(fixtures, tmp_path):
    """The per-grain stress recomputed from the pair list must reproduce LAMMPS' stress/atom,
    on every grain, to RECOMPUTE_TOL (1e-8) of the largest |S|: the strongest pair's force
    raised by 1e-7 of itself moves its two grains' S by about 1e-7 |F| r, a few 1e-8 of the
    largest |S| in the fixture (which itself recomputes to ~1e-14), and the state is refused,
    nothing else changed. (Averaged over the 37 atoms, two of them moved, the error would be
    ~18 x smaller, below the tolerance.)"""
    lines = (fixtures / "small_pairs.dump").read_text().splitlines()
    body = [k for k in range(9, len(lines)) if lines[k].strip()]
    k = max(body, key=lambda n: abs(float(lines[n].split()[5])))
    parts = lines[k].split()
    lines[k] = " ".join(parts[:5] + [repr(float(parts[5]) * (1 + 1e-7))])
    bad = tmp_path / "pairs.dump"
    bad.write_text("\n".join(lines) + "\n")
    run = RunRecord.read(fixtures / "small_run.json")
    ds = build_state(
        fixtures / "small_atoms.dump", bad, run, fixture_attrs(fixtures), stress_tol=analysis()["stress_tol"]
    )
    assert 2e-8 < ds.attrs["stress_recompute_residual"] < 1e-7
    assert ds.attrs["stress_balance_residual"] < 1e-5
    assert ds.attrs["converged"] == 0
    assert ds.attrs["not_converged_reason"].startswith("stress from forces differs from LAMMPS")


def test_the_state_file_states_its_variables_units_and_run(fixtures, tmp_path):
    """The state file is self-describing (state.VARIABLES): each variable on its dimension,
    with its dtype, description and units, read back from netCDF4 as written; the attributes
    carry the run record's counts and the sign conventions; a state that is no equilibrium
    says every reason, joined by "; "."""
    from dataclasses import replace

    import xarray as xr

    from forcechains.analyse.state import VARIABLES, atomic_write_netcdf

    run = RunRecord.read(fixtures / "small_run.json")
    stuck = replace(run, done=0, settled=0)
    atoms, pairs = fixtures / "small_atoms.dump", fixtures / "small_pairs.dump"
    ds = build_state(atoms, pairs, stuck, fixture_attrs(fixtures), stress_tol=1e-3)
    path = tmp_path / "state.nc"
    atomic_write_netcdf(ds, path)
    with xr.open_dataset(path, engine="netcdf4") as back:
        for name, (dim, dtype, description, units) in VARIABLES.items():
            assert back[name].dims == (dim,) and back[name].dtype == np.dtype(dtype), name
            assert (back[name].attrs["description"], back[name].attrs["units"]) == (description, units)
        st = back.load()
    assert st.attrs["stress_sign"] == "tension positive (LAMMPS); compression gives sigma_yy < 0"
    assert st.attrs["force_sign"] == "repulsion positive"
    assert (st.attrs["steps"], st.attrs["settle_steps"], st.attrs["front_steps"]) == (79200, 2100, 27000.0)
    assert (st.attrs["indenter"], st.attrs["stress_tol"], st.attrs["failed"]) == ("plate", 1e-3, 0)
    assert st.attrs["wall_seconds"] == run.wall_seconds and st.attrs["converged"] == 0
    assert st.attrs["not_converged_reason"] == (
        "stop criterion not met in 79200 steps; the unloaded stage did not settle in 2100 steps"
    )


def test_a_state_without_its_contract_is_refused_naming_what_is_missing(fixture_state, tmp_path):
    """open_state reads the contract: a file that is no netCDF, or lacks a variable or an
    attribute, raises ReadError naming the file and each missing name."""
    from forcechains.analyse.state import atomic_write_netcdf, open_state
    from forcechains.simulate.readers import ReadError

    junk = tmp_path / "junk.nc"
    junk.write_text("not netCDF")
    with pytest.raises(ReadError, match=r"junk\.nc: not a readable netCDF state"):
        open_state(junk)
    for drop, missing in ((("force",), "variables ['force'] and attributes []"),
                          ((), "variables [] and attributes ['steps']")):  # fmt: skip
        ds = fixture_state.drop_vars(list(drop))
        if not drop:
            del ds.attrs["steps"]
        path = tmp_path / f"lacks{len(drop)}.nc"
        atomic_write_netcdf(ds, path)
        with pytest.raises(ReadError) as err:
            open_state(path)
        assert str(err.value) == f"{path}: state lacks {missing}"


@pytest.mark.parametrize(
    "attractive, attrs",
    [
        (True, {"K_rep": K, "D_cohesion": 0.5, "delta_cohesion": 0.01}),
        (False, {"K_rep": K, "D_cohesion": 0.0}),  # no cohesion: no cohesive range needed
    ],
)
def test_a_nan_force_is_recomputed_on_its_branch_of_the_law(fixtures, tmp_path, attractive, attrs):
    """The law that replaces a NaN pair force is the case's: an attractive pair of the
    cohesive fixture gets its cohesive force back (K_att = D_cohesion K_rep over the range
    delta_cohesion); a repulsive pair read as cohesionless needs no range. A cohesive case
    without its range is refused, naming what is missing."""
    from forcechains.simulate.readers import ReadError

    lines = (fixtures / "small_pairs.dump").read_text().splitlines()
    row = next(
        n for n in range(9, len(lines))
        if "3" not in lines[n].split()[2:4] and (float(lines[n].split()[5]) < 0) == attractive
    )  # fmt: skip
    parts = lines[row].split()
    lines[row] = " ".join(parts[:5] + ["nan"])
    bad = tmp_path / "pairs.dump"
    bad.write_text("\n".join(lines) + "\n")
    run = RunRecord.read(fixtures / "small_run.json")
    ds = build_state(fixtures / "small_atoms.dump", bad, run, attrs, stress_tol=analysis()["stress_tol"])
    same = (ds["pair_i"] == int(parts[0])).values & (ds["pair_j"] == int(parts[1])).values
    assert ds["force"].values[same][0] == pytest.approx(float(parts[5]), rel=1e-9, abs=1e-9)
    if attractive:
        with pytest.raises(ReadError) as err:
            no_range = {"K_rep": K, "D_cohesion": 0.5}
            build_state(fixtures / "small_atoms.dump", bad, run, no_range, stress_tol=1e-3)
        assert str(err.value) == f"{bad}: 1 NaN pair forces and no ['delta_cohesion'] to recompute them"


def test_dumps_of_two_timesteps_are_refused(fixtures, tmp_path):
    """The atoms and the pairs of a state are one instant: dumps of different timesteps raise,
    naming both files and both steps."""
    from forcechains.simulate.readers import ReadError

    lines = (fixtures / "small_pairs.dump").read_text().splitlines()
    step = int(lines[1])
    lines[1] = str(step + 100)
    bad = tmp_path / "pairs.dump"
    bad.write_text("\n".join(lines) + "\n")
    atoms = fixtures / "small_atoms.dump"
    run = RunRecord.read(fixtures / "small_run.json")
    with pytest.raises(ReadError) as err:
        build_state(atoms, bad, run, fixture_attrs(fixtures), stress_tol=1e-3)
    assert str(err.value) == f"{bad}: timestep {step + 100} differs from {atoms} ({step})"


def test_a_state_counts_the_forces_it_recomputed_and_needs_the_cases_cohesion(fixtures, tmp_path):
    """pair_forces_from_law counts the NaN forces replaced (0 for LAMMPS' own dumps); a NaN force
    with no D_cohesion to say which law applies is refused, naming what is missing."""
    from forcechains.simulate.readers import ReadError

    run = RunRecord.read(fixtures / "small_run.json")
    atoms, pairs = fixtures / "small_atoms.dump", fixtures / "small_pairs.dump"
    ds = build_state(atoms, pairs, run, fixture_attrs(fixtures), stress_tol=1e-3)
    assert ds.attrs["pair_forces_from_law"] == 0
    lines = pairs.read_text().splitlines()
    lines[12] = " ".join(lines[12].split()[:5] + ["nan"])
    bad = tmp_path / "pairs.dump"
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(ReadError) as err:
        build_state(atoms, bad, run, {"K_rep": K}, stress_tol=1e-3)
    assert (
        str(err.value)
        == f"{bad}: 1 NaN pair forces and no ['D_cohesion', 'delta_cohesion'] to recompute them"
    )


def test_a_failed_simulation_gives_an_empty_flagged_state_that_round_trips(tmp_path):
    """failed_state: the contract's variables, empty but with their dtypes, descriptions and
    units; every step count, run measurement and check NaN; flagged failed = 1 and not
    converged, with LAMMPS' reason; the case's attributes kept; open_state accepts it."""
    import math

    from forcechains.analyse.equilibrium import CHECK_ATTRS
    from forcechains.analyse.state import RUN_ATTRS, VARIABLES, atomic_write_netcdf, failed_state, open_state

    run = RunRecord(
        failed=1, reason="ERROR: Lost atoms", done=0, steps=-1, wall_seconds=2.5, max_steps=1000, tasks=2,
        omp_threads=1, lammps_version="22 Jul 2025", project_version="abc", indenter="point",
    )  # fmt: skip
    from tests.conftest import FIXTURE_ATTRS

    attrs = {**FIXTURE_ATTRS, "Lx": 12.5, "lattice_spacing": 1.0}
    ds = failed_state(run, attrs)
    for name, (dim, dtype, description, units) in VARIABLES.items():
        assert ds[name].dims == (dim,) and ds[name].size == 0 and ds[name].dtype == np.dtype(dtype), name
        assert (ds[name].attrs["description"], ds[name].attrs["units"]) == (description, units)
    for key in ("steps", "settle_steps", "front_steps", *RUN_ATTRS, *CHECK_ATTRS):
        assert math.isnan(ds.attrs[key]), key
    assert {k: ds.attrs[k] for k in attrs} == attrs
    assert (ds.attrs["converged"], ds.attrs["failed"], ds.attrs["pair_forces_from_law"]) == (0, 1, 0)
    assert ds.attrs["not_converged_reason"] == "simulation failed: ERROR: Lost atoms"
    assert (ds.attrs["wall_seconds"], ds.attrs["indenter"]) == (2.5, "point")
    atomic_write_netcdf(ds, tmp_path / "state.nc")
    back = open_state(tmp_path / "state.nc")
    assert back.attrs["failed"] == 1 and back["force"].size == 0


def test_a_case_without_its_box_width_records_nan_and_is_no_equilibrium(fixtures):
    """Without L_x in the case's attributes the state says Lx = NaN, and its stress balance,
    which needs the width, cannot pass: not converged, and the reason says so."""
    import math

    from tests.conftest import FIXTURE_ATTRS

    run = RunRecord.read(fixtures / "small_run.json")
    atoms, pairs = fixtures / "small_atoms.dump", fixtures / "small_pairs.dump"
    ds = build_state(atoms, pairs, run, dict(FIXTURE_ATTRS), stress_tol=1e-3)
    assert math.isnan(ds.attrs["Lx"]) and ds.attrs["converged"] == 0
    assert "stress balance residual nan" in ds.attrs["not_converged_reason"]
