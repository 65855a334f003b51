"""The executor is a config value: the pipeline hands `executor.name` to the run's pool, and
every parallel_map of the run (the stages pass none) uses it; no environment variable."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
import recording_executor

from locomo.config import compose_config, validate
from locomo.lake import Lake
from locomo.parallel import parallel_map, worker_pool
from locomo.pipeline import run_pipeline
from locomo.plugins import EXECUTORS

TARGET = "recording_executor:run"


@pytest.fixture
def recording() -> Iterator[list[tuple[str, int]]]:
    recording_executor.CALLS.clear()
    yield recording_executor.CALLS
    EXECUTORS.unregister("recording")


def test_parallel_map_uses_the_open_pools_executor(recording) -> None:
    EXECUTORS.register("recording", TARGET)
    with worker_pool(1, "recording"):
        assert parallel_map(abs, [-1, 2, -3], desc="abs") == [1, 2, 3]
    assert parallel_map(abs, [-4]) == [4]  # outside a pool: local
    assert recording == [("abs", 3)]


def test_the_pools_executor_is_looked_up_once(recording, monkeypatch) -> None:
    """The name enters at the pool (or the config): the pool's maps reuse its executor, they
    do not look the name up again."""
    EXECUTORS.register("recording", TARGET)
    lookups: list[str] = []
    get = EXECUTORS.get
    monkeypatch.setattr(EXECUTORS, "get", lambda name: lookups.append(name) or get(name))
    with worker_pool(1, "recording"):
        for _ in range(3):
            parallel_map(abs, [-1, 2], desc="abs")
    assert lookups == ["recording"] and recording == [("abs", 2)] * 3


def test_the_pipeline_gives_the_configs_executor_to_its_pool(recording, tmp_path: Path) -> None:
    cfg = compose_config(["+experiment=standup", "pipeline=[generate]", "motion.n_motions=2",
                          "workers=1", f"lake.root={tmp_path}", "executor.name=recording",
                          f"+plugins.executor.recording={TARGET}"])
    validate(cfg)  # registers the config's executor
    run_pipeline(cfg, Lake(cfg.lake.root))
    # The stage's two training motions went through the config's executor.
    assert sum(n_tasks for _, n_tasks in recording) == 2
