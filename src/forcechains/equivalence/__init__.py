"""Equivalence checks: whether a change of code keeps what a run made (``forcechains same``):
the same LAMMPS inputs, the same analysis of a run's dumps, the same dataset."""
