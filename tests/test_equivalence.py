"""``forcechains same``: the equivalence checks a change of code is held to. The dataset check
finds every changed value, missing variable and attribute, and no difference where there is
none; the input check finds a changed command of a run's LAMMPS input but not a changed comment,
on inputs this code renders for a tiny config; bad input gets exit status 2."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from forcechains.cli import main
from forcechains.config import layout
from forcechains.config.axes import case_config
from forcechains.config.build import SCHEMA, from_simulate_params, load, simulate_params
from forcechains.config.variants import cases, sweep_configs
from forcechains.equivalence import dataset
from forcechains.equivalence.inputs import compare, render_all
from forcechains.model.lattice import make_packing
from tests.conftest import ROOT

TINY = ROOT / "tests" / "configs" / "tiny.yaml"


def two_datasets(tmp_path):
    """A small dataset written twice: (path, path, the dataset)."""
    ds = xr.Dataset(
        {
            "N_F": (("D_size", "seed"), np.array([[0.1, np.nan], [0.3, 0.4]])),
            "wall_seconds": (("D_size", "seed"), np.ones((2, 2))),
        },
        coords={"D_size": [0.0, 1.0], "seed": [1, 2]},
        attrs={"project_version": "a"},
    )
    a, b = tmp_path / "a.nc", tmp_path / "b.nc"
    ds.to_netcdf(a)
    return a, b, ds


def test_the_same_dataset_is_the_same_and_a_changed_value_is_not(tmp_path, capsys):
    """Identical values (NaN where NaN) with other timings and provenance: exit 0, the timing
    and the attribute reported apart; one value moved by 1e-12: exit 1 naming the variable and
    its largest difference; a variable only the new dataset has is new, not a difference; one it
    lacks is missing, exit 1."""
    a, b, ds = two_datasets(tmp_path)
    other = ds.copy(deep=True)
    other["wall_seconds"] += 5.0
    other.attrs["project_version"] = "b"
    other["extra"] = other["N_F"] * 2
    other.to_netcdf(b)
    assert main(["same", "dataset", str(a), str(b)]) == 0
    out = capsys.readouterr().out
    assert "same (1): N_F" in out and "timing (1): wall_seconds" in out and "new (1): extra" in out
    assert "attribute project_version: 'a' -> 'b'" in out
    moved = ds.copy(deep=True)
    moved["N_F"][1, 1] += 1e-12
    moved.to_netcdf(b)
    assert main(["same", "dataset", str(a), str(b)]) == 1
    out = capsys.readouterr().out
    assert "different (1): N_F" in out and "N_F: largest difference 1e-12" in out
    ds.drop_vars("N_F").to_netcdf(b)
    assert main(["same", "dataset", str(a), str(b)]) == 1
    assert "missing (1): N_F" in capsys.readouterr().out


def test_a_coordinate_that_moved_is_a_difference():
    """The same values on another grid (a D_size coordinate changed) are not the same result."""
    a = xr.DataArray([1.0, 2.0], coords={"D_size": [0.0, 1.0]}, dims="D_size")
    assert dataset.same_values(a, a.copy())
    assert not dataset.same_values(a, a.assign_coords(D_size=[0.0, 0.5]))


def fake_run(tmp_path):
    """The tiny config's inputs as this code renders them, laid out as a run's case directories
    with the initial packings a run writes beside them (``lattice.make_packing``)."""
    run = tmp_path / "run"
    render_all(str(TINY), run)
    for vdir, cfg in sweep_configs(load(TINY), SCHEMA).items():
        for case in cases(cfg):
            system, _, _, c = from_simulate_params(simulate_params(case_config(cfg, case), case))
            d = run / layout.case_dir(vdir, case.name)
            make_packing(system, c, d / "initial.data", d / "packing.json")
    return run


def test_inputs_this_code_renders_are_the_same_and_a_changed_command_is_not(tmp_path, capsys):
    """The tiny config's rendered inputs compare identical to themselves, whatever their
    comments say; one changed command (the timestep of one case) makes exit 1 and names that
    case with the diff's lines."""
    run = fake_run(tmp_path)
    same, different = compare(str(TINY), run)
    assert same == len(cases(load(TINY))) and different == []
    first = next(iter(sorted(run.rglob("in.lmp"))))
    text = first.read_text()
    first.write_text("# a comment that says something else\n" + text)
    assert main(["same", "inputs", str(TINY), str(run)]) == 0
    capsys.readouterr()
    changed = text.replace("\ntimestep        ", "\ntimestep        2*", 1)
    assert changed != text
    first.write_text(changed)
    assert main(["same", "inputs", str(TINY), str(run)]) == 1
    out = capsys.readouterr().out
    assert "1 different" in out and first.parent.name in out and "+timestep" in out


def test_the_plugin_a_run_loaded_is_compared_too(tmp_path):
    """Rendered inputs load the plugin for cohesive cases only (``pair_plugin.wanted``); a
    cohesive input that does not load it, or a cohesionless one that does, is not a run of
    this code."""
    from forcechains.equivalence.inputs import PLUGIN

    run = fake_run(tmp_path)
    load = f"plugin          load {PLUGIN}"
    inputs = {p.parent.name: p for p in run.rglob("in.lmp")}
    assert inputs and all((load in p.read_text()) == ("Dcoh0.0_" not in k) for k, p in inputs.items())
    cohesive = next(p for k, p in inputs.items() if "Dcoh0.0_" not in k)
    dry = next(p for k, p in inputs.items() if "Dcoh0.0_" in k)
    cohesive.write_text(cohesive.read_text().replace(load, "# " + load))
    law = "pair_style      harmonic/cut"
    dry.write_text(dry.read_text().replace(law, f"{load}\n{law}"))
    _, different = compare(str(TINY), run)
    assert sorted(d.split(":")[0].rsplit("/", 1)[-1] for d in different) == sorted(
        [cohesive.parent.name, dry.parent.name]
    ), different


def test_bad_input_to_same_is_one_line_and_exit_2(tmp_path, capsys):
    """A missing dataset, or inputs without their run directory, get one line on stderr naming
    the check, and exit status 2."""
    assert main(["same", "dataset", str(tmp_path / "none.nc"), str(tmp_path / "none.nc")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("forcechains same dataset: error:") and "none.nc" in err
    assert main(["same", "inputs", str(TINY)]) == 2
    assert "give CONFIG RUN_DIR" in capsys.readouterr().err


@pytest.mark.parametrize("check", ["inputs", "analysis", "dataset", "states"])
def test_every_check_explains_itself(check, capsys):
    """``forcechains same <check> --help`` prints the check's docstring."""
    with pytest.raises(SystemExit) as exit_:
        main(["same", check, "--help"])
    assert exit_.value.code == 0
    assert "forcechains same " + check in capsys.readouterr().out


def test_two_runs_states_compare_case_by_case(tmp_path, capsys):
    """``same states``: the steps of every case both runs finished and whether both dumps are
    byte-identical; one changed byte of one dump makes that case differ (exit 1); a case only
    one run finished is left out; no common case is bad input (exit 2)."""
    runs = {}
    for name in ("a", "b"):
        for vdir, cfg in sweep_configs(load(TINY), SCHEMA).items():
            for k, case in enumerate(cases(cfg)):
                d = tmp_path / name / layout.case_dir(vdir, case.name)
                d.mkdir(parents=True)
                (d / "run.json").write_text(f'{{"steps": {1000 + k}}}')
                for dump in ("atoms.dump", "pairs.dump"):
                    (d / dump).write_text(f"{case.name} {dump}\n")
        runs[name] = tmp_path / name
    out = tmp_path / "states.md"
    assert main(["same", "states", str(TINY), str(runs["a"]), str(runs["b"]), "--out", str(out)]) == 0
    n = len(cases(load(TINY)))
    assert out.read_text().splitlines()[2].startswith(f"{n} of {n} cases reached byte-identical states")
    first = sorted(runs["b"].rglob("pairs.dump"))[0]
    first.write_text(first.read_text() + " ")
    (sorted(runs["b"].rglob("run.json"))[-1]).unlink()
    capsys.readouterr()
    assert main(["same", "states", str(TINY), str(runs["a"]), str(runs["b"])]) == 1
    text = capsys.readouterr().out
    assert text.splitlines()[2].startswith(f"{n - 2} of {n - 1} cases")
    assert f"| {first.parent.name} | " in text
    assert main(["same", "states", str(TINY), str(runs["a"]), str(tmp_path / "none")]) == 2


def test_the_dataset_comparison_prints_every_outcome_in_full(tmp_path, capsys):
    """The printed comparison: one line per outcome with its count and names (or "-"), one line
    per differing variable with its largest difference, one per attribute changed, gained or
    lost; integer variables compare exactly and an integer and a float variable NaN-free too."""
    a, b, ds = two_datasets(tmp_path)
    ds = ds.assign(steps=(("D_size", "seed"), np.array([[10, 20], [30, 40]])))
    ds.to_netcdf(a)
    other = ds.copy(deep=True)
    other["steps"][0, 1] = 23
    other["N_F"][0, 0] = 0.25
    other.attrs = {"config_hash": "x"}
    other.to_netcdf(b)
    assert main(["same", "dataset", str(a), str(b)]) == 1
    assert capsys.readouterr().out.splitlines() == [
        "same (0): -",
        "different (2): N_F, steps",
        "missing (0): -",
        "new (0): -",
        "timing (1): wall_seconds",
        "  N_F: largest difference 0.15",
        "  steps: largest difference 3",
        "attribute config_hash: None -> 'x'",
        "attribute project_version: 'a' -> None",
    ]
    text = xr.DataArray(np.array(["a", "b"]), dims="k")
    assert dataset.largest_difference(text, text) == "?"
    assert dataset.largest_difference(ds["N_F"], ds["N_F"].isel(seed=[0])) == "?"
    assert dataset.largest_difference(ds["N_F"], ds["N_F"]) == "0"
    assert dataset.same_values(ds["steps"], ds["steps"].astype(float))
