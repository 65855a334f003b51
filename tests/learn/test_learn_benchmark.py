"""Smoke test of benchmarks/c45.py on tiny workloads, so the benchmark keeps working."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="module")
def bench(load_benchmark):
    return load_benchmark("c45")


def test_workload_has_both_classes_and_noise(bench) -> None:
    X, y = bench.stand_up_like(477, 2)
    assert X.shape == (477, 2) and set(y) == {"success", "failure"}


def test_compare_times_both_learners(bench) -> None:
    result = bench.compare(300, 3, repeats=1)
    assert result["c45_s"] > 0 and result["cart_s"] > 0 and result["c45_nodes"] >= 3
    assert result["ratio"] == pytest.approx(result["c45_s"] / result["cart_s"])


@pytest.mark.slow
def test_quick_run_reports_every_figure(bench) -> None:
    figures = bench.run(quick=True)
    assert [f["figure"] for f in figures][0] == "C4.5 fit, 477 x 2, ms"
    assert all({"figure", "value", "target", "met", "note"} <= set(f) for f in figures)
