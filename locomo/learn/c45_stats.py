"""C4.5's arithmetic as J48 does it: tolerant comparisons, entropies in counts, error bounds.

J48 compares doubles with a tolerance of 1e-6 almost everywhere; the same comparisons are used
here so that near-ties go the way they go in J48. Entropies are kept unnormalised (count x bits),
as J48 keeps them, and summed in the same order.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.special import ndtri

SMALL = 1e-6
LN2 = math.log(2.0)


def eq(a: float, b: float) -> bool:
    return a - b < SMALL and b - a < SMALL


def gr(a: float, b: float) -> bool:
    return a - b > SMALL


def sm(a: float, b: float) -> bool:
    return b - a > SMALL


def gr_or_eq(a: float, b: float) -> bool:
    return b - a < SMALL


def sm_or_eq(a: float, b: float) -> bool:
    return a - b < SMALL


def log2(value: float) -> float:
    return math.log(value) / LN2


def ln_terms(counts: np.ndarray) -> np.ndarray:
    """n·ln(n) elementwise, 0 below 1e-6 (J48's lnFunc)."""
    counts = np.asarray(counts, dtype=float)
    terms = np.zeros_like(counts)
    np.log(counts, out=terms, where=counts >= 1e-6)
    return terms * counts


def ln_term(count: float) -> float:
    return 0.0 if count < 1e-6 else count * math.log(count)


def sequential_sum(terms: np.ndarray) -> float:
    """Sum left to right from 0, as a Java loop `sum = sum + term` does (no pairwise sum)."""
    return float(np.cumsum(terms)[-1]) if terms.size else 0.0


def class_entropy(class_totals: np.ndarray) -> float:
    """Entropy of the class totals times their sum, in bits (J48's oldEnt)."""
    summed = sequential_sum(ln_terms(class_totals))
    return (ln_term(float(np.sum(class_totals))) - summed) / LN2


def branch_entropy(bags: list[np.ndarray]) -> np.ndarray:
    """Class entropy after a binary split times the case count, in bits (J48's newEnt).

    `bags[b]` holds the class counts of branch b, shape (candidates, classes); the result has
    one value per candidate split.
    """
    summed = np.zeros(bags[0].shape[0])
    for bag in bags:
        for column in range(bag.shape[1]):
            summed = summed + ln_terms(bag[:, column])
        summed = summed - ln_terms(bag.sum(axis=1))
    return -(summed / LN2)


def info_gain(prior_entropy: float, bags: list[np.ndarray], known: float) -> np.ndarray:
    """Information gain per case of each candidate binary split; a zero gain is exactly 0."""
    return _gain(prior_entropy - branch_entropy(bags), known)


def _gain(numerator: np.ndarray, known: float) -> np.ndarray:
    zero = (numerator < SMALL) & (-numerator < SMALL)
    return np.where(zero, 0.0, numerator / known)


def nominal_info_gain(table: np.ndarray) -> float:
    """Information gain per case of a split with one branch per row of the (branch x class)
    count table; terms are summed in J48's order: a branch's classes, minus its total."""
    terms = np.column_stack([ln_terms(table), -ln_terms(table.sum(axis=1))])
    after = -(sequential_sum(terms.ravel()) / LN2)
    numerator = class_entropy(table.sum(axis=0)) - after
    return float(_gain(np.array([numerator]), float(table.sum()))[0])


def gain_ratio(gain: float, branch_totals: np.ndarray, total: float) -> float:
    """Gain divided by the split information; 0 for a trivial split (J48's GainRatioSplitCrit)."""
    split_info = 0.0
    if gr(float(np.sum(branch_totals)), 0.0):
        split_info = sequential_sum(-ln_terms(branch_totals)) + ln_term(total)
    split_info /= LN2
    if eq(split_info, 0.0):
        return 0.0
    return gain / (split_info / total)


def max_class(counts: np.ndarray) -> int:
    """Index of the majority class; the first one on ties (J48's Distribution.maxClass)."""
    best, best_index = 0.0, 0
    for index, count in enumerate(counts):
        if gr(float(count), best):
            best, best_index = float(count), index
    return best_index


def errors_of(counts: np.ndarray) -> float:
    """Training cases at a node that are not of its majority class."""
    return float(np.sum(counts)) - float(counts[max_class(counts)])


def as_java_float(value: float) -> float:
    """J48 keeps the confidence factor in a Java float."""
    return float(np.float32(value))


def added_errors(n: float, errors: float, confidence: float) -> float:
    """Extra errors C4.5 adds for pessimism: upper confidence bound minus observed (Stats.addErrs).

    `confidence` must already be a Java float value (see `as_java_float`).
    """
    if errors < 1:
        # Below one error the normal approximation fails: exact value at 0, then linear.
        base = n * (1 - math.pow(confidence, 1 / n))
        if errors == 0:
            return base
        return base + errors * (added_errors(n, 1, confidence) - base)
    if errors + 0.5 >= n:
        return max(n - errors, 0.0)
    # 1 - CF is float arithmetic in J48.
    z = float(ndtri(float(np.float32(1.0) - np.float32(confidence))))
    f = (errors + 0.5) / n
    r = (
        f
        + (z * z) / (2 * n)
        + z * math.sqrt((f / n) - (f * f / n) + (z * z / (4 * n * n)))
    ) / (1 + (z * z) / n)
    return (r * n) - errors


def estimated_errors(counts: np.ndarray, confidence: float) -> float:
    """Pessimistic error count of a leaf holding `counts` (0 for an empty leaf)."""
    total = float(np.sum(counts))
    if eq(total, 0.0):
        return 0.0
    errors = errors_of(counts)
    return errors + added_errors(total, errors, confidence)


def first_clear_maximum(values: np.ndarray, start: float) -> int:
    """Index where J48's scan `if gr(v, best): best = v` (best starting at `start`) ends; -1 if
    no value beats `start`.

    Vectorised: a value more than SMALL above every earlier value and `start` is always taken;
    a value 2·SMALL or more below the running maximum never is; only the near-ties after the
    last sure pick are replayed one by one.
    """
    if values.size == 0:
        return -1
    prior = np.maximum.accumulate(np.concatenate(([start], values[:-1])))
    sure = np.flatnonzero(values - prior > SMALL)
    best_index = int(sure[-1]) if sure.size else -1
    best = float(values[best_index]) if best_index >= 0 else start
    near = np.flatnonzero(values - prior > -2 * SMALL)
    for index in near[near > best_index]:
        if float(values[index]) - best > SMALL:
            best, best_index = float(values[index]), int(index)
    return best_index
