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
    skin: neighbour-list skin (d). omp_threads: OpenMP threads per rank (``-sf omp``).
    """

    timestep: float = 1.0e-4
    damping: float = 0.1
    ke_threshold: float = 1.0e-9
    max_steps: int = 2_000_000
    check_every: int = 100
    balance_tol: float = 1.0e-4
    thermostat: str = "langevin"
    thermo_every: int = 1000
    checkpoint_every: int = 100_000
    method: str = "damped"
    stop: str = "ke"
    force_tol: float = 1.0e-4
    velocity_tol: float = 1.0e-6
    hybrid_switch: float = 1.0e-6
    fire_tmax: float = 10.0
    skin: float = 0.3
    omp_threads: int = 1

    def __post_init__(self) -> None:
        allowed = {
            "method": ("damped", "fire", "hybrid", "fire_damped"),
            "stop": ("ke", "force", "velocity"),
        }
        for key, values in allowed.items():
            if getattr(self, key) not in values:
                raise ValueError(f"protocol.{key} = {getattr(self, key)!r}: allowed are {list(values)}")
        if self.thermostat not in ("langevin", "viscous"):
            raise ValueError(
                f"protocol.thermostat = {self.thermostat!r}: allowed are ['langevin', 'viscous']"
            )
