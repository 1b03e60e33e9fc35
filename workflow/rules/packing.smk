rule packing:
    """Hex lattice of docs/model.md with A/B assignment from the seed → LAMMPS data file."""
    output:
        data=f"{CASE_DIR}/initial.data",
        meta=f"{CASE_DIR}/packing.json",
    log:
        f"logs/packing/{CASE_LOG}.log",
    priority: expected_cost
    conda:
        "../envs/lammps.yaml"
    params:
        code=code_fingerprint("packing"),
        packing=packing_params,
    script:
        "../scripts/packing.py"
