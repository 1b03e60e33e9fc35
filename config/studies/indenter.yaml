# The flat plate against the row of point particles, on the same lattices and seeds.
# Run: `make indenter`, then `make docs` (docs/results/indenter.md)
# The point row is the previous indenter at spacing 0.1, a corrugated wall pinned in x. N_F at
# D_size 0.005 ... 1 without cohesion, 40 x 40 discs, the default protocol.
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
