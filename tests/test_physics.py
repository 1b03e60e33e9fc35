"""The engine does what SPEC.md says: forces, energy, walls (real LAMMPS, small systems)."""

import numpy as np
import pytest

from forcechains.contact import distances, force
from forcechains.params import Physics, radii
from forcechains.probe import run_probe

pytestmark = pytest.mark.lammps
K = 1.0e5
DELTA = 0.01
R_A, R_B = radii(1.0)  # 0.55, 0.45: distinct radii so every type pair differs


def branch_separations(Ri, Rj, delta):
    """Separations across all four branches of the law, and its breakpoints +- 1e-7."""
    r_rep, r_mid, r_cut = distances(Ri, Rj, delta)
    inner = [r_rep * f for f in (0.98, 0.995, 0.9999)]
    well = list(np.linspace(r_rep, r_cut, 9)[1:-1])
    near = [r_rep + 1e-7, r_mid - 1e-7, r_mid + 1e-7, r_cut - 1e-7]
    outside = [r_cut + 1e-7, r_cut * 1.02]
    return inner + well + near + outside


@pytest.mark.parametrize("D_coh", [0.0, 0.5, 1.0])
def test_pair_forces_equal_the_law(D_coh):
    """A-A, A-B, B-B pairs at separations across all branches: the force LAMMPS applies
    equals contact.force to 1e-9 relative (of the largest force)."""
    R = {1: R_A, 2: R_B}
    x, y, t, expected = [], [], [], []
    col = 0
    for ti, tj in ((1, 1), (1, 2), (2, 2)):
        for r in branch_separations(R[ti], R[tj], DELTA):
            x0 = 3.0 * col + 1.0
            x += [x0, x0 + r]
            y += [5.0, 5.0]
            t += [ti, tj]
            expected.append(force(r, R[ti], R[tj], K, D_coh * K, DELTA)[()])
            col += 1
    atoms, _ = run_probe(
        x,
        y,
        t,
        Lx=3.0 * col + 2,
        y_hi=10.0,
        R_A=R_A,
        R_B=R_B,
        physics=Physics(K, 4.0, DELTA),
        D_cohesion=D_coh,
    )
    fx = atoms["fx"].to_numpy()
    # force on the left atom of a pair is -F (repulsion pushes it to -x); right: +F
    left, right = -fx[0::2], fx[1::2]
    expected = np.array(expected)
    scale = np.abs(expected).max()
    assert np.abs(left - expected).max() <= 1e-9 * scale
    assert np.abs(right - expected).max() <= 1e-9 * scale
    assert np.abs(atoms["fy"]).max() == 0.0
    if D_coh > 0:
        assert (expected < 0).sum() >= 9  # the cohesive branches were sampled


@pytest.mark.parametrize("D_coh", [0.0, 1.0])
def test_wall_and_indenter_repel_only(D_coh):
    """Grain-wall (y = 0) and grain-indenter-point forces are K_rep (R - d)_+ at
    distance d, never attractive, also at full cohesion."""
    ds = np.array([0.98, 0.999, 0.99999, 1.0 + 1e-7, 1.005, 1.02])
    x, y, t, kind, expected = [], [], [], [], []
    col = 0
    for ti, R in ((1, R_A), (2, R_B)):
        for d in ds * R:
            # wall: grain at height d
            x.append(3.0 * col + 1.0)
            y.append(d)
            t.append(ti)
            kind.append("wall")
            expected.append(K * max(R - d, 0.0))
            col += 1
            # indenter point above a grain at distance d (grain high above the wall)
            x += [3.0 * col + 1.0, 3.0 * col + 1.0]
            y += [5.0, 5.0 + d]
            t += [ti, 3]
            kind += ["ind", "point"]
            expected.append(K * max(R - d, 0.0))
            col += 1
    atoms, _ = run_probe(
        x,
        y,
        t,
        Lx=3.0 * col + 2,
        y_hi=10.0,
        R_A=R_A,
        R_B=R_B,
        physics=Physics(K, 4.0, DELTA),
        D_cohesion=D_coh,
    )
    fy = atoms["fy"].to_numpy()
    grains = np.array([k in ("wall", "ind") for k in kind])
    # wall pushes up (+y); the indenter point above pushes the grain down (-y)
    sign = np.array([1.0 if k == "wall" else -1.0 for k in np.array(kind)[grains]])
    got = sign * fy[grains]
    assert got == pytest.approx(np.array(expected), abs=1e-9 * K * 0.02)
    assert np.all(got >= 0.0)  # never attractive


def cohesive_nve(dt, steps):
    """Undamped NVE, D_cohesion = 1: a bound A-A pair oscillating through contact and
    the cohesive well, and a 7-grain hex patch of A grains with every bond at r_rep (the
    inner edge of its well), kicked with small velocities so it stays bound."""
    h = np.sqrt(3) / 2
    a = 2 * R_A
    x, y = [5.0, 5.0 + a], [20.0, 20.0]
    vel = ["1 vx 0.3", "2 vx -0.3"]
    patch = [(0, 0), (a, 0), (-a, 0), (a / 2, a * h), (-a / 2, a * h), (a / 2, -a * h), (-a / 2, -a * h)]
    for k, (px, py) in enumerate(patch):
        x.append(20.0 + px)
        y.append(20.0 + py)
        vel.append(f"{3 + k} vx {0.2 * np.cos(k)} vy {0.2 * np.sin(k)}")
    _, thermo = run_probe(
        x,
        y,
        [1] * 9,
        Lx=40.0,
        y_hi=40.0,
        R_A=R_A,
        R_B=R_B,
        physics=Physics(K, 4.0, DELTA),
        D_cohesion=1.0,
        nve_steps=steps,
        velocities=vel,
        timestep=dt,
        thermo_every=max(1, steps // 200),
    )
    e = thermo["TotEng"].to_numpy()
    assert thermo["PotEng"].max() < 0  # every bond stayed engaged in its well
    return np.abs(e - e[0]).max() / thermo["KinEng"].max()


def test_energy_conserved_in_cohesive_contacts():
    """1e5 steps at the paper's dt = 1e-4: total energy stays within 1e-3 of the largest
    kinetic energy (measured 3.8e-4), and halving dt cuts the error about 4x: velocity
    Verlet's second order, which a jump in the force law would break (first order)."""
    err = cohesive_nve(1e-4, 100_000)
    err_half = cohesive_nve(5e-5, 200_000)
    assert err < 1e-3, err
    assert err / err_half > 3.0, (err, err_half)
