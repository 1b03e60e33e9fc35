"""Force chains in 2D bi-disperse granular packings (Shrivastava, Dayal, Noh).

The science of the pipeline, one subpackage per stage, imports only downward
(tests/test_layout.py): infra -> model -> simulate, bench -> analyse, config -> study ->
steps.py. Lattice, contact law, LAMMPS input, readers, force-chain graph, radial
distribution function, dataset assembly and figures. Nothing here knows about Snakemake.
"""

__version__ = "0.1.0"
