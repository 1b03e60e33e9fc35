# Speed against error: a config with `benchmark: {reference: <variant>, twin: <variant>}`
# compares every variant (a protocol) with the reference case by case, against the twin's
# round-off floor, on the choose and the confirm seeds (config/benchmarks/benchmark.yaml).


rule speed_vs_error:
    """Paired errors against the reference, round-off floors, acceptance, the chosen
    protocol and its confirmation, costs: CSV tables, Markdown summary, Pareto figure.
    """
    input:
        states=benchmark_case_files("state.nc"),
        chains=benchmark_case_files("chains.json"),
        rdfs=benchmark_case_files("rdf.nc"),
        packings=benchmark_case_files("packing.json"),
        runs=benchmark_case_files("run.json"),
    output:
        **BENCHMARK_FILES,
        png=report(
            layout.figure("speed_vs_error"),
            caption="../report/speed_vs_error.rst",
            category="Benchmarks",
        ),
        pdf=layout.figure("speed_vs_error", "pdf"),
    log:
        "logs/speed_vs_error.log",
    conda:
        "../envs/analysis.yaml"
    params:
        variants=BENCHMARK_CASE_DIRS,
        cases=[[c.D_size, c.D_cohesion, c.seed] for c in CASES],
        reference=config["benchmark"]["reference"],
        twin=config["benchmark"]["twin"],
        viscous_reference=config["benchmark"].get("viscous_reference"),
        seed_sets=fcv.benchmark_seed_sets(config),
    script:
        "../scripts/speed_vs_error.py"
