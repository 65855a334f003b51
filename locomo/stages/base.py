"""What a stage is: a plain function from (config, input datasets) to one output dataset."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from omegaconf import DictConfig

from locomo.lake import Dataset, DatasetWriter

# The catalogue keys of a dataset made in one world (`env`) by one robot (Stage.catalogue_keys).
WORLD_KEYS = ("robot.name", "env.chair_height_mm if env.chair.present", "env.slope_deg",
              "env.friction")


@dataclass(frozen=True)
class StageContext:
    """Everything a stage's build function may use besides the writer."""

    cfg: DictConfig
    inputs: dict[str, Dataset]
    workers: int
    environment: str | None = None
    # What the build measured of its own work (e.g. generate's physics time), for the stage's
    # entry in metrics.json; not part of the dataset, empty when the dataset is reused.
    stats: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Stage:
    """A pipeline step.

    `reads` returns the part of the config the stage depends on: it is hashed into the dataset
    id, so it must hold every value that changes the output and nothing else. Stages with
    `per_environment` run once for each environment the experiment evaluates.
    `catalogue_keys` are dotted paths into `reads`' output (`PATH if GUARD`: null where GUARD
    is false) whose values tell its datasets apart in the card's key_config, `lake ls`,
    `Lake.scan` and the sweep summaries (locomo.lake.ids.catalogue_key). `checks` are the
    config checks only this stage needs (e.g. slice instants inside the motion, the motion
    library it runs and what that needs of the robot): each raises locomo.config.ConfigError,
    and `validate` runs them once, before any stage, for the stages in the config's pipeline
    only; `build` does not repeat them.
    """

    name: str
    schema_version: int
    inputs: tuple[str, ...]
    reads: Callable[[DictConfig], dict[str, Any]]
    build: Callable[[StageContext, DatasetWriter], None]
    per_environment: bool = False
    catalogue_keys: tuple[str, ...] = ()
    checks: tuple[Callable[[DictConfig], None], ...] = ()
