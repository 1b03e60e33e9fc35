"""Whether this code would run the same simulations as a finished run, input by input.

For every case of a config (and its amorphous reference) that the run simulated, render the LAMMPS input
with this code and compare it line by line with the ``in.lmp`` the run wrote, comment lines
aside (the templates name their own path in a comment). Exit status 1 if any input differs.

Used to show that a run made at an earlier commit is a run of the landed simulate code, e.g.
the paper study (run at dc9feca, before the package moved into stage folders):

    .venv/bin/forcechains same inputs config/studies/paper.yaml runs/paper

With ``--render OUT`` it runs nothing and needs no run: it writes the inputs this code renders
for every case of each config given (its variants and amorphous references, each case's
packing built as the simulate job builds it), into ``OUT/<config stem>/<case dir>/``: the
fresh input as the pipeline renders it (``in.lmp``, checkpointed where the protocol writes
checkpoints), the input that resumes it from a checkpoint (``resume.lmp``, where it writes
them), its bare run for benchmarks (``bare.lmp``), and the case's simulate params and state
attributes (``params.json``). Two such folders, rendered by two commits, compare with
``diff -r``: how a change of the simulate code shows that every input stays byte-identical,

    .venv/bin/forcechains same inputs --render /tmp/inputs_before config/*.yaml config/*/*.yaml
"""

from __future__ import annotations

import argparse
import difflib
import json
import re
from pathlib import Path

from ..config import layout
from ..config.axes import case_config
from ..config.build import SCHEMA, case_attrs, from_simulate_params, load, simulate_params
from ..config.variants import cases, sweep_configs
from ..model.lattice import build_packing, read_packing
from ..simulate.lammps_input import SCRATCH_FILES, render
from ..simulate.pair_plugin import LIBRARY
from ..simulate.runner import starting_point


def rendered(config: dict, case, case_dir: Path, written: str) -> str:
    """The input this code renders for ``case``, with the run's own checkpoint and settle paths."""
    system, physics, protocol, c = from_simulate_params(simulate_params(case_config(config, case), case))
    packing = read_packing(case_dir / "initial.data", case_dir / "packing.json")
    # the start the simulate job takes (the perfect lattice at its equilibrium, run 0)
    packing, protocol, _ = starting_point(packing, physics, protocol, lattice_shortcut=True)
    ckpt = re.search(r"restart\s+\d+\s+(\S+)", written)
    settle = re.search(r"(\S*settle\.json)", written)
    plugin = re.search(r"^plugin\s+load\s+(\S+)", written, re.M)  # the build the run loaded
    return render(
        c,
        packing,
        physics,
        protocol,
        **SCRATCH_FILES,
        checkpoint_pattern=ckpt.group(1) if ckpt else None,
        settle_file=settle.group(1) if settle else "settle.json",
        pair_library=plugin.group(1) if plugin else PLUGIN,
    )


def commands(text: str) -> list[str]:
    """The lines of an input that are not comments (the templates name their own path in one)."""
    return [line for line in text.splitlines() if not line.lstrip().startswith("#")]


def compare(config_file: str, run_dir: Path) -> tuple[int, list[str]]:
    """(inputs identical, names of the cases whose input differs, with the first lines of the diff)."""
    config = load(config_file)
    same, different = 0, []
    for vdir, cfg in sweep_configs(config, SCHEMA).items():  # variants and references
        for case in cases(cfg):
            d = run_dir / layout.case_dir(vdir, case.name)
            if not (d / "in.lmp").exists():
                continue
            written = (d / "in.lmp").read_text()
            a, b = commands(written), commands(rendered(cfg, case, d, written))
            if a == b:
                same += 1
            else:
                diff = list(difflib.unified_diff(a, b, lineterm=""))[:10]
                different.append(f"{vdir}{case.name}:\n" + "\n".join(diff))
    return same, different


#: The checkpoint files of a rendered input (a run's are absolute paths under its ckpt/ folder).
CKPT, RESTART, SETTLE = "ckpt/ckpt.*", "ckpt/ckpt.100000", "ckpt/settle.json"
FILES = dict(
    data_file="in.data", atoms_dump="atoms.dump", pairs_dump="pairs.dump", summary_file="summary.json"
)
#: The plugin a rendered input loads where its case uses one (``pair_plugin.wanted``); a run's
#: is the absolute path of its build.
PLUGIN = f"{layout.PAIR_PLUGIN}/{LIBRARY}"


def render_all(config_file: str, out: Path) -> int:
    """Write every input of ``config_file``'s cases under ``out`` (``--render``); the count."""
    config, n = load(config_file), 0
    files = dict(FILES, pair_library=PLUGIN)
    for vdir, cfg in sweep_configs(config, SCHEMA).items():  # variants and references
        for case in cases(cfg):
            params = simulate_params(case_config(cfg, case), case)  # as common.smk's
            system, physics, protocol, c = from_simulate_params(params)
            built = build_packing(system, c.D_size, c.seed)
            packing, proto, _ = starting_point(built, physics, protocol, lattice_shortcut=True)
            resumable = proto.method == "damped" and proto.checkpoint_every  # as runner.simulate
            d = out / layout.case_dir(vdir, case.name)
            d.mkdir(parents=True, exist_ok=True)
            ckpt = dict(checkpoint_pattern=CKPT, settle_file=SETTLE) if resumable else {}
            inputs = {"in.lmp": render(c, packing, physics, proto, **files, **ckpt)}
            if resumable:
                inputs["resume.lmp"] = render(
                    c, packing, physics, proto, **files, **ckpt, restart_file=RESTART
                )
            if proto.method == "damped":
                inputs["bare.lmp"] = render(c, built, physics, protocol, **files, checks=False)
            for name, text in inputs.items():
                (d / name).write_text(text)
            attrs = case_attrs(case_config(cfg, case), case)
            (d / "params.json").write_text(json.dumps({"simulate": params, "attrs": attrs}, indent=1) + "\n")
            n += len(inputs)
    return n


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--render",
        type=Path,
        metavar="OUT",
        help="run nothing: write every input of the configs' cases under OUT/<config stem>/",
    )
    p.add_argument(
        "paths", nargs="+", metavar="PATH", help="CONFIG RUN_DIR; with --render, one config or more"
    )


def main(args: argparse.Namespace) -> int:
    """Compare a run's inputs (CONFIG RUN_DIR) or render the configs' (``--render``)."""
    if args.render:
        for f in args.paths:
            print(f"{f}: {render_all(f, args.render / Path(f).stem)} inputs")
        return 0
    if len(args.paths) != 2:
        raise ValueError(f"give CONFIG RUN_DIR (got {args.paths}), or --render OUT CONFIG...")
    config_file, run_dir = args.paths[0], Path(args.paths[1])
    same, different = compare(config_file, run_dir)
    print(f"{same} inputs identical, {len(different)} different")
    for d in different:
        print(d)
    return 1 if different or not same else 0
