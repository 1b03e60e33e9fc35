"""How a packing is brought to equilibrium: the protocol of one LAMMPS run."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Protocol:
    """How a packing is brought to equilibrium under the load (docs/model.md, "Loading").

    timestep and damping (Langevin damping time) in the paper's time units;
    ke_threshold is kinetic energy per particle (LAMMPS ``thermo ke``, LJ norm);
    balance_tol is the relative tolerance on indenter and wall force balance.

    method: ``damped`` (damped dynamics, the paper), ``fire`` (LAMMPS ``min_style fire``
    from the start, ``timestep`` its initial step) or ``hybrid`` (damped dynamics until the
    kinetic energy per particle is below ``hybrid_switch``, then FIRE) or ``fire_damped``
    (FIRE down to force_tol, then damped dynamics from rest to the stop criterion).
    stop: what, besides both force balances, ends damped dynamics: ``ke`` (kinetic energy
    per particle < ke_threshold), ``force`` (largest net force on a particle
    < force_tol x P a, the load per lattice column) or ``velocity`` (indenter speed
    < velocity_tol, d per time unit). FIRE always stops on the force criterion.
    fire_*: LAMMPS' FIRE 2.0 settings (``min_modify``): largest step fire_tmax x timestep,
    integrator, force norm of the stop test, half step back, ABC-FIRE, uphill-step limit.
    skin: neighbour-list skin (d). settle: the paper's unloaded stage first (damped dynamics,
    indenter held, until kinetic energy per particle < ke_threshold holds). hold: damping
    times over which a damped stop criterion must hold at consecutive checks (0: the first
    check that meets it stops). No defaults here: the schema holds them, ``build.protocol``
    makes this from a validated config.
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
    force_tol: float
    velocity_tol: float
    hybrid_switch: float
    fire_tmax: float
    fire_integrator: str
    fire_norm: str
    fire_halfstepback: bool
    fire_abc: bool
    fire_vdfmax: int
    skin: float
    settle: bool
    hold: float

    def __post_init__(self) -> None:
        allowed = {
            "method": ("damped", "fire", "hybrid", "fire_damped"),
            "stop": ("ke", "force", "velocity"),
            "fire_integrator": ("eulerimplicit", "verlet", "leapfrog", "eulerexplicit"),
            "fire_norm": ("max", "two", "inf"),
        }
        for key, values in allowed.items():
            if getattr(self, key) not in values:
                raise ValueError(f"protocol.{key} = {getattr(self, key)!r}: allowed are {list(values)}")
        if self.thermostat not in ("langevin", "viscous"):
            raise ValueError(
                f"protocol.thermostat = {self.thermostat!r}: allowed are ['langevin', 'viscous']"
            )


#: Methods with a FIRE stage.
FIRE_METHODS = ("fire", "hybrid", "fire_damped")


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
