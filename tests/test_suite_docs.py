"""The documentation of the suite is the suite: docs/tests.md is generated from the tests."""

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
