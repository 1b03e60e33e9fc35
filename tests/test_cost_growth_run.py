"""The cost-growth benchmark's runs for real at tiny sizes (4 x 4 and 6 x 6 sites): each row is
one whole compression of seed 1, D_cohesion 0 (the steps the runner takes for that case); a call
keeps the CSV's other rows; a pipeline run is imported only if it is a run of the protocol named."""

from __future__ import annotations

import csv
import dataclasses
import json

import pytest

from forcechains.bench import suite
from forcechains.bench.cost_growth_report import HERE, PROTOCOLS, SHARED
from forcechains.config.build import case_attrs, default_config, physics_of, protocol_of, system_of
from forcechains.model.params import Case
from forcechains.simulate.runner import simulate_in
from forcechains.steps import extract

pytestmark = pytest.mark.lammps

FAST, PAPER, VISCOUS = PROTOCOLS  # "default (fast)", "reference (paper)", "reference, viscous drag"
COLUMNS = ["protocol", "D_size", "discs", "steps", "cost", "wall_seconds", "converged", "source"]


def rows_of(out):
    with out.with_suffix(".csv").open(newline="") as fh:
        return list(csv.DictReader(fh))


def call(out, *argv) -> list[dict]:
    assert suite.main(["cost_growth", *map(str, argv), "--out", str(out)]) == 0
    return rows_of(out)


@pytest.fixture(scope="module")
def steps(tmp_path_factory) -> dict[tuple[str, int], int]:
    """The steps the runner takes for the benchmark's case (seed 1, D_size 1, D_cohesion 0)
    under the default protocol at 4 x 4 and 6 x 6 sites, and the reference's at 4 x 4."""
    tmp = tmp_path_factory.mktemp("direct")
    runs = {("fast", 4): None, ("fast", 6): None, ("paper", 4): None}
    for name, size in runs:
        rec = simulate_in(
            tmp / f"{name}{size}", system_of(size, size), physics_of(), protocol_of(name), Case(1.0, 0.0, 1)
        )
        runs[name, size] = rec.steps
    return runs


def test_each_row_is_one_whole_compression_and_its_cost(tmp_path, steps):
    """``--sizes 4 6 --protocols fast paper --reference-max 16``: the default at both sizes, the
    reference only up to 16 discs; steps as the runner takes them, cost = steps x (discs + the
    indenter), converged, source the benchmark; sorted by D_size, discs, protocol."""
    out = tmp_path / "cg.md"
    rows = call(out, "--sizes", 4, 6, "--d-size", 1.0, "--protocols", "fast", "paper", "--reference-max", 16)
    assert list(rows[0]) == COLUMNS
    assert [(r["protocol"], r["discs"]) for r in rows] == [(FAST, "16"), (PAPER, "16"), (FAST, "36")]
    expected = [steps["fast", 4], steps["paper", 4], steps["fast", 6]]
    assert [int(r["steps"]) for r in rows] == expected
    for r in rows:
        assert int(r["cost"]) == int(r["steps"]) * (int(r["discs"]) + 1)
        assert (r["D_size"], r["converged"], r["source"]) == ("1.0", "1", HERE)
        assert float(r["wall_seconds"]) > 0
    assert out.with_suffix(".png").read_bytes()[:4] == b"\x89PNG"
    page = out.read_text()
    assert page.startswith("# Cost growth with the number of discs\n")
    assert f"| {FAST} | 1 | 16-36 | 2/2 |" in page


def test_a_call_keeps_the_rows_it_does_not_make_again_unless_fresh(tmp_path, steps):
    """A kept row of another protocol stays, a kept row of the same (protocol, D_size, discs) is
    replaced by this call's; ``--fresh`` drops the kept ones; ``--cores-shared`` marks its rows."""
    out = tmp_path / "cg.md"
    kept = [
        dict(zip(COLUMNS, (FAST, 1.0, 16, 1, 17, 0.1, 1, ""), strict=True)),
        dict(zip(COLUMNS, (VISCOUS, 1.0, 16, 5, 85, 0.2, 0, "pipeline x"), strict=True)),
    ]
    suite.write_csv(kept, out.with_suffix(".csv"), tuple(COLUMNS))
    rows = call(out, "--sizes", 4, "--d-size", 1.0, "--protocols", "fast", "--cores-shared")
    assert [(r["protocol"], r["steps"], r["source"]) for r in rows] == [
        (FAST, str(steps["fast", 4]), SHARED),
        (VISCOUS, "5", "pipeline x"),
    ]
    rows = call(out, "--sizes", 6, "--d-size", 1.0, "--protocols", "fast", "--fresh")
    assert [(r["discs"], r["source"]) for r in rows] == [("36", HERE)]


@pytest.fixture(scope="module")
def variant(tmp_path_factory):
    """A pipeline variant's results directory holding the default protocol's case (seed 1,
    D_size 1, D_cohesion 0) at 4 x 4 sites, with the state.nc the pipeline writes."""
    root = tmp_path_factory.mktemp("variant")
    d = root / "cases" / "Dsize1.0_Dcoh0.0_seed1"
    case = Case(1.0, 0.0, 1)
    # g(r)'s reach must fit the 4 x 4 packing's height (config.lengths)
    config = default_config(system={"sites_per_row": 4, "rows": 4}, analysis={"rdf_r_max": 1.0})
    simulate_in(d, system_of(4, 4), physics_of(), protocol_of("fast"), case)
    names = [d / n for n in ("atoms.dump", "pairs.dump", "run.json", "packing.json")]
    extract(*names, d / "state.nc", case_attrs(config, case), stress_tol=config["analysis"]["stress_tol"])
    return root


def test_a_pipeline_run_of_the_protocol_is_imported_with_its_steps(tmp_path, variant, steps):
    """``--from-runs "default (fast)=DIR"``: the case's steps, its discs and cost, converged; its
    seconds are the run's; the source names the directory."""
    out = tmp_path / "cg.md"
    rows = call(out, "--sizes", "--d-size", 1.0, "--from-runs", f"{FAST}={variant}")
    run = json.loads((variant / "cases" / "Dsize1.0_Dcoh0.0_seed1" / "run.json").read_text())
    assert len(rows) == 1
    r = rows[0]
    assert (r["protocol"], r["discs"], int(r["steps"])) == (FAST, "16", steps["fast", 4])
    assert int(r["cost"]) == int(r["steps"]) * 17 and r["converged"] == "1"
    assert float(r["wall_seconds"]) == round(run["wall_seconds"], 2)
    assert r["source"].startswith("pipeline ") and r["source"].endswith("cases/Dsize1.0_Dcoh0.0_seed1")
    assert f"from a checkpoint): `{r['source'].removeprefix('pipeline ')}`." in out.read_text()


def test_a_pipeline_run_of_another_protocol_or_no_run_is_refused(tmp_path, variant):
    """Imported as the reference, the default's run differs in its protocol settings: refused,
    naming them; an unknown NAME, a missing directory and a directory without the case too."""
    out = tmp_path / "cg.md"
    with pytest.raises(SystemExit) as err:
        call(out, "--sizes", "--d-size", 1.0, "--from-runs", f"{PAPER}={variant}")
    d = variant / "cases" / "Dsize1.0_Dcoh0.0_seed1"
    message = str(err.value)
    assert message.startswith(f"cost_growth: {d} is not a run of {PAPER!r}: (theirs, expected) {{")
    fast, paper = dataclasses.asdict(protocol_of("fast")), dataclasses.asdict(protocol_of("paper"))
    assert fast["timestep"] != paper["timestep"]
    assert f"'protocol_timestep': ({fast['timestep']}, {paper['timestep']})" in message
    for spec in (f"nosuch={variant}", f"{FAST}={tmp_path / 'absent'}"):
        with pytest.raises(SystemExit) as err:
            call(out, "--sizes", "--from-runs", spec)
        assert str(err.value) == (
            f"cost_growth: --from-runs {spec!r}: NAME must be one of {list(PROTOCOLS)}, DIR a directory"
        )
    with pytest.raises(SystemExit) as err:
        call(out, "--sizes", "--d-size", 0.1, "--from-runs", f"{FAST}={variant}")
    absent = variant / "cases" / "Dsize0.1_Dcoh0.0_seed1"
    assert str(err.value) == f"cost_growth: --from-runs {FAST}={variant}: no finished case {absent}"
