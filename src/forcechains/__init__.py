"""Force chains in 2D bi-disperse granular packings (Shrivastava, Dayal, Noh).

The science of the pipeline: lattice, contact law, LAMMPS input, readers,
force-chain graph, radial distribution function, dataset assembly and figures.
Nothing here knows about Snakemake.
"""

__version__ = "0.1.0"
