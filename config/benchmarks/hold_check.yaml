# The stop that holds over a damping time against the snapshot stop, by the paired rule at 30 x 30 discs.
# Run: `make hold-check` (in runs/hold_check/; docs/benchmarks/hold_check/)
# The held stop is the model's (docs/model.md, "Loading"). The comparison uses the paired
# rule of config/benchmarks/benchmark.yaml (forcechains.bench.speed: each protocol's paired
# distances to the reference against the reference's round-off twin, rule (a)-(c) there), at
# 30 x 30 discs on seeds never used before (11-14), D_size 0.1 and 1 x D_cohesion 0 and 0.01.
# The reference is the paper's protocol (dt 1e-4; its Langevin drag written as viscous drag,
# bit-identical) with the unloaded stage and the held stop, as every protocol here: a
# reference that stopped on a snapshot would carry the error this compares. `fast` is the
# default protocol; `fast_snapshot` the same with the first check that meets the criterion
# stopping the run (hold 0).
system: {sites_per_row: 30, rows: 30}
protocol: paper
sweeps:
  hold: {D_size: [0.1, 1.0], D_cohesion: [0.0, 0.01]}
seeds: [11, 12, 13, 14]
study: {name: hold_check, x: variant}
benchmark:
  reference: reference
  twin: reference_skin0.6
  choose_seeds: [11, 12]
  confirm_seeds: [13, 14]
variants:
  reference: {protocol: {preset: paper, thermostat: viscous}}
  reference_skin0.6: {protocol: {preset: paper, thermostat: viscous, skin: 0.6}}
  fast: {protocol: fast}
  fast_snapshot: {protocol: {preset: fast, hold: 0.0}}
# A check of the stop by the benchmark's paired rule: no order reference
order_reference: {D_size: []}
