# Speed against error: a config with `benchmark: {reference: <variant>}` compares every
# variant (a protocol) with the reference on the same cases (config/benchmark.yaml).


def benchmark_case_files(kind):
    """One per-case file of every variant's every case."""
    return [
        f"results/{v}cases/{c.name}/{kind}"
        for v in VARIANTS
        if v
        for c in fcc.cases(VARIANTS[v])
    ]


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
        variants={v.split("/")[1]: f"results/{v}cases" for v in VARIANTS if v},
        cases=[[c.D_size, c.D_cohesion, c.seed] for c in CASES],
        reference=config.get("benchmark", {}).get("reference", ""),
    script:
        "../scripts/speed_vs_error.py"
