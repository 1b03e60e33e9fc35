# A sweep named neither disorder nor cohesion, for the integration test of the figure table:
# one sweep, two cases, D_size varied at D_cohesion 0 (the sweep of config/tail.yaml, which
# measured the retired execution.wide_tail; 36508d1 holds it).
system: {sites_per_row: 100, rows: 100}
sweeps:
  tail: {D_size: [0.1, 1.0], D_cohesion: [0.0]}
seeds: [1]
order_reference: {D_size: []}
