# Run every job through SLURM with the executor plugin (pip install
# snakemake-executor-plugin-slurm). Usage:
#   snakemake --profile workflow/profiles/slurm --configfile config/studies/paper.yaml
# Set your partition/account here or on the command line:
#   --default-resources slurm_partition=<partition> slurm_account=<account>
executor: slurm
jobs: 100
latency-wait: 30
rerun-incomplete: true
# squeue works on clusters without job accounting; use sacct where slurmdbd runs.
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 5
default-resources:
  slurm_partition: local
  runtime: 30
  mem_mb: 1000
# A case's analysis is one job of its own (rule analyse: extract, force chains, g(r)).
