"""Infrastructure with no science: provenance, atomic writes, logging."""
