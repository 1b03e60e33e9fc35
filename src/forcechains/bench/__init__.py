"""The benchmarks: the suite of measurements a user reruns (``python -m forcechains.bench``,
``bench.suite``), speed against error of a protocol (the benchmark configs' workflow) and the
cost model of a sweep (the rules' priority)."""
