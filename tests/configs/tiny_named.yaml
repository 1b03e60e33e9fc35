# Tiny sweep over named values for the integration test, by config alone
# (forcechains.config.axes): a choice, system.indenter, and a named set, variant, on 10 x 10
# discs at D_size 1, one seed: 4 cases (plate/model is the plain case).
system: {sites_per_row: 10, rows: 10, fraction_A: 0.5}
physics: {K_rep: 1.0e5, pressure: 4.0, delta_cohesion: 0.01}
protocol: {timestep: 5.0e-4, damping: 1.0, ke_threshold: 1.0e-9, max_steps: 400000, thermostat: viscous}
analysis: {rdf_r_max: 3.0}
sweeps:
  named:
    D_size: [1.0]
    D_cohesion: [0.0]
    system.indenter: [plate, points]
    variant: {model: {}, stiff: {physics: {K_rep: 2.0e5}}}
seeds: [1]
order_reference: {D_size: []}
