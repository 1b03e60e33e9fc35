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
    params:
        analysis=claims_analysis,
    script:
        "../scripts/claims.py"


rule claims_matrix:
    """Each claim under every analysis-only reading (edge criterion, boundary rows, node
    stress; stress split, node threshold, component cut, pair rows, the authors' prototype's
    readings), read from the dataset (N_F_reading: the chains step evaluated every reading).
    """
    input:
        dataset="results/forcechains.nc",
    output:
        md=report(
            "results/claims_matrix.md",
            caption="../report/claims_matrix.rst",
            category="Claims",
        ),
        csv="results/claims_matrix.csv",
    log:
        "logs/claims_matrix.log",
    conda:
        "../envs/analysis.yaml"
    params:
        analysis=claims_analysis,
    script:
        "../scripts/claims_matrix.py"
