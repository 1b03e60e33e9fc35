# The paper's unloaded stage and the stop that holds, each paired against the model on the default sweep.
# Run: `make stages` (docs/results/stages/)
# The paper's unloaded stage and the stop that holds (docs/model.md, "Loading"), each against
# the model on the default sweep's lattices and seeds (40 x 40 discs, both sweeps, 3 seeds):
# the model (unloaded stage, stop held over one damping time), the load at t = 0 with the held
# stop, and the load at t = 0 with the snapshot stop (the model as it was before both; its
# dataset equals that run's, checked with `forcechains same dataset`).
study: {name: stages, x: variant}
variants:
  model: {}
  load_at_t0: {protocol: {preset: fast, settle: false}}
  snapshot_stop: {protocol: {preset: fast, settle: false, hold: 0.0}}
# The stage's and the stop's effect on the default sweep: no order reference
order_reference: {D_size: []}
# its summary: results/docs/stages/ (`snakemake ... docs`; `make stages` copies it to docs/results/stages/)
docs: {summary: stages, stem: stages}
