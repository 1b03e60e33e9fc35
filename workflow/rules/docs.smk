# The summary of this config's results (config key docs; forcechains.config.layout names its
# files): `snakemake --configfile <config> docs` writes it under results/docs/<stem>/, and
# `make docs` copies that into docs/results. Not part of `all`: the summaries are what the
# docs quote, asked for by name.


rule docs:
    """The config's summary (nothing for docs.summary none)."""
    input:
        **DOCS_OUTPUTS,


if DOCS_KIND != "none":

    rule summary:
        """One summary of docs/results (forcechains.study.summary, docs.summary) from exactly
        the files it reads: its tables, and copies of the claims and figures it quotes.
        """
        input:
            **DOCS_INPUTS,
        output:
            **DOCS_OUTPUTS,
        log:
            f"logs/docs/{config['docs']['stem']}.log",
        conda:
            "../envs/analysis.yaml"
        params:
            code=code_fingerprint("summary"),
            kind=DOCS_KIND,
            stem=config["docs"]["stem"],
            name=STUDY_NAME,
        script:
            "../scripts/summary.py"
