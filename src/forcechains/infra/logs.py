"""Logging of a workflow step to its log file (and uncaught errors with it)."""

from __future__ import annotations

import sys
from pathlib import Path


def log_to(path: str | Path):
    """Send this process's logging and Python warnings to ``path``; return a logger."""
    import logging

    Path(path).parent.mkdir(parents=True, exist_ok=True)
    logging.basicConfig(
        filename=str(path), level=logging.INFO, format="%(asctime)s %(levelname)s %(message)s", force=True
    )
    logging.captureWarnings(True)
    log = logging.getLogger("forcechains")

    def hook(kind, value, tb):
        log.error("failed: %s: %s", kind.__name__, value, exc_info=(kind, value, tb))
        sys.__excepthook__(kind, value, tb)

    sys.excepthook = hook
    return log
