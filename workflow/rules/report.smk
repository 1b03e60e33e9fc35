rule claims:
    """Which of the paper's qualitative claims hold in this run, with the seed spread."""
    input:
        dataset=layout.dataset(),
    output:
        claims=report(
            layout.claims(), caption="../report/claims.rst", category="Claims"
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
    readings; the Peters et al. chains), read from the dataset (N_F_reading: the chains step
    evaluated every reading), with the verdicts under each chain definition at its end.
    """
    input:
        dataset=layout.dataset(),
    output:
        md=report(
            layout.claims_matrix("md"),
            caption="../report/claims_matrix.rst",
            category="Claims",
        ),
        csv=layout.claims_matrix("csv"),
    log:
        "logs/claims_matrix.log",
    conda:
        "../envs/analysis.yaml"
    params:
        analysis=claims_analysis,
    script:
        "../scripts/claims_matrix.py"
