# A delta_cohesion sweep by config alone (forcechains.config.axes; docs/results/delta/): N_F against
# the cohesive range at 20 x 20 discs, D_size 0.1 and 1, D_cohesion 0.1, seeds 1-3.
# Run: snakemake --cores 2 --configfile config/delta.yaml --directory runs/delta
system: {sites_per_row: 20, rows: 20}
sweeps:
  delta: {D_size: [0.1, 1.0], D_cohesion: [0.1], physics.delta_cohesion: [0.005, 0.01, 0.02]}
order_reference: {D_size: []}
