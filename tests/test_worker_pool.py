"""One persistent worker pool per run: the same workers for every call, what they build kept
until the pool closes, results identical to fresh processes, per-task progress, no banner."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from locomo.episodes import run_standup, world_for
from locomo.motions.standup import standup_library
from locomo.parallel import parallel_map, resources, worker_pool
from locomo.robots.spec import load_robot_spec
from locomo.sim.config import load_env_config
from locomo.standup_library import library_tasks


def _pid_after(seconds: float) -> int:
    time.sleep(seconds)
    return os.getpid()


def _count(_: int) -> int:
    """How many tasks this process has run while its resources lived."""
    counter = resources().get("test_counter", dict)
    counter["n"] = counter.get("n", 0) + 1
    return counter["n"]


def _sleep(seconds: float) -> float:
    time.sleep(seconds)
    return seconds


def _world_id(task) -> int:
    return id(world_for(task.robot, task.env, task.seed))


def test_one_pool_serves_every_call_and_keeps_its_workers_resources() -> None:
    with worker_pool(2) as pool:
        first = parallel_map(_pid_after, [0.2] * 4, workers=2, chunk_size=1)
        second = parallel_map(_pid_after, [0.2] * 4, workers=2, chunk_size=1)
        assert set(first) == set(second) and len(set(first)) == 2 and os.getpid() not in first
        counts = parallel_map(_count, list(range(6)), workers=2, chunk_size=1)
        counts += parallel_map(_count, list(range(6)), workers=2, chunk_size=1)
        assert max(counts) > 6 // 2, "the second call's tasks counted on from the first's"
        assert pool.startup_s is not None and pool.startup_s > 0
    with worker_pool(2):  # a new pool: new workers, new resources
        assert set(parallel_map(_pid_after, [0.2] * 2, workers=2, chunk_size=1)) \
            .isdisjoint(first)


def test_a_worker_builds_a_world_once_and_restored_episodes_are_identical() -> None:
    library = standup_library("hoap1", n_motions=3, settle_ms=200)
    _, tasks = library_tasks(load_robot_spec("hoap1"), load_env_config("chair"), library, 0)
    order = [tasks[0], tasks[1], tasks[2], tasks[0]]
    fresh = parallel_map(run_standup, [tasks[0]], workers=1)[0]
    with worker_pool(2):
        worlds = parallel_map(_world_id, order, workers=2, chunk_size=4)  # one worker
        runs = parallel_map(run_standup, order, workers=2, chunk_size=4)
    assert len(set(worlds)) == 1
    for again in (runs[0], runs[3]):
        assert again.outcome == fresh.outcome
        assert np.array_equal(again.recording.q, fresh.recording.q)
        assert all(np.array_equal(v, fresh.recording.values[k])
                   for k, v in again.recording.values.items())
    assert not np.array_equal(runs[1].recording.q, runs[0].recording.q)


def test_progress_advances_per_task_within_a_chunk(capsys: pytest.CaptureFixture) -> None:
    parallel_map(_sleep, [0.4] * 4, workers=2, desc="sleeps", progress=True, chunk_size=4)
    err = capsys.readouterr().err
    assert "2/4" in err and "4/4" in err


def test_workers_print_no_pybullet_banner() -> None:
    script = Path(__file__).with_name("_quiet_pool.py")
    done = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                          cwd=Path(__file__).resolve().parents[1], check=True)
    assert done.stdout.strip() == "[1, 2, 3, 4]", done.stdout


def test_workers_first_used_by_a_thread_that_ends_outlive_it() -> None:
    """The pipeline's environment threads (and a stage's) end before the pool does: workers
    they started must live on (Linux sends a worker's die-with-parent signal when the thread
    that spawned it ends)."""
    import threading

    with worker_pool(2) as pool:
        first_user = threading.Thread(
            target=lambda: parallel_map(_pid_after, [0.0] * 2, workers=2, chunk_size=1))
        first_user.start()
        first_user.join()
        time.sleep(0.5)  # a signal from the thread's end would have arrived by now
        assert all(process.is_alive() for process in pool._executor._processes.values())
        assert len(set(parallel_map(_pid_after, [0.1] * 4, workers=2, chunk_size=1))) == 2


def test_workers_launched_early_import_while_the_caller_works() -> None:
    with worker_pool(2) as pool:
        pool.launch_workers()
        launched = set(pool._executor._processes)
        assert len(launched) == 2  # spawned at once; the first map waits for their imports
        assert set(parallel_map(_pid_after, [0.1] * 4, workers=2, chunk_size=1)) <= launched
        assert pool.startup_s is not None and pool.start() == 0.0
