"""The documentation of the suite is the suite: docs/tests.md is generated from the tests, and
docs/cli.md from the command-line parsers."""

from tests import cli_table
from tests.conftest import ROOT
from tests.suite_table import TESTS, module_tests, render


def test_docs_tests_md_is_generated_from_the_docstrings():
    """docs/tests.md equals what tests/suite_table.py makes of the tests now (regenerate it
    after adding or editing a test)."""
    assert (ROOT / "docs" / "tests.md").read_text() == render()


def test_every_test_that_runs_lammps_states_its_law():
    """A test that runs the real LAMMPS (or the pipeline) has a docstring saying what it checks."""
    silent = [
        f"{path.name}::{name}"
        for path in sorted(TESTS.glob("test_*.py"))
        for name, marks, doc in module_tests(path)[1]
        if marks & {"lammps", "pipeline", "slurm"} and not doc
    ]
    assert silent == []


def test_docs_cli_md_is_generated_from_the_parsers():
    """docs/cli.md equals what tests/cli_table.py makes of the parsers of ``forcechains`` and of
    the benchmark suite now: every command, and every option with its default and its help
    (regenerate it after changing an option)."""
    assert (ROOT / "docs" / "cli.md").read_text() == cli_table.render()


def test_every_option_says_what_it_sets():
    """No option of the user's commands or of the benchmarks is left without a help text."""
    silent = [ln.split(" | ")[0] for ln in cli_table.render().splitlines() if ln.endswith("|  |")]
    assert silent == []
