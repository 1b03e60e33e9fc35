"""Snakemake adapter: all cases → results/forcechains.nc (with the amorphous reference's
cases as ref_* variables where the sweep has one)."""

import xarray as xr

from forcechains.analyse.state import atomic_write_netcdf
from forcechains.infra.logs import log_to
from forcechains.infra.provenance import project_version
from forcechains.simulate.engine import lammps_version
from forcechains.study.dataset import assemble, attach_reference, load_case

log = log_to(snakemake.log[0])
i = snakemake.input
records = [load_case(s, c, r) for s, c, r in zip(i.states, i.chains, i.rdfs, strict=True)]
axes = dict(snakemake.params.axes)
if axes:  # a record per grid point: its case's, at the point's extra-axis values
    records = [{**records[k], "axes": at} for k, at in axes["points"]]
ds = assemble(
    records,
    axes=axes.get("axes", ()),
    attrs={
        "config_hash": snakemake.params.config_hash,
        "project_version": project_version(),
        "lammps_version": lammps_version(),
    },
)
if "reference" in i.keys():
    with xr.open_dataset(i.reference) as ref:
        ds = attach_reference(ds, ref.load())
    log.info("amorphous reference %s attached", i.reference)
atomic_write_netcdf(ds, snakemake.output.dataset)
log.info("%d cases, %d converged", len(records), int((ds["converged"] == 1).sum()))
