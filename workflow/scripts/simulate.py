"""Snakemake adapter: the initial packing and the LAMMPS compression of one case."""

from forcechains.config.build import from_simulate_params
from forcechains.infra.logs import log_to
from forcechains.model.lattice import make_packing
from forcechains.model.protocol import Execution
from forcechains.simulate.engine import SimulationError
from forcechains.simulate.pair_plugin import library
from forcechains.simulate.runner import simulate

log = log_to(snakemake.log.log)
system, physics, protocol, case = from_simulate_params(snakemake.params.sim)
make_packing(system, case, snakemake.output.data, snakemake.output.meta)
log.info("packing for D_size=%s seed=%s written to %s", case.D_size, case.seed, snakemake.output.data)
# the plugin's input is there only for a cohesive case under protocol.pair_style plugin
pair_library = library(snakemake.input.plugin) if snakemake.input.plugin else None
if snakemake.input.plugin and pair_library is None:
    log.warning("no pair style plugin was built (no C++ compiler): the law runs as the hybrid/overlay")
execution = Execution(tasks=snakemake.resources.tasks, omp_threads=snakemake.resources.omp_threads)
try:
    run = simulate(
        system,
        physics,
        protocol,
        case,
        snakemake.output.data,
        atoms_dump=snakemake.output.atoms,
        pairs_dump=snakemake.output.pairs,
        run_file=snakemake.output.run,
        input_file=snakemake.output.lmp,
        log_file=snakemake.log.lammps,
        execution=execution,
        checkpoint_dir=snakemake.params.checkpoints,
        on_failure="record",
        lattice_shortcut=True,  # the perfect lattice: equilibrium by symmetry, no dynamics
        pair_library=pair_library,
    )
except SimulationError as err:
    log.error("%s", err)
    raise
if run.failed:
    log.error("%s failed and is recorded as failed: %s", case.name, run.reason)
log.info(
    "%s: %d steps, %.1f s, converged criterion=%s, lattice short-circuit=%s, pair style %s",
    case.name,
    run.steps,
    run.wall_seconds,
    run.done,
    run.shortcut,
    run.lammps_pair_style,
)
if not run.done:
    log.warning("%s did not reach equilibrium in %d steps: flagged not converged", case.name, run.steps)
