"""state.nc from real LAMMPS dumps, checked against physical law (fixture: 6 x 6,
D_size = 1, D_cohesion = 0.5, at equilibrium)."""

import numpy as np
import pytest

from forcechains.contact import force
from forcechains.record import RunRecord
from forcechains.state import build_state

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
    pair list LAMMPS wrote (grain and point-indenter pairs, F along the minimum-image
    centre line, repulsion positive) and the bottom wall's contact K_rep (R - y)+ recomputed
    from the position, is below 1e-4 P a (the KE stop leaves about 2e-5 P a here); and the
    recomputed wall reaction, summed over grains, is the load P L_x."""
    import json

    from forcechains.periodic import minimum_image
    from forcechains.readers import read_atoms, read_pairs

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
    wall = np.where(grain, K * np.clip(R - y, 0.0, None), 0.0)
    fy += wall
    load_per_column = 4.0 * meta["a"]
    assert np.hypot(fx, fy)[grain].max() < 1e-4 * load_per_column
    assert wall.sum() == pytest.approx(4.0 * meta["Lx"], rel=1e-4)
    assert ((pairs["type_i"] == 3) | (pairs["type_j"] == 3)).any(), "the indenter's contacts are in the sum"


def test_mean_stress_matches_load(state):
    """Virial theorem at static equilibrium: the sum of sigma_yy A over all atoms is
    -(load x indenter height). LAMMPS gives half of each grain-indenter pair's virial
    to the indenter point, so the grains hold -load (h - R_top / 2), with the top-row
    radius R_top between R_B = 0.45 and R_A = 0.55 (tolerance 1e-3 for residual motion)."""
    area = np.pi * state["radius"].values ** 2
    total = float(np.sum(state["sigma_yy"].values * area))
    load, h = state.attrs["indenter_load"], state.attrs["y_indenter"]
    assert total < 0  # compression, tension-positive convention
    assert -load * (h - 0.5 * 0.45) * (1 + 1e-3) <= total <= -load * (h - 0.5 * 0.55) * (1 - 1e-3)


def test_corrupted_pair_dump_is_refused(fixtures, tmp_path):
    from forcechains.readers import ReadError

    bad = tmp_path / "pairs.dump"
    bad.write_text((fixtures / "small_pairs.dump").read_text().replace("ENTRIES c_pa[1]", "ENTRIES c_px[1]"))
    run = RunRecord.read(fixtures / "small_run.json")
    with pytest.raises(ReadError, match="missing columns"):
        build_state(fixtures / "small_atoms.dump", bad, run, {})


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
    ds = build_state(fixtures / "small_atoms.dump", bad, run, attrs)
    assert ds.attrs["pair_forces_from_law"] == 1
    same = (ds["pair_i"] == int(parts[0])).values & (ds["pair_j"] == int(parts[1])).values
    k = int(np.flatnonzero(same)[0])
    assert ds["force"].values[k] == pytest.approx(original, rel=1e-9, abs=1e-9)
    lines[row] = " ".join(parts[:5] + ["inf"])
    bad.write_text("\n".join(lines) + "\n")
    from forcechains.readers import ReadError

    with pytest.raises(ReadError, match="non-finite"):
        build_state(fixtures / "small_atoms.dump", bad, run, attrs)
