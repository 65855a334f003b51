"""The episodes the benchmarks time: the first n motions of the default training library,
HOAP-1 on the chair env, as the generate stage runs them (imported lazily by the benchmarks
that need physics, so `--help` stays fast)."""

from __future__ import annotations

import time

import polars as pl

from locomo.episodes import StandupResult, StandupTask, run_standup, ticks_frame
from locomo.motions.standup import standup_library
from locomo.robots.spec import load_robot_spec
from locomo.sim.config import load_env_config
from locomo.standup_library import library_tasks


def training_tasks(n: int) -> list[StandupTask]:
    """The library's first n training motions, seed 0."""
    library = standup_library("hoap1", n_motions=n)
    return list(library_tasks(load_robot_spec("hoap1"), load_env_config("chair"), library, 0)[1])


def episode_ticks(task: StandupTask) -> pl.DataFrame:
    """One training motion as its per-tick table (what generate stores per episode)."""
    return ticks_frame(0, run_standup(task).recording, task.robot.joint_names)


def timed_standup(task: StandupTask) -> tuple[StandupResult, float]:
    """run_standup and its seconds where it ran (a module-level function: workers import it)."""
    started = time.perf_counter()
    return run_standup(task), time.perf_counter() - started
