# N_F against the indenter load, a sweep axis by config alone, at 20 x 20 discs.
# Run: `.venv/bin/snakemake --cores 2 --configfile config/studies/pressure.yaml --directory runs/pressure`
# D_size 0.1 and 1, cohesionless, seeds 1-3 (forcechains.config.axes; docs/results/pressure/). The loads
# stay inside the small-overlap model (config.validate.check_physics: at most about 700 here).
system: {sites_per_row: 20, rows: 20}
sweeps:
  pressure: {D_size: [0.1, 1.0], D_cohesion: [0.0], physics.pressure: [1.0, 4.0, 16.0]}
order_reference: {D_size: []}
