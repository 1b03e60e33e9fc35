# N_F against the cohesive range delta_cohesion, a sweep axis by config alone, at 20 x 20 discs.
# Run: `.venv/bin/snakemake --cores 2 --configfile config/studies/delta.yaml --directory runs/delta`
# D_size 0.1 and 1, D_cohesion 0.1, seeds 1-3 (forcechains.config.axes; docs/results/delta/).
system: {sites_per_row: 20, rows: 20}
sweeps:
  delta: {D_size: [0.1, 1.0], D_cohesion: [0.1], physics.delta_cohesion: [0.005, 0.01, 0.02]}
order_reference: {D_size: []}
