rule aggregate:
    """Every case into one xarray dataset (netCDF4), NaN where a grid point was not run."""
    input:
        states=case_files("state.nc"),
        chains=case_files("chains.json"),
        rdfs=case_files("rdf.nc"),
    output:
        dataset="results/forcechains.nc",
    log:
        "logs/aggregate.log",
    conda:
        "../envs/analysis.yaml"
    params:
        config_hash=fcc.config_hash(config),
    script:
        "../scripts/aggregate.py"
