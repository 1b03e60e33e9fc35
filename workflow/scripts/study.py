"""Snakemake adapter: combine a study's variants and draw the study figure."""

from forcechains.analyse.state import atomic_write_netcdf
from forcechains.infra.logs import log_to
from forcechains.study import dataset_figures, figures
from forcechains.study.dataset import combine_variants

log = log_to(snakemake.log[0])
p = snakemake.params
ds = combine_variants(snakemake.input.datasets, p.names, p.n_grains, dict(p.axis))
atomic_write_netcdf(ds, snakemake.output.dataset)
figures.save(dataset_figures.study(ds, p.x, p.title), snakemake.output.png.removesuffix(".png"))
log.info("study %s: %d variants", p.title, ds.sizes["variant"])
