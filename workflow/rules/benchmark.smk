# Speed against error: a config with `benchmark: {reference: <variant>}` compares every
# variant (a protocol) with the reference on the same cases (config/benchmark.yaml).


rule speed_vs_error:
    """Errors against the reference, noise floors, costs: CSV tables and Pareto figure."""
    input:
        states=benchmark_case_files("state.nc"),
        chains=benchmark_case_files("chains.json"),
        rdfs=benchmark_case_files("rdf.nc"),
        packings=benchmark_case_files("packing.json"),
    output:
        table="results/benchmarks/speed_vs_error.csv",
        summary="results/benchmarks/speed_vs_error_summary.csv",
        markdown="results/benchmarks/speed_vs_error_summary.md",
        png=report(
            "results/figures/speed_vs_error.png",
            caption="../report/speed_vs_error.rst",
            category="Benchmarks",
        ),
        pdf="results/figures/speed_vs_error.pdf",
    log:
        "logs/speed_vs_error.log",
    conda:
        "../envs/analysis.yaml"
    params:
        variants=BENCHMARK_CASE_DIRS,
        cases=[[c.D_size, c.D_cohesion, c.seed] for c in CASES],
        reference=config.get("benchmark", {}).get("reference", ""),
        twin=config.get("benchmark", {}).get("twin"),
    script:
        "../scripts/speed_vs_error.py"
