rule simulate:
    """Constant-pressure compression in LAMMPS until the checked equilibrium (docs/model.md)."""
    input:
        data=f"{CASE_DIR}/initial.data",
    output:
        atoms=f"{CASE_DIR}/atoms.dump",
        pairs=f"{CASE_DIR}/pairs.dump",
        run=f"{CASE_DIR}/run.json",
        lmp=f"{CASE_DIR}/in.lmp",
    log:
        lammps=f"logs/simulate/{CASE_LOG}.lammps.log",
        log=f"logs/simulate/{CASE_LOG}.log",
    priority: simulate_priority
    conda:
        "../envs/lammps.yaml"
    threads: simulate_cores
    resources:
        # MPI ranks run inside one SLURM task on one node (MPICH's mpiexec in the script);
        # execution settings are resources, not params: changing them re-runs nothing
        cpus_per_task=simulate_cores,
        tasks=simulate_tasks,
        omp_threads=simulate_omp_threads,
        runtime=720,
        mem_mb=2000,
    params:
        code=code_fingerprint("simulate"),
        sim=simulate_params,
        checkpoints=checkpoint_dir,
    script:
        "../scripts/simulate.py"
