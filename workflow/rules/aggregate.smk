rule aggregate:
    """Every case into one xarray dataset (netCDF4), NaN where a grid point was not run."""
    input:
        states=case_files("state.nc"),
        chains=case_files("chains.json"),
        rdfs=case_files("rdf.nc"),
    output:
        dataset="results/forcechains.nc",
    params:
        config_hash=fcc.config_hash(config),
    log:
        "logs/aggregate.log",
    script:
        "../scripts/aggregate.py"
