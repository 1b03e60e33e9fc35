"""The ``study_gain`` benchmark (``bench.study_gain``) on a study committed in a scratch repository.

The former run's case table and wall-time record are committed; the rerun's are in the work
tree. The page's every number is worked out here from those tables by hand.
"""

from __future__ import annotations

import argparse
import json
import subprocess

import pytest

from forcechains.bench import study_gain

STUDY = "docs: {summary: none, stem: mine, run_time: runs/mine_time.json}\n"
HEADER = "D_size,D_cohesion,seed,steps,wall_seconds,N_F\n"
#: The former run: two cases of (0.1, 0) and one of (1, 0.5) that took no steps.
OLD = HEADER + "0.1,0.0,1,1000,10.0,0.3\n0.1,0.0,2,3000,30.0,0.3\n1.0,0.5,1,0,0.0,0.2\n"
NEW = HEADER + "0.1,0.0,1,1500,9.0,0.3\n0.1,0.0,2,1500,11.0,0.3\n1.0,0.5,1,200,4.0,0.2\n"
T_OLD = {"project_version": "1.0", "date": "2025-01-01", "wall_seconds": 3600.0, "jobs": 40}
T_NEW = {"project_version": "1.1", "date": "2025-02-01", "wall_seconds": 2700.0, "jobs": 38}


def git(repo, *argv: str) -> str:
    out = subprocess.run(
        ["git", "-c", "user.name=t", "-c", "user.email=t@t", *argv],
        cwd=repo,
        capture_output=True,
        text=True,
        check=True,
    )
    return out.stdout.strip()


@pytest.fixture
def repo(tmp_path, monkeypatch):
    """A repository with the study's former run committed and its rerun in the work tree."""
    repo = tmp_path / "repo"
    (repo / "runs").mkdir(parents=True)
    git(repo, "init", "-q")
    (repo / "study.yaml").write_text(STUDY)
    (repo / "runs" / "mine_cases.csv").write_text(OLD)
    (repo / "runs" / "mine_time.json").write_text(json.dumps(T_OLD))
    git(repo, "add", ".")
    git(repo, "commit", "-q", "-m", "former run")
    (repo / "runs" / "mine_cases.csv").write_text(NEW)
    (repo / "runs" / "mine_time.json").write_text(json.dumps({**T_NEW, "cpu_steal_fraction": 0.034}))
    monkeypatch.setattr(study_gain, "ROOT", repo)
    return repo


def test_the_files_are_the_configs_case_table_beside_its_wall_time_record(repo):
    """docs.run_time names the record; the case table is <docs.stem>_cases.csv beside it."""
    assert study_gain.docs_files("study.yaml") == ("runs/mine_cases.csv", "runs/mine_time.json")
    assert study_gain.at_revision("HEAD", "runs/mine_cases.csv") == OLD


def test_a_study_without_a_wall_time_record_is_refused(repo):
    """Without docs.run_time there is no former wall time: refused, naming the config."""
    (repo / "untimed.yaml").write_text("docs: {summary: none, stem: mine}\n")
    with pytest.raises(SystemExit) as err:
        study_gain.docs_files("untimed.yaml")
    assert str(err.value) == "study_gain: untimed.yaml names no docs.run_time (the wall-time record)"


def test_the_page_compares_the_former_run_with_the_rerun(repo):
    """Wall times, jobs and steal of both runs; totals of steps and LAMMPS seconds and their ratios.
    Then one row per group: a group whose former run took no steps has no ratio ("–")."""
    old = git(repo, "rev-parse", "--short", "HEAD")
    report = study_gain.run(argparse.Namespace(old=old, configfile="study.yaml"))
    assert report.title == "The study's rerun against its former run"
    assert report.lines == [
        f"From `runs/mine_cases.csv` and `runs/mine_time.json` at {old} (former)"
        " and in the work tree (rerun).",
        "The case table holds the study's cases, not its amorphous references.",
        "",
        "| run | project | date | wall time from nothing | jobs | CPU steal |",
        "|---|---|---|---|---|---|",
        "| former | 1.0 | 2025-01-01 | 3,600 s (60.0 min) | 40 | not recorded |",
        "| rerun | 1.1 | 2025-02-01 | 2,700 s (45.0 min) | 38 | 3.4 % |",
        "",
        "Wall time: rerun / former = 0.750.",
        # steps 4000 -> 3200, seconds 40 -> 24, per step 0.0075 / 0.01
        "Over the 3 former and 3 rerun cases: steps 4,000 → 3,200 (0.800x), LAMMPS seconds 40 → 24"
        " (0.600x), per step 0.750x.",
        "",
        "| D_size | D_cohesion | cases former | cases rerun | steps former | steps rerun | steps ratio"
        " | LAMMPS s former | LAMMPS s rerun | seconds ratio |",
        "|---|---|---|---|---|---|---|---|---|---|",
        "| 0.1 | 0 | 2 | 2 | 4,000 | 3,000 | 0.750 | 40 | 20 | 0.500 |",
        "| 1 | 0.5 | 1 | 1 | 0 | 200 | – | 0 | 4 | – |",
    ]
    first = report.records[0]
    assert {k: first[k] for k in ("D_size", "D_cohesion", "seed_old", "seed_new")} == {
        "D_size": 0.1, "D_cohesion": 0.0, "seed_old": 2, "seed_new": 2
    }  # fmt: skip
    assert (first["steps_old"], first["steps_new"], first["steps_ratio"]) == (4000, 3000, 0.75)
    assert (first["wall_seconds_old"], first["wall_seconds_new"], first["seconds_ratio"]) == (40.0, 20.0, 0.5)
    assert len(report.records) == 2


def test_steal_is_a_percentage_or_not_recorded():
    """A record's CPU steal to one decimal in percent; an older record without it says so."""
    assert study_gain.steal({"cpu_steal_fraction": 0.1234}) == "12.3 %"
    assert study_gain.steal({"cpu_steal_fraction": 0.0}) == "0.0 %"
    assert study_gain.steal({}) == "not recorded"
