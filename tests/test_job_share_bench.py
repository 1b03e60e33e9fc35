"""The pure helpers of the job-share benchmark (``forcechains.bench.job_share``; no LAMMPS run):
the engine's CPU from a LAMMPS log, the jobs per rule of a dry run, the side-by-side table."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from forcechains.bench import job_share
from forcechains.bench.timing import job_counts

FIXTURES = Path(__file__).parent / "fixtures"


def test_the_engine_cpu_is_every_runs_loop_time_times_its_ranks():
    text = (
        "Loop time of 1.5 on 2 procs for 100 steps with 40 atoms\n"
        "noise\nLoop time of 0.25 on 1 procs for 0 steps with 40 atoms\n"
        "Loop time of 2e-1 on 4 procs for 7 steps with 40 atoms\n"
    )
    assert job_share.engine_cpu(text) == pytest.approx((1.5 * 2 + 0.25 + 0.2 * 4, 107))
    assert job_share.engine_cpu("no runs") == (0.0, 0)


def test_the_steps_of_a_real_log_are_the_run_records():
    """The fixture's LAMMPS log (unloaded stage, compression, two 0-step runs) sums to the
    steps its run record counts: every stepping run is found, none twice."""
    cpu, steps = job_share.engine_cpu((FIXTURES / "small_log.lammps").read_text())
    assert steps == json.loads((FIXTURES / "small_run.json").read_text())["steps"]
    assert 0 < cpu < 60


def test_jobs_per_rule_and_the_table_name_every_rule_of_either_record():
    dry = (
        "Building DAG of jobs...\nJob stats:\njob        count\n-----  -----\nanalyse  3\nall  1\ntotal  4\n"
    )
    assert job_counts(dry) == {"analyse": 3, "all": 1}
    rec = {"project_version": "x", "wall_seconds": 1.0, "cpu_seconds": 2.0, "lammps_cpu_seconds": 1.5}
    table = {"before": {**rec, "jobs": {"chains": 3}}, "after": {**rec, "jobs": {"analyse": 3}}}
    md = job_share.to_markdown(table)
    assert "| jobs: chains | 3 | 0 |" in md and "| jobs: analyse | 0 | 3 |" in md
    assert "| | before | after |" in md


def test_the_committed_page_is_the_markdown_of_its_kept_records():
    """docs/benchmarks/job_share.md, below its header, is ``to_markdown`` of the committed
    job_share.json: every record's numbers, every rule's jobs, the one-process analysis line."""
    folder = Path(__file__).resolve().parents[1] / "docs" / "benchmarks"
    table = json.loads((folder / "job_share.json").read_text())
    page = (folder / "job_share.md").read_text().split("\n", 4)
    assert page[2].startswith("Made by `python -m forcechains.bench job_share --label <label>`")
    assert page[4] == "\n".join(job_share.to_markdown(table)) + "\n"
    rows = page[4].splitlines()
    split = [[c.strip() for c in r.strip("|").split("|")] for r in rows if r.startswith("| ")]
    for column, rec in enumerate(table.values(), start=1):
        cells = {r[0]: r[column] for r in split}
        assert cells["wall time (s)"] == str(rec["wall_seconds"]) and cells["jobs"] == str(rec["jobs_total"])
        assert all(cells[f"jobs: {r}"] == str(n) for r, n in rec["jobs"].items())
