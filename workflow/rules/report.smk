rule claims:
    """Which of the paper's qualitative claims hold in this run, with the seed spread."""
    input:
        dataset="results/forcechains.nc",
    output:
        claims=report(
            "results/claims.md", caption="../report/claims.rst", category="Claims"
        ),
    log:
        "logs/claims.log",
    conda:
        "../envs/analysis.yaml"
    script:
        "../scripts/claims.py"
