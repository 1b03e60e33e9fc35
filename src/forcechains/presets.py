"""Named protocols a config selects by one value (``protocol: paper``).

Not part of any step's code fingerprint: a preset reaches a run through the config, whose
values are the rule params, so editing a preset re-runs exactly the sweeps that use it.
"""

from __future__ import annotations

#: Named protocols, selectable in a config by one value (``protocol: paper``).
#: ``paper`` is the reference: the paper's protocol as SPEC.md reads it (dt 1e-4, Langevin
#: at T = 0 with damping time 0.1, kinetic energy per particle < 1e-9) plus SPEC's force
#: balance. ``fast`` is the default of config/config.yaml, chosen from the speed-against-
#: error benchmark (README "Speed against error").
PRESETS: dict[str, dict] = {
    "paper": dict(
        timestep=1.0e-4,
        damping=0.1,
        ke_threshold=1.0e-9,
        max_steps=5_000_000,
        balance_tol=1.0e-4,
        thermostat="langevin",
        method="damped",
        stop="ke",
    ),
    # config/benchmark.yaml, variant dt1.5e-3_damp0.1_force1e-2: 26.6x cheaper than paper in
    # steps x particles (35x in seconds), all 18 benchmark cases converged, no difference
    # the benchmark's 3 seeds can detect (worst: N_F at D_size 1, D_cohesion 1, 1.42 x the
    # reference's seed spread; README "Speed against error").
    "fast": dict(
        timestep=1.5e-3,
        damping=0.1,
        ke_threshold=1.0e-9,
        max_steps=1_000_000,
        balance_tol=1.0e-4,
        thermostat="viscous",
        method="damped",
        stop="force",
        force_tol=1.0e-2,
    ),
}
