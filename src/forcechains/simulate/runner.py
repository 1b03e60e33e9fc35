"""Running one case: the LAMMPS compression with checkpoints, the perfect-lattice
short-circuit and failure records, its outputs moved into place atomically.

The scratch directory sits beside the run record, so every move is an atomic rename.
Checkpoints: LAMMPS writes restart files every ``protocol.checkpoint_every`` steps, and a
later call with the same parameters (``max_steps`` may grow) resumes from the newest readable
one. ``lattice_shortcut`` starts a monodisperse lattice at its equilibrium by symmetry and runs
no dynamics (``simulate.shortcut``; the record says ``shortcut = 1``). ``pair_library`` is the
built plugin (``pair_plugin.library``), used by cohesive cases under ``protocol.pair_style``
plugin (``pair_plugin.wanted``); None, or a case without cohesion, keeps the ``harmonic/cut``
terms. The run record names the style used (``lammps_pair_style``)."""

from __future__ import annotations

import json
import os
import shutil
import tempfile
import time
from dataclasses import replace
from functools import partial
from pathlib import Path

from ..infra.provenance import code_fingerprint, project_version
from ..model.lattice import Packing, build_packing, make_packing, write_data_file
from ..model.params import Case, Physics, System
from ..model.protocol import SERIAL, Execution, Protocol
from . import engine
from .lammps_input import SCRATCH_FILES, pair_style_name, render
from .readers import front_step, read_summary, read_thermo
from .record import RunRecord
from .shortcut import lattice_equilibrium

FAILED_DUMP = "# FAILED: this case did not produce a state; see run.json\n"


def _checkpoint_key(
    system: System, physics: Physics, protocol: Protocol, case: Case, execution: Execution, pair_style: str
) -> str:
    """What a checkpoint must share with a run to be resumed by it: everything but the
    step budget and output cadence (raising max_steps continues a run), the pair style included."""
    import hashlib
    from dataclasses import asdict

    proto = {
        k: v
        for k, v in asdict(protocol).items()
        if k not in ("max_steps", "thermo_every", "checkpoint_every")
    }
    blob = json.dumps(
        {
            "system": asdict(system),
            "physics": asdict(physics),
            "protocol": proto,
            "case": asdict(case),
            "execution": asdict(execution),
            "code": code_fingerprint("simulate"),
            "pair_style": pair_style,
        },
        sort_keys=True,
    )
    return hashlib.sha256(blob.encode()).hexdigest()


def _checkpoints(directory: Path, key: str) -> list[Path]:
    """Restart files of ``directory`` usable for ``key``, newest first."""
    if not (directory / "key").exists() or (directory / "key").read_text() != key:
        return []
    files = [f for f in directory.glob("ckpt.*") if f.suffix[1:].isdigit() and f.stat().st_size > 0]
    return sorted(files, key=lambda f: int(f.suffix[1:]), reverse=True)


def starting_point(
    packing: Packing, physics: Physics, protocol: Protocol, lattice_shortcut: bool
) -> tuple[Packing, Protocol, Packing | None]:
    """(packing, protocol, equilibrium) a compression starts from. With ``lattice_shortcut``
    the perfect lattice starts at its equilibrium by symmetry (``forcechains.simulate.shortcut``)
    and LAMMPS only evaluates forces and stresses there (run 0, damped, no checkpoints);
    ``equilibrium`` is that packing, None for any other case (which starts as given)."""
    equilibrium = lattice_equilibrium(packing, physics) if lattice_shortcut else None
    if equilibrium is None:
        return packing, protocol, None
    return equilibrium, replace(protocol, max_steps=0, checkpoint_every=0), equilibrium


def simulate(
    system: System,
    physics: Physics,
    protocol: Protocol,
    case: Case,
    data_file: str | Path,
    *,
    atoms_dump: str | Path,
    pairs_dump: str | Path,
    run_file: str | Path,
    input_file: str | Path,
    log_file: str | Path,
    execution: Execution = SERIAL,
    packing: Packing | None = None,
    checkpoint_dir: str | Path | None = None,
    on_failure: str = "raise",
    lattice_shortcut: bool = False,
    pair_library: str | None = None,
) -> RunRecord:
    """Run the LAMMPS compression of one case, then move its outputs into place, the run
    record last (it marks a complete run). ``checkpoint_dir``: restart files to resume from
    (removed once converged). ``on_failure``: ``"record"`` records a LAMMPS failure, ``"raise"``
    raises (a run ended by a signal always raises). ``packing``: a hand-built geometry (the
    one ``data_file`` holds). ``lattice_shortcut``, ``pair_library``: the module's docstring.
    """
    packing = packing or build_packing(system, case.D_size, case.seed)
    packing, protocol, equilibrium = starting_point(packing, physics, protocol, lattice_shortcut)
    out_dir = _output_dir(Path(run_file).parent)
    ckpt = Path(checkpoint_dir).resolve() if checkpoint_dir and protocol.checkpoint_every else None
    pair_style = pair_style_name(protocol, case.D_cohesion, pair_library)
    key = _checkpoint_key(system, physics, protocol, case, execution, pair_style)
    candidates = _prepare_checkpoints(ckpt, key)
    with tempfile.TemporaryDirectory(prefix=".simulate-", dir=out_dir) as tmp:
        work = Path(tmp)
        # the unloaded stage's record: beside the checkpoints, so that a resumed run has it
        settle_file = (ckpt or work) / "settle.json"
        start = work / "in.data"
        write_data_file(equilibrium, start) if equilibrium else shutil.copy(data_file, start)
        files = dict(
            checkpoint_pattern=str(ckpt / "ckpt.*") if ckpt else None,
            settle_file=str(settle_file) if ckpt else settle_file.name,  # LAMMPS runs in work/
            pair_library=pair_library,
        )
        text_for = partial(_input_text, case, packing, physics, protocol, **files)
        t0 = time.perf_counter()
        restart, error = _run_from_newest(work, candidates, text_for, execution, case.name, Path(log_file))
        meta = _meta(time.perf_counter() - t0, protocol, execution, restart, equilibrium, packing, pair_style)
        if error is not None and (on_failure != "record" or error.killed):
            if ckpt:
                shutil.rmtree(ckpt, ignore_errors=True)
            raise error  # a killed run is no result of the case
        run = _record(work, meta, error, settle_file)
        if ckpt and (error is not None or run.done):
            shutil.rmtree(ckpt, ignore_errors=True)
        _move_into_place(
            work, run, {"in.lmp": input_file, "atoms.dump": atoms_dump, "pairs.dump": pairs_dump}, run_file
        )
    return run


def _output_dir(out_dir: Path) -> Path:
    """The case's directory, made, without the scratch of a killed run (never a result)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    for stale in out_dir.glob(".simulate-*"):
        shutil.rmtree(stale, ignore_errors=True)
    return out_dir


def _move_into_place(work: Path, run: RunRecord, outputs: dict, run_file) -> None:
    """Each output by an atomic rename, the run record last: it marks a complete run."""
    for src, dst in outputs.items():
        os.replace(work / src, dst)
    (work / "run.json").write_text(run.to_json())
    os.replace(work / "run.json", run_file)


def _input_text(case, packing, physics, protocol, restart: Path | None, **files) -> str:
    """The case's input, from ``restart`` (None: from the start), in the scratch directory's names."""
    return render(
        case,
        packing,
        physics,
        protocol,
        **SCRATCH_FILES,
        restart_file=str(restart) if restart else None,
        **files,
    )


def _meta(seconds, protocol, execution, restart, equilibrium, packing, pair_style) -> dict:
    """How the run went: the run record's entries that LAMMPS does not report."""
    return dict(
        wall_seconds=seconds,
        max_steps=protocol.max_steps,
        tasks=execution.tasks,
        omp_threads=execution.omp_threads,
        lammps_version=engine.lammps_version(),
        project_version=project_version(),
        resumed_from_step=int(restart.suffix[1:]) if restart else 0,
        shortcut=int(equilibrium is not None),
        indenter=packing.indenter,
        lammps_pair_style=pair_style,
    )


def _prepare_checkpoints(ckpt: Path | None, key: str) -> list[Path]:
    """The restart files a run with ``key`` may resume from, newest first; a checkpoint
    directory of another key is emptied, and the directory marked with this key."""
    if ckpt is None:
        return []
    candidates = _checkpoints(ckpt, key)
    if not candidates and ckpt.exists():
        shutil.rmtree(ckpt)
    ckpt.mkdir(parents=True, exist_ok=True)
    (ckpt / "key").write_text(key)
    return candidates


def _run_from_newest(
    work: Path, candidates: list[Path], text_for, execution: Execution, label: str, log_file: Path
) -> tuple[Path | None, engine.SimulationError | None]:
    """Run LAMMPS in ``work`` from the newest readable checkpoint (else from the start);
    the restart used and the run's error, if any. An unreadable restart (cut short by a
    kill) is removed and the previous one tried. The log is copied to ``log_file``."""
    error: engine.SimulationError | None = None
    restart: Path | None = None
    for restart in [*candidates, None]:
        (work / "in.lmp").write_text(text_for(restart))
        try:
            engine.run("in.lmp", "log.lammps", cwd=work, execution=execution, label=label)
            return restart, None
        except engine.SimulationError as err:
            error = err
            if restart is not None and "restart" in str(err).lower():
                restart.unlink()
                continue
            return restart, error
        finally:
            if (work / "log.lammps").exists():
                log_file.parent.mkdir(parents=True, exist_ok=True)
                shutil.copy(work / "log.lammps", log_file)
    return restart, error


def _record(work: Path, meta: dict, error: engine.SimulationError | None, settle_file: Path) -> RunRecord:
    """The run record of a finished LAMMPS run (or of a failure, recorded: its dumps say so)."""
    if error is not None:
        for name in ("atoms.dump", "pairs.dump"):
            (work / name).write_text(FAILED_DUMP)
        return RunRecord(failed=1, reason=str(error), done=0, steps=-1, **meta)
    settle = json.loads(settle_file.read_text()) if settle_file.exists() else {}
    front = front_step(
        read_thermo(work / "log.lammps"), settle.get("settle_steps", 0), meta["resumed_from_step"]
    )
    return RunRecord(
        failed=0, reason="", **read_summary(work / "summary.json"), **settle, **meta, front_steps=front
    )


def simulate_in(
    directory: str | Path,
    system: System,
    physics: Physics,
    protocol: Protocol,
    case: Case,
    *,
    packing: Packing | None = None,
    checkpoints: bool = False,
    **kwargs,
) -> RunRecord:
    """Packing (unless already there) and compression of one case in ``directory``,
    with the pipeline's file names (in.data, atoms.dump, pairs.dump, run.json, in.lmp,
    log.lammps; checkpoints in ckpt/). For tests, benchmarks and scripts."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    if packing is not None:
        write_data_file(packing, d / "in.data")
    elif not (d / "in.data").exists():
        make_packing(system, case, d / "in.data", d / "packing.json")
    return simulate(
        system,
        physics,
        protocol,
        case,
        d / "in.data",
        atoms_dump=d / "atoms.dump",
        pairs_dump=d / "pairs.dump",
        run_file=d / "run.json",
        input_file=d / "in.lmp",
        log_file=d / "log.lammps",
        packing=packing,
        checkpoint_dir=d / "ckpt" if checkpoints else None,
        **kwargs,
    )
