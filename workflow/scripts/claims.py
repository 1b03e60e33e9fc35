"""Snakemake adapter: check the paper's claims against the dataset."""

from forcechains.infra.logs import log_to
from forcechains.steps import write_claims

log = log_to(snakemake.log[0])
a = snakemake.params.analysis
for c in write_claims(snakemake.input.dataset, snakemake.output.claims, a["claim_alpha"], a["claim_margin"]):
    log.info("%s: %s (%s)", c.name, c.verdict, c.numbers)
