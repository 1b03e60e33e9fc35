"""Snakemake adapter: dumps → state.nc."""

from forcechains.infra.logs import log_to
from forcechains.steps import extract

log = log_to(snakemake.log[0])
i = snakemake.input
ds = extract(
    i.atoms,
    i.pairs,
    i.run,
    i.meta,
    snakemake.output.state,
    dict(snakemake.params.attrs),
    stress_tol=snakemake.params.analysis["stress_tol"],
)
log.info(
    "%s: %d grains, %d pairs, converged=%d",
    snakemake.output.state,
    ds.sizes["particle"],
    ds.sizes["pair"],
    ds.attrs["converged"],
)
