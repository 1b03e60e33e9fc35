"""The run record of one compression (``run.json``): what LAMMPS reported at the end of the
run and how the run went. Written by ``runner.simulate``, read by ``steps.extract``."""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, fields
from pathlib import Path

from .readers import ReadError

NAN = math.nan


@dataclass(frozen=True)
class RunRecord:
    """One compression's outcome.

    failed: 1 if LAMMPS failed (``reason`` says why; no state). done: 1 if the stop
    criterion was met. steps: MD steps run, -1 if failed.
    The LAMMPS summary (``templates/compress.lmp.j2``, NaN where a failed run has none):
    kinetic energy per particle; wall and indenter reactions (magnitudes, each equal to the
    load at balance), the load P Lx and the reactions' relative residuals;
    indenter height y_indenter (d); fmax_rel, the largest contact-force residual on a grain
    / (P a); fnet_rel, LAMMPS' fmax / (P a); grain and indenter speeds (d per time unit).
    Then: seconds of wall time, step budget, MPI ranks and OpenMP threads, versions, the
    step a resumed run started from, whether the lattice short-circuit ran, the indenter.
    """

    failed: int
    reason: str
    done: int
    steps: int
    wall_seconds: float
    max_steps: int
    tasks: int
    lammps_version: str
    project_version: str
    omp_threads: int
    #: the indenter model of the run (system.indenter)
    indenter: str
    #: the pair style that stated the contact law: "linear/cohesive" (the plugin) or
    #: "harmonic/cut" (one term, or a hybrid/overlay of them; records before the plugin)
    lammps_pair_style: str = "harmonic/cut"
    resumed_from_step: int = 0
    shortcut: int = 0
    ke_per_particle: float = NAN
    wall_reaction: float = NAN
    indenter_reaction: float = NAN
    indenter_load: float = NAN
    y_indenter: float = NAN
    wall_residual: float = NAN
    indenter_residual: float = NAN
    fmax_rel: float = NAN
    fnet_rel: float = NAN
    max_grain_speed: float = NAN
    indenter_speed: float = NAN
    #: the unloaded stage (protocol.settle): its steps, and 1 if its criterion held; a run
    #: without the stage (or recorded before it existed) has 0 steps and nothing unsettled
    settle_steps: int = 0
    settled: int = 1
    #: the step at which the bottom wall first carried the load within 1 % (the compaction
    #: front's arrival, readers.front_step; thermo resolution); NaN if never or unknown
    front_steps: float = NAN

    def to_json(self) -> str:
        return json.dumps(asdict(self), indent=1)

    @classmethod
    def read(cls, path: str | Path) -> RunRecord:
        """The record in ``path``; :class:`ReadError` if it is unreadable or incomplete."""
        try:
            data = json.loads(Path(path).read_text())
        except (OSError, json.JSONDecodeError) as err:
            raise ReadError(f"{path}: not a readable run record ({err})") from err
        data.setdefault("failed", 0)
        data.setdefault("reason", "")
        names = {f.name for f in fields(cls)}
        try:
            return cls(**{k: v for k, v in data.items() if k in names})
        except TypeError as err:
            raise ReadError(f"{path}: incomplete run record ({err})") from err
