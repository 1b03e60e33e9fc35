rule chains:
    """Force-chain network (networkx) → N_F, chains, and the graph."""
    input:
        state=f"{CASE_DIR}/state.nc",
    output:
        chains=f"{CASE_DIR}/chains.json",
        graph=f"{CASE_DIR}/chains.graphml",
    log:
        f"logs/chains/{CASE_LOG}.log",
    conda:
        "../envs/analysis.yaml"
    params:
        code=code_fingerprint("chains"),
        analysis=chains_analysis,
    script:
        "../scripts/chains.py"
