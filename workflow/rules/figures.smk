# One rule per figure of the paper; PNG (in the report, with its caption) and PDF.


rule fig2_1_contact_law:
    """Paper fig. 2.1b: the contact law, drawn from the package's own function."""
    output:
        png=report(
            "results/figures/fig2_1_contact_law.png",
            caption="../report/fig2_1.rst",
            category="Paper figures",
        ),
        pdf="results/figures/fig2_1_contact_law.pdf",
    log:
        "logs/figures/fig2_1_contact_law.log",
    conda:
        "../envs/analysis.yaml"
    params:
        delta_cohesion=config["physics"]["delta_cohesion"],
    script:
        "../scripts/figure.py"


rule fig2_2_initial_packings:
    """Paper fig. 2.2: initial packings at D_size 0.1 and 1."""
    input:
        data=[
            f"results/cases/{case_name(d, 0.0, SEEDS[0])}/initial.data"
            for d in PICTURE_SIZES
        ],
    output:
        png=report(
            "results/figures/fig2_2_initial_packings.png",
            caption="../report/fig2_2.rst",
            category="Paper figures",
        ),
        pdf="results/figures/fig2_2_initial_packings.pdf",
    log:
        "logs/figures/fig2_2_initial_packings.log",
    conda:
        "../envs/analysis.yaml"
    params:
        system=config["system"],
        D_sizes=PICTURE_SIZES,
        seed=SEEDS[0],
    script:
        "../scripts/figure.py"


rule fig2_3_stress_maps:
    """Paper fig. 2.3: sigma_yy maps at equilibrium, D_size 0.1 and 1."""
    input:
        states=[state_file(d, 0.0, SEEDS[0]) for d in PICTURE_SIZES],
    output:
        png=report(
            "results/figures/fig2_3_stress_maps.png",
            caption="../report/fig2_3.rst",
            category="Paper figures",
        ),
        pdf="results/figures/fig2_3_stress_maps.pdf",
    log:
        "logs/figures/fig2_3_stress_maps.log",
    conda:
        "../envs/analysis.yaml"
    params:
        pressure=config["physics"]["pressure"],
    script:
        "../scripts/figure.py"


rule fig2_4_network:
    """Paper fig. 2.4: force-chain network before and after pruning, D_size 1."""
    input:
        states=(
            [state_file(NETWORK_SIZE, 0.0, SEEDS[0])]
            if NETWORK_SIZE is not None
            else []
        ),
        graph=(
            [f"results/cases/{case_name(NETWORK_SIZE, 0.0, SEEDS[0])}/chains.graphml"]
            if NETWORK_SIZE is not None
            else []
        ),
    output:
        png=report(
            "results/figures/fig2_4_network.png",
            caption="../report/fig2_4.rst",
            category="Paper figures",
        ),
        pdf="results/figures/fig2_4_network.pdf",
    log:
        "logs/figures/fig2_4_network.log",
    conda:
        "../envs/analysis.yaml"
    script:
        "../scripts/figure.py"


rule fig4_1_nf_vs_disorder:
    """Paper fig. 4.1: N_F against D_size."""
    input:
        dataset="results/forcechains.nc",
    output:
        png=report(
            "results/figures/fig4_1_nf_vs_disorder.png",
            caption="../report/fig4_1.rst",
            category="Paper figures",
        ),
        pdf="results/figures/fig4_1_nf_vs_disorder.pdf",
    log:
        "logs/figures/fig4_1_nf_vs_disorder.log",
    conda:
        "../envs/analysis.yaml"
    script:
        "../scripts/figure.py"


rule fig4_2_rdf:
    """Paper fig. 4.2: g(r) panels."""
    input:
        dataset="results/forcechains.nc",
    output:
        png=report(
            "results/figures/fig4_2_rdf.png",
            caption="../report/fig4_2.rst",
            category="Paper figures",
        ),
        pdf="results/figures/fig4_2_rdf.pdf",
    log:
        "logs/figures/fig4_2_rdf.log",
    conda:
        "../envs/analysis.yaml"
    params:
        D_sizes=RDF_SIZES,
    script:
        "../scripts/figure.py"


rule fig4_3_nf_vs_cohesion:
    """Paper fig. 4.3: N_F against D_cohesion per D_size."""
    input:
        dataset="results/forcechains.nc",
    output:
        png=report(
            "results/figures/fig4_3_nf_vs_cohesion.png",
            caption="../report/fig4_3.rst",
            category="Paper figures",
        ),
        pdf="results/figures/fig4_3_nf_vs_cohesion.pdf",
    log:
        "logs/figures/fig4_3_nf_vs_cohesion.log",
    conda:
        "../envs/analysis.yaml"
    params:
        D_sizes=COHESION_SIZES,
    script:
        "../scripts/figure.py"


rule fig4_4_stress_cdf:
    """Paper fig. 4.4: cumulative distributions of normalized sigma_yy per cohesion."""
    input:
        states=[state_file(c.D_size, c.D_cohesion, c.seed) for c in CDF_CASES],
    output:
        png=report(
            "results/figures/fig4_4_stress_cdf.png",
            caption="../report/fig4_4.rst",
            category="Paper figures",
        ),
        pdf="results/figures/fig4_4_stress_cdf.pdf",
    log:
        "logs/figures/fig4_4_stress_cdf.log",
    conda:
        "../envs/analysis.yaml"
    params:
        n_seeds=len(SEEDS),
    script:
        "../scripts/figure.py"


rule fig_nf_vs_order:
    """N_F against the packing order |psi_6|: where size disorder turns positional."""
    input:
        dataset="results/forcechains.nc",
    output:
        png=report(
            "results/figures/fig_nf_vs_order.png",
            caption="../report/fig_order.rst",
            category="Packing order",
        ),
        pdf="results/figures/fig_nf_vs_order.pdf",
    log:
        "logs/figures/fig_nf_vs_order.log",
    conda:
        "../envs/analysis.yaml"
    script:
        "../scripts/figure.py"
