rule extract:
    """Dumps → results/cases/<case>/state.nc (the per-case data contract)."""
    input:
        atoms=f"{CASE_DIR}/atoms.dump",
        pairs=f"{CASE_DIR}/pairs.dump",
        run=f"{CASE_DIR}/run.json",
        meta=f"{CASE_DIR}/packing.json",
    output:
        state=f"{CASE_DIR}/state.nc",
    log:
        f"logs/extract/{CASE_LOG}.log",
    conda:
        "../envs/analysis.yaml"
    params:
        code=code_fingerprint("extract"),
        attrs=case_attrs,
        analysis=extract_analysis,
    script:
        "../scripts/extract.py"
