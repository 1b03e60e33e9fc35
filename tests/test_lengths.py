"""The analysis lengths against the packings a config sweeps (config.lengths): a g(r) range that
some packing cannot fit is refused before any job, with the key, the value and the largest
value that fits; the height bound it rests on holds on every packing LAMMPS made."""

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from forcechains.config import build
from forcechains.config.errors import ConfigError
from forcechains.config.lengths import SHRINK, largest_rdf_r_max, least_height
from tests.conftest import ROOT

TEN = {"sites_per_row": 10, "rows": 10}


def test_a_10_by_10_sweep_with_the_default_rdf_range_is_refused_naming_the_largest_that_fits():
    """The default sweep at 10 x 10 discs with the default r_max 5.0: refused, naming the key,
    the value and 3.346 (half the least height 7.793 at D_size 1, less R_A 0.55); the same
    sweep at r_max 3.346 is accepted and at 3.347 refused."""
    with pytest.raises(ConfigError) as err:
        build.default_config(system=TEN)
    msg = str(err.value)
    assert msg.startswith("config key analysis.rdf_r_max = 5.0:"), msg
    assert "D_size 1 (10 x 10 discs)" in msg and "7.793" in msg and "rdf_r_max <= 3.346" in msg
    build.default_config(system=TEN, analysis={"rdf_r_max": 3.346})
    with pytest.raises(ConfigError, match="rdf_r_max = 3.347"):
        build.default_config(system=TEN, analysis={"rdf_r_max": 3.347})


def test_a_range_wider_than_half_the_box_is_refused_naming_the_box():
    """g(r) needs r_max below half the box width: a tall narrow box (10 sites x 40 rows) takes
    r_max 4.9 and refuses 5.0, half its width at D_size 0."""
    tall = {"sites_per_row": 10, "rows": 40}
    build.default_config(system=tall, analysis={"rdf_r_max": 4.9})
    with pytest.raises(ConfigError, match=r"rdf_r_max = 5.0: g\(r\) needs r_max below half the box.*below 5"):
        build.default_config(system=tall)


def test_a_variant_or_an_axis_point_that_cannot_fit_is_refused():
    """Each variant and each point of a sweep axis is checked on its own packing: a variant
    of 10 rows, or a system.rows axis reaching 10, is refused with the default r_max."""
    study = {"study": {"name": "s", "x": "variant"}, "variants": {"thin": {"system": {"rows": 10}}}}
    from forcechains.config.variants import variant_configs

    with pytest.raises(ConfigError, match="in variants.thin: config key analysis.rdf_r_max = 5.0"):
        variant_configs(build.default_config(**study), build.SCHEMA)
    axis = {"s": {"D_size": [1.0], "D_cohesion": [0.0], "system.rows": [10, 40]}}
    with pytest.raises(ConfigError, match="at the sweep point system.rows = 10: config key analysis.rdf_r"):
        build.default_config(sweeps=axis)


def test_snakemake_refuses_the_sweep_at_parse_time(tmp_path):
    """A dry run of the workflow on the 10 x 10 sweep stops while parsing, with the message,
    and schedules no job."""
    configfile = tmp_path / "ten.yaml"
    configfile.write_text("system: {sites_per_row: 10, rows: 10}\n")
    proc = subprocess.run(
        [str(Path(sys.executable).with_name("snakemake")), "-n", "--cores", "1"]
        + ["--configfile", str(configfile), "--directory", str(tmp_path)],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert proc.returncode != 0
    out = proc.stdout + proc.stderr
    assert "invalid configuration: config key analysis.rdf_r_max = 5.0" in out and "3.346" in out
    assert "Job stats" not in out and "rule simulate" not in out


@pytest.mark.parametrize(
    "table, system",
    [
        ("docs/results/default_run_cases.csv", {"sites_per_row": 40, "rows": 40, "fraction_A": 0.5}),
        ("docs/results/paper/paper_run_cases.csv", {"sites_per_row": 100, "rows": 100, "fraction_A": 0.5}),
    ],
)
def test_every_committed_packing_lies_above_the_least_height(table, system):
    """Every case LAMMPS compressed (the default run at 1,600 discs, the paper's study at
    10,000; every D_size and D_cohesion) ends with its plate above the least height, and
    every one fits the largest g(r) range: half its own height less R_A is at least that."""
    cases = pd.read_csv(ROOT / table)
    low = np.array([least_height(system, d) for d in cases["D_size"]])
    assert (cases["y_indenter"].to_numpy() > low).all()
    r_A = 0.5 * (1 + 0.1 * cases["D_size"].to_numpy())
    fits = np.array([largest_rdf_r_max(system, d) for d in cases["D_size"]])
    assert (cases["y_indenter"].to_numpy() / 2 - r_A >= fits).all()


def test_the_perfect_lattice_is_the_densest_packing_but_its_boundary_rows(monkeypatch):
    """Without the overlap allowance the least height is rows x the row spacing sqrt(3)/2 a (the
    triangular lattice fills pi/sqrt(12) of the plane); the lattice between wall and plate
    is higher by a (1 - sqrt(3)/2) exactly: its two boundary rows' half-gaps (docs/model.md)."""
    import forcechains.config.lengths as lengths
    from forcechains.model.lattice import build_packing

    monkeypatch.setattr(lengths, "SHRINK", 0.0)
    for D in (0.0, 0.5):
        for sites, rows in ((10, 10), (40, 40), (12, 30)):
            system = {"sites_per_row": sites, "rows": rows, "fraction_A": 0.5}
            lattice = build_packing(build.system_of(sites, rows), D, 1)
            if D == 0.0:
                assert lengths.least_height(system, D) == pytest.approx(rows * math.sqrt(3) / 2 * lattice.a)
                assert lattice.y_indenter - lengths.least_height(system, D) == pytest.approx(
                    lattice.a * (1 - math.sqrt(3) / 2)
                )
            else:  # two radii: the discs fill less of the lattice, so it stands higher still
                gap = lattice.y_indenter - lengths.least_height(system, D)
                assert gap > lattice.a * (1 - math.sqrt(3) / 2)


def test_the_overlap_allowance_is_the_small_overlap_limit():
    """The least height shrinks every radius by the limit check_physics puts on the mean
    contact overlap (1 % of a radius), not by a number of its own."""
    from forcechains.config.validate import MAX_MEAN_OVERLAP

    assert SHRINK == MAX_MEAN_OVERLAP


def test_g_of_r_at_the_largest_range_runs_on_the_packing_lammps_made(fixture_state):
    """The fixture (6 x 6 discs, D_size 1, D_cohesion 0.5, a strict equilibrium LAMMPS
    reached) takes g(r) at the largest range the check allows; past half its height less
    nothing, no grain is left in the band and g(r) refuses (its own rule)."""
    from forcechains.analyse.rdf import rdf

    st = fixture_state
    grains = st["type"].values != 3
    x, y = st["x"].values[grains], st["y"].values[grains]
    Lx, H = st.attrs["Lx"], st.attrs["y_indenter"]
    r_max = largest_rdf_r_max({"sites_per_row": 6, "rows": 6, "fraction_A": 0.5}, 1.0)
    r, g = rdf(x, y, Lx, H, r_max=r_max, dr=0.02)
    assert np.isfinite(g).all() and g.max() > 0
    with pytest.raises(ValueError, match="no grain is farther than r_max"):
        rdf(x, y, Lx, H, r_max=min(H / 2 + 1e-6, Lx / 2 - 1e-6), dr=0.02)


def test_the_refusal_names_the_largest_range_floored_to_three_decimals_word_for_word():
    """The bound a refusal names is the largest range floored to 3 decimals, so it fits itself:
    3.3467 at 10 x 10 is written 3.346; the thinnest packing the schema allows (4 rows, all
    small grains) still takes a range, 0.7 (a bound below 1 is a bound, not "no value")."""
    with pytest.raises(ConfigError) as err:
        build.default_config(system=TEN)
    assert str(err.value).endswith(
        'less the larger radius is 3.3467 (docs/model.md, "Packing order"); allowed is rdf_r_max <= 3.346,'
        " the largest that fits every case"
    )
    thin = {"sites_per_row": 10, "rows": 4, "fraction_A": 0.0}
    with pytest.raises(ConfigError) as err:
        build.default_config(system=thin, analysis={"rdf_r_max": 2.0})
    assert str(err.value).endswith("allowed is rdf_r_max <= 0.7, the largest that fits every case")
    build.default_config(system=thin, analysis={"rdf_r_max": 0.7})
