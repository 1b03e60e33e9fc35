# Tiny pressure sweep for the integration test, by config alone (forcechains.config.axes):
# 3 cases of 10 x 10 discs at pressure 1, 4 (the default: the plain case) and 16.
system: {sites_per_row: 10, rows: 10, fraction_A: 0.5}
physics: {K_rep: 1.0e5, pressure: 4.0, delta_cohesion: 0.01}
protocol: {timestep: 5.0e-4, damping: 1.0, ke_threshold: 1.0e-9, max_steps: 400000, thermostat: viscous}
analysis: {rdf_r_max: 3.0}
sweeps:
  pressure: {D_size: [1.0], D_cohesion: [0.0], physics.pressure: [1.0, 4.0, 16.0]}
seeds: [1]
order_reference: {D_size: []}
