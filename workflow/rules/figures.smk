rule figures:
    """The sweep figures of the paper (4.1, 4.2, 4.3), PNG and PDF."""
    input:
        dataset="results/forcechains.nc",
    output:
        figures=FIGURES,
    log:
        "logs/figures.log",
    conda:
        "../envs/analysis.yaml"
    params:
        disorder_sizes=sweep_sizes("disorder"),
        cohesion_sizes=sweep_sizes("cohesion"),
        stems=FIGURE_STEMS,
    script:
        "../scripts/figures.py"
