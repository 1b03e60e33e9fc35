"""Snakemake adapter: force chains of one case."""

from forcechains.infra.logs import log_to
from forcechains.steps import chains

log = log_to(snakemake.log[0])
summary = chains(
    snakemake.input.state,
    snakemake.output.chains,
    snakemake.output.graph,
    min_size=snakemake.params.analysis["min_chain_size"],
    tie_tol=snakemake.params.analysis["tie_tol"],
    edge_mean=snakemake.params.analysis["edge_mean"],
)
log.info("N_F = %.4f in %d chains", summary["N_F"], summary["n_chains"])
