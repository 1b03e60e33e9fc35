"""The stress split of a pair between its two grains (docs/model.md "Measurements"): ½–½
(the model, LAMMPS' per-atom virial) and the branch-vector split R_i / (R_i + R_j), checked
by their laws on hand-built packings."""

import numpy as np
import pandas as pd
import pytest

from forcechains.analyse.stress import SPLITS, branch_shares, resplit_sigma_yy, virial_stress

K = 1e5
LX = 6.0


def packing(radii, seed=0, n_points=0):
    """Grains on a jittered 3 x 2 grid in a box 6 wide (the bottom row touching the wall, the
    top row the plate at y 2.9), every pair closer than 1.2 with a random signed force; with
    ``n_points`` indenter points (type 3, radius 0) above the top row, each pushing the grain
    below it. Returns atoms, pairs, plate height."""
    rng = np.random.default_rng(seed)
    n = len(radii)
    gx, gy = np.meshgrid(np.arange(3) * 2.0 + 0.5, [0.48, 1.45])
    x = gx.ravel()[:n] + rng.uniform(-0.05, 0.05, n)
    y = gy.ravel()[:n] + rng.uniform(-0.03, 0.03, n)
    atoms = pd.DataFrame({"id": np.arange(1, n + 1), "type": 1 + (np.asarray(radii) < 0.5), "radius": radii})
    atoms["x"], atoms["y"] = x, y
    rows = [
        (a + 1, b + 1)
        for a in range(n)
        for b in range(a + 1, n)
        if np.hypot((x[a] - x[b] + LX / 2) % LX - LX / 2, y[a] - y[b]) < 2.2
    ]
    for k in range(n_points):
        top = int(np.argmax(y))
        pid = n + k + 1
        atoms.loc[len(atoms)] = [pid, 3, 0.0, x[top] + 0.1 * k, y[top] + 0.5]
        rows.append((top + 1, pid))
    atoms = atoms.astype({"id": int, "type": int})
    pairs = pd.DataFrame(rows, columns=["i", "j"])
    pairs["force"] = rng.uniform(-50.0, 400.0, len(pairs))
    return atoms, pairs, 1.45 + 0.5


def test_equal_radii_give_the_same_stress_under_both_splits_exactly():
    """R / (R + R) is ½ to the last bit: the branch split of a monodisperse packing is the
    ½–½ split, wall and plate contacts included, bit for bit."""
    atoms, pairs, plate = packing([0.5] * 6)
    half = virial_stress(atoms, pairs, LX, K, plate_y=plate)
    branch = virial_stress(atoms, pairs, LX, K, plate_y=plate, split="branch")
    for k in ("xx", "yy", "xy"):
        assert np.array_equal(half[k], branch[k])
    assert np.any(half["yy"] != 0.0)


@pytest.mark.parametrize("n_points", [0, 2])
def test_the_total_virial_does_not_depend_on_the_split(n_points):
    """Unequal radii: the splits differ grain by grain but the sum of S over all atoms (over
    the grains, under the plate) is the same: a split only moves a pair's r (x) f between
    its two atoms. With indenter points (radius 0) the grain takes their whole contact."""
    atoms, pairs, plate = packing([0.55, 0.45, 0.45, 0.55, 0.45, 0.55], seed=3, n_points=n_points)
    plate_y = None if n_points else plate
    half = virial_stress(atoms, pairs, LX, K, plate_y=plate_y)
    branch = virial_stress(atoms, pairs, LX, K, plate_y=plate_y, split="branch")
    for k in ("xx", "yy", "xy"):
        assert not np.allclose(half[k], branch[k])
        assert branch[k].sum() == pytest.approx(half[k].sum(), rel=1e-12, abs=1e-9)
    if n_points:
        point = (atoms["type"] == 3).to_numpy()
        assert np.all(branch["yy"][point] == 0.0) and np.all(half["yy"][point] != 0.0)


def test_two_unequal_grains_take_shares_r_i_over_r_i_plus_r_j():
    """Two grains in contact, clear of the wall and with no plate: grain i's S is
    -R_i / (R_i + R_j) r_ij (x) f_ij under the branch split, -½ r_ij (x) f_ij under ½–½."""
    Ri, Rj = 0.55, 0.45
    dx, dy = 0.6, 0.8  # centre distance 1.0 = R_i + R_j: a contact, F given
    atoms = pd.DataFrame(
        {"id": [1, 2], "type": [1, 2], "radius": [Ri, Rj], "x": [1.0 + dx, 1.0], "y": [3.0 + dy, 3.0]}
    )
    F = 120.0
    pairs = pd.DataFrame({"i": [1], "j": [2], "force": [F]})
    rf = {"xx": dx * F * dx, "yy": dy * F * dy, "xy": dx * F * dy}  # r (x) f, r = 1
    branch = virial_stress(atoms, pairs, LX, K, split="branch")
    half = virial_stress(atoms, pairs, LX, K)
    assert branch_shares(Ri, Rj) == pytest.approx(0.55)
    for k, w in rf.items():
        assert branch[k] == pytest.approx([-Ri / (Ri + Rj) * w, -Rj / (Ri + Rj) * w], rel=1e-12)
        assert half[k] == pytest.approx([-0.5 * w, -0.5 * w], rel=1e-12)
    # at D_size 1 the larger grain's share is 10 % above the half
    assert branch["yy"][0] / half["yy"][0] == pytest.approx(1.1)


def test_a_state_resplit_from_its_own_pairs_equals_the_branch_virial():
    """What the matrix does: sigma_yy of a state (½–½, LAMMPS sign) plus each grain-grain
    pair's shift is the branch-split sigma_yy that virial_stress gives from the dumps,
    wall and plate contacts included; "half" is the state's own sigma_yy."""
    atoms, pairs, plate = packing([0.55, 0.45, 0.45, 0.55, 0.45, 0.55], seed=5)
    area = np.pi * atoms["radius"].to_numpy() ** 2
    sigma_half = virial_stress(atoms, pairs, LX, K, plate_y=plate)["yy"] / area
    sigma_branch = virial_stress(atoms, pairs, LX, K, plate_y=plate, split="branch")["yy"] / area
    args = [atoms[c].to_numpy() for c in ("id", "radius", "x", "y")]
    pair_args = [pairs[c].to_numpy() for c in ("i", "j", "force")]
    got = resplit_sigma_yy(*args, sigma_half, *pair_args, LX, "branch")
    assert got == pytest.approx(sigma_branch, rel=1e-12, abs=1e-9)
    assert np.array_equal(resplit_sigma_yy(*args, sigma_half, *pair_args, LX, "half"), sigma_half)


def test_unknown_split_is_refused():
    """A split outside SPLITS is refused by both the virial and the resplit of a state, with a
    message naming the key, the value and the choices."""
    atoms, pairs, plate = packing([0.5] * 6)
    assert SPLITS[0] == "half"
    message = "split = 'love': allowed are ['half', 'branch']"
    with pytest.raises(ValueError) as err:
        virial_stress(atoms, pairs, LX, K, split="love")
    assert str(err.value) == message
    args = [atoms[c].to_numpy() for c in ("id", "radius", "x", "y")]
    pair_args = [pairs[c].to_numpy() for c in ("i", "j", "force")]
    with pytest.raises(ValueError) as err:
        resplit_sigma_yy(*args, np.zeros(len(atoms)), *pair_args, LX, "love")
    assert str(err.value) == message
