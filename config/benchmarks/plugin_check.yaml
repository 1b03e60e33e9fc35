# The cohesive law as the one-pass plugin pair style against the hybrid/overlay, by the paired rule at 100 x 100 discs.
# Run: `make plugin-check` (Snakemake in runs/plugin_check; its tables copied to docs/benchmarks/plugin_check/)
# The candidate is protocol.pair_style plugin; the reference and its round-off twin (skin 0.6)
# run the hybrid/overlay of harmonic/cut terms. The paired rule is config/benchmarks/benchmark.yaml's
# (forcechains.bench.speed, rule (a)-(c) there), on seeds never used before (51-54), with and
# without cohesion, at the paper's disorder D_size 1 (2 groups x 4 seeds, as paper_check's 2 x 2 design
# doubled). Only the summation order of the pair forces differs, so the plugin must
# land inside the round-off floor.
system: {sites_per_row: 100, rows: 100}
protocol: fast
sweeps:
  plugin: {D_size: [1.0], D_cohesion: [0.0, 0.1]}
seeds: [51, 52, 53, 54]
study: {name: plugin_check, x: variant}
benchmark:
  reference: reference
  twin: reference_skin0.6
  choose_seeds: [51, 52]
  confirm_seeds: [53, 54]
variants:
  reference: {protocol: {preset: fast, pair_style: hybrid}}
  reference_skin0.6: {protocol: {preset: fast, pair_style: hybrid, skin: 0.6}}
  plugin: {protocol: {preset: fast, pair_style: plugin}}
# A check of the pair style by the benchmark's paired rule: no order reference
order_reference: {D_size: []}
