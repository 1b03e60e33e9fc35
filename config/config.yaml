# Default sweep: both of the paper's sweeps at 50 x 50 discs, 3 seeds (README "Default
# run"). Edit to make a new sweep; `protocol: paper` selects the paper's own protocol.
system: {sites_per_row: 50, rows: 50, fraction_A: 0.5}
physics: {K_rep: 1.0e5, pressure: 4.0, delta_cohesion: 0.01}
# The "fast" preset (forcechains.presets), chosen by config/benchmark.yaml: 27x cheaper
# than the paper's protocol, no difference its 3 seeds can detect (README "Speed against error").
protocol:
  timestep: 1.5e-3        # paper: 1e-4; 55 % of the lowest stable limit at this damping
  damping: 0.1            # the paper's (SPEC assumption): it changes the packing, so kept
  stop: force             # largest net force < force_tol x P a, and both force balances
  force_tol: 1.0e-2
  ke_threshold: 1.0e-9    # per particle, LAMMPS thermo ke (used by stop: ke)
  max_steps: 1000000
  balance_tol: 1.0e-4
  thermostat: viscous     # exactly Langevin at T = 0 (zero random force), cheaper
  method: damped
sweeps:
  disorder: {D_size: [0.0, 0.005, 0.01, 0.05, 0.1, 0.2, 0.5, 1.0], D_cohesion: [0.0]}
  cohesion: {D_size: [0.05, 0.1, 1.0], D_cohesion: [0.0, 0.1, 0.2, 0.5, 1.0]}
seeds: [1, 2, 3]
