"""How a packing is brought to equilibrium: the protocol of one LAMMPS run."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Protocol:
    """How a packing is brought to equilibrium under the load (docs/model.md, "Loading").

    timestep and damping (Langevin damping time) in the paper's time units;
    ke_threshold is kinetic energy per particle (LAMMPS ``thermo ke``, LJ norm);
    balance_tol is the relative tolerance on indenter and wall force balance.

    method: ``damped``, damped dynamics (the paper), the one method left (FIRE, damped dynamics
    then FIRE and FIRE then damped dynamics were rejected and retired: docs/model.md,
    "Rejected methods").
    stop: what, besides both force balances, ends damped dynamics: ``ke`` (kinetic energy
    per particle < ke_threshold), ``force`` (largest net force on a particle
    < force_tol x P a, the load per lattice column) or ``velocity`` (indenter speed
    < velocity_tol, d per time unit).
    skin: neighbour-list skin (d). settle: the paper's unloaded stage first (damped dynamics,
    indenter held, until kinetic energy per particle < ke_threshold holds). hold: damping
    times over which a damped stop criterion must hold at consecutive checks (0: the first
    check that meets it stops). The relative-drag compaction, the approach under a lighter
    drag and the staged load were rejected and retired (docs/model.md, "Rejected methods").
    pair_style: how LAMMPS evaluates the law: ``plugin``, the one-pass ``linear/cohesive``
    pair style (``simulate.pair_plugin``; the hybrid where no compiler built it), or
    ``hybrid``, a hybrid/overlay of ``harmonic/cut`` terms (one term without cohesion). The
    same law either way, summed in another order.
    No defaults here: the schema holds them, ``build.protocol`` makes this from a validated
    config.

    A key the case's stop does not read (``read_keys``: e.g. velocity_tol under the force
    stop) may be ``None``: the simulate job receives only the keys it reads
    (``build.simulate_params``), so editing another re-runs nothing.
    """

    timestep: float
    damping: float
    ke_threshold: float
    max_steps: int
    check_every: int
    balance_tol: float
    thermostat: str
    thermo_every: int
    checkpoint_every: int
    method: str
    stop: str
    force_tol: float | None
    velocity_tol: float | None
    skin: float
    settle: bool
    hold: float
    pair_style: str

    def __post_init__(self) -> None:
        allowed = {
            "method": METHODS,
            "stop": ("ke", "force", "velocity"),
            "pair_style": PAIR_STYLES,
        }
        for key, values in allowed.items():
            value = getattr(self, key)
            if value not in values:
                raise ValueError(f"protocol.{key} = {value!r}: allowed are {list(values)}")
        missing = [k for k in read_keys(self.stop) if getattr(self, k) is None]
        if missing:
            raise ValueError(f"protocol.{missing[0]} is None, but stop {self.stop} reads it")
        if self.thermostat not in ("langevin", "viscous"):
            raise ValueError(
                f"protocol.thermostat = {self.thermostat!r}: allowed are ['langevin', 'viscous']"
            )


#: The one method (``protocol.method``): damped dynamics.
METHODS = ("damped",)
#: How a cohesive law is summed (``protocol.pair_style``).
PAIR_STYLES = ("plugin", "hybrid")

#: The protocol keys every compression reads (templates/compress.lmp.j2 and
#: simulate/runner.py), besides its stop's (``STOP_KEYS``): its simulate job receives these
#: and no others (``build.simulate_params``). The step and the damping fix, the unloaded
#: stage (settle: ke_threshold, check_every, hold), checks and output cadence, the
#: neighbour skin and pair style, the stop and the checkpoints (a monodisperse lattice skips to its
#: equilibrium and evaluates it as damped dynamics, by ``stop``).
COMMON_KEYS = (
    "timestep",
    "damping",
    "thermostat",
    "ke_threshold",
    "max_steps",
    "balance_tol",
    "check_every",
    "thermo_every",
    "skin",
    "settle",
    "hold",
    "method",
    "stop",
    "checkpoint_every",
    "pair_style",
)
#: The keys each stop criterion adds (ke_threshold is read by every stop: the unloaded stage).
STOP_KEYS: dict[str, tuple[str, ...]] = {"ke": (), "force": ("force_tol",), "velocity": ("velocity_tol",)}


def read_keys(stop: str) -> tuple[str, ...]:
    """The protocol keys a compression with stop criterion ``stop`` reads."""
    return COMMON_KEYS + STOP_KEYS[stop]


@dataclass(frozen=True)
class Execution:
    """How one LAMMPS run uses the cores: ``tasks`` MPI ranks of ``omp_threads`` OpenMP
    threads each (``-sf omp`` when > 1). Not a parameter of the result (beyond round-off)."""

    tasks: int
    omp_threads: int

    @property
    def cores(self) -> int:
        return self.tasks * self.omp_threads


#: One rank, one thread: what a call without execution settings runs on.
SERIAL = Execution(tasks=1, omp_threads=1)
