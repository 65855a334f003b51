"""Benchmark scripts; `python -m benchmarks` runs them all in quick mode (see __main__)."""
