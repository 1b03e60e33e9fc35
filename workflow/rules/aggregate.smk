rule aggregate:
    """Every case of a sweep (or of one variant) into one xarray dataset (netCDF4),
    NaN where a grid point was not run."""
    input:
        unpack(variant_case_files),
    output:
        dataset=layout.dataset("{vdir}"),
    log:
        "logs/{vdir}aggregate.log",
    conda:
        "../envs/analysis.yaml"
    params:
        config_hash=variant_hash,
        axes=variant_axes,
    script:
        "../scripts/aggregate.py"
