"""Snakemake adapter: build the pair style plugin (or record that no compiler was found)."""

from forcechains.infra.logs import log_to
from forcechains.simulate.pair_plugin import build

log = log_to(snakemake.log[0])
made = build(snakemake.output.plugin)
if made.library is None:
    log.warning("no pair style plugin (%s): cohesive cases run the hybrid/overlay", made.reason)
else:
    log.info("built %s for LAMMPS %s: %s", made.library, made.lammps_version, " ".join(made.command))
