rule chains:
    """Force-chain network (networkx) → N_F, chains, and the graph."""
    input:
        state=f"{CASE_DIR}/state.nc",
    output:
        chains=f"{CASE_DIR}/chains.json",
        graph=f"{CASE_DIR}/chains.graphml",
    params:
        min_size=config["analysis"]["min_chain_size"],
        tie_tol=config["analysis"]["tie_tol"],
    log:
        f"logs/chains/{CASE_LOG}.log",
    script:
        "../scripts/chains.py"
