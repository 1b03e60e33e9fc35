"""``forcechains same inputs --render``: every input this code renders for a config's cases, laid
out as a run's case directories, with each case's params; and the comparison's exit status and
refusal (``equivalence.inputs``)."""

from __future__ import annotations

import json

from forcechains.cli import main
from forcechains.config import layout
from forcechains.config.axes import case_config
from forcechains.config.build import SCHEMA, case_attrs, load, simulate_params
from forcechains.config.variants import cases, sweep_configs
from forcechains.equivalence.inputs import CKPT, RESTART, SETTLE
from tests.conftest import ROOT

TINY = ROOT / "tests" / "configs" / "tiny.yaml"


def test_render_writes_each_cases_fresh_resumed_and_bare_input_and_its_params(tmp_path, capsys):
    """A damped protocol that checkpoints: in.lmp writes restarts to ckpt/ckpt.* and the settle
    record to ckpt/settle.json; resume.lmp reads ckpt/ckpt.100000; bare.lmp has neither. The
    perfect lattice (D_size 0) starts at its equilibrium and runs 0 steps: nothing to resume,
    no resume.lmp. params.json holds the simulate params and state attributes the pipeline gives
    the case. The command prints the count of inputs written."""
    out = tmp_path / "inputs"
    assert main(["same", "inputs", "--render", str(out), str(TINY)]) == 0
    (cfg,) = sweep_configs(load(TINY), SCHEMA).values()  # the tiny config has no reference
    assert [c.D_size for c in cases(cfg)] == [0.0, 1.0, 1.0]
    assert capsys.readouterr().out == f"{TINY}: {2 + 3 + 3} inputs\n"
    for case in cases(cfg):
        d = out / "tiny" / layout.case_dir("", case.name)
        names = ["bare.lmp", "in.lmp", "params.json"] + (["resume.lmp"] if case.D_size > 0 else [])
        assert sorted(p.name for p in d.iterdir()) == names
        fresh, bare = (d / "in.lmp").read_text(), (d / "bare.lmp").read_text()
        assert CKPT not in bare and RESTART not in bare and SETTLE not in bare
        if case.D_size > 0:
            assert CKPT in fresh and SETTLE in fresh and RESTART not in fresh
            assert RESTART in (d / "resume.lmp").read_text()
        given = {
            "simulate": simulate_params(case_config(cfg, case), case),
            "attrs": case_attrs(case_config(cfg, case), case),
        }
        assert json.loads((d / "params.json").read_text()) == json.loads(json.dumps(given))


def test_a_run_with_no_input_is_not_a_match_and_a_wrong_call_is_refused(tmp_path, capsys):
    """No case of the config has an in.lmp under the folder: nothing is identical, exit 1; one
    path, or three, is bad input (exit 2) naming what to give."""
    assert main(["same", "inputs", str(TINY), str(tmp_path)]) == 1
    assert capsys.readouterr().out == "0 inputs identical, 0 different\n"
    assert main(["same", "inputs", str(TINY)]) == 2
    err = capsys.readouterr().err
    usage = f"give CONFIG RUN_DIR (got ['{TINY}']), or --render OUT CONFIG..."
    assert err == f"forcechains same inputs: error: {usage}\n"
