# The default protocol against the paper's at the paper's size, 100 x 100 discs, by the same paired rule.
# Run: `make paper-check` (in runs/paper_check/; docs/benchmarks/paper_check/)
# The paired comparison of config/benchmarks/benchmark.yaml (forcechains.bench.speed, the same acceptance rule,
# the reference's round-off twin as the floor) on 2 groups x 2 seeds, D_size 0.1 (near the
# lattice) and 1 (the creeping packings, where the two protocols' stops differ most), both
# cohesionless. A check, not a choice: the protocol was chosen at 50 x 50 (config/benchmarks/benchmark.yaml);
# the summary's "chosen" column only says which candidate is accepted here.
# It writes runs/paper_check/results/benchmarks/speed_vs_error*.{csv,md}; the reference at
# D_size 1 takes millions of steps at this size, most of the run's LAMMPS time.
system: {sites_per_row: 100, rows: 100}
protocol: paper
sweeps:
  check: {D_size: [0.1, 1.0], D_cohesion: [0.0]}
seeds: [1, 2]
study: {name: paper_check, x: variant}
benchmark:
  reference: reference
  twin: reference_skin0.6
  choose_seeds: [1, 2]
variants:
  # the paper's protocol, its Langevin drag at T = 0 written as viscous drag (bit-identical:
  # docs/benchmarks/archive/thermostat_identity.md)
  reference: {protocol: {preset: paper, thermostat: viscous}}
  reference_skin0.6: {protocol: {preset: paper, thermostat: viscous, skin: 0.6}}
  # the default protocol (config/config.yaml)
  fast: {protocol: fast}
# A check of the protocol on its cases: no order reference
order_reference: {D_size: []}
