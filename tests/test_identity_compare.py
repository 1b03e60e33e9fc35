"""``forcechains same identity``'s comparison of two runs of one case (``equivalence.identity``):
byte identity of the dumps, the run records' largest relative difference, and the largest
differences of a grain's position and of a pair force, on the dumps real LAMMPS wrote."""

import json
import shutil

import numpy as np
import pytest

from forcechains.equivalence import identity
from tests.conftest import ROOT

FIXTURES = ROOT / "tests" / "fixtures"


def case_dir(path):
    """A case directory as a run leaves it: the fixture's dumps and run record."""
    path.mkdir()
    shutil.copy(FIXTURES / "small_atoms.dump", path / "atoms.dump")
    shutil.copy(FIXTURES / "small_pairs.dump", path / "pairs.dump")
    shutil.copy(FIXTURES / "small_run.json", path / "run.json")
    return path


def edit_row(path, row, column, delta):
    """Add ``delta`` to one number of a dump's data rows (row 0 is the first below the header)."""
    lines = path.read_text().splitlines()
    cells = lines[9 + row].split()
    cells[column] = repr(float(cells[column]) + delta)
    lines[9 + row] = " ".join(cells)
    path.write_text("\n".join(lines) + "\n")


def test_two_runs_of_the_same_files_are_identical(tmp_path):
    a, b = case_dir(tmp_path / "a"), case_dir(tmp_path / "b")
    assert identity.compare(a, b) == {
        "atoms.dump": True, "pairs.dump": True, "run.json": "0.0e+00", "dpos": 0.0, "dforce": 0.0
    }  # fmt: skip


def test_a_moved_grain_and_a_changed_force_are_measured_where_they_differ(tmp_path):
    """A grain moved by 3e-7 in y and a pair force changed by -2e-6: neither dump is byte-identical
    any more, and the largest differences are exactly those (positions: columns x, y; forces:
    the last column), while the other columns (here a stress) do not count."""
    a, b = case_dir(tmp_path / "a"), case_dir(tmp_path / "b")
    edit_row(b / "atoms.dump", 4, 4, 3e-7)
    edit_row(b / "atoms.dump", 2, 6, 1.0)  # a stress column: not a position
    edit_row(b / "pairs.dump", 7, 5, -2e-6)
    edit_row(b / "pairs.dump", 3, 4, 0.5)  # the distance column: not the force
    got = identity.compare(a, b)
    assert got["atoms.dump"] is False and got["pairs.dump"] is False
    assert got["dpos"] == pytest.approx(3e-7, rel=1e-6) and got["dforce"] == pytest.approx(2e-6, rel=1e-6)


def test_dumps_of_different_lengths_have_no_largest_difference(tmp_path):
    a, b = case_dir(tmp_path / "a"), case_dir(tmp_path / "b")
    lines = (b / "pairs.dump").read_text().splitlines()
    (b / "pairs.dump").write_text("\n".join(lines[:-1]) + "\n")
    got = identity.compare(a, b)
    assert got["pairs.dump"] is False and np.isnan(got["dforce"]) and got["dpos"] == 0.0


def test_the_run_records_differ_by_their_largest_relative_difference_less_how_the_run_went(tmp_path):
    """Floats differ by |x - y| / max(|x|, |y|), the worst of them counts; wall seconds, version
    and pair style do not count; any other entry that differs (a step count, a new key) is inf."""
    a, b = case_dir(tmp_path / "a"), case_dir(tmp_path / "b")
    record = json.loads((a / "run.json").read_text())
    floats = [
        k for k, v in record.items() if isinstance(v, float) and v != 0.0 and k not in identity.RUN_META
    ]
    assert len(floats) >= 2
    changed = dict(record)
    changed[floats[0]] = record[floats[0]] * 1.001
    changed[floats[1]] = record[floats[1]] * 1.00001
    changed |= {k: "other" for k in identity.RUN_META}
    (b / "run.json").write_text(json.dumps(changed))
    assert identity.record_difference(a, b) == pytest.approx(0.001 / 1.001, rel=1e-9)
    assert identity.compare(a, b)["run.json"] == f"{0.001 / 1.001:.1e}"
    (b / "run.json").write_text(json.dumps(record | {"steps_extra": 1}))
    assert identity.record_difference(a, b) == float("inf")
    ints = [k for k, v in record.items() if isinstance(v, int) and not isinstance(v, bool)]
    (b / "run.json").write_text(json.dumps(record | {ints[0]: record[ints[0]] + 1}))
    assert identity.record_difference(a, b) == float("inf")
