"""Snakemake adapter: g(r) of one case."""

from forcechains.infra.logs import log_to
from forcechains.steps import radial_distribution

log = log_to(snakemake.log[0])
radial_distribution(
    snakemake.input.state,
    snakemake.output.rdf,
    r_max=snakemake.params.analysis["rdf_r_max"],
    dr=snakemake.params.analysis["rdf_dr"],
)
log.info("g(r) written to %s", snakemake.output.rdf)
