"""Candidate tests of one C4.5 node and the choice among them (J48's C45Split/C45ModelSelection).

A numeric attribute offers binary `<=`/`>` tests at cuts between distinct sorted values; the best
cut by information gain is charged log2(cuts tried)/n (the MDL correction). A nominal attribute
offers one branch per value. The node takes the test of highest gain ratio among those whose gain
is at least the average gain of the candidates. A numeric test's threshold is then moved from the
midpoint onto a training value, with J48's 1e-6 tolerance (`split_point`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from locomo.learn.c45_stats import (
    SMALL,
    class_entropy,
    eq,
    first_clear_maximum,
    gain_ratio,
    gr,
    info_gain,
    log2,
    nominal_info_gain,
    sm,
    sm_or_eq,
)

# J48 treats sorted values closer than this as one value: no cut between them.
DISTINCT_GAP = 1e-5
# Nominal attributes with at least this fraction of the training set as values are left out of
# the average gain (unless every attribute is such), as in C4.5.
MANY_VALUES_FRACTION = 0.3
# A candidate's gain may fall this far short of the average and still be chosen (J48's 1e-3).
AVERAGE_GAIN_SLACK = 1e-3
MAX_MIN_SPLIT = 25.0


@dataclass(frozen=True)
class CandidateTest:
    """A possible test at a node; `cut` is the midpoint cut of a numeric test, NaN if nominal."""

    attribute: int
    info_gain: float
    gain_ratio: float
    cut: float = float("nan")


def min_split(known: int, n_classes: int, min_objects: int) -> float:
    """Cases each side of a numeric cut must hold: 10 % of the cases per class, within
    [min_objects, 25]."""
    value = 0.1 * known / n_classes
    if sm_or_eq(value, min_objects):
        return float(min_objects)
    if gr(value, MAX_MIN_SPLIT):
        return MAX_MIN_SPLIT
    return value


def _cumulative_counts(labels: np.ndarray, positions: np.ndarray, n_classes: int) -> np.ndarray:
    """Class counts of the cases up to and including each sorted position."""
    columns = [np.cumsum(labels == code)[positions] for code in range(n_classes)]
    return np.column_stack(columns).astype(float)


def numeric_test(
    attribute: int,
    values: np.ndarray,
    labels: np.ndarray,
    n_classes: int,
    min_objects: int,
    total: float,
) -> CandidateTest | None:
    """Best binary cut of a numeric attribute; `values` sorted ascending, `labels` alike."""
    known = len(values)
    least = min_split(known, n_classes, min_objects)
    if sm(known, 2 * least):
        return None
    cuts = np.flatnonzero(values[:-1] + DISTINCT_GAP < values[1:])
    left_sizes = cuts + 1.0
    enough = (least - left_sizes < SMALL) & (least - (known - left_sizes) < SMALL)
    cuts = cuts[enough]
    if cuts.size == 0:
        return None
    class_totals = np.bincount(labels, minlength=n_classes).astype(float)
    left = _cumulative_counts(labels, cuts, n_classes)
    right = class_totals - left
    gains = info_gain(class_entropy(class_totals), [left, right], known)
    best = first_clear_maximum(gains, 0.0)
    if best < 0:
        return None
    gain = float(gains[best]) - log2(cuts.size) / total
    if sm_or_eq(gain, 0.0):
        return None
    ratio = gain_ratio(gain, np.array([left[best].sum(), right[best].sum()]), total)
    return CandidateTest(attribute, gain, ratio, _midpoint(values, int(cuts[best])))


def _midpoint(values: np.ndarray, position: int) -> float:
    below, above = float(values[position]), float(values[position + 1])
    middle = (above + below) / 2
    # Rounding can land the midpoint on the upper value; the cut must stay below it.
    return below if middle == above else middle


def split_point(column: np.ndarray, distinct: np.ndarray, cut: float) -> float:
    """The threshold J48 prints for a cut (C45Split.setSplitPoint): scanning all training values
    in case order, a value replaces the kept one if it is above it by more than 1e-6 and not
    above the cut by 1e-6 or more. `distinct` holds the column's sorted distinct values.

    So a value a rounding error above the midpoint still counts, and of values closer than 1e-6
    the first in case order wins. Only the top cluster of the values not above the cut (gaps of
    at most 1e-6) can win, since its first value in case order replaces any lower kept one; and
    only a value's first case matters. A cluster of one value needs no scan, but zero is 0.0 or
    -0.0, whichever comes first.
    """
    cluster = _top_cluster(distinct, cut)
    if len(cluster) == 1:
        value = float(cluster[0])
        return value if value != 0.0 else float(column[np.argmax(column == 0.0)])
    in_cluster = column[(column >= cluster[0]) & (column - cut < SMALL)]
    _, first_cases = np.unique(in_cluster, return_index=True)
    kept = -np.finfo(float).max
    for value in in_cluster[np.sort(first_cases)]:
        if gr(float(value), kept):
            kept = float(value)
    return kept


def _top_cluster(distinct: np.ndarray, cut: float) -> np.ndarray:
    """The highest distinct values not above the cut by 1e-6 or more, down to the first gap
    of more than 1e-6."""
    end = int(np.searchsorted(distinct, cut + SMALL))
    # cut + SMALL is rounded: settle the edge with J48's own comparison.
    while end < len(distinct) and distinct[end] - cut < SMALL:
        end += 1
    while end > 1 and not distinct[end - 1] - cut < SMALL:
        end -= 1
    start = end - 1
    while start > 0 and not gr(float(distinct[start]), float(distinct[start - 1])):
        start -= 1
    return distinct[start:end]


def nominal_test(
    attribute: int,
    codes: np.ndarray,
    labels: np.ndarray,
    n_values: int,
    n_classes: int,
    min_objects: int,
    total: float,
) -> CandidateTest | None:
    """One branch per value; needs two branches holding at least `min_objects` cases."""
    table = np.zeros((n_values, n_classes))
    np.add.at(table, (codes, labels), 1.0)
    branch_totals = table.sum(axis=1)
    if np.count_nonzero(min_objects - branch_totals < SMALL) < 2:
        return None
    gain = nominal_info_gain(table)
    return CandidateTest(attribute, gain, gain_ratio(gain, branch_totals, total))


def counts_in_average(n_values: Sequence[int | None], n_training: int) -> list[bool]:
    """Which attributes' gains enter the average: all numeric ones, and nominal ones with fewer
    values than 30 % of the training cases, unless every attribute is nominal with that many."""
    many = [
        count is not None and not sm(count, MANY_VALUES_FRACTION * n_training)
        for count in n_values
    ]
    if all(many):
        return [True] * len(n_values)
    return [not is_many for is_many in many]


def choose_test(
    candidates: Sequence[CandidateTest | None], in_average: Sequence[bool]
) -> CandidateTest | None:
    """Highest gain ratio among the tests whose gain reaches the average gain (less 1e-3)."""
    pairs = zip(candidates, in_average, strict=True)
    gains = [test.info_gain for test, used in pairs if test and used]
    if not gains:
        return None
    average = sum(gains) / len(gains)
    best, best_ratio = None, 0.0
    for test in candidates:
        if test is None:
            continue
        if test.info_gain >= average - AVERAGE_GAIN_SLACK and gr(test.gain_ratio, best_ratio):
            best, best_ratio = test, test.gain_ratio
    if eq(best_ratio, 0.0):
        return None
    return best
