"""Snakemake adapter: one case's analysis (dumps → state.nc → force chains, g(r))."""

from forcechains.infra.logs import log_to
from forcechains.steps import analyse

log = log_to(snakemake.log[0])
i, o, a = snakemake.input, snakemake.output, snakemake.params.analysis
ds, summary = analyse(
    i.atoms,
    i.pairs,
    i.run,
    i.meta,
    o.state,
    o.chains,
    o.graph,
    o.rdf,
    dict(snakemake.params.attrs),
    stress_tol=a["stress_tol"],
    min_size=a["min_chain_size"],
    tie_tol=a["tie_tol"],
    edge_mean=a["edge_mean"],
    peters_tolerance=a["peters_tolerance"],
    peters_min_length=a["peters_min_length"],
    r_max=a["rdf_r_max"],
    dr=a["rdf_dr"],
)
log.info(
    "%s: %d grains, %d pairs, converged=%d; N_F = %.4f in %d chains; g(r) in %s",
    o.state,
    ds.sizes["particle"],
    ds.sizes["pair"],
    ds.attrs["converged"],
    summary["N_F"],
    summary["n_chains"],
    o.rdf,
)
