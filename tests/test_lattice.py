"""Initial packing (docs/model.md "Particles and packing")."""

import math

import numpy as np
import pytest

from forcechains.config.build import system_of
from forcechains.model.lattice import TYPE_A, TYPE_B, TYPE_INDENTER, assign_types, build_packing, hex_lattice
from forcechains.model.params import System, radii
from tests.conftest import analysis


def min_periodic_distance(x, y, Lx):
    dx = x[:, None] - x[None, :]
    dx -= Lx * np.round(dx / Lx)
    d = np.hypot(dx, y[:, None] - y[None, :])
    np.fill_diagonal(d, np.inf)
    return d


@pytest.mark.parametrize("D_size", [0.0, 0.05, 1.0])
def test_counts_spacing_and_no_overlap(D_size):
    p = build_packing(system_of(10, 8), D_size, seed=3)
    R_A, R_B = radii(D_size)
    assert p.n_grains == 80
    assert p.a == pytest.approx(2 * max(R_A, R_B))  # spacing = largest diameter
    g = p.type != TYPE_INDENTER
    d = min_periodic_distance(p.x[g], p.y[g], p.Lx)
    # nearest neighbours at exactly a (6 of them in the bulk), never closer: no overlap
    assert d.min() == pytest.approx(p.a, rel=1e-12)
    rsum = p.radius[g][:, None] + p.radius[g][None, :]
    assert np.all(d >= rsum - 1e-12)
    assert p.Lx == pytest.approx(10 * p.a)


@pytest.mark.parametrize("indenter", ["plate", "points"])
def test_lowest_row_touches_wall_and_indenter_touches_top(indenter):
    """The lowest row touches the wall, the indenter the top row. The plate is one atom at
    L_x / 2 of mass sites_per_row (about one per column); the point row has unit masses at
    spacing <= 0.1, evenly spread."""
    p = build_packing(system_of(10, 8, indenter=indenter), 1.0, seed=3)
    g = p.type != TYPE_INDENTER
    assert p.y[g].min() == pytest.approx(max(p.R_A, p.R_B))
    assert p.y_indenter == pytest.approx(p.y[g].max() + max(p.R_A, p.R_B))
    ind = ~g
    assert np.all(p.y[ind] == p.y_indenter)
    assert p.indenter == indenter
    if indenter == "plate":
        assert p.n_indenter == 1 and p.x[ind][0] == p.Lx / 2 and p.indenter_mass == 10.0
        return
    assert p.indenter_mass == 1.0
    spacing = np.diff(np.sort(p.x[ind]))
    assert spacing.max() <= 0.1 + 1e-12
    assert np.allclose(spacing, spacing[0])


def test_bad_indenter_kind_is_refused():
    with pytest.raises(ValueError, match=r"system.indenter = 'wall': allowed are \['plate', 'points'\]"):
        System(10, 8, 0.5, 0.1, indenter="wall", start="lattice")


def test_fraction_and_seed_reproducibility():
    t1 = assign_types(1000, 0.5, seed=11)
    assert np.count_nonzero(t1 == TYPE_A) == 500 and np.count_nonzero(t1 == TYPE_B) == 500
    assert np.array_equal(t1, assign_types(1000, 0.5, seed=11))
    assert not np.array_equal(t1, assign_types(1000, 0.5, seed=12))
    assert np.count_nonzero(assign_types(10, 0.3, seed=1) == TYPE_A) == 3


def test_hex_lattice_has_six_neighbours_in_bulk():
    x, y = hex_lattice(8, 8, 1.0, 0.5)
    Lx = 8.0
    d = min_periodic_distance(x, y, Lx)
    interior = (y > 1.0) & (y < y.max() - 0.5)
    counts = (np.abs(d - 1.0) < 1e-9).sum(axis=1)
    assert np.all(counts[interior] == 6)
    assert math.isclose(np.unique(np.round(np.diff(np.unique(y)), 12))[0], math.sqrt(3) / 2)


def test_bad_system_is_refused():
    with pytest.raises(ValueError, match="D_size"):
        build_packing(system_of(10, 8), 1.5, seed=1)
    with pytest.raises(ValueError, match="fraction_A"):
        assign_types(10, 1.2, seed=1)


def amorphous(n: int = 20, rows: int | None = None, **settings) -> System:
    return system_of(n, rows or n, start="amorphous", **settings)


@pytest.mark.parametrize("D_size", [0.0, 0.1, 1.0])
def test_amorphous_start_has_the_lattice_grains_without_overlap_inside_the_box(D_size):
    """system.start amorphous: the lattice case's grains (N, radii, A/B counts of the seed),
    box width, indenter and mass; random positions that overlap nowhere (every gap > 0, minimum
    image in x), inside the slab above the wall, filling AMORPHOUS_FILL of it; the plate touches
    the highest grain."""
    from forcechains.model.lattice import AMORPHOUS_FILL

    lat = build_packing(system_of(20, 20), D_size, seed=5)
    p = build_packing(amorphous(), D_size, seed=5)
    assert p.start == "amorphous" and lat.start == "lattice"
    assert p.n_grains == lat.n_grains == 400
    g = p.type != TYPE_INDENTER
    assert sorted(p.type[g]) == sorted(lat.type[lat.type != TYPE_INDENTER])
    assert np.array_equal(p.type, lat.type) and np.array_equal(p.radius, lat.radius)
    assert (p.Lx, p.a, p.R_A, p.R_B, p.indenter, p.indenter_mass) == (
        lat.Lx,
        lat.a,
        lat.R_A,
        lat.R_B,
        lat.indenter,
        lat.indenter_mass,
    )
    x, y, r = p.x[g], p.y[g], p.radius[g]
    assert np.all((x >= 0) & (x < p.Lx))
    assert np.all(y - r >= 0.0)
    d = min_periodic_distance(x, y, p.Lx)
    assert np.all(d > r[:, None] + r[None, :])
    assert p.y_indenter == pytest.approx((y + r).max(), rel=1e-15)
    assert np.all(p.y[~g] == p.y_indenter) and p.y_box_hi > p.y_indenter
    assert np.sum(np.pi * r**2) / (p.Lx * p.y_indenter) == pytest.approx(AMORPHOUS_FILL, rel=0.01)


def test_amorphous_start_is_reproducible_by_seed_and_differs_across_seeds():
    """The positions follow the seed (the same packing twice), another seed gives another one;
    the same seed's A/B assignment is the lattice's."""
    a1, a2 = build_packing(amorphous(), 1.0, seed=1), build_packing(amorphous(), 1.0, seed=1)
    b = build_packing(amorphous(), 1.0, seed=2)
    assert np.array_equal(a1.x, a2.x) and np.array_equal(a1.y, a2.y)
    assert not np.allclose(a1.x, b.x)
    assert not np.array_equal(a1.type, b.type)


def test_amorphous_start_is_not_a_lattice_and_gets_no_shortcut():
    """A monodisperse amorphous start lacks the lattice's symmetry: the perfect-lattice
    short-circuit (equilibrium by symmetry) refuses it."""
    from forcechains.analyse.order import mean_hexatic
    from forcechains.config.build import physics_of
    from forcechains.simulate.shortcut import lattice_equilibrium

    p = build_packing(amorphous(), 0.0, seed=1)
    assert lattice_equilibrium(p, physics_of()) is None
    assert lattice_equilibrium(build_packing(system_of(20, 20), 0.0, seed=1), physics_of()) is not None
    g = p.type != TYPE_INDENTER
    assert mean_hexatic(p.x[g], p.y[g], p.Lx, p.y_indenter) < 0.7


def test_amorphous_packing_files_round_trip(tmp_path):
    """make_packing / read_packing keep the start (packing.json), the positions, the types
    (integers), radii and the indenter's mass; packing.json counts grains and indenter atoms."""
    from forcechains.model.lattice import make_packing, read_packing
    from forcechains.model.params import Case

    make_packing(amorphous(10), Case(1.0, 0.0, 3), tmp_path / "in.data", tmp_path / "packing.json")
    back = read_packing(tmp_path / "in.data", tmp_path / "packing.json")
    p = build_packing(amorphous(10), 1.0, seed=3)
    assert back.start == "amorphous"
    assert np.array_equal(back.x, p.x) and np.array_equal(back.y, p.y)
    assert back.y_box_hi == p.y_box_hi
    assert back.type.dtype.kind == "i" and np.array_equal(back.type, p.type)
    assert np.array_equal(back.radius, p.radius) and back.indenter_mass == p.indenter_mass
    import json

    meta = json.loads((tmp_path / "packing.json").read_text())
    assert (meta["n_grains"], meta["n_indenter"]) == (p.n_grains, p.n_indenter)


def test_random_sequential_addition_refuses_an_overfull_slab():
    """Beyond RSA's saturation the placement stops with a message, not an endless loop."""
    from forcechains.model.lattice import random_sequential_addition

    radius = np.full(200, 0.5)
    H = 200 * np.pi * 0.25 / (0.7 * 10.0)  # fill 0.7 > RSA saturation 0.547
    with pytest.raises(RuntimeError, match="lower the fill fraction"):
        random_sequential_addition(radius, 10.0, H, seed=1, batch=64, max_batches=200)


def test_unknown_start_is_refused():
    with pytest.raises(ValueError, match=r"system.start = 'random': allowed are \['lattice', 'amorphous'\]"):
        System(10, 8, 0.5, 0.1, "plate", start="random")


@pytest.mark.lammps
def test_an_amorphous_start_converges_under_the_default_protocol(tmp_path):
    """Real LAMMPS, 10 x 10 discs at D_size 1 from random positions, the default protocol
    (fast): the plate compacts the half-filled slab to a jammed packing and the run stops on
    its criterion (both balances, contact forces), with every grain between wall and plate,
    overlaps small, the packing far denser than its start and locally disordered."""
    from forcechains.analyse.state import open_state
    from forcechains.config.build import default_config, physics, protocol, system
    from forcechains.config.lengths import least_height
    from forcechains.model.params import Case
    from forcechains.simulate.runner import simulate_in
    from forcechains.steps import extract

    # g(r) fits 10 x 10 discs up to r_max 3.346 (config.lengths)
    ten = {"sites_per_row": 10, "rows": 10, "start": "amorphous"}
    cfg = default_config(system=ten, analysis={"rdf_r_max": 3.0})
    case = Case(1.0, 0.0, 1)
    run = simulate_in(tmp_path, system(cfg), physics(cfg, 0.0), protocol(cfg), case)
    assert run.done == 1 and run.failed == 0
    extract(
        tmp_path / "atoms.dump",
        tmp_path / "pairs.dump",
        tmp_path / "run.json",
        tmp_path / "packing.json",
        tmp_path / "state.nc",
        {"D_size": 1.0, "D_cohesion": 0.0, "seed": 1, "K_rep": 1e5, "pressure": 4.0},
        stress_tol=analysis()["stress_tol"],
    )
    st = open_state(tmp_path / "state.nc")
    assert st.attrs["converged"] == 1
    assert st.attrs["grains_above_indenter"] == 0 and st.attrs["grains_below_wall"] == 0
    start = build_packing(system(cfg), 1.0, 1)
    r = st["radius"].values
    phi = float(np.sum(np.pi * r**2)) / (start.Lx * st.attrs["y_indenter"])
    assert 0.75 < phi < 0.92  # from 0.5: jammed
    assert st.attrs["y_indenter"] < 0.7 * start.y_indenter
    # the height config.lengths assumes no packing of these grains goes below
    assert st.attrs["y_indenter"] > least_height(cfg["system"], 1.0)


def one_at_a_time(radius, Lx, H, seed, batch):
    """Random sequential addition by its definition: larger discs first (then by index), each
    candidate of the same random stream accepted when it overlaps (or touches) no disc placed
    before it, periodic in x."""
    from forcechains.model.lattice import POSITION_STREAM

    rng = np.random.default_rng([seed, POSITION_STREAM])
    x, y = np.full(radius.size, np.nan), np.full(radius.size, np.nan)
    for R in sorted(set(radius.tolist()), reverse=True):
        todo = list(np.flatnonzero(radius == R))
        while todo:
            cx, cy = rng.uniform(0.0, Lx, batch), rng.uniform(R, H - R, batch)
            for px, py in zip(cx, cy, strict=True):
                if not todo:
                    break
                placed = np.isfinite(x)
                dx = (px - x[placed]) - Lx * np.round((px - x[placed]) / Lx)
                if np.all(np.hypot(dx, py - y[placed]) > R + radius[placed]):
                    k = todo.pop(0)
                    x[k], y[k] = px, py
    return x, y


def test_batched_random_sequential_addition_is_one_candidate_at_a_time():
    """The batched placement (k-d trees, a batch's own conflicts in drawing order) gives the
    discs exactly the positions one-at-a-time addition gives from the same stream, for a
    bidisperse set listed small and large mixed; a single disc and none are placed too."""
    from forcechains.model.lattice import random_sequential_addition

    radius = np.where(np.arange(40) % 3 == 0, 0.55, 0.45)
    for seed in (1, 2):
        got = random_sequential_addition(radius, 10.0, 8.0, seed=seed, batch=16)
        want = one_at_a_time(radius, 10.0, 8.0, seed, 16)
        assert np.array_equal(got[0], want[0]) and np.array_equal(got[1], want[1]), seed
    x, y = random_sequential_addition(np.array([0.5]), 10.0, 8.0, seed=1, batch=16)
    assert np.isfinite(x).all() and 0.5 <= y[0] <= 7.5
    assert random_sequential_addition(np.array([]), 10.0, 8.0, seed=1)[0].size == 0


def test_a_slab_too_small_for_its_discs_is_refused_at_its_bounds():
    """A disc must fit the slab's height (2R <= H) and be narrower than half its width
    (2R < Lx / 2, so no disc meets its own image); the message names the slab and radius."""
    from forcechains.model.lattice import random_sequential_addition

    random_sequential_addition(np.array([0.5]), 2.01, 1.0, seed=1, batch=16)  # 2R = H: fits
    for Lx, H in ((10.0, 0.99), (2.0, 5.0)):
        with pytest.raises(ValueError) as err:
            random_sequential_addition(np.array([0.5, 0.4]), Lx, H, seed=1)
        assert str(err.value) == f"slab {Lx} x {H} is too small for discs of radius 0.5"


def _number(word: str) -> bool:
    try:
        float(word)
    except ValueError:
        return False
    return True


def lammps_data(path):
    """(header counts and box, masses by type, atoms by id as (type, x, y)) of a data file
    LAMMPS wrote (``write_data``: sections ``Masses`` and ``Atoms # atomic``)."""
    lines = path.read_text().splitlines()
    head = {}
    for ln in lines[1 : lines.index("Masses")]:
        words = ln.split()
        values = [w for w in words if _number(w)]
        if words:
            head[" ".join(words[len(values) :])] = values
    section = {}
    for name in ("Masses", "Atoms # atomic"):
        start = lines.index(name) + 2
        end = next((k for k in range(start, len(lines)) if not lines[k].strip()), len(lines))
        section[name] = [ln.split() for ln in lines[start:end]]
    masses = {int(r[0]): float(r[1]) for r in section["Masses"]}
    atoms = {int(r[0]): (int(r[1]), float(r[2]), float(r[3])) for r in section["Atoms # atomic"]}
    return head, masses, atoms


@pytest.mark.lammps_read
def test_lammps_reads_the_initial_packing_as_written(tmp_path):
    """The data file is what LAMMPS reads: read back by the real binary and written out by
    ``write_data``, it has every grain and the plate with its id, type and exact position
    (17 digits), three types, the box 0..L_x by 0..y_box_hi, unit grain masses and the
    plate's; the file lists the atoms by type, by id within a type."""
    from forcechains.model.lattice import write_data_file
    from forcechains.simulate import engine

    p = build_packing(system_of(10, 10), 1.0, seed=4)
    write_data_file(p, tmp_path / "in.data")
    commands = ("units lj", "dimension 2", "atom_style atomic", "boundary p f p", "read_data in.data")
    (tmp_path / "in.lmp").write_text("\n".join([*commands, "write_data out.data nocoeff", ""]))
    engine.run("in.lmp", "log.lammps", cwd=tmp_path, label="read back")
    head, masses, atoms = lammps_data(tmp_path / "out.data")
    assert head["atoms"] == [str(p.x.size)] and head["atom types"] == ["3"]
    assert [float(v) for v in head["xlo xhi"] + head["ylo yhi"]] == [0.0, p.Lx, 0.0, p.y_box_hi]
    assert masses == {1: 1.0, 2: 1.0, 3: p.indenter_mass}
    assert atoms == {k + 1: (int(p.type[k]), float(p.x[k]), float(p.y[k])) for k in range(p.x.size)}
    title = "LAMMPS data file: forcechains initial packing (types 1 = A, 2 = B, 3 = indenter)"
    written = (tmp_path / "in.data").read_text().splitlines()
    assert written[:2] == [title, ""], "LAMMPS skips the title"
    for keyword in ("Masses", "Atoms # atomic"):  # LAMMPS skips the line after a keyword unread
        assert written[written.index(keyword) + 1] == "", keyword
    body = (tmp_path / "in.data").read_text().split("Atoms # atomic\n\n")[1]
    ids = [int(ln.split()[0]) for ln in body.splitlines()]
    assert ids == sorted(ids, key=lambda i: (p.type[i - 1], i))


def test_a_point_indenter_spaced_to_divide_the_box_has_exactly_that_many_points():
    """Points at ``indenter_spacing`` across L_x: n = L_x / spacing when that is a whole number
    (round-off below 1e-9 does not add a point), otherwise the next whole number."""
    from dataclasses import replace

    base = system_of(10, 10, indenter="points")
    a = 2 * max(radii(1.0))
    exact = build_packing(replace(base, indenter_spacing=a), 1.0, seed=1)
    assert exact.n_indenter == 10 and np.allclose(np.diff(exact.x[exact.type == TYPE_INDENTER]), a)
    assert build_packing(replace(base, indenter_spacing=a * 1.01), 1.0, seed=1).n_indenter == 10
    assert build_packing(replace(base, indenter_spacing=a * 0.99), 1.0, seed=1).n_indenter == 11


@pytest.mark.parametrize("size", [(1, 5), (2, 0)])
def test_a_packing_needs_two_sites_per_row_and_one_row(size):
    """build_packing refuses fewer than 2 sites per row or no row, naming the size and what
    is allowed; 2 x 1 is built."""
    from dataclasses import replace

    base = system_of(10, 10)
    with pytest.raises(ValueError) as err:
        build_packing(replace(base, sites_per_row=size[0], rows=size[1]), 0.0, seed=1)
    assert str(err.value) == (f"system = {size[0]} x {size[1]}: allowed are >= 2 sites per row and >= 1 row")
    assert build_packing(replace(base, sites_per_row=2, rows=1), 0.0, seed=1).n_grains == 2


def test_the_box_reaches_above_the_indenter_by_its_height_or_two_spacings():
    """y_box_hi = y_I + max(2 a, y_I): room above the indenter as tall as the packing, and at
    least two lattice spacings for a packing lower than that (one row at D_size 1, a = 1.1)."""
    from dataclasses import replace

    low = build_packing(replace(system_of(10, 10), sites_per_row=2, rows=1), 1.0, seed=1)
    assert low.a == pytest.approx(1.1) and low.y_indenter < 2 * low.a
    assert low.y_box_hi == low.y_indenter + 2 * low.a
    tall = build_packing(system_of(10, 10), 1.0, seed=1)
    assert tall.y_box_hi == 2 * tall.y_indenter


def test_fractions_of_large_grains_from_none_to_all_are_allowed():
    """fraction_A = 0 makes every grain B, 1 every grain A; outside [0, 1] is refused."""
    assert set(assign_types(20, 0.0, seed=1)) == {TYPE_B}
    assert set(assign_types(20, 1.0, seed=1)) == {TYPE_A}
    with pytest.raises(ValueError, match=r"fraction_A = 1\.5: allowed is a number in \[0, 1\]"):
        assign_types(20, 1.5, seed=1)


def test_a_case_refuses_each_parameter_out_of_range_by_name():
    """Case names the parameter, its value and the range allowed (D_size in [0, 1], D_cohesion
    in [0, D_COHESION_MAX], seed an integer >= 0)."""
    from forcechains.model.params import D_COHESION_MAX, Case

    for kw, message in (
        ({"D_size": 1.5}, "D_size = 1.5: allowed is a number in [0.0, 1.0]"),
        ({"D_cohesion": -0.1}, f"D_cohesion = -0.1: allowed is a number in [0.0, {D_COHESION_MAX}]"),
        ({"seed": 1.5}, "seed = 1.5: allowed are integers >= 0"),
    ):
        with pytest.raises(ValueError) as err:
            Case(**({"D_size": 0.1, "D_cohesion": 0.0, "seed": 1} | kw))
        assert str(err.value) == message
    assert Case(D_size=1.0, D_cohesion=D_COHESION_MAX, seed=0).name


def test_the_radii_refuse_a_size_disorder_outside_0_to_1_by_name():
    """radii (paper eq. 2.2) of D_size in [0, 1]; another is refused naming key and range."""
    assert radii(1.0) == (0.55, 0.45)
    with pytest.raises(ValueError) as err:
        radii(-0.5)
    assert str(err.value) == "D_size = -0.5: allowed is a number in [0.0, 1.0]"
