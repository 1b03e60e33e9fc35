# The claims under each choice the paper leaves open that needs its own simulations.
# Run: `make robustness` (about 6 default runs; docs/results/robustness/)
# The choices: the damping time, the cohesive range delta_cohesion and the indenter, each
# against the model (the default sweep: 40 x 40 discs, both sweeps, 3 seeds, the default protocol). The
# analysis-only readings (edge criterion, boundary rows, node stress) need no simulation: every
# run writes them to results/claims_matrix.md. Writes results/study/robustness_claims.md (.csv).
sweeps:
  disorder: {D_size: [0.0, 0.005, 0.01, 0.05, 0.1, 0.2, 0.5, 1.0], D_cohesion: [0.0]}
  cohesion: {D_size: [0.05, 0.1, 1.0], D_cohesion: [0.0, 0.01, 0.1, 1.0]}
seeds: [1, 2, 3]
study: {name: robustness, x: variant}
variants:
  model: {}
  damping_0.1: {protocol: {preset: fast, damping: 0.1}}
  damping_3: {protocol: {preset: fast, damping: 3.0}}
  delta_0.005: {physics: {delta_cohesion: 0.005}}
  delta_0.02: {physics: {delta_cohesion: 0.02}}
  indenter_points: {system: {indenter: points, indenter_spacing: 0.1}}
# its summary: results/docs/robustness/ (`make docs` copies it to docs/results/robustness/), with the
# wall time of the committed run
docs: {summary: robustness, stem: robustness, run_time: docs/results/robustness/run_time.json}
