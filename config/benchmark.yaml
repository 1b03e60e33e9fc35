# Speed against error (docs/benchmarks/previous-model/ has its last results, made on the
# previous model): every variant is a protocol run on the
# same cases (same lattices, same seeds) and compared with the reference, the paper's protocol
# (`protocol: paper`: since the model revision its damping time is 1, the authors'; the
# variants named damp0.1 set the earlier reference's 0.1 explicitly). `make benchmark`, i.e.
#   .venv/bin/snakemake --cores 2 --configfile config/benchmark.yaml
# writes results/benchmarks/speed_vs_error.csv (per protocol and case group),
# speed_vs_error_summary.csv / .md (per protocol) and results/figures/speed_vs_error.png
# (about 40 minutes on 2 cores; the reference alone is 60 % of the LAMMPS time).
system: {sites_per_row: 20, rows: 20, fraction_A: 0.5}
physics: {K_rep: 1.0e+5, pressure: 4.0, delta_cohesion: 0.01}
protocol: paper
sweeps:
  hard_and_easy: {D_size: [0.05, 0.1, 1.0], D_cohesion: [0.0, 1.0]}
seeds: [1, 2, 3]
study: {name: benchmark, x: variant}
benchmark: {reference: reference, twin: reference_skin0.6}
variants:
  reference: {}
  # the reference's round-off twin: the same protocol with another neighbour-list skin, i.e.
  # another force summation order (and viscous drag, the same drag bit for bit)
  reference_skin0.6: {protocol: {thermostat: viscous, skin: 0.6}}
  # the same drag without random numbers (exactly Langevin at T = 0)
  paper_viscous: {protocol: {thermostat: viscous}}
  # timestep at the reference's damping time
  dt5e-4_damp0.1: {protocol: {thermostat: viscous, timestep: 5.0e-4, damping: 0.1}}
  dt1e-3_damp0.1: {protocol: {thermostat: viscous, timestep: 1.0e-3, damping: 0.1}}
  dt1.5e-3_damp0.1: {protocol: {thermostat: viscous, timestep: 1.5e-3, damping: 0.1}}
  # damping time
  dt1e-3_damp0.3: {protocol: {thermostat: viscous, timestep: 1.0e-3, damping: 0.3}}
  dt1.5e-3_damp0.3: {protocol: {thermostat: viscous, timestep: 1.5e-3, damping: 0.3}}
  dt5e-4_damp1: {protocol: {thermostat: viscous, timestep: 5.0e-4, damping: 1.0}}
  dt1e-3_damp1: {protocol: {thermostat: viscous, timestep: 1.0e-3, damping: 1.0}}
  dt1e-3_damp3: {protocol: {thermostat: viscous, timestep: 1.0e-3, damping: 3.0}}
  # stop criterion (always with both force balances within balance_tol)
  dt1.5e-3_damp0.1_ke1e-7: {protocol: {thermostat: viscous, timestep: 1.5e-3, ke_threshold: 1.0e-7, damping: 0.1}}
  dt1.5e-3_damp0.1_force1e-2: {protocol: {thermostat: viscous, timestep: 1.5e-3, stop: force, force_tol: 1.0e-2, damping: 0.1}}
  dt1.5e-3_damp0.1_velocity1e-5: {protocol: {thermostat: viscous, timestep: 1.5e-3, stop: velocity, velocity_tol: 1.0e-5, damping: 0.1}}
  dt1.5e-3_damp0.1_balance1e-3: {protocol: {thermostat: viscous, timestep: 1.5e-3, balance_tol: 1.0e-3, damping: 0.1}}
  # energy minimisation, damped dynamics handing over to it, and FIRE handing over to damping
  fire_dt1e-3: {protocol: {method: fire, timestep: 1.0e-3, fire_tmax: 2.0, force_tol: 1.0e-5, max_steps: 500000}}
  hybrid_dt1e-3_damp0.1: {protocol: {thermostat: viscous, method: hybrid, timestep: 1.0e-3, hybrid_switch: 1.0e-6, force_tol: 1.0e-5, max_steps: 500000, damping: 0.1}}
  fire_damped_dt1.5e-3_damp0.1: {protocol: {thermostat: viscous, method: fire_damped, timestep: 1.5e-3, fire_tmax: 2.0, force_tol: 1.0e-2, damping: 0.1}}
  # neighbour list (same dynamics, other cost)
  dt1.5e-3_damp0.1_skin0.1: {protocol: {thermostat: viscous, timestep: 1.5e-3, skin: 0.1, damping: 0.1}}
  dt1.5e-3_damp0.1_skin0.6: {protocol: {thermostat: viscous, timestep: 1.5e-3, skin: 0.6, damping: 0.1}}
