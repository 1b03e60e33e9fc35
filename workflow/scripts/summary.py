"""Snakemake adapter: one summary of docs/results from the files the docs rule names."""

from forcechains.infra.logs import log_to
from forcechains.study.summary import write

log = log_to(snakemake.log[0])
p = snakemake.params
inputs = {k: v for k, v in snakemake.input.items()}
outputs = {k: v for k, v in snakemake.output.items()}
write(p.kind, inputs, outputs, stem=p.stem, name=p.name)
log.info("%s summary %s: %d files written", p.kind, p.stem, len(snakemake.output))
