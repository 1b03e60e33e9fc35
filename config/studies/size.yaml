# How N_F's seed spread and finite-size shift depend on the number of discs.
# Run: `.venv/bin/snakemake --cores 2 --configfile config/studies/size.yaml` (about 10 minutes)
# It picked the default size from a measurement. It writes results/study/size.nc and
# results/figures/study_size.png.
system: {sites_per_row: 50, rows: 50}
protocol: {timestep: 5.0e-4, damping: 1.0, ke_threshold: 1.0e-9, max_steps: 2000000, thermostat: viscous}
sweeps:
  disorder: {D_size: [0.1, 1.0], D_cohesion: [0.0]}
seeds: [1, 2, 3, 4, 5]
study: {name: size, x: n_grains}
variants:
  n400: {system: {sites_per_row: 20, rows: 20}}
  n900: {system: {sites_per_row: 30, rows: 30}}
  n2500: {system: {sites_per_row: 50, rows: 50}}
  n4900: {system: {sites_per_row: 70, rows: 70}}
# A study of N_F against size: no order reference (its D_size 1 cases would double the cost)
order_reference: {D_size: []}
