# A sweep whose wall time on 2 cores is set by its longest case: one creeping 100 x 100
# packing (D_size 1) beside a short one (D_size 0.1), under the default protocol. What
# execution.wide_tail (off by default) is for: with it the model (forcechains.bench.cost.wide_tail)
# runs both cases on both cores, one after the other, instead of one case per core. Measured by
#   .venv/bin/python benchmarks/start_order.py --configfile config/tail.yaml --setting wide_tail \
#       --rounds 2 --out docs/benchmarks/wide_tail.md
system: {sites_per_row: 100, rows: 100}
sweeps:
  tail: {D_size: [0.1, 1.0], D_cohesion: [0.0]}
seeds: [1]
# Measures the wall time of these two cases: no order reference
order_reference: {D_size: []}
