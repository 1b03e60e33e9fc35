"""Readers on dumps written by the real LAMMPS (tests/fixtures/make_fixtures.py)."""

import json

import numpy as np
import pytest

from forcechains.readers import ReadError, read_atoms_dump, read_local_dump, read_summary, read_thermo


def test_atoms_dump(fixtures):
    step, atoms = read_atoms_dump(fixtures / "small_atoms.dump")
    run = json.loads((fixtures / "small_run.json").read_text())
    assert step == run["steps"]
    assert list(atoms["id"]) == sorted(atoms["id"])
    assert set(atoms["type"]) == {1, 2, 3}
    assert (atoms["type"] < 3).sum() == 36
    # full precision positions (17 digits): not rounded to 6
    assert any(len(repr(v)) > 12 for v in atoms["x"])


def test_local_dump_pairs_match_positions(fixtures):
    """Each pair's listed distance equals the distance of its atoms' positions."""
    _, atoms = read_atoms_dump(fixtures / "small_atoms.dump")
    _, pairs = read_local_dump(fixtures / "small_pairs.dump")
    pos = atoms.set_index("id")[["x", "y"]]
    Lx = json.loads((fixtures / "small_packing.json").read_text())["Lx"]
    pi = pos.loc[pairs["c_pa[1]"].astype(int)].to_numpy()
    pj = pos.loc[pairs["c_pa[2]"].astype(int)].to_numpy()
    dx = pi[:, 0] - pj[:, 0]
    dx -= Lx * np.round(dx / Lx)
    d = np.hypot(dx, pi[:, 1] - pj[:, 1])
    assert d == pytest.approx(pairs["c_pl[1]"].to_numpy(), rel=1e-12)


def test_truncated_dump_is_refused(fixtures, tmp_path):
    text = (fixtures / "small_atoms.dump").read_text().splitlines()
    bad = tmp_path / "cut.dump"
    bad.write_text("\n".join(text[:-5]) + "\n")
    with pytest.raises(ReadError, match="cut.dump.*truncated"):
        read_atoms_dump(bad)


def test_nan_in_dump_is_refused(fixtures, tmp_path):
    lines = (fixtures / "small_atoms.dump").read_text().splitlines()
    lines[12] = " ".join(lines[12].split()[:-1] + ["nan"])
    bad = tmp_path / "nan.dump"
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(ReadError, match="non-finite"):
        read_atoms_dump(bad)


def test_missing_files_and_summary(fixtures, tmp_path):
    with pytest.raises(ReadError, match="does not exist"):
        read_local_dump(tmp_path / "none.dump")
    (tmp_path / "s.json").write_text('{"steps": 3}')
    with pytest.raises(ReadError, match="lacks"):
        read_summary(tmp_path / "s.json")


def test_thermo_from_log(fixtures):
    thermo = read_thermo(fixtures / "small_log.lammps")
    assert thermo["Step"].iloc[0] == 0 and thermo["v_ke_pp"].iloc[0] == 0.0
    assert thermo["Step"].is_monotonic_increasing
