"""Fitted trees to and from polars frames (one row per node), for Parquet in the lake."""

from __future__ import annotations

from typing import Any

import polars as pl

from locomo.learn.c45 import C45Classifier
from locomo.learn.tree import LearnedTree, as_learned_tree


def tree_to_frame(model: Any) -> pl.DataFrame:
    """Nodes of a fitted C45Classifier or CartClassifier (or a LearnedTree) as rows.

    Columns: node_id, parent_id, branch, attr, threshold, categories, class_counts, label and
    model_json (learner, features, classes and parameters; the same on every row).
    """
    return as_learned_tree(model).to_frame()


def tree_from_frame(frame: pl.DataFrame) -> C45Classifier:
    """A fitted C45Classifier from `tree_to_frame` output; predict works on it."""
    return C45Classifier.from_learned_tree(LearnedTree.from_frame(frame))
