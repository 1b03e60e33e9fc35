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
    check that meets it stops). compaction_damping: ``None`` (the damping fix throughout, the
    paper) or the rate c (1/time, per unit mass, as 1/damping) of a drag on relative normal
    velocities that replaces the damping fix while the compaction front travels down: from
    the end of the unloaded stage until the bottom wall carries the load within
    ``readers.FRONT_TOL`` (``RELATIVE_DRAG_CUTOFF``).
    approach_damping: ``None`` (the damping fix throughout, the paper) or the damping time
    (as ``damping``) of the damping fix from the compaction front's arrival (the bottom wall
    carries the load within ``readers.FRONT_TOL``) to the stop, in cohesionless cases only
    (``cohesionless_stage``): the approach to the tolerance (``hold`` stays in units of
    ``damping``).
    compaction_load: ``None`` (the load P from the end of the unloaded stage, the paper) or a
    factor lam > 1: the indenter pushes with lam P L_x until the bottom wall carries that
    within ``readers.FRONT_TOL``, then with P L_x (a staged load; cohesionless cases only,
    not with compaction_damping). No defaults
    here: the schema holds them, ``build.protocol`` makes this from a validated config.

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
    compaction_damping: float | None
    approach_damping: float | None
    compaction_load: float | None

    def __post_init__(self) -> None:
        allowed = {
            "method": METHODS,
            "stop": ("ke", "force", "velocity"),
        }
        for key, values in allowed.items():
            value = getattr(self, key)
            if value not in values:
                raise ValueError(f"protocol.{key} = {value!r}: allowed are {list(values)}")
        missing = [k for k in read_keys(self.stop) if getattr(self, k) is None and k not in OPTIONAL_KEYS]
        if missing:
            raise ValueError(f"protocol.{missing[0]} is None, but stop {self.stop} reads it")
        if self.compaction_load is not None and self.compaction_damping is not None:
            raise ValueError(
                f"protocol.compaction_load = {self.compaction_load!r} with compaction_damping = "
                f"{self.compaction_damping!r}: both replace the compaction; set one of them null"
            )
        if self.thermostat not in ("langevin", "viscous"):
            raise ValueError(
                f"protocol.thermostat = {self.thermostat!r}: allowed are ['langevin', 'viscous']"
            )


#: The optional stages of damped dynamics, by key.
DAMPED_STAGES = {
    "compaction_damping": "the relative-drag compaction",
    "approach_damping": "the approach stage",
    "compaction_load": "the staged load",
}
#: The one method (``protocol.method``): damped dynamics.
METHODS = ("damped",)

#: The protocol keys every compression reads (templates/compress.lmp.j2 and
#: simulate/runner.py), besides its stop's (``STOP_KEYS``): its simulate job receives these
#: and no others (``build.simulate_params``). The step and the damping fix, the unloaded
#: stage (settle: ke_threshold, check_every, hold), checks and output cadence, the
#: neighbour skin, the stop, the checkpoints (a monodisperse lattice skips to its
#: equilibrium and evaluates it as damped dynamics, by ``stop``), and the optional stages.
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
    *DAMPED_STAGES,
)
#: Keys a compression reads that may be null, where null means "not used" (no stage): a
#: compression receives them only when set (``build.case_protocol``), so a config without
#: them runs, and records, exactly what it did before they existed.
OPTIONAL_KEYS = tuple(DAMPED_STAGES)  # every one a damped stage


#: The stages a cohesive case does not have (``cohesionless_stage``): their keys reach only
#: cohesionless cases' compressions and simulate params.
COHESIONLESS_KEYS = ("approach_damping", "compaction_load")


def cohesionless_stage(value: float | None, D_cohesion: float) -> bool:
    """Whether a case's compression has the stage of a ``COHESIONLESS_KEYS`` key set to
    ``value``: set, and the case cohesionless. A cohesive packing's approach already decays
    at the drag's underdamped rate 1 / (2 damping), which a lighter drag would slow
    (docs/benchmarks/approach_stage.md), and its bonds keep the denser state a larger load
    made (docs/benchmarks/staged_load.md); its compression, and its simulate params, stay
    the paper's."""
    return value is not None and D_cohesion == 0.0


#: The relative drag's reach: pairs within this factor of their contact distance
#: R_i + R_j (LAMMPS ``bpm/spring`` without its spring, whose weight 1 - (r / r_c)^8
#: vanishes at r_c).
RELATIVE_DRAG_CUTOFF = 1.1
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
