# LAMMPS runs (packing, simulate) for `snakemake --sdm conda`. Pins match pyproject.toml:
# LAMMPS 22 Jul 2025 update 4 (pip: lammps[mpi]==2025.7.22.4.0).
channels: [conda-forge, nodefaults]
dependencies:
  - python=3.11
  - pip
  - pip:
      - lammps[mpi]==2025.7.22.4.0
      - -e ../..
