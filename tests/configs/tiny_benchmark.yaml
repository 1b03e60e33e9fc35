# Tiny speed-against-error benchmark for the integration test: 2 x 2 cases of 8 x 8 discs,
# the protocol chosen on seed 1 and confirmed on seed 2.
system: {sites_per_row: 8, rows: 8, fraction_A: 0.5}
physics: {K_rep: 1.0e5, pressure: 4.0, delta_cohesion: 0.01}
protocol: paper
analysis: {rdf_r_max: 2.0}
sweeps:
  main: {D_size: [1.0], D_cohesion: [0.0, 1.0]}
seeds: [1, 2]
study: {name: benchmark, x: variant}
benchmark: {reference: reference, twin: reference_skin0.6, viscous_reference: viscous, choose_seeds: [1], confirm_seeds: [2]}
variants:
  reference: {}
  reference_skin0.6: {protocol: {preset: paper, skin: 0.6}}
  viscous: {protocol: {thermostat: viscous}}
  fast: {protocol: {thermostat: viscous, timestep: 1.0e-3, stop: force, force_tol: 1.0e-2}}
# As config/benchmarks/benchmark.yaml: a check of the protocols, no amorphous order reference
order_reference: {D_size: []}
