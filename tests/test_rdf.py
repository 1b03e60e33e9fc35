"""g(r) of a perfect hex lattice: peaks at a, sqrt(3) a, 2a, sqrt(7) a, 3a."""

import math

import numpy as np
import pytest

from forcechains.lattice import hex_lattice
from forcechains.rdf import rdf


def test_hex_peaks_and_large_r_limit():
    a = 1.1
    x, y = hex_lattice(40, 40, a, 0.5 * a)
    H = y.max() + 0.5 * a
    r, g = rdf(x, y, 40 * a, H, r_max=4.0, dr=0.02)
    peaks = r[np.flatnonzero((g[1:-1] > g[:-2]) & (g[1:-1] >= g[2:]) & (g[1:-1] > 0)) + 1]
    expected = [a * v for v in (1, math.sqrt(3), 2, math.sqrt(7), 3, 2 * math.sqrt(3))]
    assert peaks[:6] == pytest.approx(expected, abs=0.011)
    assert np.all(g[r < 0.98 * a] == 0)
    # coordination: integral of rho g(r) 2 pi r dr over the first shell = 6 neighbours
    rho = 1 / (a * a * math.sqrt(3) / 2)
    shell = (r > 0.9 * a) & (r < 1.1 * a)
    assert np.sum(rho * g[shell] * 2 * math.pi * r[shell] * 0.02) == pytest.approx(6.0, rel=0.02)


def test_the_density_is_that_of_the_reference_band():
    """g(r) is normalised by the density of the grains it is measured around, those of the
    interior band r_max <= y <= H - r_max (module docstring), not by the slab's: the 40 x 40
    hex lattice (a = 1.1, r_max = 4) with 400 more points crowded into y < 1, farther than
    1.5 a below every reference, still has 6 neighbours in its first shell (the band's
    density is the lattice's); normalised by the slab's density, (1600 + 400) / 1600 times
    the lattice's, it would count 6 x 1600 / 2000 = 4.8."""
    a = 1.1
    x, y = hex_lattice(40, 40, a, 0.5 * a)
    H = y.max() + 0.5 * a
    rng = np.random.default_rng(2)
    xs = np.concatenate([x, rng.uniform(0, 40 * a, 400)])
    ys = np.concatenate([y, rng.uniform(0, 1.0, 400)])
    r, g = rdf(xs, ys, 40 * a, H, r_max=4.0, dr=0.02)
    rho = 1 / (a * a * math.sqrt(3) / 2)
    shell = (r > 0.9 * a) & (r < 1.1 * a)
    assert np.sum(rho * g[shell] * 2 * math.pi * r[shell] * 0.02) == pytest.approx(6.0, rel=0.02)


def test_random_gas_is_flat():
    rng = np.random.default_rng(1)
    x = rng.uniform(0, 60, 20000)
    y = rng.uniform(0, 60, 20000)
    r, g = rdf(x, y, 60.0, 60.0, r_max=3.0, dr=0.1)
    assert np.mean(g[5:]) == pytest.approx(1.0, abs=0.03)


def test_too_thin_slab_is_refused():
    with pytest.raises(ValueError, match="r_max"):
        rdf(np.zeros(3), np.array([0.5, 1.0, 1.5]), 10.0, 2.0, r_max=3.0)


def test_hexatic_order_limits():
    """|psi_6| = 1 on a perfect triangular lattice (any spacing), ~0.4 or less for a
    random gas, and it drops when the lattice is scrambled."""
    from forcechains.order import mean_hexatic

    for a in (1.0, 1.1):
        x, y = hex_lattice(20, 20, a, 0.5 * a)
        assert mean_hexatic(x, y, 20 * a, y.max() + 0.5 * a) == pytest.approx(1.0, abs=1e-12)
    rng = np.random.default_rng(3)
    xr, yr = rng.uniform(0, 30, 900), rng.uniform(0, 30, 900)
    assert mean_hexatic(xr, yr, 30.0, 30.0) < 0.45
    x, y = hex_lattice(20, 20, 1.0, 0.5)
    x2 = x + rng.normal(0, 0.15, x.size)
    y2 = y + rng.normal(0, 0.15, y.size)
    assert 0.3 < mean_hexatic(x2, y2, 20.0, y.max() + 0.5) < 0.95


def test_psi6_of_one_grain_by_hand():
    """|psi_6,i| = |(1/6) sum over the 6 nearest neighbours of exp(6 i theta)|: a grain with
    five neighbours at distance 1 and angles 0, 60, ..., 240 deg and a sixth at distance 1.05
    and 300 + 15 deg has |5 + exp(i 90 deg)| / 6 = sqrt(26) / 6 = 0.8498 (the five alone would
    give 1, seven neighbours would take in the grain at distance 2)."""
    from forcechains.order import hexatic

    angles = np.radians([0, 60, 120, 180, 240, 315])
    dist = np.array([1, 1, 1, 1, 1, 1.05])
    x = np.concatenate([[10.0], 10.0 + dist * np.cos(angles), [12.0]])
    y = np.concatenate([[5.0], 5.0 + dist * np.sin(angles), [5.0]])
    psi = hexatic(x, y, 20.0, 10.0)
    assert psi[0] == pytest.approx(math.sqrt(26) / 6, rel=1e-12)
