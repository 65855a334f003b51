"""Benchmark scripts; `python -m benchmarks` runs them all in quick mode (see __main__)."""

# Every benchmark script, in the order `python -m benchmarks` lists them (it runs them in this
# order but generate just after paper1: __main__.run_order).
SCRIPTS = ("sim_overhead", "pool", "generate", "lake", "c45", "paper1", "sweep")
