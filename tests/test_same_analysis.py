"""``forcechains same analysis`` (``equivalence.analysis``) on a run of the fixture case.

The run's files are the dumps real LAMMPS wrote (tests/fixtures) and what ``steps.analyse``
made of them. The command analyses them again into scratch and compares the two datasets.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from forcechains.cli import main, parser
from forcechains.config import axes
from forcechains.config import variants as fcv
from forcechains.config.build import DEFAULT_CONFIG, case_attrs, load
from forcechains.equivalence import analysis
from forcechains.study.dataset import assemble, load_case
from tests.conftest import FIXTURES

#: The fixture case (tests/conftest.py FIXTURE_ATTRS) and analysis settings off the schema's defaults.
CONFIG = """\
system: {sites_per_row: 6, rows: 6, indenter: plate}
sweeps:
  one: {D_size: [1.0], D_cohesion: [0.5]}
seeds: [7]
order_reference: {D_size: []}
analysis: {edge_mean: signed, min_chain_size: 3, tie_tol: 0.002, stress_tol: 0.002,
           peters_tolerance: 30.0, peters_min_length: 4, rdf_r_max: 1.5, rdf_dr: 0.05}
"""
RUN_FILES = ("atoms.dump", "pairs.dump", "run.json", "packing.json")
OUTPUTS = ("state.nc", "chains.json", "chains.graphml", "rdf.nc")


@pytest.fixture
def run(tmp_path):
    """(config file, results, the case's directory): the fixture dumps as a run left them."""
    cfg = tmp_path / "fixture.yaml"
    cfg.write_text(CONFIG)
    (case,) = fcv.cases(load(cfg))
    d = tmp_path / "results" / "cases" / case.name
    d.mkdir(parents=True)
    for name in RUN_FILES:
        shutil.copy(FIXTURES / f"small_{name}", d / name)
    return cfg, tmp_path / "results", d


def analysed(cfg, d):
    """The run's own analysis: the files ``analyse_again`` writes, written into ``d``."""
    c = load(cfg)
    (case,) = fcv.cases(c)
    analysis.analyse_again(c, case, d, d)
    return d


def test_analyse_again_writes_the_four_files_with_the_configs_settings(run, tmp_path):
    """The analysis reads the run's dumps and writes state, chains, graph and g(r) elsewhere.
    Each setting is the config's: chain reading, stress tolerance, g(r) range and bin."""
    cfg, _, d = run
    c = load(cfg)
    (case,) = fcv.cases(c)
    o = tmp_path / "scratch"
    o.mkdir()
    rec = analysis.analyse_again(c, case, d, o)
    assert sorted(p.name for p in o.iterdir()) == sorted(OUTPUTS)
    assert sorted(p.name for p in d.iterdir()) == sorted(RUN_FILES)
    chains = json.loads((o / "chains.json").read_text())
    a = c["analysis"]
    assert {k: chains[k] for k in ("tie_tol", "edge_mean", "peters_tolerance", "peters_min_length")} == {
        k: a[k] for k in ("tie_tol", "edge_mean", "peters_tolerance", "peters_min_length")
    }
    assert chains["min_chain_size"] == a["min_chain_size"] == 3
    for key, value in case_attrs(axes.case_config(c, case), case).items():
        assert rec["attrs"][key] == value, key
    assert rec["attrs"]["stress_tol"] == a["stress_tol"] == 0.002
    bins = round(a["rdf_r_max"] / a["rdf_dr"])
    np.testing.assert_allclose(rec["r"], (np.arange(bins) + 0.5) * a["rdf_dr"], rtol=1e-12)
    assert rec["N_F"] == chains["N_F"] and rec["name"] == "scratch"
    assert rec["reading"]["min_chain_size"] == 3


def outcome_lines(run_files, **counts):
    """The printed outcome lines of a comparison whose every other variable is the same."""
    ds = assemble([load_case(*(run_files / n for n in ("state.nc", "chains.json", "rdf.nc")))])
    named = [n for names in counts.values() for n in names]
    others = [str(n) for n in ds.data_vars if n != "wall_seconds" and n not in named]
    return [
        f"same ({len(others)}): {', '.join(others)}",
        *(f"{k} ({len(v)}): {', '.join(v) or '-'}" for k, v in counts.items()),
        "timing (1): wall_seconds",
    ]


def test_a_run_this_code_analysed_is_the_same(run, capsys):
    """Analysed by this code, every result is the same: exit 0, nothing different.
    The run's files are only read: not one byte of them changes."""
    cfg, results, d = run
    analysed(cfg, d)
    before = {p.name: p.read_bytes() for p in d.iterdir()}
    assert main(["same", "analysis", "--configfile", str(cfg), "--results", str(results)]) == 0
    assert capsys.readouterr().out.splitlines() == outcome_lines(d, different=[], missing=[], new=[])
    assert {p.name: p.read_bytes() for p in d.iterdir()} == before


def test_a_changed_result_differs_and_one_the_run_lacks_is_new(run, capsys):
    """A run whose N_F is 0.25 off and whose chains step made no N_F_reading (older code).
    N_F differs by 0.25, N_F_reading is new (not missing), and the exit status is 1."""
    cfg, results, d = run
    analysed(cfg, d)
    record = json.loads((d / "chains.json").read_text())
    record["N_F"] += 0.25
    del record["N_F_reading"]
    (d / "chains.json").write_text(json.dumps(record))
    assert main(["same", "analysis", "--configfile", str(cfg), "--results", str(results)]) == 1
    lines = outcome_lines(d, different=["N_F"], missing=[], new=["N_F_reading"])
    assert capsys.readouterr().out.splitlines() == [*lines, "  N_F: largest difference 0.25"]


def test_a_case_the_run_did_not_analyse_is_bad_input(run, capsys):
    """A case without its chains.json: one line naming the missing file, exit status 2."""
    cfg, results, d = run
    assert main(["same", "analysis", "--configfile", str(cfg), "--results", str(results)]) == 2
    missing = d / "chains.json"
    assert capsys.readouterr().err == (
        f"forcechains same analysis: error: [Errno 2] No such file or directory: '{missing}'\n"
    )


def test_the_defaults_are_the_default_config_and_results():
    """Without options: the default config and ./results, as ``make run`` leaves them."""
    args = parser().parse_args(["same", "analysis"])
    assert (args.configfile, args.results) == (DEFAULT_CONFIG, Path("results"))
    assert isinstance(args.configfile, Path) and isinstance(args.results, Path)


def test_the_state_the_analysis_writes_is_the_fixtures_case(run):
    """The state analyse_again writes holds the fixture's grains (36) under the case's name."""
    cfg, _, d = run
    analysed(cfg, d)
    with xr.open_dataset(d / "state.nc") as st:
        assert st.sizes["particle"] == 36 and (float(st.attrs["D_size"]), int(st.attrs["seed"])) == (1.0, 7)
