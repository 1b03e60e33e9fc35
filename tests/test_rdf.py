"""g(r) of a perfect hex lattice: peaks at a, sqrt(3) a, 2a, sqrt(7) a, 3a."""

import math

import numpy as np
import pytest

from forcechains.analyse.rdf import rdf
from forcechains.model.lattice import hex_lattice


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
        rdf(np.zeros(3), np.array([0.5, 1.0, 1.5]), 10.0, 2.0, r_max=3.0, dr=0.02)


def test_hexatic_order_limits():
    """|psi_6| = 1 on a perfect triangular lattice (any spacing), ~0.4 or less for a
    random gas, and it drops when the lattice is scrambled."""
    from forcechains.analyse.order import mean_hexatic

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
    give 1, seven neighbours would take in the grain at distance 2); to 1e-5, as freud computes
    in single precision."""
    from forcechains.analyse.order import hexatic

    angles = np.radians([0, 60, 120, 180, 240, 315])
    dist = np.array([1, 1, 1, 1, 1, 1.05])
    x = np.concatenate([[10.0], 10.0 + dist * np.cos(angles), [12.0]])
    y = np.concatenate([[5.0], 5.0 + dist * np.sin(angles), [5.0]])
    psi = hexatic(x, y, 20.0, 10.0)
    assert psi[0] == pytest.approx(math.sqrt(26) / 6, abs=1e-5)


def test_local_and_global_order_of_a_lattice_are_both_one():
    """The perfect triangular lattice (any spacing): local mean |psi_6,i| = global
    |mean psi_6,i| = 1, and the local value is mean_hexatic's, bit for bit."""
    from forcechains.analyse.order import mean_hexatic, order_parameters

    for a in (1.0, 1.1):
        x, y = hex_lattice(20, 20, a, 0.5 * a)
        H = y.max() + 0.5 * a
        local, glob = order_parameters(x, y, 20 * a, H)
        assert local == pytest.approx(1.0, abs=1e-12) and glob == pytest.approx(1.0, abs=1e-12)
        assert local == mean_hexatic(x, y, 20 * a, H)


def rotated_patches(n: int = 6, side: float = 15.0, seed: int = 2):
    """n x n square patches of a triangular lattice (spacing 1), patch k rotated by
    k x 60 deg / n^2 (placed in random order): every neighbourhood triangular, the
    orientations 6 theta spread evenly over the circle."""
    rng = np.random.default_rng(seed)
    angles = rng.permutation(np.arange(n * n) * (math.pi / 3) / (n * n))
    base_x, base_y = hex_lattice(40, 40, 1.0, 0.0)
    base_x, base_y = base_x - base_x.mean(), base_y - base_y.mean()
    xs, ys = [], []
    for k, theta in enumerate(angles):
        c, s = math.cos(theta), math.sin(theta)
        x, y = c * base_x - s * base_y, s * base_x + c * base_y
        keep = (np.abs(x) < side / 2) & (np.abs(y) < side / 2)
        xs.append(x[keep] + (k % n + 0.5) * side)
        ys.append(y[keep] + (k // n + 0.5) * side)
    return np.concatenate(xs), np.concatenate(ys), n * side


def test_rotated_crystallites_are_ordered_locally_but_not_globally():
    """Triangular patches of evenly spread orientations: each grain's neighbourhood is
    triangular (local |psi_6| near 1; grains at a patch border lower it), the phases cancel
    (global |<psi_6>| near 0) -- the two readings separate orientational order of the whole
    packing from local order."""
    from forcechains.analyse.order import order_parameters

    x, y, L = rotated_patches()
    local, glob = order_parameters(x, y, L, L)
    assert local > 0.8
    assert glob < 0.05


def test_first_minimum_of_g_is_zero_in_every_triangular_lattice_and_not_in_a_square_one():
    """g(r) at its first minimum (mean over 1.2 <= r <= 1.45): exactly 0 in the triangular
    lattice at the spacing of every D_size in [0, 1] (a = 1 ... 1.1: neighbours at a <= 1.1
    and sqrt(3) a >= 1.73, none in the window); in a square lattice (spacing 1) its
    diagonal sqrt(2) lies in the window: 4 neighbours in one bin of width dr,
    g = 4 / (rho 2 pi r dr) there, averaged over the window's bins."""
    from forcechains.analyse.rdf import FIRST_MIN, first_minimum

    for a in (1.0, 1.05, 1.1):
        x, y = hex_lattice(30, 30, a, 0.5 * a)
        r, g = rdf(x, y, 30 * a, y.max() + 0.5 * a, r_max=5.0, dr=0.02)
        assert first_minimum(r, g) == 0.0
    i, j = np.meshgrid(np.arange(30), np.arange(30))
    x, y = i.ravel() + 0.5, j.ravel() + 0.5
    r, g = rdf(x, y, 30.0, 30.0, r_max=5.0, dr=0.02)
    inside = (r >= FIRST_MIN[0]) & (r <= FIRST_MIN[1])
    k = np.argmin(np.abs(r - math.sqrt(2)))
    rho = 1.0  # the interior band's density of a unit square lattice
    expected = 4 / (rho * 2 * math.pi * r[k] * 0.02) / inside.sum()
    assert first_minimum(r, g) == pytest.approx(expected, rel=0.02)


def test_bins_are_centred_between_their_edges():
    """The r coordinate: bin k spans [k dr, (k + 1) dr] and sits at (k + 1/2) dr, up to r_max."""
    from forcechains.analyse.rdf import bin_centres, bin_edges

    r = bin_centres(3.0, 0.25)
    assert r == pytest.approx(0.25 * (np.arange(12) + 0.5), abs=1e-15)
    assert r.size == bin_edges(3.0, 0.25).size - 1


def test_first_minimum_is_the_mean_over_its_window_ends_included():
    """The first minimum's height: the mean of g over the bins whose centres lie in the
    window, its two ends included; NaN where no bin lies there."""
    from forcechains.analyse.rdf import first_minimum

    r = np.array([1.0, 1.2, 1.3, 1.45, 1.5])
    g = np.array([9.0, 1.0, 2.0, 6.0, 9.0])
    assert first_minimum(r, g, (1.2, 1.45)) == pytest.approx(3.0)
    assert math.isnan(first_minimum(r, g, (2.0, 3.0)))


def test_only_grains_beyond_wall_gap_from_the_wall_and_indenter_carry_psi6():
    """psi_6 is measured on the grains farther than ``wall_gap`` (1.5 d by default) from the
    wall (y = 0) and the indenter (y = H); none left gives NaN order parameters."""
    from forcechains.analyse.order import bond_order, hexatic, mean_hexatic, order_parameters

    x, y = hex_lattice(20, 20, 1.0, 0.5)
    H = y.max() + 0.5
    for gap in (1.5, 3.0):
        inner = int(((y > gap) & (y < H - gap)).sum())
        expected = hexatic(x, y, 20.0, H) if gap == 1.5 else hexatic(x, y, 20.0, H, gap)
        assert expected.size == inner == bond_order(x, y, 20.0, H, gap).size
    assert all(math.isnan(v) for v in (mean_hexatic(x, y, 20.0, 2.0), *order_parameters(x, y, 20.0, 2.0)))


def test_r_max_must_stay_below_half_the_box_width_word_for_word():
    """r_max = L_x / 2 is refused (a neighbour would be its own image), naming both values."""
    with pytest.raises(ValueError) as err:
        rdf(np.arange(10.0), np.full(10, 5.0), 10.0, 10.0, r_max=5.0, dr=0.5)
    assert str(err.value) == "rdf r_max = 5.0: allowed is below half the box width 5.0"


def test_references_include_the_band_edges_and_separations_stop_below_r_max():
    """The reference band r_max <= y <= H - r_max is closed: grains on both its edges are
    references (4 of them, density 4 / (L_x (H - 2 r_max)) = 0.4); a separation of exactly
    r_max lies outside the last bin [r_max - dr, r_max). So only the pair at 1 counts, from
    both its grains: g = 2 / (4 x 0.4 x pi (1.5^2 - 1^2)) = 1 / pi in [1, 1.5), 0 elsewhere."""
    x, y = np.array([0.0, 1.0, 3.0, 6.0]), np.array([2.0, 2.0, 2.0, 3.0])  # d = 1, 2 (= r_max), ...
    r, g = rdf(x, y, 10.0, 5.0, r_max=2.0, dr=0.5)
    assert list(r) == [0.25, 0.75, 1.25, 1.75]
    assert g == pytest.approx([0.0, 0.0, 1 / math.pi, 0.0], abs=1e-15)
