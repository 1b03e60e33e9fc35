"""Snakemake adapter: force chains of one case."""

from forcechains.pipeline import chains, log_to

log = log_to(snakemake.log[0])
summary = chains(
    snakemake.input.state,
    snakemake.output.chains,
    snakemake.output.graph,
    min_size=snakemake.params.min_size,
    tie_tol=snakemake.params.tie_tol,
)
log.info("N_F = %.4f in %d chains", summary["N_F"], summary["n_chains"])
