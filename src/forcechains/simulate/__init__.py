"""LAMMPS in and out: the input templates, the engine, the run, its record and the dump readers."""
