"""Benchmark scripts; `python -m benchmarks` runs them all in quick mode (see __main__)."""

# Every benchmark script, in the order `python -m benchmarks` runs and lists them.
SCRIPTS = ("sim_overhead", "pool", "generate", "lake", "c45", "paper1", "sweep")
