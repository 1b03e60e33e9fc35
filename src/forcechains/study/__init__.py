"""A sweep's outcome: the dataset, the claims, the claims matrix, figures and summaries."""
