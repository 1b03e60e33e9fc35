"""Snakemake adapter: initial packing of one case."""

from forcechains.infra.logs import log_to
from forcechains.model.lattice import make_packing
from forcechains.model.params import Case, System

log = log_to(snakemake.log[0])
p = snakemake.params.packing
case = Case(p["D_size"], 0.0, p["seed"])
make_packing(System(**p["system"]), case, snakemake.output.data, snakemake.output.meta)
log.info("packing for D_size=%s seed=%s written to %s", case.D_size, case.seed, snakemake.output.data)
