"""Snakemake adapter: one figure (the rule's name) from its inputs."""

from forcechains.logs import log_to
from forcechains.steps import make_figure

log = log_to(snakemake.log[0])
inputs = {k: list(v) if isinstance(v, list) else [v] for k, v in snakemake.input.items()}
paths = make_figure(snakemake.rule, inputs, snakemake.output.png, dict(snakemake.params.items()))
log.info("%s written: %s", snakemake.rule, ", ".join(map(str, paths)))
