"""Run the real LAMMPS binary (``lmp`` from the ``lammps`` PyPI package) on an input.

A run that LAMMPS reports as failed (ERROR line, non-zero exit, lost atoms, blow-up)
raises :class:`SimulationError` naming the case and the cause.
"""

from __future__ import annotations

import functools
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from ..model.protocol import SERIAL, Execution


class SimulationError(RuntimeError):
    """LAMMPS failed or produced a state that must not be used. ``killed``: LAMMPS was
    ended by a signal (an interrupted job, not a property of the case)."""

    def __init__(self, message: str, killed: bool = False) -> None:
        super().__init__(message)
        self.killed = killed


#: What a LAMMPS error means for this model, by a fragment of its text.
DIAGNOSES = {
    "Lost atoms": "particles left the box (thrown above twice the packing's height): a numerical "
    "instability (timestep above the stable limit?)",
    "Fix halt condition": "kinetic energy exceeded what the load and cohesion can supply, or became NaN: "
    "a numerical instability (timestep above the stable limit?)",
    "Out of range atoms": "an atom moved too far in one step: a numerical instability",
    "Particle on or inside fix wall surface": "a grain reached the centre plane of the bottom wall or "
    "the plate (an overlap of a whole radius): a numerical instability (timestep above the stable limit?)",
}


def diagnose(error_line: str) -> str:
    """The LAMMPS error line followed by what it means here, if known."""
    for fragment, meaning in DIAGNOSES.items():
        if fragment in error_line:
            return f"{meaning} [{error_line}]"
    return error_line


def lmp_executable() -> str:
    """Path of ``lmp``: next to this Python interpreter first, then on PATH."""
    here = Path(sys.executable).with_name("lmp")
    if here.exists():
        return str(here)
    found = shutil.which("lmp")
    if found is None:
        raise SimulationError("LAMMPS executable 'lmp' not found (pip install 'lammps[mpi]')")
    return found


@functools.cache
def lammps_version() -> str:
    """Version string of the LAMMPS binary, e.g. '22 Jul 2025 - Update 4'. Asked once per
    process (``lmp -h`` starts LAMMPS): a simulate job needs it for the plugin's manifest
    check and for its run record."""
    out = subprocess.run([lmp_executable(), "-h"], capture_output=True, text=True, check=False).stdout
    m = re.search(r"Large-scale Atomic/Molecular Massively Parallel Simulator - (.+)", out)
    return m.group(1).strip() if m else "unknown"


def command(input_file: str, log_file: str, execution: Execution = SERIAL) -> list[str]:
    """The command line for ``execution.tasks`` MPI ranks (1 = no mpiexec) of
    ``execution.omp_threads`` OpenMP threads each (> 1 = the OPENMP package's styles, ``-sf omp``)."""
    lmp = lmp_executable()
    cmd = [lmp, "-in", input_file, "-log", log_file, "-screen", "none", "-nocite"]
    if execution.omp_threads > 1:
        cmd += ["-sf", "omp", "-pk", "omp", str(execution.omp_threads)]
    if execution.tasks > 1:
        mpiexec = Path(lmp).with_name("mpiexec")
        cmd = [str(mpiexec) if mpiexec.exists() else "mpiexec", "-n", str(execution.tasks), *cmd]
    return cmd


def run(
    input_file: str | Path,
    log_file: str | Path,
    *,
    cwd: str | Path,
    execution: Execution = SERIAL,
    label: str = "",
) -> None:
    """Run LAMMPS; raise :class:`SimulationError` with the LAMMPS error text on failure."""
    env = dict(os.environ, OMP_NUM_THREADS=str(execution.omp_threads))
    proc = subprocess.run(
        command(str(input_file), str(log_file), execution),
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
    )
    log_text = Path(cwd, log_file).read_text() if Path(cwd, log_file).exists() else ""
    errors = [ln for ln in (log_text + proc.stdout + proc.stderr).splitlines() if "ERROR" in ln]
    if proc.returncode != 0 or errors:
        cause = errors[0].strip() if errors else (proc.stderr.strip().splitlines() or ["no message"])[-1]
        raise SimulationError(
            f"LAMMPS failed for case {label or input_file}: {diagnose(cause)} (exit {proc.returncode})",
            killed=proc.returncode < 0,
        )
