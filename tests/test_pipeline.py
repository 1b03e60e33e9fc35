"""The real pipeline through Snakemake on a tiny config (3 cases of 144 discs)."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from tests.conftest import ROOT

pytestmark = [pytest.mark.lammps, pytest.mark.pipeline]
SNAKEMAKE = str(Path(sys.executable).with_name("snakemake"))
#: Targets of the tests that check the dataset or the claims and not every figure (test_dataset
#: checks those): each skips the figure jobs, whose start-up is most of a tiny run's time. A
#: target goes before --configfile, which takes every word after it as a config file.
DATASET, CLAIMS = "results/forcechains.nc", "results/claims.md"


def smk(workdir, *args, check=True):
    proc = subprocess.run([SNAKEMAKE, "--cores", "2", *args], cwd=workdir, capture_output=True, text=True)
    if check and proc.returncode != 0:
        raise AssertionError(proc.stdout[-3000:] + proc.stderr[-3000:])
    return proc


def job_counts(output: str) -> dict:
    lines = output.split("Job stats:")[1].splitlines()[3:]
    counts = {}
    for ln in lines:
        parts = ln.split()
        if len(parts) != 2:
            break
        counts[parts[0]] = int(parts[1])
    return counts


def copy_workflow(wd, config=ROOT / "tests" / "configs" / "tiny.yaml"):
    """A fresh copy of the workflow in ``wd`` (Snakefile, workflow/, config/, the profiles
    link) with ``config`` beside it as tiny.yaml."""
    wd.mkdir(parents=True, exist_ok=True)
    for item in ("Snakefile", "workflow", "config"):
        src = ROOT / item
        (shutil.copytree if src.is_dir() else shutil.copy)(src, wd / item)
    (wd / "profiles").symlink_to("workflow/profiles")
    shutil.copy(config, wd / "tiny.yaml")
    return wd


def assert_same_dataset(a_path, b_path, variables):
    with xr.open_dataset(a_path) as a, xr.open_dataset(b_path) as b:
        for v in variables:
            assert np.array_equal(a[v].values, b[v].values, equal_nan=True), v


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    """A fresh copy of the workflow, run once on the tiny config."""
    wd = tmp_path_factory.mktemp("wf")
    copy_workflow(wd)
    smk(wd, "--configfile", "tiny.yaml")
    return wd


def test_dataset(workdir):
    """The tiny sweep end to end: the dataset has the grid with NaN and converged = -1 where
    no case ran, N_F = 0 for the perfect lattice and in (0, 1) otherwise, every variable
    described, LAMMPS' version; the contact number of the perfect lattice (4 - 2 / rows); N_F
    under the model's reading is N_F; every figure as PNG and PDF with provenance; per-case
    provenance attributes; the claims table; the LAMMPS log kept."""
    with xr.open_dataset(workdir / "results" / "forcechains.nc") as ds:
        assert set(ds["D_size"].values) == {0.0, 1.0}
        assert set(ds["D_cohesion"].values) == {0.0, 0.5}
        conv = ds["converged"]
        assert int((conv == 1).sum()) == 3
        # the grid point (0, 0.5) was not run: NaN, converged = -1
        assert np.isnan(ds["N_F"].sel(D_size=0.0, D_cohesion=0.5, seed=1))
        assert conv.sel(D_size=0.0, D_cohesion=0.5, seed=1) == -1
        assert ds["N_F"].sel(D_size=0.0, D_cohesion=0.0, seed=1) == 0.0  # perfect lattice
        assert 0.0 < float(ds["N_F"].sel(D_size=1.0, D_cohesion=0.0, seed=1)) < 1.0
        assert ds["g_r"].dims == ("D_size", "D_cohesion", "seed", "r")
        for v in ("N_F", "n_chains", "g_r", "converged", "steps", "wall_seconds"):
            assert v in ds and "description" in ds[v].attrs
        assert ds.attrs["lammps_version"].startswith("22 Jul 2025")
        # the contact number (analyse.observables): the loaded perfect lattice's horizontal
        # pairs carry no force, so each grain has its 4 inclined contacts, the bottom and top
        # rows 2 of them and the wall or the plate: Z = 4 - 2 / rows, and no rattler
        lattice = ds.sel(D_size=0.0, D_cohesion=0.0, seed=1)
        assert float(lattice["contact_number"]) == pytest.approx(4 - 2 / 12, abs=1e-12)
        assert float(lattice["rattler_fraction"]) == 0.0
        assert "description" in ds["contact_number"].attrs
        np.testing.assert_array_equal(ds["N_F_reading"].isel(reading=0).values, ds["N_F"].values)
    stems = [
        "fig2_1_contact_law",
        "fig2_2_initial_packings",
        "fig2_3_stress_maps",
        "fig2_4_network",
        "fig4_1_nf_vs_disorder",
        "fig4_2_rdf",
        "fig4_3_nf_vs_cohesion",
        "fig4_4_stress_cdf",
        "fig_nf_vs_order",
        "fig_chain_sizes",
        "fig_contact_number_vs_disorder",
    ]
    for stem in stems:
        for ext in ("png", "pdf"):
            assert (workdir / "results" / "figures" / f"{stem}.{ext}").stat().st_size > 1000
    from PIL import Image

    info = Image.open(workdir / "results" / "figures" / "fig4_1_nf_vs_disorder.png").info
    assert "project_version=" in info["Comment"] and "config_hash=" in info["Comment"]
    with xr.open_dataset(workdir / "results" / "cases" / "Dsize1.0_Dcoh0.5_seed1" / "state.nc") as st:
        for key in (
            "project_version",
            "lammps_version",
            "params_hash",
            "delta_cohesion",
            "protocol_timestep",
        ):
            assert key in st.attrs, key
    assert "| magnitude, boundary included, sigma |" in (workdir / "results" / "claims_matrix.md").read_text()
    claims = (workdir / "results" / "claims.md").read_text()
    assert "N_F = 0 at D_size = 0 (perfect lattice) | **holds**" in claims
    assert (workdir / "logs" / "simulate" / "Dsize1.0_Dcoh0.5_seed1.lammps.log").exists()


def test_nothing_to_do_after_a_run(workdir):
    """A finished sweep run again schedules no job."""
    out = smk(workdir, "-n", "--configfile", "tiny.yaml").stdout
    assert "Nothing to be done" in out


def test_adding_a_value_runs_only_new_cases(workdir):
    """A D_size added to a sweep schedules exactly its own compression (which writes its
    packing) and nothing else of the cases'."""
    cfg = yaml.safe_load((workdir / "tiny.yaml").read_text())
    cfg["sweeps"]["disorder"]["D_size"].append(0.1)
    (workdir / "more.yaml").write_text(yaml.safe_dump(cfg))
    counts = job_counts(smk(workdir, "-n", "--configfile", "more.yaml").stdout)
    assert counts["simulate"] == 1 and counts["analyse"] == 1, counts


def test_editing_delta_cohesion_reruns_only_cohesive_cases(workdir):
    """delta_cohesion is a parameter of cohesive cases only: editing it re-runs exactly
    the one cohesive case."""
    cfg = yaml.safe_load((workdir / "tiny.yaml").read_text())
    cfg["physics"]["delta_cohesion"] = 0.02
    (workdir / "delta.yaml").write_text(yaml.safe_dump(cfg))
    out = smk(workdir, "-n", "--configfile", "delta.yaml").stdout
    counts = job_counts(out)
    assert counts["simulate"] == 1  # only the D_cohesion = 0.5 case
    assert "Dsize1.0_Dcoh0.5_seed1/atoms.dump" in out


@pytest.mark.parametrize(
    "key, value, per_case",
    [
        ("edge_mean", "signed", 3),
        ("min_chain_size", 3, 3),
        ("tie_tol", 2.0e-3, 3),
        ("rdf_dr", 0.05, 3),
        ("rdf_r_max", 2.5, 3),
        ("stress_tol", 2.0e-3, 3),
        ("claim_alpha", 0.1, 0),  # read by the claims only
    ],
)
def test_an_analysis_edit_reruns_only_the_analysis_that_reads_it(workdir, key, value, per_case):
    """Each rule receives only the config keys it uses: an analysis-only edit schedules no
    LAMMPS job; a key a case's analysis reads re-runs that one job (rule analyse:
    extract, force chains, g(r)) for every case, a key only the claims read none of them
    (the aggregate re-runs for any edit: the dataset records the config's hash)."""
    cfg = yaml.safe_load((workdir / "tiny.yaml").read_text())
    cfg.setdefault("analysis", {})[key] = value
    (workdir / f"analysis_{key}.yaml").write_text(yaml.safe_dump(cfg))
    counts = job_counts(smk(workdir, "-n", "--configfile", f"analysis_{key}.yaml").stdout)
    assert counts.get("simulate", 0) == 0, counts
    assert counts.get("analyse", 0) == per_case, (key, counts)
    # the dataset records the config's hash, and the claims read the dataset
    assert counts["aggregate"] == 1 and counts["claims"] == 1, (key, counts)


def test_an_execution_edit_reruns_nothing(workdir):
    """MPI ranks, threads and the start order are resources, not parameters of a result."""
    cfg = yaml.safe_load((workdir / "tiny.yaml").read_text())
    cfg["execution"] = {"tasks": 2, "omp_threads": 1, "longest_first": False}
    (workdir / "ranks.yaml").write_text(yaml.safe_dump(cfg))
    assert "Nothing to be done" in smk(workdir, "-n", "--configfile", "ranks.yaml").stdout


def simulate_blocks(output: str) -> dict:
    """``{(D_size, D_cohesion): the job's text}`` of the simulate jobs of a dry run."""
    out = {}
    for block in output.split("\nrule simulate:")[1:]:
        block = block.split("\nrule ")[0]
        ds = float(block.split("D_size=")[1].split(",")[0])
        dc = float(block.split("D_cohesion=")[1].split(",")[0])
        out[(ds, dc)] = block
    return out


def simulate_priorities(output: str) -> dict:
    """``{(D_size, D_cohesion): priority}`` of the simulate jobs of a dry run (0 where the
    job prints none)."""
    return {
        k: float(b.split("priority: ")[1].split()[0]) if "priority: " in b else 0.0
        for k, b in simulate_blocks(output).items()
    }


@pytest.fixture(scope="module")
def tiny_plan(tmp_path_factory):
    """A fresh copy of the workflow and its dry run on the tiny config (nothing run)."""
    wd = copy_workflow(tmp_path_factory.mktemp("plan"))
    return wd, smk(wd, "-n", "--configfile", "tiny.yaml").stdout


def test_the_costliest_cases_start_first_unless_switched_off(tiny_plan):
    """Start order (longest-processing-time first): a dry run gives each simulate job its
    expected cost as priority, highest for the creeping D_size 1 without cohesion, lowest
    for the lattice; execution.longest_first false gives every job priority 0."""
    wd, plan = tiny_plan
    on = simulate_priorities(plan)
    assert on[(1.0, 0.0)] > on[(1.0, 0.5)] > on[(0.0, 0.0)] > 0, on
    (wd / "order.yaml").write_text("execution: {longest_first: false}\n")
    off = simulate_priorities(smk(wd, "-n", "--configfile", "tiny.yaml", "order.yaml").stdout)
    assert off == dict.fromkeys(on, 0.0), off


def test_only_cohesive_cases_wait_for_the_pair_plugin(tiny_plan):
    """The plugin's build is an input of the cohesive simulate jobs only (pair_plugin.wanted):
    a cohesionless case states its law as one harmonic/cut term, and a rebuild leaves it alone."""
    from forcechains.config.layout import PAIR_PLUGIN

    blocks = simulate_blocks(tiny_plan[1])
    takes = {k: f"input: {PAIR_PLUGIN}" in b for k, b in blocks.items()}
    assert takes == {(1.0, 0.5): True, (1.0, 0.0): False, (0.0, 0.0): False}, takes


def test_a_sweep_of_its_own_plans_only_the_figures_its_cases_can_draw(tmp_path):
    """A sweep named neither disorder nor cohesion (tests/configs/own_sweep.yaml: one sweep, two cases,
    D_size varied at D_cohesion 0) plans the figures of the axes it varies, whatever its
    name (forcechains.study.figure_table): N_F against D_size and g(r) per D_size, and no N_F
    against cohesion (fig. 4.3: no sweep varies D_cohesion), instead of a figure job that
    fails on an empty panel list."""
    wd = copy_workflow(tmp_path / "wf", config=ROOT / "tests" / "configs" / "own_sweep.yaml")
    figures = set(re.findall(r"figure=(\w+)", smk(wd, "-n", "--configfile", "tiny.yaml").stdout))
    assert {"fig4_1_nf_vs_disorder", "fig4_2_rdf"} <= figures, figures
    assert "fig4_3_nf_vs_cohesion" not in figures, figures


def test_editing_the_timestep_reruns_every_case(workdir):
    """A protocol edit re-runs every compression."""
    cfg = yaml.safe_load((workdir / "tiny.yaml").read_text())
    cfg["protocol"]["timestep"] = 4.0e-4
    (workdir / "dt.yaml").write_text(yaml.safe_dump(cfg))
    counts = job_counts(smk(workdir, "-n", "--configfile", "dt.yaml").stdout)
    assert counts["simulate"] == 3


@pytest.mark.parametrize(
    "section, key, value, fragments",
    [
        (
            "sweeps",
            "cohesion",
            {"D_size": [0.1], "D_cohesion": [0.5, 1.5]},
            ["sweeps.cohesion.D_cohesion[1] = 1.5", "<= 1"],
        ),
        ("system", "indenter", "wall", ["system.indenter = 'wall'", "['plate', 'points']"]),
        (
            "analysis",
            "edge_mean",
            "median",
            ["analysis.edge_mean = 'median'", "['magnitude', 'signed', 'repulsive']"],
        ),
    ],
)
def test_bad_config_stops_before_any_job(workdir, tmp_path, section, key, value, fragments):
    """A bad value (a range, the indenter kind, the edge reading) stops Snakemake before
    any job, with the key, the value and what is allowed."""
    wd = tmp_path / "bad"
    shutil.copytree(workdir / "workflow", wd / "workflow")
    shutil.copytree(workdir / "config", wd / "config")
    shutil.copy(workdir / "Snakefile", wd / "Snakefile")
    cfg = yaml.safe_load((workdir / "tiny.yaml").read_text())
    cfg.setdefault(section, {})[key] = value
    (wd / "bad.yaml").write_text(yaml.safe_dump(cfg))
    proc = smk(wd, "--configfile", "bad.yaml", check=False)
    assert proc.returncode != 0
    msg = proc.stdout + proc.stderr
    assert all(f in msg for f in fragments), msg[-2000:]
    assert not (wd / "results").exists() and not (wd / "logs").exists()


def test_report_bundles_figures_and_claims(workdir):
    """`snakemake --report` bundles the figures (with their captions) and the claims."""
    smk(workdir, "--configfile", "tiny.yaml", "--report", "report.html")
    html = (workdir / "report.html").read_text(errors="replace")
    assert "fig4_1_nf_vs_disorder.png" in html and "claims.md" in html


def test_a_study_config_runs_its_variants(workdir):
    """A tiny size study: two variants, each its own sweep under results/variants/."""
    cfg = yaml.safe_load((workdir / "tiny.yaml").read_text())
    cfg["sweeps"] = {"disorder": {"D_size": [1.0], "D_cohesion": [0.0]}}
    cfg["study"] = {"name": "tinysize", "x": "n_grains"}
    cfg["variants"] = {"n100": {"system": {"sites_per_row": 10, "rows": 10}}, "n144": {}}
    cfg["seeds"] = [1, 2]
    (workdir / "study.yaml").write_text(yaml.safe_dump(cfg))
    smk(workdir, "--configfile", "study.yaml")
    with xr.open_dataset(workdir / "results" / "study" / "tinysize.nc") as ds:
        assert list(ds["variant"].values) == ["n100", "n144"]
        assert list(ds["n_grains"].values) == [100, 144]
        # the axis `variant` (forcechains.config.axes): n144 sets nothing, the default
        attrs = ds["variant"].attrs
        assert (attrs["config_key"], attrs["default"]) == ("variants", "n144")
        assert attrs["sets"] == "system.rows, system.sites_per_row"
        assert int((ds["converged"] == 1).sum()) == 4
    assert (
        workdir / "results" / "variants" / "n100" / "cases" / "Dsize1.0_Dcoh0.0_seed2" / "state.nc"
    ).exists()
    assert (workdir / "results" / "figures" / "study_tinysize.png").stat().st_size > 1000
    # the main sweep of this workdir was not touched by the study
    assert (workdir / "results" / "forcechains.nc").exists()


def test_speed_vs_error_benchmark_runs_from_its_config(tmp_path):
    """The benchmark target on a tiny config (reference = the paper's protocol, selected by
    `protocol: paper`; its skin-0.6 twin; chosen on seed 1, confirmed on seed 2): one row per
    protocol, case group and seed set, the reference's paired errors against itself 0 and its
    speed-up 1; the twin's errors are its own floor (ratio 1, or 0 where both are 0); viscous
    drag, exactly Langevin at T = 0, reaches the same states in the same steps; the cheaper
    protocol is cheaper; at most one protocol is chosen; the CSVs, the Markdown summary and
    the Pareto figure are written."""
    import pandas as pd

    from forcechains.bench.distance import METRICS

    wd = copy_workflow(tmp_path / "wf", ROOT / "tests" / "configs" / "tiny_benchmark.yaml")
    smk(wd, "--configfile", "tiny.yaml")
    table = pd.read_csv(wd / "results" / "benchmarks" / "speed_vs_error.csv")
    summary = pd.read_csv(wd / "results" / "benchmarks" / "speed_vs_error_summary.csv")
    assert sorted(table["protocol"].unique()) == ["fast", "reference", "reference_skin0.6", "viscous"]
    assert len(table) == 4 * 2 * 2 and (table["converged"] == 1).all()
    # the paired values case by case: |d| = e for the signed observables, and a group's mean
    # error is the mean over its cases on the set's seeds
    cases = pd.read_csv(wd / "results" / "benchmarks" / "speed_vs_error_cases.csv")
    assert len(cases) == 4 * 4 and (cases["e_N_F"] == cases["d_N_F"].abs()).all()
    fast = table[(table.protocol == "fast") & (table.seed_set == "choose")]
    for _, group in fast.iterrows():
        mine = cases[(cases.protocol == "fast") & (cases.D_size == group.D_size) & (cases.seed == 1)]
        mine = mine[mine.D_cohesion == group.D_cohesion]
        assert group["e_y_indenter"] == pytest.approx(mine["e_y_indenter"].mean())
    assert sorted(summary["seed_set"].unique()) == ["choose", "confirm"] and len(summary) == 4 * 2
    ref = table[table.protocol == "reference"]
    assert (ref[[f"e_{m}" for m in METRICS]] == 0).all().all()
    assert (summary.loc[summary.protocol == "reference", "speedup"] == 1).all()
    twin = table[table.protocol == "reference_skin0.6"]
    for m in METRICS:
        assert ((twin[f"ratio_{m}"] == 1) | ((twin[f"e_{m}"] == 0) & (twin[f"floor_{m}"] == 0))).all()
    visc = table[table.protocol == "viscous"]
    assert (visc["cost"].to_numpy() == ref["cost"].to_numpy()).all()
    assert (visc["e_N_F"] < 1e-9).all() and (visc["e_y_indenter"] < 1e-9).all()
    # Langevin at T = 0 is the drag m/damping without random numbers: viscous drag gives
    # the same trajectory bit for bit (config/benchmarks/benchmark.yaml's reference relies on it)
    for case in ("Dsize1.0_Dcoh0.0_seed1", "Dsize1.0_Dcoh1.0_seed2"):
        for dump in ("atoms.dump", "pairs.dump"):
            a, b = (wd / "results" / "variants" / v / "cases" / case / dump for v in ("reference", "viscous"))
            assert a.read_bytes() == b.read_bytes(), (case, dump)
    assert (summary.loc[summary.protocol == "fast", "speedup"] > 1.0).all()
    assert summary.loc[summary["chosen"], "protocol"].nunique() <= 1
    assert (
        "Acceptance rule: a protocol is accepted"
        in (wd / "results" / "benchmarks" / "speed_vs_error_summary.md").read_text()
    )
    png = wd / "results" / "figures" / "speed_vs_error.png"
    assert png.stat().st_size > 10_000
    # the protocol preset expanded to the paper's values in every reference case
    with xr.open_dataset(
        wd / "results" / "variants" / "reference" / "cases" / "Dsize1.0_Dcoh0.0_seed1" / "state.nc"
    ) as st:
        assert st.attrs["protocol_timestep"] == 1e-4 and st.attrs["protocol_damping"] == 1.0
        assert st.attrs["protocol_thermostat"] == "langevin"


@pytest.mark.parametrize("sig", ["SIGTERM", "SIGKILL"])
def test_killed_sweep_finishes_on_rerun_with_the_same_dataset(workdir, tmp_path, sig):
    """Kill Snakemake and its LAMMPS children while a simulation runs: no case output
    is left looking complete; after `snakemake --unlock` (needed after SIGKILL) the same
    command finishes the sweep and the dataset equals the uninterrupted run's. Both runs ask
    for the dataset only: the figures and claims read it and nothing else."""
    import os
    import signal
    import time

    wd = copy_workflow(tmp_path / "killed")
    proc = subprocess.Popen(
        [SNAKEMAKE, "--cores", "2", DATASET, "--configfile", "tiny.yaml"],
        cwd=wd,
        start_new_session=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    deadline = time.time() + 120
    running = "results/cases/Dsize1.0_*/.simulate-*"  # a case with dynamics (D_size 0 has none)
    while time.time() < deadline and not list(wd.glob(running)):
        time.sleep(0.05)
    assert list(wd.glob(running)), "no compression started within 120 s"
    time.sleep(0.5)
    os.killpg(proc.pid, getattr(signal, sig))
    proc.wait(timeout=60)
    # something was interrupted: a compression's scratch directory is left behind, and its
    # case has no run record; no case output looks complete without one
    left = list(wd.glob(running))
    assert left, "the kill came after the compressions had finished: nothing was interrupted"
    assert not (left[0].parent / "run.json").exists()
    assert not (wd / "results" / "forcechains.nc").exists()
    for case in (wd / "results" / "cases").iterdir():
        if (case / "run.json").exists():
            continue  # finished before the kill
        assert not (case / "state.nc").exists() and not (case / "atoms.dump").exists()
    smk(wd, "--unlock", "--configfile", "tiny.yaml")
    rerun = smk(wd, DATASET, "--configfile", "tiny.yaml")
    counts = job_counts(rerun.stdout + rerun.stderr)
    assert counts["simulate"] >= 1  # the interrupted case ran again
    assert not list(wd.glob("results/cases/*/.simulate-*"))  # its stale scratch is gone
    local = workdir / "results" / "forcechains.nc"
    assert_same_dataset(
        local,
        wd / "results" / "forcechains.nc",
        ("N_F", "n_chains", "steps", "converged", "g_r", "y_indenter"),
    )


#: Written by .ci/slurm-up.sh (which CI runs), removed by .ci/slurm-down.sh.
SLURM_MARK = Path("/run/forcechains-slurm-up")


@pytest.mark.slurm
def test_slurm_profile_reproduces_the_local_dataset(workdir, tmp_path):
    """The tiny sweep submitted through workflow/profiles/slurm to a real SLURM cluster
    (.ci/slurm-up.sh; CI brings it up) gives the local --cores 2 dataset, bitwise. It asks for
    the dataset only: each further job is one more submission and status poll."""
    import os

    from forcechains.bench.suite_time import slurm_up

    if not slurm_up():
        if SLURM_MARK.exists() or os.environ.get("CI"):
            pytest.fail(f"a SLURM cluster was started here ({SLURM_MARK}) but sinfo cannot reach it")
        pytest.skip("no SLURM cluster here (run .ci/slurm-up.sh as root)")
    wd = copy_workflow(tmp_path / "slurm")
    proc = subprocess.run(
        [SNAKEMAKE, "--profile", "workflow/profiles/slurm", DATASET, "--configfile", "tiny.yaml"],
        cwd=wd,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "slurm" in (proc.stdout + proc.stderr).lower()
    local = workdir / "results" / "forcechains.nc"
    assert_same_dataset(
        local, wd / "results" / "forcechains.nc", ("N_F", "n_chains", "steps", "converged", "g_r")
    )


def test_the_amorphous_reference_runs_as_cases_of_the_dag_and_judges_order(tmp_path):
    """order_reference on a tiny sweep (12 x 12 discs, D_size 0 and 1, 2 seeds, the default
    protocol): the dry run plans the reference's packings and compressions under
    results/reference/cases/ beside the sweep's; after the run its dataset and the sweep's
    ref_* variables hold them, the claims judge order against them (no Poisson gas), and a
    rerun has nothing to do (cached like any case). It runs up to the claims and the figure of
    N_F against order, which reads the reference's ref_* variables (test_dataset draws the rest)."""
    wd = copy_workflow(tmp_path / "wf")
    cfg = {
        "system": {"sites_per_row": 12, "rows": 12},
        "analysis": {"rdf_r_max": 3.0},
        "sweeps": {"disorder": {"D_size": [0.0, 1.0], "D_cohesion": [0.0]}},
        "seeds": [1, 2],
        "order_reference": {"D_size": [1.0]},
    }
    (wd / "ref.yaml").write_text(yaml.safe_dump(cfg))
    targets = (CLAIMS, "results/figures/fig_nf_vs_order.png")
    dry = smk(wd, "-n", *targets, "--configfile", "ref.yaml").stdout
    counts = job_counts(dry)
    assert counts["simulate"] == 4 + 2 and counts["aggregate"] == 2, counts
    for seed in (1, 2):
        assert f"results/reference/cases/Dsize1.0_Dcoh0.0_seed{seed}/run.json" in dry
    smk(wd, *targets, "--configfile", "ref.yaml")
    meta = yaml.safe_load((wd / "results/reference/cases/Dsize1.0_Dcoh0.0_seed1/packing.json").read_text())
    assert meta["start"] == "amorphous"
    with xr.open_dataset(wd / "results" / "forcechains.nc") as ds:
        assert list(ds["ref_seed"].values) == [1, 2] and list(ds["ref_D_size"].values) == [1.0]
        assert int((ds["ref_converged"] == 1).sum()) == 2
        assert float(ds["ref_psi6"].max()) < 0.9 and float(ds["ref_psi6_global"].max()) < 0.5
        assert float(ds["psi6_global"].sel(D_size=0.0).min()) == pytest.approx(1.0)
        assert float(ds["g_first_min"].sel(D_size=0.0).max()) == 0.0
    claims = (wd / "results" / "claims.md").read_text()
    row = next(ln for ln in claims.splitlines() if ln.startswith("| disordered at D_size 1"))
    assert "local \\|psi6\\|: amorphous (D_size 1)" in row and "(n=2)" in row and "not checked" not in row
    assert "poisson" not in claims.lower()
    assert (wd / "results" / "figures" / "fig_nf_vs_order.png").stat().st_size > 1000
    assert "Nothing to be done" in smk(wd, "-n", *targets, "--configfile", "ref.yaml").stdout


def test_a_pressure_sweep_runs_from_its_config_alone(tmp_path):
    """An extra axis by config alone (forcechains.config.axes): physics.pressure at 1, 4 and 16 on
    10 x 10 discs, one seed. The case at the default pressure 4 is the plain case, the
    others carry the suffix; the dataset has a `pressure` dimension with its units, N_F is
    finite and converged at each value, the N_F-against-pressure figure is drawn, and so is
    N_F against order from the dataset with its extra axis."""
    wd = copy_workflow(tmp_path / "wf", ROOT / "tests" / "configs" / "tiny_pressure.yaml")
    targets = (CLAIMS, "results/figures/fig_nf_vs_pressure.png", "results/figures/fig_nf_vs_order.png")
    smk(wd, *targets, "--configfile", "tiny.yaml")
    cases = sorted(p.name for p in (wd / "results" / "cases").iterdir())
    assert cases == [
        "Dsize1.0_Dcoh0.0_seed1",
        "Dsize1.0_Dcoh0.0_seed1_pressure1.0",
        "Dsize1.0_Dcoh0.0_seed1_pressure16.0",
    ], cases
    with xr.open_dataset(wd / "results" / "forcechains.nc") as ds:
        assert ds["N_F"].dims == ("D_size", "D_cohesion", "pressure", "seed")
        assert list(ds["pressure"].values) == [1.0, 4.0, 16.0]
        assert ds["pressure"].attrs["units"] == "force / d"
        assert ds["pressure"].attrs["config_key"] == "physics.pressure"
        assert (ds["converged"] == 1).all()
        nf = ds["N_F"].sel(D_size=1.0, D_cohesion=0.0, seed=1).values
        assert np.isfinite(nf).all() and ((nf > 0) & (nf < 1)).all(), nf
        y = ds["y_indenter"].sel(D_size=1.0, D_cohesion=0.0, seed=1).values
        assert y[0] > y[1] > y[2], y  # a larger load compresses more
    for ext in ("png", "pdf"):
        assert (wd / "results" / "figures" / f"fig_nf_vs_pressure.{ext}").stat().st_size > 1000
    # a figure of the sweep's own axes drawn from a dataset with an extra axis (at its default)
    assert (wd / "results" / "figures" / "fig_nf_vs_order.png").stat().st_size > 1000
    assert "pressure = 4 (the default)" in (wd / "results" / "claims.md").read_text()
    assert "nothing to be done" in smk(wd, "-n", *targets, "--configfile", "tiny.yaml").stdout.lower()


def test_named_values_sweep_from_their_config_alone(tmp_path):
    """Axes of named values by config alone (forcechains.config.axes): the choice
    system.indenter (plate, points) and the named set variant (model, stiff: K_rep doubled)
    on 10 x 10 discs. Each value reaches its run (the indenter the state records, K_rep its
    attribute); a value that does not enter the packing leaves it unchanged (K_rep: the same
    initial.data); the dataset has text dimensions in the listed order, the claims read the
    defaults, and the N_F figure of each axis is drawn, and N_F against order at the defaults."""
    wd = copy_workflow(tmp_path / "wf", ROOT / "tests" / "configs" / "tiny_named.yaml")
    targets = (CLAIMS, "results/figures/fig_nf_vs_indenter.png", "results/figures/fig_nf_vs_variant.png")
    targets += ("results/figures/fig_nf_vs_order.png",)  # a figure of the sweep's axes, at the defaults
    smk(wd, *targets, "--configfile", "tiny.yaml")
    base = "Dsize1.0_Dcoh0.0_seed1"
    names = [base, f"{base}_indenterpoints", f"{base}_indenterpoints_variantstiff", f"{base}_variantstiff"]
    assert sorted(p.name for p in (wd / "results" / "cases").iterdir()) == names
    for name in names:
        with xr.open_dataset(wd / "results" / "cases" / name / "state.nc") as st:
            assert st.attrs["system_indenter"] == ("points" if "indenterpoints" in name else "plate")
            assert st.attrs["K_rep"] == (2.0e5 if "stiff" in name else 1.0e5)
    same = {(wd / "results" / "cases" / n / "initial.data").read_bytes() for n in (base, names[3])}
    assert len(same) == 1
    with xr.open_dataset(wd / "results" / "forcechains.nc") as ds:
        assert ds["N_F"].dims == ("D_size", "D_cohesion", "indenter", "variant", "seed")
        assert list(ds["indenter"].values) == ["plate", "points"]
        assert list(ds["variant"].values) == ["model", "stiff"]
        assert ds["variant"].attrs["sets"] == "physics.K_rep"
        assert (ds["converged"] == 1).all()
        nf = ds["N_F"].values
        assert np.isfinite(nf).all() and ((nf > 0) & (nf < 1)).all(), nf
        assert "K_rep" not in ds.attrs and "indenter" not in ds.attrs
    for fig in ("fig_nf_vs_indenter", "fig_nf_vs_variant", "fig_nf_vs_order"):
        assert (wd / "results" / "figures" / f"{fig}.png").stat().st_size > 1000
    claims = (wd / "results" / "claims.md").read_text()
    assert "indenter = plate (the default); variant = model (the default)" in claims
    assert "nothing to be done" in smk(wd, "-n", *targets, "--configfile", "tiny.yaml").stdout.lower()
