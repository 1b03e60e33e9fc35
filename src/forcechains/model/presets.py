"""Named protocols a config selects by one value (``protocol: paper``).

Not part of any step's code fingerprint: a preset reaches a run through the config, whose
values are the rule params, so editing a preset re-runs exactly the sweeps that use it.
"""

from __future__ import annotations

#: Named protocols, selectable in a config by one value (``protocol: paper``). Each names
#: only what differs from the schema's defaults (workflow/schemas/config.schema.yaml).
#: ``paper`` is the reference: the paper's protocol as the project reads it (dt 1e-4,
#: Langevin at T = 0 with the authors' damping time 1, kinetic energy per particle < 1e-9)
#: plus the force balances. ``fast`` is the default of config/config.yaml: the same damping
#: time (damping is physics: it changes which packing a quench reaches), a larger step and
#: the stop on contact forces (docs/model.md).
PRESETS: dict[str, dict] = {
    # the schema's defaults for the rest: langevin, damped, stop ke, balance_tol 1e-4
    "paper": dict(
        timestep=1.0e-4,
        damping=1.0,
        ke_threshold=1.0e-9,
        max_steps=5_000_000,
    ),
    # dt 1e-3: at damping time 1, dt 1.5e-3 locks a cohesive near-lattice packing (D_size
    # 0.05, D_cohesion 0.003, seed 2) into a period-10-step oscillation across a kink of the
    # contact law that the drag never removes (KE 3e-11 per particle, both balances within
    # 3e-6, but a contact residual of 0.03 P a for 10^6 steps); dt 1e-3 converges it in
    # 18,400 steps. The stop: the largest contact-force residual on a grain < 1e-2 P a with
    # both balances within 1e-4.
    "fast": dict(
        timestep=1.0e-3,
        damping=1.0,
        ke_threshold=1.0e-9,
        max_steps=1_000_000,
        thermostat="viscous",
        stop="force",
        force_tol=1.0e-2,
    ),
}
