# The default sweep at 40 x 40 and 50 x 50 discs on the same seeds: what the smaller default costs.
# Run: `.venv/bin/snakemake --cores 2 --configfile config/studies/size_default.yaml`, then `make docs`
# About 25 minutes; `make docs` then writes docs/results/size_default.md (group means,
# their difference and the seed spread).
sweeps:
  disorder: {D_size: [0.0, 0.005, 0.01, 0.05, 0.1, 0.2, 0.5, 1.0], D_cohesion: [0.0]}
  cohesion: {D_size: [0.05, 0.1, 1.0], D_cohesion: [0.0, 0.01, 0.1, 1.0]}
seeds: [1, 2, 3]
study: {name: size_default, x: n_grains}
variants:
  n1600: {}
  n2500: {system: {sites_per_row: 50, rows: 50}}
# N_F's finite-size shift: no order reference
order_reference: {D_size: []}
# its summary: results/docs/size_default/ (`make docs` copies it to docs/results/)
docs: {summary: size, stem: size_default}
