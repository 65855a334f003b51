"""The learner a config names: `{"name": "c45", ...}` or `{"name": "cart", ...}`."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from locomo.learn.c45 import C45Classifier
from locomo.learn.cart import CartClassifier

LEARNERS: dict[str, type] = {"c45": C45Classifier, "cart": CartClassifier}
# Sections of the `learner` config group that configure the learn stage, not the estimator.
STAGE_SECTIONS = frozenset({"slices", "guideposts"})


def learner_keys(name: str) -> list[str]:
    """The settings a learner accepts besides `name`."""
    if name not in LEARNERS:
        raise ValueError(f"learner name {name!r} is not one of {sorted(LEARNERS)}")
    return sorted(LEARNERS[name]().get_params())


def build_learner(params: Mapping[str, Any]) -> C45Classifier | CartClassifier:
    """An unfitted estimator from learner settings; unknown names or keys are errors."""
    if "name" not in params:
        raise ValueError(f"learner settings need a 'name' ({' or '.join(sorted(LEARNERS))})")
    name = str(params["name"])
    allowed = learner_keys(name)
    settings = {k: v for k, v in params.items() if k != "name" and k not in STAGE_SECTIONS}
    unknown = sorted(set(settings) - set(allowed))
    if unknown:
        raise ValueError(f"learner {name!r} has no setting {unknown[0]!r} (allowed: {allowed})")
    estimator = LEARNERS[name](**settings)
    if isinstance(estimator, C45Classifier):
        estimator.check_params()
    return estimator


def fit_slice_trees(
    slices_X: Sequence[Any],
    y: Any,
    params: Mapping[str, Any],
    feature_names: Sequence[str] | None = None,
) -> list[C45Classifier | CartClassifier]:
    """One tree per time slice, all with the same settings and the same labels."""
    return [build_learner(params).fit(data, y, feature_names=feature_names) for data in slices_X]
