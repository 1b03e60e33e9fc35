# The paper's figures: one rule, driven by FIGURE_TABLE (common.smk).


wildcard_constraints:
    figure="|".join(FIGURE_TABLE),


rule figure:
    """One figure of FIGURE_TABLE from its inputs: PNG (in the report, with its caption
    and labels) and PDF."""
    input:
        unpack(figure_inputs),
    output:
        png=report(
            layout.figure("{figure}"),
            caption="../report/figure.rst",
            category=figure_category,
            labels=figure_labels,
        ),
        pdf=layout.figure("{figure}", "pdf"),
    log:
        "logs/figures/{figure}.log",
    conda:
        "../envs/analysis.yaml"
    params:
        settings=figure_params,
    script:
        "../scripts/figure.py"
