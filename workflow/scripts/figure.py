"""Snakemake adapter: one figure of the paper (the ``figure`` wildcard) from its inputs."""

from forcechains.infra.logs import log_to
from forcechains.steps import make_figure

log = log_to(snakemake.log[0])
name = snakemake.wildcards.figure
inputs = {k: list(v) if isinstance(v, list) else [v] for k, v in snakemake.input.items()}
paths = make_figure(name, inputs, snakemake.output.png, dict(snakemake.params.settings))
log.info("%s written: %s", name, ", ".join(map(str, paths)))
