# Default sweep: both of the paper's sweeps at 50 x 50 discs, 3 seeds, in about
# 15 minutes on 2 cores (README "Default run"). Edit to make a new sweep.
system: {sites_per_row: 50, rows: 50, fraction_A: 0.5}
physics: {K_rep: 1.0e5, pressure: 4.0, delta_cohesion: 0.01}
protocol:
  timestep: 5.0e-4        # paper: 1e-4; same equilibria (README), 1/5 of the steps
  damping: 1.0            # paper: not given (SPEC assumption 0.1); see README
  ke_threshold: 1.0e-9    # per particle, LAMMPS thermo ke
  max_steps: 1000000
  balance_tol: 1.0e-4
  thermostat: viscous     # exactly Langevin at T = 0 (zero random force), cheaper
sweeps:
  disorder: {D_size: [0.0, 0.005, 0.01, 0.05, 0.1, 0.2, 0.5, 1.0], D_cohesion: [0.0]}
  cohesion: {D_size: [0.05, 0.1, 1.0], D_cohesion: [0.0, 0.1, 0.2, 0.5, 1.0]}
seeds: [1, 2, 3]
