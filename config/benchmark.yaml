# Speed against error at the production size (50 x 50 discs; NOT RUN YET at this size:
# docs/benchmarks/previous-model/ has the last results, made at 20 x 20 on the previous model
# with the earlier unpaired comparison). Every variant is a protocol run on the same cases
# (same lattice, same seed: 3 D_size x 3 D_cohesion x 6 seeds) and compared with the
# reference, the paper's protocol (`protocol: paper`), case by case (forcechains.speed):
# the paired distance e_k of each case to the reference's same case (|N_F - N_F,ref|,
# |y_indenter - y_ref|, KS distance of the normalized sigma_yy, L2 distance of g(r)), the
# signed difference d_k of N_F and y_indenter, and the round-off floor f_k: the same
# distances of the reference's twin (reference_skin0.6: only the neighbour skin changed,
# i.e. another force summation order, the same Langevin thermostat) to the reference.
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
# seeds 4-6; speed-ups are given over the reference and over paper_viscous (the reference with
# viscous drag), so that no gain is counted that is only a cheaper thermostat. `make benchmark`,
# i.e.
#   .venv/bin/snakemake --cores 2 --configfile config/benchmark.yaml
# writes results/benchmarks/speed_vs_error.csv (per protocol, case group and seed set),
# speed_vs_error_summary.csv / .md (per protocol and seed set: speed-ups, acceptance, the
# choice and its confirmation) and results/figures/speed_vs_error.png. The three protocols at
# the paper's timestep 1e-4 (reference, twin, paper_viscous) take most of its LAMMPS time.
system: {sites_per_row: 50, rows: 50, fraction_A: 0.5}
physics: {K_rep: 1.0e+5, pressure: 4.0, delta_cohesion: 0.01}
protocol: paper
sweeps:
  benchmark: {D_size: [0.05, 0.1, 1.0], D_cohesion: [0.0, 0.01, 1.0]}
seeds: [1, 2, 3, 4, 5, 6]
study: {name: benchmark, x: variant}
benchmark:
  reference: reference
  twin: reference_skin0.6
  viscous_reference: paper_viscous
  choose_seeds: [1, 2, 3]
  confirm_seeds: [4, 5, 6]
variants:
  reference: {}
  # the reference's round-off twin: the same protocol (Langevin) with another neighbour-list
  # skin, i.e. another force summation order
  reference_skin0.6: {protocol: {preset: paper, skin: 0.6}}
  # the reference with viscous drag instead of Langevin (the same drag without random numbers)
  paper_viscous: {protocol: {preset: paper, thermostat: viscous}}
  # candidates: the default protocol (config/config.yaml) and one change of it each
  fast: {protocol: fast}
  fast_dt5e-4: {protocol: {preset: fast, timestep: 5.0e-4}}
  fast_force3e-3: {protocol: {preset: fast, force_tol: 3.0e-3}}
  fast_damp0.3: {protocol: {preset: fast, damping: 0.3}}
