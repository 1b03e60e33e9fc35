"""Snakemake adapter: combine a study's variants and draw the study figure."""

from forcechains import figures
from forcechains.dataset import combine_variants
from forcechains.logs import log_to
from forcechains.state import atomic_write_netcdf

log = log_to(snakemake.log[0])
p = snakemake.params
ds = combine_variants(snakemake.input.datasets, p.names, p.n_grains)
atomic_write_netcdf(ds, snakemake.output.dataset)
figures.save(figures.study(ds, p.x, p.title), snakemake.output.png.removesuffix(".png"))
log.info("study %s: %d variants", p.title, ds.sizes["variant"])
