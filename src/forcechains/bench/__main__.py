"""``python -m forcechains.bench``: the benchmark suite's entry point (``bench.suite``)."""

import sys

from .suite import main

sys.exit(main())
