"""scikit-learn's CART (`DecisionTreeClassifier(criterion="entropy")`) behind locomo's interface.

The wrapper takes the same inputs as C45Classifier (arrays or frames, labels of any type) and
exposes the fitted tree as a LearnedTree, so guidepost extraction does not care which learner
grew it. CART needs numeric attributes.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.tree import DecisionTreeClassifier

from locomo.learn.data import Feature, encode_features, encode_like, is_frame, label_vector
from locomo.learn.tree import FittedTreeMixin, LearnedTree, TreeNode

SKLEARN_LEAF = -1


class CartClassifier(FittedTreeMixin, ClassifierMixin, BaseEstimator):
    """CART with the entropy criterion; the settings are DecisionTreeClassifier's."""

    def __init__(
        self,
        max_depth: int | None = None,
        min_samples_split: int = 2,
        min_samples_leaf: int = 2,
        min_impurity_decrease: float = 0.0,
        max_leaf_nodes: int | None = None,
        ccp_alpha: float = 0.0,
        random_state: int = 0,
    ) -> None:
        self.max_depth = max_depth
        self.min_samples_split = min_samples_split
        self.min_samples_leaf = min_samples_leaf
        self.min_impurity_decrease = min_impurity_decrease
        self.max_leaf_nodes = max_leaf_nodes
        self.ccp_alpha = ccp_alpha
        self.random_state = random_state

    def fit(self, X: Any, y: Any, feature_names: Sequence[str] | None = None) -> CartClassifier:
        encoded = encode_features(X, feature_names)
        nominal = [f.name for f in encoded.features if f.is_nominal]
        if nominal:
            raise ValueError(f"CART needs numeric attributes; {nominal} are nominal")
        labels, classes = label_vector(y, encoded.matrix.shape[0])
        estimator = DecisionTreeClassifier(criterion="entropy", **self.get_params())
        estimator.fit(encoded.matrix, labels)
        self.estimator_ = estimator
        self.classes_ = classes
        self.n_features_in_ = len(encoded.features)
        self.__dict__.pop("feature_names_in_", None)
        if is_frame(X) or feature_names is not None:
            self.feature_names_in_ = np.array([f.name for f in encoded.features], dtype=object)
        self.learned_tree_ = learned_tree_from_sklearn(
            estimator, encoded.features, tuple(_plain(c) for c in classes), self.get_params()
        )
        return self

    def predict_proba(self, X: Any) -> np.ndarray:
        """Class fractions at each case's leaf, one column per class of `classes_`."""
        tree = self._fitted_tree()
        matrix = encode_like(X, tree.features)
        fractions = np.zeros((matrix.shape[0], len(self.classes_)))
        # scikit-learn only knows the classes present in y; put its columns in place.
        fractions[:, self.estimator_.classes_] = self.estimator_.predict_proba(matrix)
        return fractions



def _plain(value: Any) -> Any:
    return value.item() if isinstance(value, np.generic) else value


def node_counts(estimator: DecisionTreeClassifier) -> np.ndarray:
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
    estimator: DecisionTreeClassifier,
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
        classes, columns = tuple(_plain(c) for c in estimator.classes_), None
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
