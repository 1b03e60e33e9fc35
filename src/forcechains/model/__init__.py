"""The physics and its parameters: case parameters, protocols and presets, the contact law, the lattice."""
