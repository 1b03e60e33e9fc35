"""Snakemake adapter: the sweep figures."""

import xarray as xr

from forcechains import figures
from forcechains.pipeline import log_to

log = log_to(snakemake.log[0])
p = snakemake.params
out = dict(zip(p.stems, [snakemake.output.figures[2 * k] for k in range(len(p.stems))], strict=True))
with xr.open_dataset(snakemake.input.dataset) as ds:
    ds = ds.load()
figures.save(figures.nf_vs_disorder(ds), out["fig4_1_nf_vs_disorder"].removesuffix(".png"))
rdf_sizes = [d for d in p.disorder_sizes if d in (0.0, 0.005, 0.01, 0.05, 0.1, 1.0)] or p.disorder_sizes
figures.save(figures.rdf_panels(ds, rdf_sizes), out["fig4_2_rdf"].removesuffix(".png"))
figures.save(figures.nf_vs_cohesion(ds, p.cohesion_sizes), out["fig4_3_nf_vs_cohesion"].removesuffix(".png"))
log.info("figures written: %s", ", ".join(snakemake.output.figures))
