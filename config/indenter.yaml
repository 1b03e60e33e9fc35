# The flat plate (the model) against the row of point particles at spacing 0.1 (the previous
# indenter, a corrugated wall pinned in x), on the same lattices and seeds: N_F at D_size
# 0.005 ... 1 without cohesion, 40 x 40 discs (the default size), the default protocol.
# `snakemake --cores 2 --configfile config/indenter.yaml`, then `make docs` writes
# docs/results/indenter.md (paired differences plate - points).
sweeps:
  disorder: {D_size: [0.005, 0.01, 0.05, 0.1, 0.2, 0.5, 1.0], D_cohesion: [0.0]}
seeds: [1, 2, 3]
study: {name: indenter, x: variant}
variants:
  plate: {system: {indenter: plate}}
  points: {system: {indenter: points, indenter_spacing: 0.1}}
# N_F under the two indenters: no order reference
order_reference: {D_size: []}
# its summary: results/docs/indenter/ (`make docs` copies it to docs/results/)
docs: {summary: indenter, stem: indenter}
