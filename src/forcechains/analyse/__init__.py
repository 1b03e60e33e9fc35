"""One case's equilibrium to numbers: state, stress, force chains, g(r), order."""
