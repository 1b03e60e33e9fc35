"""Running one case: the LAMMPS compression with checkpoints, the perfect-lattice
short-circuit and failure records, its outputs moved into place atomically."""

from __future__ import annotations

import json
import os
import shutil
import tempfile
import time
from dataclasses import replace
from pathlib import Path

from ..infra.provenance import code_fingerprint, project_version
from ..model.lattice import Packing, build_packing, make_packing, write_data_file
from ..model.params import Case, Physics, System
from ..model.protocol import SERIAL, Execution, Protocol
from . import engine
from .lammps_input import pair_style_name, render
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
    """Run the LAMMPS compression of one case, then move its outputs into place (the
    run record last, so that it marks a complete run).

    The scratch directory sits beside ``run_file`` so every move is an atomic rename.
    With ``checkpoint_dir`` LAMMPS writes restart files every
    ``protocol.checkpoint_every`` steps, and a later call with the same parameters
    (``max_steps`` may grow) resumes from the newest readable one. Checkpoints are removed
    once the case converged. ``on_failure = "record"`` turns a LAMMPS failure into a run
    record with ``failed = 1`` and its reason (the sweep goes on); ``"raise"`` raises
    :class:`engine.SimulationError`, as does a LAMMPS ended by a signal in either mode.
    ``packing`` overrides the lattice of ``system`` (tests of hand-built geometries); it
    must be the packing ``data_file`` holds.
    ``lattice_shortcut`` starts a monodisperse lattice at its equilibrium by symmetry and
    runs no dynamics (``forcechains.simulate.shortcut``; the run record says ``shortcut = 1``).
    ``pair_library``: the built ``linear/cohesive`` plugin (``pair_plugin.library``), which
    states a cohesive law in one pass under ``protocol.pair_style`` plugin; None (no
    compiler) keeps the ``harmonic/cut`` terms. The run record names the style used.
    """
    packing = packing or build_packing(system, case.D_size, case.seed)
    packing, protocol, equilibrium = starting_point(packing, physics, protocol, lattice_shortcut)
    out_dir = Path(run_file).parent
    out_dir.mkdir(parents=True, exist_ok=True)
    for stale in out_dir.glob(".simulate-*"):  # scratch of a killed run: never a result
        shutil.rmtree(stale, ignore_errors=True)
    ckpt = Path(checkpoint_dir).resolve() if checkpoint_dir and protocol.checkpoint_every else None
    pair_style = pair_style_name(protocol, pair_library, case.D_cohesion)
    key = _checkpoint_key(system, physics, protocol, case, execution, pair_style)
    candidates = _checkpoints(ckpt, key) if ckpt else []
    if ckpt:
        if not candidates and ckpt.exists():
            shutil.rmtree(ckpt)
        ckpt.mkdir(parents=True, exist_ok=True)
        (ckpt / "key").write_text(key)
    with tempfile.TemporaryDirectory(prefix=".simulate-", dir=out_dir) as tmp:
        work = Path(tmp)
        # the unloaded stage's record: beside the checkpoints, so that a resumed run has it
        settle_file = (ckpt or work) / "settle.json"
        settle_name = str(settle_file) if ckpt else settle_file.name  # LAMMPS runs in work/
        if equilibrium is not None:
            write_data_file(equilibrium, work / "in.data")
        else:
            shutil.copy(data_file, work / "in.data")
        t0 = time.perf_counter()
        error: engine.SimulationError | None = None
        for restart in [*candidates, None]:
            text = render(
                case,
                packing,
                physics,
                protocol,
                data_file="in.data",
                atoms_dump="atoms.dump",
                pairs_dump="pairs.dump",
                summary_file="summary.json",
                restart_file=str(restart) if restart else None,
                checkpoint_pattern=str(ckpt / "ckpt.*") if ckpt else None,
                settle_file=settle_name,
                pair_library=pair_library,
            )
            (work / "in.lmp").write_text(text)
            try:
                engine.run("in.lmp", "log.lammps", cwd=work, execution=execution, label=case.name)
                error = None
                break
            except engine.SimulationError as err:
                error = err
                if restart is not None and "restart" in str(err).lower():
                    restart.unlink()  # unreadable (cut short by a kill): try the previous one
                    continue
                break
            finally:
                if (work / "log.lammps").exists():
                    Path(log_file).parent.mkdir(parents=True, exist_ok=True)
                    shutil.copy(work / "log.lammps", log_file)
        seconds = time.perf_counter() - t0
        meta = dict(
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
        if error is not None:
            if ckpt:
                shutil.rmtree(ckpt, ignore_errors=True)
            if on_failure != "record" or error.killed:  # a killed run is no result of the case
                raise error
            run = RunRecord(failed=1, reason=str(error), done=0, steps=-1, **meta)
            for name in ("atoms.dump", "pairs.dump"):
                (work / name).write_text(FAILED_DUMP)
        else:
            settle = json.loads(settle_file.read_text()) if settle_file.exists() else {}
            front = front_step(
                read_thermo(work / "log.lammps"), settle.get("settle_steps", 0), meta["resumed_from_step"]
            )
            run = RunRecord(
                failed=0,
                reason="",
                **read_summary(work / "summary.json"),
                **settle,
                **meta,
                front_steps=front,
            )
            if ckpt and run.done:
                shutil.rmtree(ckpt, ignore_errors=True)
        for src, dst in (("in.lmp", input_file), ("atoms.dump", atoms_dump), ("pairs.dump", pairs_dump)):
            os.replace(work / src, dst)
        (work / "run.json").write_text(run.to_json())
        os.replace(work / "run.json", run_file)
    return run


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
