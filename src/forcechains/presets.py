"""Named protocols a config selects by one value (``protocol: paper``).

Not part of any step's code fingerprint: a preset reaches a run through the config, whose
values are the rule params, so editing a preset re-runs exactly the sweeps that use it.
"""

from __future__ import annotations

#: Named protocols, selectable in a config by one value (``protocol: paper``).
#: ``paper`` is the reference: the paper's protocol as the project reads it (dt 1e-4,
#: Langevin at T = 0 with the authors' damping time 1, kinetic energy per particle < 1e-9)
#: plus the force balances. ``fast`` is the default of config/config.yaml: the same damping
#: time (damping is physics: it changes which packing a quench reaches), a larger step and
#: the stop on contact forces (docs/model.md).
PRESETS: dict[str, dict] = {
    "paper": dict(
        timestep=1.0e-4,
        damping=1.0,
        ke_threshold=1.0e-9,
        max_steps=5_000_000,
        balance_tol=1.0e-4,
        thermostat="langevin",
        method="damped",
        stop="ke",
    ),
    # dt 1.5e-3 is 69 % of the lowest stable step measured at damping time 1 (cohesive
    # near-lattice packings, docs/benchmarks/stable_timestep.csv); the stop is the largest
    # contact-force residual on a grain < 1e-2 P a with both balances within 1e-4.
    "fast": dict(
        timestep=1.5e-3,
        damping=1.0,
        ke_threshold=1.0e-9,
        max_steps=1_000_000,
        balance_tol=1.0e-4,
        thermostat="viscous",
        method="damped",
        stop="force",
        force_tol=1.0e-2,
    ),
}
