# The paper's own study: 10,000 discs (100 x 100), the paper's protocol as the project reads
# it (`protocol: paper`: dt 1e-4, Langevin at T = 0 with the authors' damping time 1,
# KE < 1e-9 per particle, both force balances), the flat plate indenter.
system: {sites_per_row: 100, rows: 100, fraction_A: 0.5, indenter: plate}
physics: {K_rep: 1.0e5, pressure: 4.0, delta_cohesion: 0.01}
protocol:
  timestep: 1.0e-4
  damping: 1.0
  ke_threshold: 1.0e-9
  max_steps: 20000000
  balance_tol: 1.0e-4
  thermostat: langevin
sweeps:
  disorder: {D_size: [0.0, 0.005, 0.01, 0.05, 0.1, 0.2, 0.5, 1.0], D_cohesion: [0.0]}
  cohesion: {D_size: [0.05, 0.1, 1.0], D_cohesion: [0.0, 0.001, 0.003, 0.01, 0.03, 0.1, 0.2, 0.5, 1.0]}
seeds: [1, 2, 3, 4, 5]
