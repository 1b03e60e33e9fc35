# Tiny sweep for the integration test: 3 cases of 12 x 12 discs.
system: {sites_per_row: 12, rows: 12, fraction_A: 0.5}
physics: {K_rep: 1.0e5, pressure: 4.0, delta_cohesion: 0.01}
protocol: {timestep: 5.0e-4, damping: 1.0, ke_threshold: 1.0e-9, max_steps: 400000, thermostat: viscous}
analysis: {rdf_r_max: 3.0}
sweeps:
  disorder: {D_size: [0.0, 1.0], D_cohesion: [0.0]}
  cohesion: {D_size: [1.0], D_cohesion: [0.5]}
seeds: [1]
# no amorphous order reference here (tests/test_pipeline.py runs one of its own)
order_reference: {D_size: []}
