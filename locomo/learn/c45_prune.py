"""Collapsing and pessimistic pruning with subtree raising (J48's C45PruneableClassifierTree).

A node's training cases are not stored: they are the rows that reach it from the root through
the current tree, so they are routed down again where J48 would read its stored copy.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator
from contextlib import contextmanager

import numpy as np

from locomo.learn.c45_grow import GrowNode, partition
from locomo.learn.c45_stats import errors_of, estimated_errors, gr_or_eq, sm_or_eq

# J48 prefers the simpler tree unless the bigger one saves more than 0.1 estimated errors.
PRUNE_SLACK = 0.1
# A subtree that does not cut training errors by more than this is collapsed to a leaf.
COLLAPSE_SLACK = 1e-3


@contextmanager
def recursion_room(depth: int) -> Iterator[None]:
    """Let the recursive passes run on trees deeper than Python's default limit."""
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old, 4 * depth + 200))
    try:
        yield
    finally:
        sys.setrecursionlimit(old)


def depth_of(node: GrowNode) -> int:
    deepest, stack = 0, [(node, 0)]
    while stack:
        current, depth = stack.pop()
        deepest = max(deepest, depth)
        stack.extend((child, depth + 1) for child in current.children)
    return deepest


def _training_errors(node: GrowNode) -> float:
    """Training errors of a subtree's leaves, summed branch by branch as J48 sums them."""
    if node.is_leaf:
        return errors_of(node.counts)
    return sum(_training_errors(child) for child in node.children)


def collapse(node: GrowNode) -> None:
    """Turn subtrees that classify the training cases no better than a leaf into leaves."""
    if node.is_leaf:
        return
    if _training_errors(node) >= errors_of(node.counts) - COLLAPSE_SLACK:
        node.make_leaf()
        return
    for child in node.children:
        collapse(child)


class Pruner:
    """Pessimistic error pruning with confidence `confidence` (a Java float value)."""

    def __init__(
        self, matrix: np.ndarray, labels: np.ndarray, n_classes: int, confidence: float,
        raise_subtrees: bool = True,
    ) -> None:
        self.matrix, self.labels, self.n_classes = matrix, labels, n_classes
        self.confidence, self.raise_subtrees = confidence, raise_subtrees

    def prune(self, node: GrowNode, rows: np.ndarray) -> None:
        """Prune bottom-up: keep the subtree, make a leaf, or raise the largest branch."""
        if node.is_leaf:
            return
        parts = partition(node, self.matrix, rows)
        for child, part in zip(node.children, parts, strict=True):
            self.prune(child, part)
        largest = _largest_branch([len(part) for part in parts])
        largest_errors = float("inf")
        if self.raise_subtrees:
            largest_errors = self._branch_errors(node.children[largest], rows)
        leaf_errors = estimated_errors(node.counts, self.confidence)
        tree_errors = self._tree_errors(node)
        if sm_or_eq(leaf_errors, tree_errors + PRUNE_SLACK) and sm_or_eq(
            leaf_errors, largest_errors + PRUNE_SLACK
        ):
            node.make_leaf()
            return
        if sm_or_eq(largest_errors, tree_errors + PRUNE_SLACK):
            raised = node.children[largest]
            node.attribute, node.threshold = raised.attribute, raised.threshold
            node.children = raised.children
            self._recount(node, rows)
            self.prune(node, rows)

    def _tree_errors(self, node: GrowNode) -> float:
        """Estimated errors of a subtree's leaves, summed branch by branch."""
        if node.is_leaf:
            return estimated_errors(node.counts, self.confidence)
        return sum(self._tree_errors(child) for child in node.children)

    def _branch_errors(self, node: GrowNode, rows: np.ndarray) -> float:
        """Estimated errors of a subtree if it received `rows` instead of its own cases."""
        if node.is_leaf:
            return estimated_errors(self._counts(rows), self.confidence)
        parts = partition(node, self.matrix, rows)
        pairs = zip(node.children, parts, strict=True)
        return sum(self._branch_errors(child, part) for child, part in pairs)

    def _recount(self, node: GrowNode, rows: np.ndarray) -> None:
        """Class counts of every node of a subtree that now receives `rows`."""
        node.counts = self._counts(rows)
        if not node.is_leaf:
            parts = partition(node, self.matrix, rows)
            for child, part in zip(node.children, parts, strict=True):
                self._recount(child, part)

    def _counts(self, rows: np.ndarray) -> np.ndarray:
        return np.bincount(self.labels[rows], minlength=self.n_classes).astype(float)


def _largest_branch(sizes: list[int]) -> int:
    """The branch with most cases; the last one on ties (J48's Distribution.maxBag)."""
    best, best_index = 0.0, -1
    for index, size in enumerate(sizes):
        if gr_or_eq(float(size), best):
            best, best_index = float(size), index
    return best_index
