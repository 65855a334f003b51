"""Learning paper 1's guideposts: C4.5 (J48 semantics, the default), scikit-learn's CART, and the
extraction of one guidepost per time-slice tree.

The names below are imported on first use (PEP 562): scikit-learn's import costs about a second
of CPU, and every `python -m locomo` and every worker process imports this package through
`locomo.learn.config` or the search's `Guidepost`, most of them without fitting a tree."""

from __future__ import annotations

import importlib
from typing import Any

# Each public name and the submodule that defines it.
_SOURCES: dict[str, str] = {
    "ArffData": "arff", "read_arff": "arff",
    "C45Classifier": "c45", "export_text": "c45", "j48_text": "c45",
    "CartClassifier": "cart",
    "Feature": "data",
    "Guidepost": "guideposts", "GuidepostOptions": "guideposts",
    "extract_guideposts": "guideposts", "guidepost_consistency": "guideposts",
    "guideposts_from_frame": "guideposts", "guideposts_from_records": "guideposts",
    "guideposts_to_frame": "guideposts", "guideposts_to_records": "guideposts",
    "merge_conditions": "guideposts",
    "build_learner": "learners", "fit_slice_trees": "learners",
    "tree_from_frame": "storage", "tree_to_frame": "storage",
    "Condition": "tree", "Leaf": "tree", "LearnedTree": "tree", "TreeNode": "tree",
    "as_learned_tree": "tree",
}

__all__ = sorted(_SOURCES)


def __getattr__(name: str) -> Any:
    if name not in _SOURCES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{_SOURCES[name]}"), name)
    globals()[name] = value  # later lookups skip __getattr__
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_SOURCES))

