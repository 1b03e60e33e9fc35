# N_F's sensitivity to the cohesive range, the damping time, the edge reading and the indenter.
# Run: `.venv/bin/snakemake --cores 2 --configfile config/studies/sensitivity.yaml` (about 5 minutes)
# These are choices the paper leaves open (docs/model.md). It writes results/study/sensitivity.nc
# and results/figures/study_sensitivity.png.
system: {sites_per_row: 30, rows: 30}
protocol: {timestep: 5.0e-4, damping: 1.0, ke_threshold: 1.0e-9, max_steps: 2000000, thermostat: viscous}
sweeps:
  main: {D_size: [0.1, 1.0], D_cohesion: [0.0, 0.5]}
seeds: [1, 2, 3]
study: {name: sensitivity, x: variant}
variants:
  base: {}
  delta_0.005: {physics: {delta_cohesion: 0.005}}
  delta_0.02: {physics: {delta_cohesion: 0.02}}
  damping_0.1: {protocol: {damping: 0.1}}
  damping_3: {protocol: {damping: 3.0}}
  edge_mean_signed: {analysis: {edge_mean: signed}}
  edge_mean_repulsive: {analysis: {edge_mean: repulsive}}
  indenter_points: {system: {indenter: points, indenter_spacing: 0.1}}
# A study of N_F under the open assumptions: no order reference
order_reference: {D_size: []}
