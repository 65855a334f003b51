"""Benchmark C4.5's fit time beside scikit-learn's CART (criterion="entropy") on the same data.

    python benchmarks/c45.py [--quick]

Workloads: paper 1's size (477 motions x 2 attributes, target < 50 ms) and 100 000 x 10
numeric cases (target < 10 s). Each is timed as the median of several fits; the table shows
both learners and the ratio C4.5 / CART.
"""

from __future__ import annotations

import statistics
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from sklearn.tree import DecisionTreeClassifier

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run as a script too
from benchmarks import table  # noqa: E402


def stand_up_like(n: int, n_attributes: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Cases shaped like paper 1's slices: COM-like attributes, a success region with a curved
    border and 5 % label noise, so the trees have real depth."""
    rng = np.random.default_rng(seed)
    X = rng.normal(size=(n, n_attributes))
    border = X[:, 0] + 0.5 * X[:, 1] ** 2 - (0.5 * X[:, 2] if n_attributes > 2 else 0.0)
    success = (border > 0.3) ^ (rng.random(n) < 0.05)
    return X, np.where(success, "success", "failure")


def median_fit_seconds(fit: Callable[[], Any], repeats: int) -> tuple[float, Any]:
    """Median wall time of `fit()` over `repeats` calls, and the last fitted model."""
    times, model = [], None
    for _ in range(repeats):
        start = time.perf_counter()
        model = fit()
        times.append(time.perf_counter() - start)
    return statistics.median(times), model


def compare(n: int, n_attributes: int, repeats: int) -> dict[str, float]:
    """Median fit seconds of C4.5 and CART on one workload, and C4.5's tree size."""
    from locomo.learn.c45 import C45Classifier

    X, y = stand_up_like(n, n_attributes)
    c45_s, c45 = median_fit_seconds(lambda: C45Classifier().fit(X, y), repeats)
    cart = DecisionTreeClassifier(criterion="entropy", random_state=0)
    cart_s, _ = median_fit_seconds(lambda: cart.fit(X, y), repeats)
    return {"c45_s": c45_s, "cart_s": cart_s, "ratio": c45_s / cart_s,
            "c45_nodes": c45.learned_tree_.size}


WORKLOADS = (
    # (cases, attributes, unit, scale to unit, target in that unit)
    (477, 2, "ms", 1e3, 50.0),
    (100_000, 10, "s", 1.0, 10.0),
)


def run(quick: bool = False) -> list[dict[str, Any]]:
    """The figures as {figure, value, target, met, note}."""
    figures = []
    for n, n_attributes, unit, scale, target in WORKLOADS:
        small = n < 1000
        repeats = (5 if quick else 21) if small else (1 if quick else 3)
        result = compare(n, n_attributes, repeats)
        value = result["c45_s"] * scale
        figures.append({
            "figure": f"C4.5 fit, {n} x {n_attributes}, {unit}",
            "value": value, "target": f"< {target:g}", "met": value < target,
            "note": f"median of {repeats}; CART {result['cart_s'] * scale:.3g} {unit}; "
                    f"C4.5 tree {result['c45_nodes']:.0f} nodes",
        })
        figures.append({
            "figure": f"C4.5 / CART fit time, {n} x {n_attributes}",
            "value": result["ratio"], "target": "report", "met": True,
            "note": "scikit-learn's CART is compiled code; C4.5 here is numpy",
        })
    return figures


def main(argv: Sequence[str] | None = None) -> int:
    return table.main(run, __doc__, argv, "fewer repeats (about 10 s)")


if __name__ == "__main__":
    sys.exit(main())
