"""One representation of a learned decision tree, whichever learner grew it.

A `LearnedTree` is a table of nodes in preorder (node 0 is the root). A split node tests one
attribute: numeric splits send `attr <= threshold` to branch 0 and `attr > threshold` to branch 1;
nominal splits send `attr = categories[i]` to branch i. Every node keeps the class counts of the
training cases that reach it, so leaves, their paths and their accuracies come from the table
alone. It is stored as a polars frame (one row per node), never pickled.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import polars as pl

from locomo.learn.c45_stats import max_class
from locomo.learn.data import Feature, encode_like

FRAME_FORMAT = 1
SKLEARN_LEAF = -1  # scikit-learn's children_left of a leaf
OPERATORS = ("<=", ">", "=")


@dataclass(frozen=True)
class Condition:
    """One test on a path: `attr op value` with op in `<=`, `>` (numeric) or `=` (nominal)."""

    attr: str
    op: str
    value: float | str

    def __post_init__(self) -> None:
        if self.op not in OPERATORS:
            raise ValueError(f"condition operator {self.op!r} is not one of {OPERATORS}")

    def holds(self, value: float | str) -> bool:
        if self.op == "=":
            return str(value) == self.value
        if self.op == "<=":
            return float(value) <= float(self.value)
        return float(value) > float(self.value)

    def mask(self, column: np.ndarray) -> np.ndarray:
        """Which entries of a column satisfy the condition."""
        if self.op == "=":
            return np.array([str(value) == self.value for value in column], dtype=bool)
        values = np.asarray(column, dtype=float)
        return values <= float(self.value) if self.op == "<=" else values > float(self.value)


@dataclass(frozen=True)
class TreeNode:
    """One node; `attr is None` for a leaf. `class_counts` follow the tree's class order."""

    node_id: int
    parent_id: int | None
    branch: int | None
    attr: str | None
    threshold: float | None
    categories: tuple[str, ...] | None
    class_counts: tuple[float, ...]
    children: tuple[int, ...] = ()

    @property
    def is_leaf(self) -> bool:
        return self.attr is None

    def edge(self, branch: int) -> Condition:
        """The condition a case meets to go down `branch` of this split node."""
        if self.categories is not None:
            return Condition(str(self.attr), "=", self.categories[branch])
        return Condition(str(self.attr), "<=" if branch == 0 else ">", float(self.threshold))


@dataclass(frozen=True)
class Leaf:
    """A root-to-leaf path: its conditions in root-to-leaf order and the leaf's class counts."""

    node_id: int
    conditions: tuple[Condition, ...]
    class_counts: tuple[float, ...]
    label: Any

    @property
    def support(self) -> float:
        return float(sum(self.class_counts))


@dataclass(frozen=True)
class LearnedTree:
    learner: str
    features: tuple[Feature, ...]
    classes: tuple[Any, ...]
    nodes: tuple[TreeNode, ...]
    params: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for position, node in enumerate(self.nodes):
            if node.node_id != position:
                raise ValueError(f"tree nodes must be numbered 0..n-1 in order; got {node.node_id}")

    @property
    def feature_names(self) -> list[str]:
        return [feature.name for feature in self.features]

    @property
    def n_leaves(self) -> int:
        return sum(node.is_leaf for node in self.nodes)

    @property
    def size(self) -> int:
        return len(self.nodes)

    def label_index(self, node_id: int) -> int:
        """Class a node predicts: its majority, or its parent's if no training case reached it."""
        node = self.nodes[node_id]
        if sum(node.class_counts) > 1e-6 or node.parent_id is None:
            return max_class(np.array(node.class_counts))
        return max_class(np.array(self.nodes[node.parent_id].class_counts))

    def leaves(self) -> list[Leaf]:
        """Every leaf with its path, left to right."""
        found: list[Leaf] = []
        stack: list[tuple[int, tuple[Condition, ...]]] = [(0, ())]
        while stack:
            node_id, path = stack.pop()
            node = self.nodes[node_id]
            if node.is_leaf:
                label = self.classes[self.label_index(node_id)]
                found.append(Leaf(node_id, path, node.class_counts, label))
                continue
            for branch in reversed(range(len(node.children))):
                stack.append((node.children[branch], path + (node.edge(branch),)))
        return found

    def apply(self, data: Any) -> np.ndarray:
        """Leaf node id of each case (`data`: a frame, or an array in `features` order)."""
        matrix = encode_like(data, self.features)
        index = {name: position for position, name in enumerate(self.feature_names)}
        leaf_of = np.empty(matrix.shape[0], dtype=np.intp)
        stack = [(0, np.arange(matrix.shape[0]))]
        while stack:
            node_id, rows = stack.pop()
            node = self.nodes[node_id]
            if node.is_leaf:
                leaf_of[rows] = node_id
                continue
            column = matrix[rows, index[str(node.attr)]]
            if node.categories is not None:
                branches = column.astype(np.intp)
            else:
                branches = np.where(column <= float(node.threshold), 0, 1)
            for branch, child in enumerate(node.children):
                stack.append((child, rows[branches == branch]))
        return leaf_of

    def probabilities(self, leaf_ids: np.ndarray) -> np.ndarray:
        """Class fractions at each given leaf (its parent's for a leaf no training case reached)."""
        table = np.array([self._fractions(node.node_id) for node in self.nodes])
        return table[leaf_ids]

    def _fractions(self, node_id: int) -> np.ndarray:
        node = self.nodes[node_id]
        counts = np.array(node.class_counts, dtype=float)
        if counts.sum() <= 1e-6 and node.parent_id is not None:
            counts = np.array(self.nodes[node.parent_id].class_counts, dtype=float)
        total = counts.sum()
        return counts / total if total > 0 else counts

    def to_frame(self) -> pl.DataFrame:
        """One row per node; `model_json` (the same on every row) holds classes and features."""
        model = json.dumps(
            {
                "format": FRAME_FORMAT,
                "learner": self.learner,
                "features": [
                    {"name": f.name, "categories": None if f.categories is None
                     else list(f.categories)}
                    for f in self.features
                ],
                "classes": [_json_label(label) for label in self.classes],
                "params": dict(self.params),
            }
        )
        rows = [
            {
                "node_id": node.node_id,
                "parent_id": node.parent_id,
                "branch": node.branch,
                "attr": node.attr,
                "threshold": node.threshold,
                "categories": None if node.categories is None else list(node.categories),
                "class_counts": list(node.class_counts),
                "label": str(self.classes[self.label_index(node.node_id)]),
                "model_json": model,
            }
            for node in self.nodes
        ]
        return pl.DataFrame(rows, schema=NODE_SCHEMA)

    @classmethod
    def from_frame(cls, frame: pl.DataFrame) -> LearnedTree:
        missing = [name for name in NODE_SCHEMA if name not in frame.columns]
        if missing:
            raise ValueError(f"tree frame lacks the columns {missing}")
        if frame.height == 0:
            raise ValueError("tree frame has no rows")
        model = json.loads(frame["model_json"][0])
        if model.get("format") != FRAME_FORMAT:
            raise ValueError(f"tree frame format {model.get('format')} is not {FRAME_FORMAT}")
        rows = frame.sort("node_id").to_dicts()
        children: dict[int, list[tuple[int, int]]] = {}
        for row in rows:
            if row["parent_id"] is not None:
                children.setdefault(row["parent_id"], []).append((row["branch"], row["node_id"]))
        nodes = tuple(_node_from_row(row, children.get(row["node_id"], [])) for row in rows)
        features = tuple(
            Feature(f["name"], None if f["categories"] is None else tuple(f["categories"]))
            for f in model["features"]
        )
        return cls(model["learner"], features, tuple(model["classes"]), nodes, model["params"])


NODE_SCHEMA = {
    "node_id": pl.Int64,
    "parent_id": pl.Int64,
    "branch": pl.Int64,
    "attr": pl.String,
    "threshold": pl.Float64,
    "categories": pl.List(pl.String),
    "class_counts": pl.List(pl.Float64),
    "label": pl.String,
    "model_json": pl.String,
}


def _node_from_row(row: Mapping[str, Any], children: Sequence[tuple[int, int]]) -> TreeNode:
    categories = row["categories"]
    return TreeNode(
        node_id=row["node_id"],
        parent_id=row["parent_id"],
        branch=row["branch"],
        attr=row["attr"],
        threshold=row["threshold"],
        categories=None if categories is None else tuple(categories),
        class_counts=tuple(row["class_counts"]),
        children=tuple(node_id for _, node_id in sorted(children)),
    )


def plain_value(value: Any) -> Any:
    """A numpy scalar as the Python value (labels and parameters stored as JSON)."""
    return value.item() if isinstance(value, np.generic) else value


def _json_label(label: Any) -> Any:
    value = plain_value(label)
    if not isinstance(value, str | int | float | bool):
        raise ValueError(f"class label {value!r} cannot be stored as JSON")
    return value


def as_learned_tree(model: Any) -> LearnedTree:
    """The LearnedTree of a fitted C45Classifier, CartClassifier or scikit-learn
    DecisionTreeClassifier (a LearnedTree is returned as it is)."""
    if isinstance(model, LearnedTree):
        return model
    learned = getattr(model, "learned_tree_", None)
    if isinstance(learned, LearnedTree):
        return learned
    if hasattr(getattr(model, "tree_", None), "children_left"):
        return learned_tree_from_sklearn(model)
    raise ValueError(f"{type(model).__name__} is not a fitted tree learner")


class FittedTreeMixin:
    """predict and the fitted-tree guard shared by the estimators that hold a LearnedTree."""

    def predict(self, X: Any) -> np.ndarray:
        proba = self.predict_proba(X)
        return self.classes_[np.argmax(proba, axis=1)]

    def _fitted_tree(self) -> LearnedTree:
        tree = getattr(self, "learned_tree_", None)
        if tree is None:
            # Imported here: scikit-learn is heavy, and most users of this module (the search,
            # the stages' configs) never fit a tree (locomo/learn/__init__.py).
            from sklearn.exceptions import NotFittedError

            raise NotFittedError(f"this {type(self).__name__} is not fitted yet; call fit first")
        return tree


# A fitted scikit-learn DecisionTreeClassifier (a CartClassifier's, or one fitted elsewhere)
# as a LearnedTree: here rather than in cart.py, so that as_learned_tree needs no import of it.

def node_counts(estimator: Any) -> np.ndarray:
    """Training class counts per node, shape (nodes, classes of the estimator).

    Since scikit-learn 1.4.1 `tree_.value` holds class fractions, before that counts; scaling
    the row-normalised values by the node's (weighted) case count is right for both.
    """
    values = estimator.tree_.value[:, 0, :]
    fractions = values / values.sum(axis=1, keepdims=True)
    counts = fractions * estimator.tree_.weighted_n_node_samples[:, None]
    rounded = np.rint(counts)
    return np.where(np.abs(counts - rounded) < 1e-9, rounded, counts)


def learned_tree_from_sklearn(
    estimator: Any,
    features: Sequence[Feature] | None = None,
    classes: Sequence[Any] | None = None,
    params: dict[str, Any] | None = None,
) -> LearnedTree:
    """A fitted DecisionTreeClassifier as a LearnedTree (node ids renumbered in preorder).

    Without `classes`, the estimator's `classes_` are used; with them, the estimator's classes
    are taken as indices into `classes` (as CartClassifier fits on class codes).
    """
    sk = estimator.tree_
    if features is None:
        names = getattr(estimator, "feature_names_in_", None)
        names = list(names) if names is not None else [f"x{i}" for i in range(sk.n_features)]
        features = [Feature(str(name)) for name in names]
    if classes is None:
        classes, columns = tuple(plain_value(c) for c in estimator.classes_), None
    else:
        columns = np.asarray(estimator.classes_, dtype=np.intp)
    counts = node_counts(estimator)
    nodes = _preorder_nodes(sk, counts, features, len(classes), columns)
    return LearnedTree("cart", tuple(features), tuple(classes), nodes, dict(params or {}))


def _preorder_nodes(
    sk: Any, counts: np.ndarray, features: Sequence[Feature], n_classes: int,
    columns: np.ndarray | None,
) -> tuple[TreeNode, ...]:
    order: list[tuple[int, int | None, int | None]] = []
    stack: list[tuple[int, int | None, int | None]] = [(0, None, None)]
    while stack:
        sk_id, parent, branch = stack.pop()
        order.append((sk_id, parent, branch))
        new_id = len(order) - 1
        if sk.children_left[sk_id] != SKLEARN_LEAF:
            stack.append((int(sk.children_right[sk_id]), new_id, 1))
            stack.append((int(sk.children_left[sk_id]), new_id, 0))
    children: dict[int, list[int]] = {}
    for new_id, (_, parent, _) in enumerate(order):
        if parent is not None:
            children.setdefault(parent, []).append(new_id)
    nodes = []
    for new_id, (sk_id, parent, branch) in enumerate(order):
        is_leaf = sk.children_left[sk_id] == SKLEARN_LEAF
        full = np.zeros(n_classes)
        if columns is None:
            full[:] = counts[sk_id]
        else:
            full[columns] = counts[sk_id]
        nodes.append(TreeNode(
            node_id=new_id,
            parent_id=parent,
            branch=branch,
            attr=None if is_leaf else features[int(sk.feature[sk_id])].name,
            threshold=None if is_leaf else float(sk.threshold[sk_id]),
            categories=None,
            class_counts=tuple(float(c) for c in full),
            children=tuple(children.get(new_id, [])),
        ))
    return tuple(nodes)
