"""The jobs a dry run plans (``bench.timing.planned_jobs``): a real Snakemake dry run of a toy
workflow, with and without a config file, counted from its "Job stats" table."""

from __future__ import annotations

import pytest

from forcechains.bench import timing

#: One job per file, one that joins them, the target: n + 2 jobs of three rules.
SNAKEFILE = """\
N = config.get("n", 2)
rule all:
    input: "out/joined.txt"
rule make:
    output: "out/{i}.txt"
    shell: "touch {output}"
rule join:
    input: expand("out/{i}.txt", i=range(N))
    output: "out/joined.txt"
    shell: "cat {input} > {output}"
"""


@pytest.fixture
def workflow(tmp_path):
    (tmp_path / "Snakefile").write_text(SNAKEFILE)
    (tmp_path / "five.yaml").write_text("n: 5\n")
    return tmp_path


def test_a_dry_run_counts_the_jobs_of_each_rule_in_its_directory(workflow):
    """Without a config: the workflow's own (2 files): make 2, join 1, all 1; nothing runs."""
    assert timing.planned_jobs(None, cwd=workflow) == {"make": 2, "join": 1, "all": 1}
    assert not (workflow / "out").exists()


def test_the_config_file_given_is_the_dry_runs(workflow):
    """With --configfile five.yaml (5 files): make 5; the others once."""
    assert timing.planned_jobs("five.yaml", cwd=workflow) == {"make": 5, "join": 1, "all": 1}


def test_a_workflow_with_nothing_to_do_plans_no_job(workflow):
    """Once every output exists and is newer than its inputs, the dry run plans nothing."""
    (workflow / "out").mkdir()
    for i in range(2):
        (workflow / "out" / f"{i}.txt").write_text("")
    (workflow / "out" / "joined.txt").write_text("")
    assert timing.planned_jobs(None, cwd=workflow) == {}
