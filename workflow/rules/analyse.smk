# One case's analysis in one job: the dumps -> state.nc (the per-case data contract), then its
# force chains and g(r). As three jobs each cost ~0.5 s CPU of Snakemake and Python start-up
# (108 fewer jobs saved 55 s of the default run), against 0.26 s of work for all three steps
# of a case at 40 x 40 (docs/benchmarks/job_share.md); so an analysis edit re-runs this one job
# per case, never LAMMPS.


rule analyse:
    """Dumps → state.nc; force-chain network (networkx) → N_F, chains and the graph; g(r)."""
    input:
        atoms=f"{CASE_DIR}/atoms.dump",
        pairs=f"{CASE_DIR}/pairs.dump",
        run=f"{CASE_DIR}/run.json",
        meta=f"{CASE_DIR}/packing.json",
    output:
        state=f"{CASE_DIR}/state.nc",
        chains=f"{CASE_DIR}/chains.json",
        graph=f"{CASE_DIR}/chains.graphml",
        rdf=f"{CASE_DIR}/rdf.nc",
    log:
        f"logs/analyse/{CASE_LOG}.log",
    conda:
        "../envs/analysis.yaml"
    params:
        code=code_fingerprint("analyse"),
        attrs=case_attrs,
        analysis=analyse_analysis,
    script:
        "../scripts/analyse.py"
