"""Growing the unpruned C4.5 tree (J48's ClassifierTree.buildTree with C45ModelSelection).

Each numeric attribute is sorted once, at the root; a child's sorted orders are its parent's,
filtered, so no node sorts again.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from locomo.learn.c45_split import (
    CandidateTest,
    choose_test,
    counts_in_average,
    nominal_test,
    numeric_test,
    split_point,
)
from locomo.learn.c45_stats import SMALL, eq, max_class, sm


@dataclass
class GrowNode:
    """A node while the tree is grown and pruned; `attribute < 0` marks a leaf."""

    counts: np.ndarray
    attribute: int = -1
    threshold: float = float("nan")
    children: list[GrowNode] = field(default_factory=list)

    @property
    def is_leaf(self) -> bool:
        return self.attribute < 0

    def make_leaf(self) -> None:
        self.attribute, self.threshold, self.children = -1, float("nan"), []


def branch_of(node: GrowNode, column: np.ndarray) -> np.ndarray:
    """Branch index of each value at a split node: `<=` threshold (within J48's 1e-6) goes to
    branch 0."""
    if np.isnan(node.threshold):
        return column.astype(np.intp)
    return np.where(column - node.threshold < SMALL, 0, 1)


def group_by_branch(items: np.ndarray, branches: np.ndarray, n_branches: int) -> list[np.ndarray]:
    """`items` split by their branch index, each group keeping the items' order."""
    if n_branches == 2:
        left = branches == 0
        return [items[left], items[~left]]
    order = np.argsort(branches, kind="stable")
    bounds = np.cumsum(np.bincount(branches, minlength=n_branches))[:-1]
    return np.split(items[order], bounds)


def partition(node: GrowNode, matrix: np.ndarray, rows: np.ndarray) -> list[np.ndarray]:
    """The rows going down each branch of a split node, in row order."""
    branches = branch_of(node, matrix[rows, node.attribute])
    return group_by_branch(rows, branches, len(node.children))


class Grower:
    """Grows a C4.5 tree on an encoded training set (codes of nominal values in `matrix`)."""

    def __init__(
        self,
        matrix: np.ndarray,
        labels: np.ndarray,
        n_classes: int,
        n_values: Sequence[int | None],
        min_objects: int,
    ) -> None:
        self.matrix, self.labels, self.n_classes = matrix, labels, n_classes
        self.n_values, self.min_objects = list(n_values), min_objects
        self.in_average = counts_in_average(self.n_values, len(labels))
        self.numeric = [a for a, count in enumerate(self.n_values) if count is None]
        # Distinct training values per numeric attribute, to move cuts onto training values.
        self.distinct = {a: np.unique(matrix[:, a]) for a in self.numeric}

    def grow(self) -> GrowNode:
        rows = np.arange(len(self.labels))
        orders = {a: np.argsort(self.matrix[:, a], kind="stable") for a in self.numeric}
        root = GrowNode(self._counts(rows))
        stack = [(root, rows, orders)]
        while stack:
            node, rows, orders = stack.pop()
            test = self._select(node, rows, orders)
            if test is None:
                continue
            self._split(node, test)
            stack.extend(self._children(node, rows, orders))
        return root

    def _counts(self, rows: np.ndarray) -> np.ndarray:
        return np.bincount(self.labels[rows], minlength=self.n_classes).astype(float)

    def _select(
        self, node: GrowNode, rows: np.ndarray, orders: dict[int, np.ndarray]
    ) -> CandidateTest | None:
        """J48's C45ModelSelection.selectModel: None makes the node a leaf."""
        total = float(len(rows))
        majority = float(node.counts[max_class(node.counts)])
        if sm(total, 2 * self.min_objects) or eq(total, majority):
            return None
        candidates = [self._candidate(a, rows, orders, total) for a in range(len(self.n_values))]
        return choose_test(candidates, self.in_average)

    def _candidate(
        self, attribute: int, rows: np.ndarray, orders: dict[int, np.ndarray], total: float
    ) -> CandidateTest | None:
        n_values = self.n_values[attribute]
        if n_values is None:
            order = orders[attribute]
            values = self.matrix[order, attribute]
            return numeric_test(
                attribute, values, self.labels[order], self.n_classes, self.min_objects, total
            )
        codes = self.matrix[rows, attribute].astype(np.intp)
        return nominal_test(
            attribute, codes, self.labels[rows], n_values, self.n_classes, self.min_objects, total
        )

    def _split(self, node: GrowNode, test: CandidateTest) -> None:
        node.attribute = test.attribute
        n_values = self.n_values[test.attribute]
        if n_values is None:
            column = self.matrix[:, test.attribute]
            node.threshold = split_point(column, self.distinct[test.attribute], test.cut)
            n_values = 2
        node.children = [GrowNode(np.zeros(self.n_classes)) for _ in range(n_values)]

    def _children(
        self, node: GrowNode, rows: np.ndarray, orders: dict[int, np.ndarray]
    ) -> list[tuple[GrowNode, np.ndarray, dict[int, np.ndarray]]]:
        parts = partition(node, self.matrix, rows)
        branch = np.empty(len(self.labels), dtype=np.intp)
        for index, part in enumerate(parts):
            branch[part] = index
        n_branches = len(node.children)
        grouped = {
            a: group_by_branch(order, branch[order], n_branches) for a, order in orders.items()
        }
        pending = []
        for index, (child, part) in enumerate(zip(node.children, parts, strict=True)):
            child.counts = self._counts(part)
            child_orders = {a: groups[index] for a, groups in grouped.items()}
            pending.append((child, part, child_orders))
        # Reversed so the first branch is grown first (the order does not change the tree).
        return pending[::-1]
