rule rdf:
    """Radial distribution function of grain centres (2D, periodic in x)."""
    input:
        state=f"{CASE_DIR}/state.nc",
    output:
        rdf=f"{CASE_DIR}/rdf.nc",
    log:
        f"logs/rdf/{CASE_LOG}.log",
    conda:
        "../envs/analysis.yaml"
    params:
        code=code_fingerprint("rdf"),
        analysis=rdf_analysis,
    script:
        "../scripts/rdf.py"
