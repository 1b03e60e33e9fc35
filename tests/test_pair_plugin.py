"""The ``linear/cohesive`` pair style plugin: the law of docs/model.md exactly, in one pass
(real LAMMPS), and the fallback to the hybrid/overlay where no compiler built it."""

import json
from dataclasses import replace

import numpy as np
import pytest

from forcechains.config.build import physics_of, protocol_of, system_of
from forcechains.model import contact
from forcechains.model.lattice import build_packing
from forcechains.model.params import Case, Physics, radii
from forcechains.simulate import engine, pair_plugin
from forcechains.simulate.lammps_input import interaction_law, pair_style_name, render
from forcechains.simulate.probe import pair_law
from forcechains.simulate.runner import simulate_in

K = 1.0e5
DELTA = 0.01
R_A, R_B = radii(1.0)  # 0.55, 0.45
FILES = dict(data_file="in.data", atoms_dump="a.dump", pairs_dump="p.dump", summary_file="s.json")


def separations(i: int, j: int, delta: float) -> list[tuple[int, int, float]]:
    """Every branch of the law (repulsion, the well's two sides, beyond the cutoff) and each
    breakpoint r_rep, r_mid, r_cut exactly and 1e-6 (relative) either side of it."""
    R = {1: R_A, 2: R_B}
    r_rep, r_mid, r_cut = contact.distances(R[i], R[j], delta)
    rs = list(np.linspace(0.97 * r_rep, r_cut, 25)[:-1])
    for b in (r_rep, r_mid, r_cut):
        rs += [b, b * (1 - 1e-6), b * (1 + 1e-6)]
    return [(i, j, float(r)) for r in rs]


@pytest.mark.lammps
@pytest.mark.parametrize("D_coh", [0.1, 1.0])
def test_plugin_forces_and_energies_are_the_law(D_coh, pair_library):
    """F and U of every pair LAMMPS evaluates, at its own distance, equal contact.force and
    contact.energy to 1e-12 relative (F below F0 = 1e-6 K r_rep, near a zero of the law,
    to 1e-12 F0); the force on the atoms is the pair force (Newton's third law); a pair
    beyond r_cut does not interact."""
    physics = Physics(K, 4.0, DELTA)
    pairs = [p for ij in ((1, 1), (1, 2), (2, 2)) for p in separations(*ij, DELTA)]
    t = pair_law(pairs, R_A=R_A, R_B=R_B, physics=physics, D_cohesion=D_coh, pair_library=pair_library)
    R = {1: R_A, 2: R_B}
    Ka = D_coh * K
    F = np.array(
        [contact.force(r, R[i], R[j], K, Ka, DELTA) for i, j, r in zip(t.i, t.j, t.distance, strict=True)]
    )
    U = np.array(
        [contact.energy(r, R[i], R[j], K, Ka, DELTA) for i, j, r in zip(t.i, t.j, t.distance, strict=True)]
    )
    F0 = 1e-6 * K * 2 * R_B
    assert np.all(np.abs(t["force"] - F) <= 1e-12 * np.maximum(np.abs(F), F0))
    assert np.all(np.abs(t["energy"] - U) <= 1e-12 * np.maximum(np.abs(U), F0 * DELTA))
    assert np.all(np.abs(t["fx"] - t["force"]) <= 1e-12 * np.maximum(np.abs(F), F0))
    beyond = [p for p in pairs if p[2] > contact.distances(R[p[0]], R[p[1]], DELTA)[2]]
    # the three pairs placed exactly at r_cut sit on either side of it by rounding
    assert len(pairs) - len(beyond) - 3 <= len(t) <= len(pairs) - len(beyond)
    r_cut = np.array([contact.distances(R[i], R[j], DELTA)[2] for i, j in zip(t.i, t.j, strict=True)])
    assert np.all(t["distance"] < r_cut)
    assert (F < 0).sum() >= 30 and (F > 0).sum() >= 20  # both signs of the law were sampled


@pytest.mark.lammps
def test_bad_coefficients_are_refused_by_name(tmp_path, pair_library):
    """A negative K_att, or r_cut below r_rep, stops LAMMPS with a message naming them."""
    for coeff, words in (("1.0 -0.5 1.0 1.1", "K_att"), ("1.0 0.5 1.0 0.9", "r_cut")):
        (tmp_path / "in.lmp").write_text(
            "units lj\ndimension 2\nboundary p p p\natom_style atomic\nregion b block 0 4 0 4 -0.5 0.5\n"
            f"create_box 1 b\nmass 1 1\nplugin load {pair_library}\npair_style linear/cohesive\n"
            f"pair_coeff 1 1 {coeff}\nrun 0\n"
        )
        with pytest.raises(engine.SimulationError, match=words):
            engine.run("in.lmp", "log.lammps", cwd=tmp_path, label="bad coefficients")


@pytest.mark.lammps
def test_plugin_trajectory_equals_the_hybrids_to_round_off(tmp_path, pair_library):
    """Only the summation order differs: after 200 damped steps of a cohesive 12 x 12
    compression the grains stand where the hybrid/overlay puts them, to 1e-10 d, and the run
    record names the pair style each used. (Later the collapsing lattice amplifies round-off
    about e^35 per time unit, the skin twin's alike: docs/benchmarks/pair_plugin.md.)"""
    system, physics, case = system_of(12, 12), physics_of(), Case(1.0, 0.1, 5)
    proto = replace(protocol_of("fast"), max_steps=200, force_tol=1e-12, settle=False)
    runs, pos = {}, {}
    for style in ("hybrid", "plugin"):
        runs[style] = simulate_in(
            tmp_path / style,
            system,
            physics,
            replace(proto, pair_style=style),
            case,
            pair_library=pair_library,
        )
        pos[style] = np.loadtxt(tmp_path / style / "atoms.dump", skiprows=9)[:, 3:5]
    assert runs["hybrid"].steps == runs["plugin"].steps == 200
    assert (runs["hybrid"].lammps_pair_style, runs["plugin"].lammps_pair_style) == (
        "harmonic/cut",
        "linear/cohesive",
    )
    assert np.abs(pos["plugin"] - pos["hybrid"]).max() < 1e-10


def test_without_a_compiler_the_law_falls_back_to_the_hybrid(tmp_path, monkeypatch):
    """CXX set empty: nothing is compiled, the manifest says why, and a cohesive case's
    input states the law as the hybrid/overlay of harmonic/cut terms."""
    monkeypatch.setenv("CXX", "")
    made = pair_plugin.build(tmp_path)
    assert made.library is None and "no C++ compiler" in made.reason
    assert pair_plugin.library(tmp_path) is None
    assert not (tmp_path / pair_plugin.LIBRARY).exists()
    case = Case(1.0, 0.1, 3)
    packing = build_packing(system_of(4, 4), case.D_size, case.seed)
    text = render(case, packing, physics_of(), protocol_of("fast"), pair_library=None, **FILES)
    assert "pair_style      hybrid/overlay harmonic/cut" in text and "plugin" not in text
    assert pair_style_name(protocol_of("fast"), case.D_cohesion, None) == "harmonic/cut"


def test_plugin_lines_for_cohesive_cases_only():
    """The plugin states a cohesive law under pair_style plugin; a cohesionless case keeps the
    one harmonic/cut term (faster over a run: docs/benchmarks/pair_plugin_dense.md), its input
    byte for byte the one without a plugin; the hybrid protocol keeps the harmonic/cut lines."""
    lib = "/nowhere/pair.so"
    physics = physics_of()
    cohesive = interaction_law(R_A, R_B, physics, 0.1, lib)
    assert cohesive[:2] == [f"plugin          load {lib}", "pair_style      linear/cohesive"]
    r_rep, _, r_cut = contact.distances(R_A, R_B, physics.delta_cohesion)
    assert f"pair_coeff      1 2 {physics.K_rep!r} {0.1 * physics.K_rep!r} {r_rep!r} {r_cut!r}" in cohesive
    dry = interaction_law(R_A, R_B, physics, 0.0, lib)  # the benchmarks' plugin without cohesion
    assert f"pair_coeff      1 2 {physics.K_rep!r} 0.0 {R_A + R_B!r} {R_A + R_B!r}" in dry
    assert interaction_law(R_A, R_B, physics, 0.0, None)[0] == "pair_style      harmonic/cut"
    fast = protocol_of("fast")
    hybrid = replace(fast, pair_style="hybrid")
    assert pair_style_name(hybrid, 0.1, lib) == "harmonic/cut"
    assert pair_style_name(fast, 0.1, lib) == "linear/cohesive"
    assert pair_style_name(fast, 0.0, lib) == "harmonic/cut"
    assert pair_style_name(fast, 0.1, None) == "harmonic/cut"
    for D_coh, plugin in ((0.0, False), (1e-3, True)):
        case = Case(1.0, D_coh, 3)
        packing = build_packing(system_of(4, 4), case.D_size, case.seed)
        text = render(case, packing, physics, fast, pair_library=lib, **FILES)
        assert (f"plugin          load {lib}" in text) is plugin
        bare = render(case, packing, physics, hybrid, pair_library=lib, **FILES)
        assert (text == bare) is not plugin, "without cohesion the input is the hybrid protocol's"


def test_a_build_of_other_sources_or_another_lammps_is_refused(tmp_path, monkeypatch):
    """The manifest binds a build to its sources' digest and to the LAMMPS binary: a change
    to either makes ``library`` refuse it, naming what to do."""
    monkeypatch.setenv("CXX", "")
    pair_plugin.build(tmp_path)
    manifest = tmp_path / pair_plugin.MANIFEST
    made = json.loads(manifest.read_text())
    manifest.write_text(json.dumps({**made, "source_digest": "0" * 64}))
    with pytest.raises(pair_plugin.PluginError, match="other sources"):
        pair_plugin.library(tmp_path)
    manifest.write_text(json.dumps({**made, "lammps_version": "1 Jan 1999"}))
    with pytest.raises(pair_plugin.PluginError, match="1 Jan 1999"):
        pair_plugin.library(tmp_path)
    with pytest.raises(pair_plugin.PluginError, match="no plugin build"):
        pair_plugin.library(tmp_path / "elsewhere")


def test_a_failing_compiler_is_an_error_not_a_fallback(tmp_path, monkeypatch):
    """A compiler that exists and fails raises, with its command: a build that was possible
    is never silently replaced by the hybrid; nothing is left behind."""
    monkeypatch.setenv("CXX", "false")  # /bin/false: found, fails
    with pytest.raises(pair_plugin.PluginError, match="failed"):
        pair_plugin.build(tmp_path)
    assert not (tmp_path / pair_plugin.MANIFEST).exists()
    assert not list(tmp_path.glob("*.so*"))
