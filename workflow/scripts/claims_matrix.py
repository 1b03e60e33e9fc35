"""Snakemake adapter: the claims under every analysis-only reading."""

from pathlib import Path

from forcechains.infra.logs import log_to
from forcechains.study.matrix import write

log = log_to(snakemake.log[0])
a = snakemake.params.analysis
table = write(
    Path(snakemake.input.dataset),
    Path(snakemake.output.md).with_suffix(""),
    alpha=a["claim_alpha"],
    margin=a["claim_margin"],
)
log.info("%d claim x reading verdicts written to %s", len(table), snakemake.output.md)
