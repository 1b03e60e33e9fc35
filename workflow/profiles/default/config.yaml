# Used automatically by `snakemake` in this repository (Snakemake >= 8).
cores: 2
rerun-incomplete: true
printshellcmds: true
