"""A sweep's configuration: validation, the sweep axes, the step parameters, the schema's documentation."""
