# Studies: a config with `variants` runs each variant as a whole sweep under
# results/variants/<name>/ and compares them here (config/studies/size.yaml, config/studies/sensitivity.yaml).


rule study:
    """Every variant's dataset stacked along `variant`, and the study figure."""
    input:
        datasets=[layout.dataset(v) for v in VARIANTS if v],
    output:
        dataset=layout.study_dataset(STUDY_NAME),
        png=report(
            layout.study_figure(STUDY_NAME),
            caption="../report/study.rst",
            category="Studies",
        ),
        pdf=layout.study_figure(STUDY_NAME, "pdf"),
    log:
        f"logs/study_{STUDY_NAME}.log",
    conda:
        "../envs/analysis.yaml"
    params:
        names=[variant_name(v) for v in VARIANTS if v],
        n_grains=[
            c["system"]["sites_per_row"] * c["system"]["rows"]
            for v, c in VARIANTS.items()
            if v
        ],
        # the attributes of the variant coordinate: the axis `variant` (forcechains.config.axes)
        axis=fcv.variant_axis(config, VARIANTS),
        x=config["study"]["x"],
        title=STUDY_NAME,
    script:
        "../scripts/study.py"


rule study_claims:
    """The paper's claims checked in every variant of the study (results/study/<name>_claims.md)."""
    input:
        dataset=layout.study_dataset(STUDY_NAME),
    output:
        md=layout.study_claims(STUDY_NAME, "md"),
        csv=layout.study_claims(STUDY_NAME, "csv"),
    log:
        f"logs/study_{STUDY_NAME}_claims.log",
    conda:
        "../envs/analysis.yaml"
    params:
        analysis=claims_analysis,
    script:
        "../scripts/study_claims.py"
