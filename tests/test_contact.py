"""Contact law, paper eq. (2.1) as docs/model.md reads it."""

import numpy as np
import pytest

from forcechains.config.build import physics_of
from forcechains.model.contact import distances, energy, force, force_from_ramps, ramps
from forcechains.simulate.lammps_input import pair_coefficients

K = 1.0e5


@pytest.mark.parametrize("D_coh", [0.0, 0.3, 1.0])
def test_branches(D_coh):
    Ri, Rj, delta = 0.55, 0.45, 0.01
    Ka = D_coh * K
    r_rep, r_mid, r_cut = distances(Ri, Rj, delta)
    assert r_mid == pytest.approx(0.5 * (r_rep + r_cut))
    r = np.array([0.99 * r_rep, r_rep + 0.3 * (r_mid - r_rep), r_mid + 0.4 * (r_cut - r_mid), 1.1 * r_cut])
    expected = [K * (r_rep - r[0]), -Ka * (r[1] - r_rep), -Ka * (r_cut - r[2]), 0.0]
    assert force(r, Ri, Rj, K, Ka, delta) == pytest.approx(expected, rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("D_coh", [0.0, 0.5, 1.0])
def test_continuity_at_breakpoints(D_coh):
    """F is continuous at r_rep, r_mid and r_cut (the paper says the law is continuous)."""
    Ri = Rj = 0.5
    r_rep, r_mid, r_cut = distances(Ri, Rj, 0.01)
    eps = 1e-12
    for r0 in (r_rep, r_mid, r_cut):
        lo, hi = force([r0 - eps, r0 + eps], Ri, Rj, K, D_coh * K, 0.01)
        assert abs(lo - hi) < 1e-5  # slope <= K = 1e5 times 2e-12
    assert force([r_rep], Ri, Rj, K, D_coh * K, 0.01)[0] == 0.0
    assert force([r_cut], Ri, Rj, K, D_coh * K, 0.01)[0] == 0.0
    assert force([r_mid], Ri, Rj, K, D_coh * K, 0.01)[0] == pytest.approx(-D_coh * K * (r_mid - r_rep))


@pytest.mark.parametrize("D_coh", [0.0, 1e-5, 0.2, 1.0])  # 1e-5: K_att = 1
def test_ramps_equal_law_everywhere(D_coh):
    r = np.linspace(0.9, 1.03, 5001)
    terms = ramps(0.5, 0.5, K, D_coh * K, 0.01)
    assert force_from_ramps(r, terms) == pytest.approx(force(r, 0.5, 0.5, K, D_coh * K, 0.01), abs=1e-9)
    if D_coh == 0.0:
        assert len(terms) == 1  # no cohesive terms where the case has no cohesion


def test_the_law_is_a_float_array_of_the_distances_shape():
    """F, U and a sum of ramps are float arrays shaped as r (a scalar r gives a 0-d result);
    the sum of no ramps is no force."""
    terms = ramps(0.5, 0.5, K, 0.3 * K, 0.01)
    for r in (np.linspace(0.99, 1.02, 7), np.full((2, 3), 1.004), 1.004):
        for value in (force(r, 0.5, 0.5, K, 0.3 * K, 0.01), energy(r, 0.5, 0.5, K, 0.3 * K, 0.01),
                      force_from_ramps(r, terms)):  # fmt: skip
            assert value.dtype == np.float64 and value.shape == np.shape(r)
        none = force_from_ramps(r, [])
        assert isinstance(none, np.ndarray) and none.shape == np.shape(r) and not none.any()


def test_energy_is_potential_of_force():
    """F = -dU/dr (central differences), and U = 0 beyond r_cut."""
    h = 1e-7
    r = np.linspace(0.95, 1.02, 701)
    kinks = np.array(distances(0.5, 0.5, 0.01))
    r = r[np.min(np.abs(r[:, None] - kinks[None, :]), axis=1) > 2 * h]  # piecewise smooth
    dU = (energy(r + h, 0.5, 0.5, K, 0.5 * K, 0.01) - energy(r - h, 0.5, 0.5, K, 0.5 * K, 0.01)) / (2 * h)
    assert -dU == pytest.approx(force(r, 0.5, 0.5, K, 0.5 * K, 0.01), abs=1e-3)
    assert energy([1.2], 0.5, 0.5, K, 0.5 * K, 0.01)[0] == 0.0


def test_walls_and_indenter_never_attract():
    """Grain-indenter coefficients: one repulsive ramp, cutoff = grain radius, at any cohesion."""
    for D_coh in (0.0, 0.5, 1.0):
        n_terms, lines = pair_coefficients(0.55, 0.45, physics_of(), D_coh)
        ind = [ln.split() for ln in lines if ln.split()[1] == "3" and ln.split()[0] != "3"]
        assert len(ind) == 2
        for parts in ind:
            k, rc = float(parts[-2]), float(parts[-1])
            assert k == K / 2 and rc in (0.55, 0.45)
        assert n_terms == (1 if D_coh == 0 else 3 if D_coh < 1 else 2)


def test_the_cohesive_range_enters_only_cohesive_cases():
    """delta_cohesion is the range of a cohesive law (D_cohesion > 0, up to 1) and 0 without
    cohesion, even where no range is set; a cohesive case without one is refused by name."""
    from dataclasses import replace

    physics = physics_of()
    assert physics.cohesive_range(0.0) == 0.0
    assert physics.cohesive_range(1.0) == physics.cohesive_range(0.2) == physics.delta_cohesion == 0.01
    unset = replace(physics, delta_cohesion=None)
    assert unset.cohesive_range(0.0) == 0.0
    with pytest.raises(ValueError) as err:
        unset.cohesive_range(0.3)
    assert str(err.value) == "physics.delta_cohesion is None but D_cohesion = 0.3 > 0"
