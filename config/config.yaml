# The default sweep: both of the paper's sweeps at 40 x 40 discs on 3 seeds, with the amorphous
# order reference.
# Run: `make run`
# Edit it to make a new sweep; `protocol: paper` selects the paper's own protocol.
system: {sites_per_row: 40, rows: 40, fraction_A: 0.5, indenter: plate}
physics: {K_rep: 1.0e5, pressure: 4.0, delta_cohesion: 0.01}
# The "fast" preset (forcechains.model.presets): the reference's damping time 1 (the authors'),
# a step 10x the paper's, viscous drag (Langevin at T = 0 without random numbers) and the
# stop on contact forces, < 1e-2 P a with both balances within 1e-4 (docs/model.md).
# `protocol: paper` selects the paper's own; `protocol: {preset: fast, timestep: 5.0e-4}`
# overrides one setting of a preset.
protocol: fast
analysis: {edge_mean: magnitude}   # |F| > mean |F| (the paper's "magnitude"); or signed, repulsive
sweeps:
  disorder: {D_size: [0.0, 0.005, 0.01, 0.05, 0.1, 0.2, 0.5, 1.0], D_cohesion: [0.0]}
  # 0.01 resolves the onset: at delta 0.01 the strongest bond pulls with
  # 125 D_cohesion P a, i.e. 1.25 P a at 0.01: where cohesion starts to matter
  cohesion: {D_size: [0.05, 0.1, 1.0], D_cohesion: [0.0, 0.01, 0.1, 1.0]}
seeds: [1, 2, 3]
# The disorder reference of the order claims (docs/model.md, "Packing order"): amorphous packings
# of the same grains, box, load and protocol from random non-overlapping positions, at D_size 1,
# one per seed (absent seeds: the sweep's), under results/reference/cases/; [] turns it off.
order_reference: {D_size: [1.0]}
