# The compaction front under a relative drag (protocol.compaction_damping; issue 26, item 2)
# against the default protocol `fast`, by the paired rule of config/benchmark.yaml
# (forcechains.bench.speed: each protocol's paired distances to the reference against the
# reference's round-off twin, rule (a)-(c) there), at the paper's size, 100 x 100 discs, on
# seeds never used before (41-44: choose 41-42, confirm 43-44), D_size 0.1 and 1 x
# D_cohesion 0 and 0.01. The reference is `fast` (its own error against the paper's
# protocol is measured: docs/benchmarks/speed_vs_error, paper_check); its twin the same
# protocol with another neighbour-list skin, i.e. another force summation order. The
# candidate `fast_relative10`: from the end of the unloaded stage until the bottom wall
# carries the load within 1 %, a drag on relative normal velocities of rate 10 at contact
# instead of the damping fix (chosen by a screen at 30 x 30 discs, seeds 51-52, D_size 1,
# with the drag's first form, dpd/tstat; the screen of the committed form, bpm/spring:
# benchmarks/compaction_stage.py, docs/benchmarks/compaction_stage.md).
#   .venv/bin/snakemake --cores 2 --configfile config/compaction_check.yaml --directory runs/compaction_check
system: {sites_per_row: 100, rows: 100}
sweeps:
  compaction: {D_size: [0.1, 1.0], D_cohesion: [0.0, 0.01]}
seeds: [41, 42, 43, 44]
study: {name: compaction_check, x: variant}
benchmark:
  reference: fast
  twin: fast_skin0.6
  choose_seeds: [41, 42]
  confirm_seeds: [43, 44]
variants:
  fast: {protocol: fast}
  fast_skin0.6: {protocol: {preset: fast, skin: 0.6}}
  fast_relative10: {protocol: {preset: fast, compaction_damping: 10.0}}
# A check of a protocol by the benchmark's paired rule: no order reference
order_reference: {D_size: []}
