# Speed against error at 50 x 50 discs: every candidate protocol paired with the paper's, case by case.
# Run: `make benchmark` (docs/benchmarks/speed_vs_error/)
# Every variant is a protocol
# run on the same cases (same lattice, same seed: 3 D_size x 3 D_cohesion x 6 seeds) and
# compared with the reference, the paper's protocol, case by case (forcechains.bench.speed): the
# paired distance e_k of each case to the reference's same case (|N_F - N_F,ref|,
# |y_indenter - y_ref|, KS distance of the normalized sigma_yy, L2 distance of g(r)), the
# signed difference d_k of N_F and y_indenter, and the round-off floor f_k: the same
# distances of the reference's twin (only the neighbour skin changed, i.e. another force
# summation order) to the reference.
#
# The reference runs with viscous drag: the paper's Langevin thermostat at T = 0 is the same
# drag m/damping without random numbers, and the two give bit-identical trajectories
# (atoms.dump and pairs.dump equal byte for byte on the 4 of 4 cases run both ways at 50 x 50,
# D_size 1; docs/benchmarks/archive/thermostat_identity.md), Langevin taking 1.1-1.9x the seconds. So the seconds
# speed-ups below count no gain that is only a cheaper thermostat, and the Langevin-based
# speed-ups are docs/benchmarks/cost_growth.md's.
#
# Acceptance rule: a protocol is accepted on a set of seeds when (a) every one of its cases
# on those seeds converged, and (b) for every observable m, over all cases of all groups on
# those seeds, the one-sided 95 % upper confidence bound (Student t) of mean_k (e_k - f_k) is
# at most 0.5 x mean_k f_k -- its errors are at most 1.5 x the round-off floor at 95 %
# confidence -- and (c) for N_F and y_indenter, no group shows a systematic shift beyond its
# floor: no group whose 95 % t-interval of mean d_k lies entirely outside [-floor, +floor].
#
# The protocol is chosen on seeds 1-3 (the cheapest in LAMMPS steps x particles among the
# accepted ones, the reference and its twin excepted) and confirmed, or not, on the held-out
# seeds 4-6. It writes results/benchmarks/speed_vs_error.csv (per protocol, case group and seed set),
# speed_vs_error_summary.csv / .md (per protocol and seed set: speed-ups, acceptance, the
# choice and its confirmation) and results/figures/speed_vs_error.png. The reference and its
# twin at the paper's timestep 1e-4 take most of its LAMMPS time.
system: {sites_per_row: 50, rows: 50}
protocol: paper
sweeps:
  benchmark: {D_size: [0.05, 0.1, 1.0], D_cohesion: [0.0, 0.01, 1.0]}
seeds: [1, 2, 3, 4, 5, 6]
study: {name: benchmark, x: variant}
benchmark:
  reference: reference
  twin: reference_skin0.6
  choose_seeds: [1, 2, 3]
  confirm_seeds: [4, 5, 6]
variants:
  # the paper's protocol with its Langevin drag at T = 0 written as viscous drag (bit-identical)
  reference: {protocol: {preset: paper, thermostat: viscous}}
  # the reference's round-off twin: the same protocol with another neighbour-list skin,
  # i.e. another force summation order
  reference_skin0.6: {protocol: {preset: paper, thermostat: viscous, skin: 0.6}}
  # candidates: the default protocol (config/config.yaml), a half step, a looser force stop
  fast: {protocol: fast}
  fast_dt5e-4: {protocol: {preset: fast, timestep: 5.0e-4}}
  fast_force3e-2: {protocol: {preset: fast, force_tol: 3.0e-2}}
# The benchmark times protocols on its cases: no order reference
order_reference: {D_size: []}
