# The cohesionless stages (issue 26, item 2): the approach to the stop under a lighter drag
# (protocol.approach_damping) and a staged load (protocol.compaction_load) against the default
# protocol `fast`, by the paired rule of config/benchmark.yaml
# (forcechains.bench.speed: each protocol's paired distances to the reference against the
# reference's round-off twin, rule (a)-(c) there), at the paper's size, 100 x 100 discs, on
# seeds never used before (choose 45-48, confirm 49, 50, 53, 54), D_size 0.1 and 1 without
# cohesion. Cohesionless cases only: a cohesive case has neither stage
# (protocol.cohesionless_stage), its compression is the reference's byte for byte
# (tests/test_protocol_keys.py, tests/test_cohesionless_stages.py), so its errors would be
# zero and would only dilute the pooled rule. The candidates: from the compaction front's arrival (the bottom wall loaded
# within 1 %) to the stop, the damping fix with damping time 2 or 4 instead of 1: the
# approach's slowest mode at D_size 1 decays at 0.012-0.022 per time unit under the paper's
# drag (overdamped: rate w^2 tau, w ~ 0.13), the underdamped ones at 1 / (2 tau)
# (docs/benchmarks/approach_stage.md; the same logs show the approach is creep, not one mode:
# its residual rebounds up to 554x). The staged load: 4 P L_x until the bottom wall carries
# it, then P L_x: the front, drag-limited, crosses the packing 4x sooner; chosen by the screen
# at 30 x 30 discs, seeds 61-63 (docs/benchmarks/staged_load.md), which also showed that a
# cohesive packing keeps the denser state (its plate 0.14 d lower), hence cohesionless only.
# Verdict (docs/benchmarks/README.md, "The stages of cohesionless cases"): all three rejected.
#   .venv/bin/snakemake --cores 2 --configfile config/approach_check.yaml --directory runs/approach_check
system: {sites_per_row: 100, rows: 100}
sweeps:
  approach: {D_size: [0.1, 1.0], D_cohesion: [0.0]}
# 8 seeds: on 2 seeds per set (4 cases) the floor's own spread kept even the reference, with
# zero error, from rule (b) (a first run of this check, seeds 45-48)
seeds: [45, 46, 47, 48, 49, 50, 53, 54]
study: {name: approach_check, x: variant}
benchmark:
  reference: fast
  twin: fast_skin0.6
  choose_seeds: [45, 46, 47, 48]
  confirm_seeds: [49, 50, 53, 54]
variants:
  fast: {protocol: fast}
  fast_skin0.6: {protocol: {preset: fast, skin: 0.6}}
  fast_approach2: {protocol: {preset: fast, approach_damping: 2.0}}
  fast_approach4: {protocol: {preset: fast, approach_damping: 4.0}}
  fast_load4: {protocol: {preset: fast, compaction_load: 4.0}}
# A check of a protocol by the benchmark's paired rule: no order reference
order_reference: {D_size: []}
