"""Stage registry: `pipeline: [generate, slice, ...]` in a config names modules of this package.

Each stage module defines `STAGE: Stage`. Stages never import each other; they meet only through
lake datasets.
"""

from __future__ import annotations

import importlib
import pkgutil

from locomo.stages.base import Stage, StageContext

__all__ = ["Stage", "StageContext", "get_stage", "stage_names"]

_NOT_STAGES = {"base"}


def stage_names() -> list[str]:
    return sorted(
        m.name for m in pkgutil.iter_modules(__path__) if m.name not in _NOT_STAGES
    )


def get_stage(name: str) -> Stage:
    if name not in stage_names():
        raise KeyError(f"unknown stage {name!r}; known stages: {', '.join(stage_names())}")
    return importlib.import_module(f"locomo.stages.{name}").STAGE
