# Speed against error (README "Speed against error"): every variant is a protocol run on the
# same cases (same lattices, same seeds) and compared with the reference, the paper's protocol.
#   .venv/bin/snakemake --cores 2 --configfile config/benchmark.yaml
# writes results/benchmarks/speed_vs_error.csv, speed_vs_error_summary.csv and
# results/figures/speed_vs_error.png (about 25 minutes on 2 cores).
system: {sites_per_row: 20, rows: 20, fraction_A: 0.5}
physics: {K_rep: 1.0e+5, pressure: 4.0, delta_cohesion: 0.01}
protocol: paper
sweeps:
  hard_and_easy: {D_size: [0.05, 0.1, 1.0], D_cohesion: [0.0, 1.0]}
seeds: [1, 2, 3]
study: {name: benchmark, x: variant}
benchmark: {reference: reference}
variants:
  reference: {}
  # the same drag without random numbers (exactly Langevin at T = 0)
  paper_viscous: {protocol: {thermostat: viscous}}
  # timestep and damping time
  dt5e-4_damp0.1: {protocol: {thermostat: viscous, timestep: 5.0e-4}}
  dt5e-4_damp1: {protocol: {thermostat: viscous, timestep: 5.0e-4, damping: 1.0}}
  dt1e-3_damp0.3: {protocol: {thermostat: viscous, timestep: 1.0e-3, damping: 0.3}}
  dt1e-3_damp1: {protocol: {thermostat: viscous, timestep: 1.0e-3, damping: 1.0}}
  dt1e-3_damp3: {protocol: {thermostat: viscous, timestep: 1.0e-3, damping: 3.0}}
  dt2e-3_damp1: {protocol: {thermostat: viscous, timestep: 2.0e-3, damping: 1.0}}
  # stop criterion
  dt1e-3_damp1_ke1e-7: {protocol: {thermostat: viscous, timestep: 1.0e-3, damping: 1.0, ke_threshold: 1.0e-7}}
  dt1e-3_damp1_force1e-2: {protocol: {thermostat: viscous, timestep: 1.0e-3, damping: 1.0, stop: force, force_tol: 1.0e-2}}
  dt1e-3_damp1_velocity1e-5: {protocol: {thermostat: viscous, timestep: 1.0e-3, damping: 1.0, stop: velocity, velocity_tol: 1.0e-5}}
  # energy minimisation, and damped dynamics handing over to it
  fire_dt1e-3: {protocol: {method: fire, timestep: 1.0e-3, fire_tmax: 2.0, force_tol: 1.0e-3}}
  hybrid_dt1e-3_damp1: {protocol: {thermostat: viscous, method: hybrid, timestep: 1.0e-3, damping: 1.0, hybrid_switch: 1.0e-6, force_tol: 1.0e-3}}
  # the reference's round-off twin: the same protocol with another neighbour-list skin,
  # i.e. another force summation order; how far the reference is from itself
  reference_skin0.6: {protocol: {thermostat: viscous, skin: 0.6}}
  # the reference's damping time with larger timesteps and other stop criteria
  dt1e-3_damp0.1: {protocol: {thermostat: viscous, timestep: 1.0e-3}}
  dt1.5e-3_damp0.1: {protocol: {thermostat: viscous, timestep: 1.5e-3}}
  dt1.5e-3_damp0.3: {protocol: {thermostat: viscous, timestep: 1.5e-3, damping: 0.3}}
  dt1e-3_damp0.1_ke1e-7: {protocol: {thermostat: viscous, timestep: 1.0e-3, ke_threshold: 1.0e-7}}
  dt1e-3_damp0.1_force1e-2: {protocol: {thermostat: viscous, timestep: 1.0e-3, stop: force, force_tol: 1.0e-2}}
  dt1e-3_damp0.1_balance1e-3: {protocol: {thermostat: viscous, timestep: 1.0e-3, balance_tol: 1.0e-3}}
  fire_dt1e-3_f1e-5: {protocol: {method: fire, timestep: 1.0e-3, fire_tmax: 2.0, force_tol: 1.0e-5, max_steps: 1000000}}
  hybrid_dt1e-3_damp0.1_f1e-5: {protocol: {thermostat: viscous, method: hybrid, timestep: 1.0e-3, hybrid_switch: 1.0e-6, force_tol: 1.0e-5, max_steps: 1000000}}
  fire_damped_dt1e-3_damp0.1: {protocol: {thermostat: viscous, method: fire_damped, timestep: 1.0e-3, fire_tmax: 2.0, force_tol: 1.0e-2}}
  # neighbour list (same dynamics, other cost)
  dt1e-3_damp1_skin0.1: {protocol: {thermostat: viscous, timestep: 1.0e-3, damping: 1.0, skin: 0.1}}
  dt1e-3_damp1_skin0.6: {protocol: {thermostat: viscous, timestep: 1.0e-3, damping: 1.0, skin: 0.6}}
