"""``forcechains same identity`` up to its first LAMMPS run (``equivalence.identity``).

Each case runs in its own Python process on one tree's code; a case the code refuses stops the
command there. A refusal comes before LAMMPS starts, so these tests run no simulation.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from forcechains.cli import parser
from forcechains.config.build import system_of
from forcechains.config.errors import ConfigError
from forcechains.equivalence import identity
from tests.conftest import ROOT


def refusal(n: int) -> str:
    """This code's refusal of an n x n lattice, as its last line on stderr."""
    with pytest.raises(ConfigError) as err:
        system_of(n, n)
    return f"{ConfigError.__module__}.ConfigError: {err.value}"


def worktrees() -> list[str]:
    """The repository's worktrees (``git worktree list --porcelain``: "worktree PATH" lines)."""
    out = subprocess.run(["git", "worktree", "list", "--porcelain"], cwd=ROOT, capture_output=True, text=True)
    return [ln for ln in out.stdout.splitlines() if ln.startswith("worktree ")]


def test_a_case_runs_in_its_own_process_on_the_trees_code(tmp_path):
    """run_case: this Python, the script RUN, the case with its directory as JSON.
    The code is the given tree's (its src first on the path): its refusal comes from there."""
    tree = tmp_path / "tree"
    shutil.copytree(ROOT / "src", tree / "src")
    for part in ("config", "workflow"):
        shutil.copytree(ROOT / part, tree / part)
    case = {"n": 2, "D_size": 1.0, "D_cohesion": 0.0, "seed": 5, "pair_style": "hybrid", "library": None}
    with pytest.raises(subprocess.CalledProcessError) as err:
        identity.run_case(tree, tmp_path / "work", case)
    given = json.dumps({**case, "dir": str(tmp_path / "work")})
    assert err.value.cmd == [sys.executable, "-c", identity.RUN, given]
    assert err.value.stderr.splitlines()[-1] == refusal(2)
    assert f'File "{tree}/src/forcechains/config/build.py"' in err.value.stderr
    assert err.value.stdout == "" and not (tmp_path / "work").exists()


def args_of(*argv: str):
    return parser().parse_args(["same", "identity", *argv])


def test_the_options_and_their_defaults():
    """--before, --pair-style, --seeds and --out are required; --sites is 30 by default.
    --pair-style is plugin or hybrid, the seeds integers, the output a path."""
    a = args_of("--before", "abc", "--pair-style", "plugin", "--seeds", "4", "5", "--out", "t.md")
    assert (a.before, a.pair_style, a.sites, a.seeds, a.out) == ("abc", "plugin", 30, [4, 5], Path("t.md"))
    with pytest.raises(SystemExit) as exit_:
        args_of("--before", "abc", "--pair-style", "lj", "--seeds", "4", "--out", "t.md")
    assert exit_.value.code == 2
    for missing in ("--before", "--pair-style", "--seeds", "--out"):
        argv = {"--before": ["abc"], "--pair-style": ["hybrid"], "--seeds": ["4"], "--out": ["t.md"]}
        del argv[missing]
        with pytest.raises(SystemExit):
            args_of(*[x for k, v in argv.items() for x in (k, *v)])


def test_a_revision_git_does_not_know_stops_before_any_run(tmp_path):
    """An unknown --before: git refuses the worktree, the command stops there.
    No table is written and no worktree is left."""
    out = tmp_path / "table.md"
    args = args_of(
        "--before", "no-such-revision-0", "--pair-style", "hybrid", "--seeds", "11", "--out", str(out)
    )
    with pytest.raises(subprocess.CalledProcessError) as err:
        identity.main(args)
    before = Path(err.value.cmd[4])
    assert err.value.cmd == ["git", "worktree", "add", "--detach", str(before), "no-such-revision-0"]
    assert before.name == "before" and before.parent.name.startswith("identity-")
    # only this test's worktree is looked for: another test may hold one of its own meanwhile
    assert not before.parent.exists() and not out.exists() and f"worktree {before}" not in worktrees()


def test_a_case_the_former_code_refuses_stops_the_command_and_removes_its_worktree(tmp_path):
    """The first case (D_size 0.1, D_cohesion 0, the first seed) runs the former tree's code first.
    Its refusal of the lattice stops the command; the former tree's worktree is removed."""
    out = tmp_path / "table.md"
    argv = ("--before", "HEAD", "--pair-style", "hybrid", "--sites", "3", "--seeds", "11", "12")
    with pytest.raises(subprocess.CalledProcessError) as err:
        identity.main(args_of(*argv, "--out", str(out)))
    case = json.loads(err.value.cmd[3])
    work = Path(case.pop("dir"))
    assert (work.name, work.parent.name) == ("Dsize0.1_Dcoh0.0_seed11", "a")
    before = work.parents[1] / "before"
    assert case == dict(n=3, D_size=0.1, D_cohesion=0.0, seed=11, pair_style="hybrid", library=None)
    assert err.value.stderr.splitlines()[-1] == refusal(3)
    assert f'File "{before}/src/forcechains/config/build.py"' in err.value.stderr
    assert not before.parent.exists() and not out.exists() and f"worktree {before}" not in worktrees()
