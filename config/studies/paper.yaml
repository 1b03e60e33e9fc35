# The paper's study at its size: 10,000 discs, both sweeps, 5 seeds, under the default protocol.
# Run: `make paper` (in runs/paper/; about 85 minutes on 2 cores)
# 100 x 100 discs, the flat plate, the default protocol (`fast`: dt 1e-3, damping time 1,
# viscous drag, stop on contact forces < 1e-2 P a with both balances within 1e-4). The paper's own protocol is
# `protocol: paper` (dt 1e-4, Langevin at T = 0, KE < 1e-9 per particle): about 10x the steps.
# The cohesion sweep resolves the onset (0.01) and spans the paper's range.
system: {sites_per_row: 100, rows: 100}
sweeps:
  disorder: {D_size: [0.0, 0.005, 0.01, 0.05, 0.1, 0.2, 0.5, 1.0], D_cohesion: [0.0]}
  cohesion: {D_size: [0.05, 0.1, 1.0], D_cohesion: [0.0, 0.01, 0.1, 1.0]}
seeds: [1, 2, 3, 4, 5]
# The amorphous reference on 3 seeds, not 5: from random positions the plate first compacts a
# half-filled slab, 0.6-1.1 M steps per case at 10,000 discs under `fast` (54,600-78,600 steps
# at 20 x 20, 168,800-173,700 at 40 x 40, 299,200 at 60 x 60), 3-5x a lattice case at D_size 1
# and up to `fast`'s budget of 1 M steps (a case beyond it is flagged not converged and left
# out of the order verdict); its seed spread is small beside the distances the order claims
# test (local |psi6| sd 0.013, global 0.04 at 40 x 40).
order_reference: {seeds: [1, 2, 3]}
# the amorphous references compact from a half-filled slab: about 0.6-1.1 M steps at this size
# (extrapolated from 20 x 20 to 60 x 60), past fast's budget of 1 M
protocol: {preset: fast, max_steps: 2000000}
# its summary: results/docs/paper_run/ (`make docs` copies it to docs/results/paper/)
docs: {summary: sweep, stem: paper_run, run_time: docs/results/paper/paper_run_time.json}
