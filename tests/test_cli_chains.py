"""``forcechains chains``: the force chains of any packing from its LAMMPS dumps. On the
pipeline's own dumps it gives exactly the dataset's N_F under every definition; on dumps of
a plain LAMMPS input (tests/lammps/user_packing.lmp, other column names and order) it gives
what the kernels give on the same numbers; bad input gets one line and exit status 2, and
no file is written or overwritten."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import networkx as nx
import numpy as np
import pytest

from forcechains.analyse.chains import force_chains
from forcechains.analyse.peters import peters_chains
from forcechains.analyse.readings import DEFINITIONS, MODEL, label
from forcechains.cli import main
from tests.conftest import ROOT, analysis

USER_INPUT = ROOT / "tests" / "lammps" / "user_packing.lmp"
#: The user's dump columns (tests/lammps/user_packing.lmp) as options of the command.
USER_COLUMNS = [
    "--radius", "radius", "--sxx", "c_s[1]", "--syy", "c_s[2]", "--sxy", "c_s[4]",
    "--pair-i", "c_pids[1]", "--pair-j", "c_pids[2]", "--force", "c_pf[2]",
]  # fmt: skip
EVERY_OPTION = (
    "--atoms --pairs --definition --id --type --x --y --radius --sxx --syy --sxy --pair-i --pair-j "
    "--force --exclude-types --stress --min-size --edge-mean --tie-tol --tolerance --min-length "
    "--json --graphml --png"
).split()


def chains_json(capsys, *args: str) -> dict:
    """Run the command with ``args``; its JSON result from stdout (exit 0 required)."""
    assert main(["chains", *map(str, args)]) == 0
    return json.loads(capsys.readouterr().out)


def test_help_lists_every_option_and_the_command_is_installed():
    """The console script is installed beside the interpreter and its help names every option."""
    exe = Path(sys.executable).with_name("forcechains")
    out = subprocess.run([str(exe), "chains", "--help"], capture_output=True, text=True, check=True).stdout
    for option in EVERY_OPTION:
        assert option in out, option
    for definition in DEFINITIONS:
        assert definition in out


def test_pipeline_dumps_give_the_datasets_N_F_under_every_definition(fixtures, fixture_state_file, capsys):
    """On the fixture dumps real LAMMPS wrote (the plate, type 3, excluded), N_F and the chain
    counts equal the dataset's exactly: N_F (paper), the prototype's N_F_reading, N_F_peters."""
    from forcechains.steps import chains
    from forcechains.study.dataset import assemble, load_case

    a = analysis()
    case_dir = fixture_state_file.parent
    chains(
        fixture_state_file,
        case_dir / "chains.json",
        case_dir / "chains.graphml",
        min_size=a["min_chain_size"],
        tie_tol=a["tie_tol"],
        edge_mean=a["edge_mean"],
        peters_tolerance=a["peters_tolerance"],
        peters_min_length=a["peters_min_length"],
    )
    from forcechains.steps import radial_distribution

    radial_distribution(fixture_state_file, case_dir / "rdf.nc", r_max=2.0, dr=0.05)
    ds = assemble([load_case(fixture_state_file, case_dir / "chains.json", case_dir / "rdf.nc")])
    one = {"D_size": 1.0, "D_cohesion": 0.5, "seed": 7}
    expected = {
        "paper": (ds["N_F"].sel(one).item(), ds["n_chains"].sel(one).item()),
        "prototype": (
            ds["N_F_reading"].sel(one | {"reading": label(MODEL | DEFINITIONS["prototype"])}).item(),
            None,
        ),
        "peters": (ds["N_F_peters"].sel(one).item(), ds["n_chains_peters"].sel(one).item()),
    }
    dumps = ["--atoms", fixtures / "small_atoms.dump", "--pairs", fixtures / "small_pairs.dump"]
    for definition, (nf, n_chains) in expected.items():
        got = chains_json(capsys, *dumps, "--exclude-types", "3", "--definition", definition)
        assert got["N_F"] == nf, definition
        assert n_chains is None or got["n_chains"] == n_chains
        assert got["n_grains"] == ds.sizes.get("particle", 36) == 36
    assert 0.0 < expected["peters"][0] < 1.0


def _user_arrays(atoms: Path, pairs: Path) -> dict:
    """The user's dumps parsed by column position (their header order), independently of the
    command: id x y c_s[2] type radius c_s[1] c_s[4], and c_pids[1] c_pids[2] c_pf[2] c_pf[1]."""
    a = np.loadtxt(atoms, skiprows=9)
    p = np.loadtxt(pairs, skiprows=9)
    area = np.pi * a[:, 5] ** 2
    box = np.loadtxt(atoms, skiprows=5, max_rows=2)
    return {
        "ids": a[:, 0].astype(int),
        "x": a[:, 1],
        "y": a[:, 2],
        "sxx": a[:, 6] / area,
        "syy": a[:, 3] / area,
        "sxy": a[:, 7] / area,
        "pi": p[:, 0].astype(int),
        "pj": p[:, 1].astype(int),
        "f": p[:, 2],
        "Lx": box[0, 1] - box[0, 0],
        "Ly": box[1, 1] - box[1, 0],
    }


@pytest.mark.lammps
def test_user_dumps_of_a_plain_lammps_input(tmp_path, capsys):
    """A packing that a plain LAMMPS input made (atom_style sphere, periodic in x and y, the
    user's column names in another order): the command's N_F under each definition is the
    kernels' on the same numbers; the periods come from the box; a compressed packing has
    chains; a larger tolerance never loses a Peters chain grain (links only added)."""
    from forcechains.simulate import engine

    (tmp_path / "in.lmp").write_text(USER_INPUT.read_text())
    engine.run("in.lmp", "log.lammps", cwd=tmp_path, label="user packing")
    atoms, pairs = tmp_path / "user_atoms.dump", tmp_path / "user_pairs.dump"
    u = _user_arrays(atoms, pairs)
    a = analysis()
    dumps = ["--atoms", atoms, "--pairs", pairs, *USER_COLUMNS]
    paper = chains_json(capsys, *dumps)
    kernel = force_chains(
        u["ids"], u["syy"], u["pi"], u["pj"], u["f"],
        min_size=a["min_chain_size"], tie_tol=a["tie_tol"], edge_mean=a["edge_mean"],
    )  # fmt: skip
    assert paper["N_F"] == kernel.N_F and paper["chain_sizes"] == kernel.chain_sizes
    assert paper["n_grains"] == u["ids"].size and paper["Lx"] == u["Lx"]
    assert np.mean(u["syy"]) < 0 and 0.0 < paper["N_F"] < 1.0
    nf = {}
    for tolerance in (30.0, 45.0, 60.0, 90.0):
        got = chains_json(capsys, *dumps, "--definition", "peters", "--tolerance", tolerance)
        ref = peters_chains(
            u["ids"], u["x"], u["y"], u["sxx"], u["syy"], u["sxy"], u["pi"], u["pj"], u["f"], u["Lx"],
            Ly=u["Ly"], tolerance=tolerance, min_length=a["peters_min_length"], tie_tol=a["tie_tol"],
        )  # fmt: skip
        assert got["N_F"] == ref.N_F and got["chain_sizes"] == ref.chain_sizes
        assert got["orientations_deg"] == pytest.approx(ref.orientations)
        nf[tolerance] = got["N_F"]
    assert 0.0 < nf[45.0]
    assert nf[30.0] <= nf[45.0] <= nf[60.0] <= nf[90.0]
    proto = chains_json(capsys, *dumps, "--definition", "prototype")
    assert proto["parameters"]["node_threshold"] == "percentile60" and proto["parameters"]["min_size"] == 26


def test_outputs_json_graphml_png(fixtures, tmp_path, capsys):
    """--json, --graphml and --png write the result, the network (its nodes the chain grains,
    with their centres) and a PNG picture; the JSON names every parameter used."""
    out = {k: tmp_path / f"out.{k}" for k in ("json", "graphml", "png")}
    args = [
        "chains",
        "--atoms",
        str(fixtures / "small_atoms.dump"),
        "--pairs",
        str(fixtures / "small_pairs.dump"),
    ]
    args += ["--exclude-types", "3", "--definition", "peters"]
    args += [x for k, p in out.items() for x in (f"--{k}", str(p))]
    assert main(args) == 0 and capsys.readouterr().out == ""
    result = json.loads(out["json"].read_text())
    assert result["parameters"] == {"tolerance": 45.0, "min_length": 3, "tie_tol": 1e-3}
    g = nx.read_graphml(out["graphml"], node_type=int)
    assert g.number_of_nodes() == result["grains_in_chains"] == round(result["N_F"] * result["n_grains"])
    assert all({"x", "y", "c"} <= set(d) for _, d in g.nodes(data=True))
    assert out["png"].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def _bad(fixtures: Path, tmp_path: Path) -> dict[str, tuple[list[str], str]]:
    """Bad inputs: the arguments and the fragment their one line must hold."""
    atoms, pairs = fixtures / "small_atoms.dump", fixtures / "small_pairs.dump"
    lines = pairs.read_text().splitlines()
    lines[9] = "999 " + lines[9].split(" ", 1)[1]
    stray = tmp_path / "stray_pairs.dump"
    stray.write_text("\n".join(lines) + "\n")
    head = atoms.read_text().splitlines()
    body = [" ".join(r.split()[:5] + ["0", "0", "0"]) for r in head[9:]]
    unloaded = tmp_path / "unloaded_atoms.dump"
    unloaded.write_text("\n".join(head[:9] + body) + "\n")
    both = ["--atoms", str(atoms), "--pairs", str(pairs)]
    return {
        "missing column": (
            [*both, "--sxx", "sigma_xx"],
            "no column 'sigma_xx' (--sxx); the columns found: ['id', 'type', 'v_radius', 'x', 'y'",
        ),
        "pair id absent": (
            ["--atoms", str(atoms), "--pairs", str(stray)],
            "stray_pairs.dump: pair row 1 names atom id 999, which is not in",
        ),
        "unloaded (paper)": (
            ["--atoms", str(unloaded), "--pairs", str(pairs), "--exclude-types", "3"],
            "mean sigma_yy = 0.0: cannot normalize stresses (is the packing loaded?)",
        ),
        "unloaded (peters)": (
            [
                "--atoms",
                str(unloaded),
                "--pairs",
                str(pairs),
                "--definition",
                "peters",
                "--exclude-types",
                "3",
            ],
            "mean compressive principal stress = 0.0: no grain is compressed (is the packing loaded?)",
        ),
        "the plate counted as a grain": (
            both,
            "small_atoms.dump: atom id 37 has radius 0, not a grain: exclude its type (--exclude-types",
        ),
        "tolerance out of range": ([*both, "--tolerance", "95"], "--tolerance = 95.0: allowed is"),
        "length below 1": ([*both, "--min-length", "0"], "--min-length = 0: allowed is"),
        "missing file": (["--atoms", str(tmp_path / "none.dump"), "--pairs", str(pairs)], "none.dump"),
    }


def test_bad_input_gets_one_line_exit_2_and_writes_nothing(fixtures, tmp_path, capsys):
    """Each bad input: exit status 2, one line on stderr that names what is wrong, no output
    file made, and an existing one left as it was."""
    old = tmp_path / "old.json"
    for name, (args, fragment) in _bad(fixtures, tmp_path).items():
        old.write_text("kept")
        png = tmp_path / "new.png"
        code = main(["chains", *args, "--json", str(old), "--png", str(png)])
        err = capsys.readouterr().err
        assert code == 2, name
        assert err.count("\n") == 1 and err.startswith("forcechains chains: error: "), (name, err)
        assert fragment in err, (name, err)
        assert old.read_text() == "kept" and not png.exists(), name


def test_dump_box_and_ids_as_read(fixtures, tmp_path):
    """The periods come from the box flags (pp: periodic, Lx = xhi - xlo; otherwise no image);
    a box periodic in y gives Ly; repeated atom ids and a triclinic box are refused by name."""
    from forcechains.analyse.dumps import NON_PERIODIC, packing_from_dumps
    from forcechains.simulate.readers import ReadError

    atoms, pairs = fixtures / "small_atoms.dump", fixtures / "small_pairs.dump"
    st = packing_from_dumps(atoms, pairs, exclude_types=(3,))
    assert st.attrs["Lx"] == 6.6000000000000005 and st.attrs["periodic_x"] == 1 and "Ly" not in st.attrs
    assert (st.attrs["timestep"], st.attrs["atoms"], st.attrs["pairs"]) == (79200, str(atoms), str(pairs))
    text = atoms.read_text()
    variants = {
        "fixed_x": text.replace("ITEM: BOX BOUNDS pp ff pp", "ITEM: BOX BOUNDS ff ff pp"),
        "periodic_y": text.replace("ITEM: BOX BOUNDS pp ff pp", "ITEM: BOX BOUNDS pp pp pp"),
        "triclinic": text.replace("ITEM: BOX BOUNDS pp ff pp", "ITEM: BOX BOUNDS xy xz yz pp ff pp"),
    }
    paths = {}
    for name, body in variants.items():
        paths[name] = tmp_path / f"{name}.dump"
        paths[name].write_text(body)
    fixed = packing_from_dumps(paths["fixed_x"], pairs, exclude_types=(3,))
    assert fixed.attrs["Lx"] == NON_PERIODIC and fixed.attrs["periodic_x"] == 0
    assert (
        packing_from_dumps(paths["periodic_y"], pairs, exclude_types=(3,)).attrs["Ly"] == 11.726279441628824
    )
    with pytest.raises(ReadError, match="a triclinic box"):
        packing_from_dumps(paths["triclinic"], pairs, exclude_types=(3,))
    lines = text.splitlines()
    lines[10] = "1" + lines[10][lines[10].index(" ") :]
    twice = tmp_path / "twice.dump"
    twice.write_text("\n".join(lines) + "\n")
    with pytest.raises(ReadError, match="atom ids repeat"):
        packing_from_dumps(twice, pairs, exclude_types=(3,))


def dump_variant(tmp_path, path, name, edit):
    """A copy of a fixture dump under ``name`` with ``edit`` applied to its text."""
    out = tmp_path / name
    out.write_text(edit(path.read_text()))
    return out


def with_row(row: str):
    """An edit that appends ``row`` to a local dump and counts it in its header."""

    def edit(text):
        lines = text.splitlines()
        lines[3] = str(int(lines[3]) + 1)
        return "\n".join([*lines, row]) + "\n"

    return edit


def test_the_packing_of_user_dumps_is_the_states_shape_and_box(fixtures, tmp_path):
    """Read from two dumps, a packing has the state's variables on its dimensions, ids and
    pair ids as integers, only grain-grain pairs (a pair with an excluded type's atom is left
    out), and its periods from the box as hi - lo, wherever the box starts."""
    from forcechains.analyse.dumps import packing_from_dumps
    from forcechains.analyse.state import VARIABLES

    atoms, pairs = fixtures / "small_atoms.dump", fixtures / "small_pairs.dump"

    plate_pair = dump_variant(tmp_path, pairs, "plate_pair.dump", with_row("36 37 1 3 0.5 1.0"))
    st = packing_from_dumps(atoms, plate_pair, exclude_types=(3,))
    assert {name: st[name].dims for name in st.data_vars} == {
        name: (dim,) for name, (dim, *_) in VARIABLES.items() if name != "distance"
    }
    assert all(st[v].dtype.kind == "i" for v in ("id", "type", "pair_i", "pair_j"))
    assert 37 not in set(st["pair_i"].values) | set(st["pair_j"].values)

    def shifted(text):  # the same box, moved by -1 in x and -2 in y, periodic in y too
        text = text.replace("ITEM: BOX BOUNDS pp ff pp", "ITEM: BOX BOUNDS pp pp pp")
        text = text.replace("0.0000000000000000e+00 6.6000000000000005e+00", "-1.0 5.6000000000000005")
        return text.replace("0.0000000000000000e+00 1.1726279441628824e+01", "-2.0 9.726279441628824")

    moved = packing_from_dumps(
        dump_variant(tmp_path, atoms, "moved.dump", shifted), pairs, exclude_types=(3,)
    )
    assert moved.attrs["Lx"] == pytest.approx(6.6, abs=1e-12)
    assert moved.attrs["Ly"] == pytest.approx(11.726279441628824, abs=1e-12)


def test_virial_columns_are_divided_by_the_disc_area_and_stresses_are_not(fixtures):
    """``--stress virial`` reads stress x area and divides by pi R^2; ``--stress stress`` takes
    the columns as stresses; any other kind is refused, naming the kinds allowed."""
    from forcechains.analyse.dumps import packing_from_dumps

    atoms, pairs = fixtures / "small_atoms.dump", fixtures / "small_pairs.dump"
    virial = packing_from_dumps(atoms, pairs, exclude_types=(3,), stress="virial")
    stress = packing_from_dumps(atoms, pairs, exclude_types=(3,), stress="stress")
    area = np.pi * virial["radius"].values ** 2
    for k in ("xx", "yy", "xy"):
        assert np.allclose(virial[f"sigma_{k}"].values * area, stress[f"sigma_{k}"].values, rtol=1e-15)
    assert not np.allclose(virial["sigma_yy"].values, stress["sigma_yy"].values)
    with pytest.raises(ValueError) as err:
        packing_from_dumps(atoms, pairs, stress="area")
    assert str(err.value) == "stress = 'area': allowed are ['virial', 'stress']"


def test_each_refusal_of_user_dumps_names_its_file_and_cause(fixtures, tmp_path):
    """A missing column names its option's flag and the columns found; dumps of two timesteps
    name both; a pair naming an unknown atom id names its row and the id, whichever side; no
    grain left names the types excluded."""
    from forcechains.analyse.dumps import packing_from_dumps
    from forcechains.simulate.readers import ReadError

    atoms, pairs = fixtures / "small_atoms.dump", fixtures / "small_pairs.dump"

    def refusal(a, p, **kw):
        with pytest.raises(ReadError) as err:
            packing_from_dumps(a, p, **kw)
        return str(err.value)

    text = refusal(atoms, pairs, columns={"pair_i": "c_none[1]"}, exclude_types=(3,))
    assert text.startswith(f"{pairs}: no column 'c_none[1]' (--pair-i); the columns found: ['c_pa[1]'")
    text = refusal(atoms, pairs, columns={"sxx": "c_none[1]"}, exclude_types=(3,))
    assert text.startswith(f"{atoms}: no column 'c_none[1]' (--sxx); the columns found: ['id'")
    later = dump_variant(tmp_path, pairs, "later.dump", lambda t: t.replace("79200", "79300", 1))
    assert refusal(atoms, later) == f"{later}: timestep 79300 differs from {atoms} (79200)"
    for side, row in (("i", "99 2 1 2 1.0 1.0"), ("j", "2 99 1 2 1.0 1.0")):
        bad = dump_variant(tmp_path, pairs, f"unknown_{side}.dump", with_row(row))
        n = len(bad.read_text().splitlines()) - 9
        assert refusal(atoms, bad) == f"{bad}: pair row {n} names atom id 99, which is not in {atoms}"
    assert refusal(atoms, pairs, exclude_types=(1, 2, 3)) == (
        f"{atoms}: no grain left once types [1, 2, 3] are excluded"
    )


def test_the_json_record_names_what_was_read_and_what_was_found(fixtures, capsys):
    """The JSON result of the fixture's dumps (the plate excluded): the definition, the grains
    and pair rows read, chains whose sizes add up to the grains in chains, the x period (the
    box is periodic in x) and the dump's timestep, the files, columns, excluded types and the
    stress reading as given."""
    atoms, pairs = fixtures / "small_atoms.dump", fixtures / "small_pairs.dump"
    got = chains_json(capsys, "--atoms", atoms, "--pairs", pairs, "--exclude-types", "3")
    head = atoms.read_text().splitlines()
    assert got["definition"] == "paper"
    assert got["n_grains"] == int(head[3]) - 1  # less the plate
    assert got["n_pairs"] == len(pairs.read_text().splitlines()) - 9
    assert sum(got["chain_sizes"]) == got["grains_in_chains"] and len(got["chain_sizes"]) == got["n_chains"]
    assert got["N_F"] == pytest.approx(got["grains_in_chains"] / got["n_grains"], abs=0)
    low, high = map(float, head[5].split())
    assert head[4].split()[3] == "pp" and got["Lx"] == pytest.approx(high - low, abs=1e-12)
    assert got["timestep"] == int(head[1])
    assert (got["atoms"], got["pairs"]) == (str(atoms), str(pairs))
    assert got["exclude_types"] == [3] and "orientations_deg" not in got
    assert set(got["columns"]) == {o.lstrip("-").replace("-", "_") for o in EVERY_OPTION[3:14]}
    assert got["stress"] == "virial"  # the default: compute stress/atom's virial columns


def test_bad_input_is_one_line_naming_the_command_and_the_errors_kind_when_it_has_no_words(capsys):
    """``cli.bad_input``: the error's first line only, or its kind's name when it says nothing;
    the exit status of bad input either way."""
    from forcechains import cli

    assert cli.bad_input("same states", ValueError("first line\nsecond line")) == cli.EXIT_BAD_INPUT
    assert capsys.readouterr().err == "forcechains same states: error: first line\n"
    assert cli.bad_input("chains", KeyError()) == cli.EXIT_BAD_INPUT
    assert capsys.readouterr().err == "forcechains chains: error: KeyError\n"
