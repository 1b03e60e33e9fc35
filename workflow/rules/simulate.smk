rule pair_plugin:
    """The cohesive law's one-pass pair style (src/forcechains/simulate/plugin/), compiled
    against the installed LAMMPS wheel; without a C++ compiler its manifest says so and the
    cohesive cases keep the hybrid/overlay (forcechains.simulate.pair_plugin)."""
    input:
        sources=PLUGIN_SOURCES,
    output:
        plugin=directory(layout.PAIR_PLUGIN),
    log:
        layout.PAIR_PLUGIN_LOG,
    conda:
        "../envs/lammps.yaml"
    params:
        lammps=LAMMPS_VERSION,
    script:
        "../scripts/pair_plugin.py"


rule simulate:
    """The initial packing (hex lattice of docs/model.md, A/B from the seed; a LAMMPS data
    file), then its constant-pressure compression in LAMMPS until the checked equilibrium
    (docs/model.md). One job: the packing depends on nothing the compression does not.
    """
    input:
        plugin=plugin_input,
    output:
        data=f"{CASE_DIR}/initial.data",
        meta=f"{CASE_DIR}/packing.json",
        atoms=f"{CASE_DIR}/atoms.dump",
        pairs=f"{CASE_DIR}/pairs.dump",
        run=f"{CASE_DIR}/run.json",
        lmp=f"{CASE_DIR}/in.lmp",
    log:
        lammps=f"logs/simulate/{CASE_LOG}.lammps.log",
        log=f"logs/simulate/{CASE_LOG}.log",
    priority: expected_cost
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
