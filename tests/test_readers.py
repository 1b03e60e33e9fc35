"""Readers on dumps written by the real LAMMPS (tests/fixtures/make_fixtures.py)."""

import json

import numpy as np
import pytest

from forcechains.simulate.readers import (
    ATOM_COLUMNS,
    PAIR_COLUMNS,
    ReadError,
    read_atoms,
    read_atoms_dump,
    read_atoms_table,
    read_local_dump,
    read_pairs,
    read_summary,
    read_thermo,
)
from forcechains.simulate.record import RunRecord


def test_atoms_dump(fixtures):
    step, atoms = read_atoms_dump(fixtures / "small_atoms.dump")
    run = RunRecord.read(fixtures / "small_run.json")
    assert step == run.steps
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


def test_named_columns_are_the_dump_columns_renamed(fixtures):
    """The typed boundary: read_atoms / read_pairs hold the same numbers as the raw dump,
    under the names of ATOM_COLUMNS / PAIR_COLUMNS; integer ids and types."""
    _, raw = read_atoms_dump(fixtures / "small_atoms.dump")
    _, atoms = read_atoms(fixtures / "small_atoms.dump")
    for lammps, name in ATOM_COLUMNS.items():
        assert np.array_equal(atoms[name].to_numpy(), raw[lammps].to_numpy())
    _, raw_p = read_local_dump(fixtures / "small_pairs.dump", nan_ok=("c_pl[2]",))
    _, pairs = read_pairs(fixtures / "small_pairs.dump")
    for lammps, name in PAIR_COLUMNS.items():
        assert np.array_equal(pairs[name].to_numpy(), raw_p[lammps].to_numpy(), equal_nan=True)
    assert pairs["i"].dtype == np.int64 and list(pairs.columns) == list(PAIR_COLUMNS.values())


def test_a_dump_without_a_named_column_is_refused(fixtures, tmp_path):
    bad = tmp_path / "atoms.dump"
    bad.write_text((fixtures / "small_atoms.dump").read_text().replace(" c_st[2] ", " c_sx[2] "))
    with pytest.raises(ReadError, match=r"missing columns \['c_st\[2\]'\]"):
        read_atoms(bad)


def test_run_record_round_trip_and_incomplete_record(fixtures, tmp_path):
    """RunRecord.read holds what the file says: every value of the fixture's run.json (written
    by runner.simulate) is the record's, unchanged; a record written by to_json reads back
    equal to the record that was written, a failed run's (failed = 1, its reason, NaN
    measurements) included, not to a second reading of itself; a record lacking a required
    field is refused."""
    raw = json.loads((fixtures / "small_run.json").read_text())
    run = RunRecord.read(fixtures / "small_run.json")
    assert {k: getattr(run, k) for k in raw} == raw
    assert run.failed == 0 and run.done == 1 and run.indenter == "plate"
    failed = RunRecord(
        failed=1,
        reason="ERROR: Lost atoms",
        done=0,
        steps=-1,
        wall_seconds=2.5,
        max_steps=1000,
        tasks=2,
        omp_threads=1,
        lammps_version="22 Jul 2025",
        project_version="abc",
        indenter="plate",
    )
    for record in (run, failed):
        (tmp_path / "run.json").write_text(record.to_json())
        back = RunRecord.read(tmp_path / "run.json")
        assert back.to_json() == record.to_json()  # NaN-safe equality of every field
    assert back.failed == 1 and back.reason == "ERROR: Lost atoms"
    (tmp_path / "bad.json").write_text(json.dumps({"steps": 3}))
    with pytest.raises(ReadError, match="incomplete run record"):
        RunRecord.read(tmp_path / "bad.json")


def test_packing_read_back_equals_the_packing_written(tmp_path):
    """read_packing inverts make_packing (positions to the last bit, types, radii, mass)."""
    from forcechains.config.build import system_of
    from forcechains.model.lattice import build_packing, make_packing, read_packing
    from forcechains.model.params import Case

    for indenter in ("plate", "points"):
        system = system_of(6, 5, indenter=indenter)
        make_packing(system, Case(0.5, 0.0, 4), tmp_path / "p.data", tmp_path / "p.json")
        back = read_packing(tmp_path / "p.data", tmp_path / "p.json")
        ref = build_packing(system, 0.5, 4)
        for f in ("x", "y", "type", "radius"):
            assert np.array_equal(getattr(back, f), getattr(ref, f)), f
        for f in ("Lx", "y_indenter", "y_box_hi", "a", "R_A", "R_B", "indenter", "indenter_mass"):
            assert getattr(back, f) == getattr(ref, f), f


def test_data_file_lists_atoms_by_type_each_with_its_packing_id(tmp_path):
    """The data file lists the grains of class A, then B, then the indenter (so that a fix
    on one class loops over a contiguous run of LAMMPS' atoms), and atom id k + 1 is
    packing index k (position and type), so dumps read by id stay the packing's."""
    from forcechains.config.build import system_of
    from forcechains.model.lattice import build_packing, write_data_file

    p = build_packing(system_of(7, 6), 1.0, 5)
    write_data_file(p, tmp_path / "p.data")
    lines = (tmp_path / "p.data").read_text().splitlines()
    body = [ln.split() for ln in lines[lines.index("Atoms # atomic") + 2 :] if ln.strip()]
    ids = np.array([int(b[0]) for b in body])
    kinds = np.array([int(b[1]) for b in body])
    xy = np.array([[float(b[2]), float(b[3])] for b in body])
    assert not np.all(np.diff(p.type) >= 0), "the packing's classes are mixed"
    assert np.all(np.diff(kinds) >= 0), "types not in order"
    assert sorted(ids) == list(range(1, p.x.size + 1))
    assert np.array_equal(kinds, p.type[ids - 1])
    assert np.array_equal(xy[:, 0], p.x[ids - 1]) and np.array_equal(xy[:, 1], p.y[ids - 1])


def test_front_step_is_the_first_loaded_thermo_line_with_the_wall_carrying_the_load():
    """The compaction front's arrival in the fixture's log (unloaded stage 2,100 steps): the
    first thermo step past the stage with |wall - P Lx| / P Lx < 1 %. Before the stage's end
    nothing counts; a log that never has it gives NaN, and so does a resumed log that has
    it at its first line (the arrival predates the log)."""
    import math
    from pathlib import Path

    from forcechains.simulate.readers import FRONT_TOL, front_step, read_thermo

    t = read_thermo(Path(__file__).parent / "fixtures" / "small_log.lammps")
    step = front_step(t, after=2100)
    before = t[(t.Step > 2100) & (t.Step < step)]
    assert len(before) > 0 and (before.v_wall_res >= FRONT_TOL).all()
    assert t.loc[t.Step == step, "v_wall_res"].item() < FRONT_TOL
    assert math.isnan(front_step(t.assign(v_wall_res=1.0), after=2100))
    assert front_step(t, after=step) > step
    assert math.isnan(front_step(t[t.Step >= step], after=0, resumed_from=int(step)))


def test_the_fixture_input_is_what_the_code_renders_for_the_fixture_case(fixtures):
    """tests/fixtures/small_in.lmp, the input LAMMPS ran to make the fixture dumps, is the one
    ``lammps_input.render`` writes today for the fixture's case, packing and protocol
    (tests/fixtures/make_fixtures.py): a template change that alters the input fails here
    until the fixtures are made again."""
    from tests.fixtures.make_fixtures import fixture_input

    assert (fixtures / "small_in.lmp").read_text() == fixture_input()


#: A LAMMPS log in miniature: it opens at a thermo header, a warning interrupts the second
#: block, and the second block (a resumed run) repeats step 10 with its own values.
TWO_BLOCKS = """Step v_a v_b
0 1.0 2.0
10 1.5 2.5
Loop time of 0.1 on 1 procs for 10 steps with 3 atoms
Performance: 4386172.514 tau/day, 101531.771 timesteps/s
Step v_a v_b
10 9.0 9.5
20 3.0 4.0
WARNING: a warning of four words
30 5.0 6.0
Loop time of 0.1 on 1 procs for 20 steps with 3 atoms
"""


def test_thermo_keeps_every_step_once_and_a_repeated_step_from_the_later_block(tmp_path):
    """Every thermo line of every block is read, from a log's first line on; a step printed
    by two blocks (the end of a run and the start of the next) keeps the later block's values;
    the rows are numbered 0, 1, ... and carry only the header's columns."""
    log = tmp_path / "log.lammps"
    log.write_text(TWO_BLOCKS)
    t = read_thermo(log)
    assert list(t.columns) == ["Step", "v_a", "v_b"]
    assert t["Step"].tolist() == [0, 10, 20, 30]
    assert t["v_a"].tolist() == [1.0, 9.0, 3.0, 5.0] and t["v_b"].tolist() == [2.0, 9.5, 4.0, 6.0]
    assert t.index.tolist() == [0, 1, 2, 3]


def test_thermo_of_a_killed_run_and_a_block_cut_by_a_text_line(tmp_path):
    """A log that ends inside a block (a killed run) yields the lines it has; a line of text
    with as many words as the header ends its block, and the blocks after it are still read; a
    log without a thermo header is refused by name."""
    log = tmp_path / "log.lammps"
    log.write_text("Step v_a v_b\n0 1 2\n10 3 4")
    assert read_thermo(log)["Step"].tolist() == [0, 10]
    log.write_text("Step v_a v_b\n0 1 2\nERROR: lost atoms\n10 3 4\nLoop time of 1\nStep v_a v_b\n20 5 6\n")
    assert read_thermo(log)["Step"].tolist() == [0, 20]
    log.write_text("LAMMPS (22 Jul 2025)\nERROR: Unknown command\n")
    with pytest.raises(ReadError) as err:
        read_thermo(log)
    assert str(err.value) == f"{log}: no thermo output found"


def test_thermo_of_the_fixture_log_has_every_printed_line(fixtures):
    """The fixture's log (settle, compaction, two zero-step runs): one row per distinct printed
    step, counted here from the log's text: the lines of as many numbers as the header."""
    text = (fixtures / "small_log.lammps").read_text().splitlines()
    width = len(next(line for line in text if line.split()[:1] == ["Step"]).split())
    steps = set()
    for line in text:
        parts = line.split()
        if len(parts) == width and all(
            p.replace(".", "").replace("e-", "").replace("-", "").isdigit() for p in parts
        ):
            steps.add(float(parts[0]))
    t = read_thermo(fixtures / "small_log.lammps")
    assert t["Step"].tolist() == sorted(steps) and len(steps) > 80


def test_a_run_summary_names_exactly_the_keys_it_lacks(tmp_path):
    """A run summary lacking keys is refused naming those keys and no other; an unreadable one
    names its file and says it is not a readable run summary; a whole one reads back as written."""
    from forcechains.simulate.readers import SUMMARY_KEYS

    whole = {k: 1.0 for k in SUMMARY_KEYS}
    path = tmp_path / "run.json"
    path.write_text(json.dumps(whole))
    assert read_summary(path) == whole
    path.write_text(json.dumps({k: v for k, v in whole.items() if k not in SUMMARY_KEYS[1:3]}))
    with pytest.raises(ReadError) as err:
        read_summary(path)
    assert str(err.value) == f"{path}: run summary lacks {list(SUMMARY_KEYS[1:3])}"
    path.write_text("{not json")
    with pytest.raises(ReadError, match=rf"^{path}: not a readable run summary \("):
        read_summary(path)


def test_the_front_arrives_strictly_within_the_tolerance_and_a_resumed_log_judges_its_first_line():
    """front_step: the first line past ``after`` (0 unless given) with the wall's residual
    strictly below FRONT_TOL; a run resumed from a step > 0 (not one that started at 0) gives
    NaN only when its first loaded line already has the load."""
    import math

    import pandas as pd

    from forcechains.simulate.readers import FRONT_TOL, front_step

    t = pd.DataFrame({"Step": [0.0, 1.0, 2.0, 3.0], "v_wall_res": [0.5, 0.001, 0.001, 0.001]})
    assert front_step(t) == 1.0 and front_step(t, resumed_from=0) == 1.0
    assert math.isnan(front_step(t, resumed_from=1)) and math.isnan(front_step(t, resumed_from=5))
    late = t.assign(v_wall_res=[0.5, 0.5, 0.001, 0.001])
    assert front_step(late, resumed_from=1) == 2.0
    assert math.isnan(front_step(t.assign(v_wall_res=FRONT_TOL)))


def _edited(fixtures, path, edit):
    """``path``: the fixture atoms dump with ``edit`` applied to its lines."""
    path.write_text("\n".join(edit((fixtures / "small_atoms.dump").read_text().splitlines())) + "\n")
    return path


def test_each_refusal_of_a_dump_names_the_file_the_row_and_what_is_wrong_in_full(fixtures, tmp_path):
    """Not a dump, a triclinic box, no box, unreadable bounds, a row not a number (counted from 1
    below the header, by its column), a dump without ids: each refusal is one message naming
    the file; a dump of no rows reads as no rows of the dump's columns."""
    from forcechains.simulate.readers import read_box

    def refused(call, path, message):
        with pytest.raises(ReadError) as err:
            call(path)
        assert str(err.value) == message

    plain = tmp_path / "plain.txt"
    plain.write_text("hello\n")
    refused(read_atoms_dump, plain, f"{plain}: not a LAMMPS dump with NUMBER OF ATOMS and ATOMS "
            "('ITEM: TIMESTEP' is not in list)")  # fmt: skip
    tri = _edited(fixtures, tmp_path / "tri.dump", lambda ls: [*ls[:4], ls[4] + " xy", *ls[5:]])
    refused(
        read_box,
        tri,
        f"{tri}: a triclinic box (ITEM: BOX BOUNDS pp ff pp xy); only orthogonal boxes are read",
    )
    refused(read_box, plain, f"{plain}: no 'ITEM: BOX BOUNDS' (not a LAMMPS dump?)")
    none = tmp_path / "none.dump"
    refused(read_box, none, f"{none}: no 'ITEM: BOX BOUNDS' (not a LAMMPS dump?)")
    cut = tmp_path / "bounds.dump"
    cut.write_text("ITEM: BOX BOUNDS pp ff pp\n0 1\nnot numbers\n")
    with pytest.raises(
        ReadError, match=rf"^{cut}: unreadable box bounds after 'ITEM: BOX BOUNDS pp ff pp' \("
    ):
        read_box(cut)
    word = _edited(
        fixtures, tmp_path / "word.dump", lambda ls: [*ls[:11], "x " + ls[11].split(" ", 1)[1], *ls[12:]]
    )
    refused(read_atoms_dump, word, f"{word}: non-finite or non-numeric value in row 3, column 'id'")
    flags, bounds = read_box(fixtures / "small_atoms.dump")
    assert (
        flags == ["pp", "ff", "pp"]
        and bounds.shape == (3, 2)
        and bounds[0].tolist() == [0.0, 6.6000000000000005]
    )
    noid = _edited(
        fixtures, tmp_path / "noid.dump", lambda ls: [*ls[:8], ls[8].replace(" id ", " ident "), *ls[9:]]
    )
    refused(read_atoms_dump, noid, f"{noid}: no 'id' column")
    empty = _edited(fixtures, tmp_path / "empty.dump", lambda ls: [*ls[:3], "0", *ls[4:9]])
    head = (fixtures / "small_atoms.dump").read_text().splitlines()
    step, table = read_atoms_dump(empty)
    assert step == int(head[1]) and len(table) == 0 and list(table.columns) == head[8].split()[2:]


def test_a_record_from_before_the_failure_fields_reads_as_a_run_that_did_not_fail(fixtures, tmp_path):
    """A run.json without ``failed`` and ``reason`` (written before they existed) reads as a run
    that did not fail, with no reason; the record is written one key per line (indent 1); an
    unreadable record names its file."""
    data = json.loads((fixtures / "small_run.json").read_text())
    old = {k: v for k, v in data.items() if k not in ("failed", "reason")}
    (tmp_path / "old.json").write_text(json.dumps(old))
    back = RunRecord.read(tmp_path / "old.json")
    assert (back.failed, back.reason) == (0, "")
    assert back.to_json().splitlines()[1] == ' "failed": 0,'
    (tmp_path / "bad.json").write_text("{")
    with pytest.raises(ReadError, match=rf"^{tmp_path / 'bad.json'}: not a readable run record \("):
        RunRecord.read(tmp_path / "bad.json")


def test_a_dump_of_one_row_and_one_of_none_read_with_their_kinds(fixtures, tmp_path):
    """One atom: read as one row (ids int64, types int32, the rest floats); no atom: no rows,
    the dump's columns as floats; a row of too few columns is refused naming the file, the row
    and the first column it lacks."""
    lines = (fixtures / "small_atoms.dump").read_text().splitlines()
    one = _edited(fixtures, tmp_path / "one.dump", lambda ls: [*ls[:3], "1", *ls[4:10]])
    _, table = read_atoms_dump(one)
    assert len(table) == 1 and table["id"].tolist() == [int(lines[9].split()[0])]
    assert (table["id"].dtype, table["type"].dtype, table["x"].dtype) == (np.int64, np.int32, np.float64)
    none = _edited(fixtures, tmp_path / "none.dump", lambda ls: [*ls[:3], "0", *ls[4:9]])
    _, empty = read_atoms_table(none)
    assert empty.dtypes.tolist() == [np.float64] * len(lines[8].split()[2:])
    short = _edited(fixtures, tmp_path / "short.dump", lambda ls: [*ls[:9], "1 1 0.5", *ls[10:]])
    with pytest.raises(ReadError) as err:
        read_atoms_dump(short)
    assert str(err.value) == f"{short}: non-finite or non-numeric value in row 1, column 'x'"


def test_a_pair_force_may_be_nan_in_any_spelling_and_a_missing_column_names_the_file(fixtures, tmp_path):
    """The pair force column (c_pl[2]) may read nan, -nan or +nan (LAMMPS prints a force it
    could not compute so; the state repairs it), in any case; another column may not. A pair
    dump without a column the reader needs is refused naming the file and the columns."""
    lines = (fixtures / "small_pairs.dump").read_text().splitlines()
    for k, spelling in enumerate(("nan", "-nan", "+nan", "+NaN")):
        edited = list(lines)
        edited[9 + k] = " ".join(edited[9 + k].split()[:-1] + [spelling])
        path = tmp_path / f"nan{k}.dump"
        path.write_text("\n".join(edited) + "\n")
        _, pairs = read_pairs(path)
        assert np.isnan(pairs["force"].iloc[k]) and pairs["i"].dtype == np.int64
    edited = list(lines)
    edited[9] = " ".join(["nan", *edited[9].split()[1:]])
    bad = tmp_path / "badid.dump"
    bad.write_text("\n".join(edited) + "\n")
    with pytest.raises(ReadError) as err:
        read_pairs(bad)
    assert str(err.value) == f"{bad}: non-finite or non-numeric value in row 1, column 'c_pa[1]'"
    dropped = tmp_path / "dropped.dump"
    dropped.write_text("\n".join([*lines[:8], lines[8].replace(" c_pl[2]", " other"), *lines[9:]]) + "\n")
    with pytest.raises(ReadError) as err:
        read_pairs(dropped)
    assert str(err.value) == f"{dropped}: missing columns ['c_pl[2]']"
    noradius = _edited(
        fixtures, tmp_path / "norad.dump", lambda ls: [*ls[:8], ls[8].replace("v_radius", "v_r"), *ls[9:]]
    )
    with pytest.raises(ReadError) as err:
        read_atoms(noradius)
    assert str(err.value) == f"{noradius}: missing columns ['v_radius']"
