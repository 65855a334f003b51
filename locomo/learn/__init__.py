"""Learning paper 1's guideposts: C4.5 (J48 semantics, the default), scikit-learn's CART, and the
extraction of one guidepost per time-slice tree."""

from locomo.learn.arff import ArffData, read_arff
from locomo.learn.c45 import C45Classifier, export_text, j48_text
from locomo.learn.cart import CartClassifier
from locomo.learn.data import Feature
from locomo.learn.guideposts import (
    Guidepost,
    GuidepostOptions,
    extract_guideposts,
    guidepost_consistency,
    guideposts_from_frame,
    guideposts_from_records,
    guideposts_to_frame,
    guideposts_to_records,
    merge_conditions,
)
from locomo.learn.learners import build_learner, fit_slice_trees
from locomo.learn.storage import tree_from_frame, tree_to_frame
from locomo.learn.tree import Condition, Leaf, LearnedTree, TreeNode, as_learned_tree

__all__ = [
    "ArffData",
    "C45Classifier",
    "CartClassifier",
    "Condition",
    "Feature",
    "Guidepost",
    "GuidepostOptions",
    "Leaf",
    "LearnedTree",
    "TreeNode",
    "as_learned_tree",
    "build_learner",
    "export_text",
    "extract_guideposts",
    "fit_slice_trees",
    "guidepost_consistency",
    "guideposts_from_frame",
    "guideposts_from_records",
    "guideposts_to_frame",
    "guideposts_to_records",
    "j48_text",
    "merge_conditions",
    "read_arff",
    "tree_from_frame",
    "tree_to_frame",
]
