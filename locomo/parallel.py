"""Run many independent tasks (simulated episodes) in a process pool, results in task order.

Each task's result depends only on the task (its seed travels with it), so the results are
the same, bit for bit, for any number of workers. Worker processes are started with `spawn`:
forking a process whose polars/BLAS thread pools are live can deadlock, and a fresh process
also guarantees every worker builds its own pybullet client.

With $LOCOMO_EXECUTOR=ray (the `executor=ray` config) the chunks run as Ray tasks instead, on
the Ray instance this process is connected to (inside a Ray-launched sweep job: the sweep's
cluster), else on the one at $RAY_ADDRESS, else on a new local one. The same chunk function
runs either way, so the results are the same, bit for bit.
"""

from __future__ import annotations

import ctypes
import math
import multiprocessing
import os
import pickle
import signal
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_EXCEPTION, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any, TypeVar

from tqdm import tqdm

T = TypeVar("T")
R = TypeVar("R")

JOBS_ENV = "LOCOMO_PARALLEL_JOBS"
PROGRESS_ENV = "LOCOMO_PROGRESS"
# Put in front of every progress bar's label, so that each job of a sweep shows its own bars.
PROGRESS_LABEL_ENV = "LOCOMO_PROGRESS_LABEL"
EXECUTOR_ENV = "LOCOMO_EXECUTOR"
EXECUTORS = ("local", "ray")
_CHUNKS_PER_WORKER = 8


class TaskError(RuntimeError):
    """A task raised; the message names the task index and the original error."""


def usable_cores() -> int:
    """The cores this process may run on (a SLURM allocation, a taskset), else all of them."""
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1


def default_workers() -> int:
    """Usable cores, shared between $LOCOMO_PARALLEL_JOBS concurrent jobs; at least 1."""
    cores = usable_cores()
    raw = os.environ.get(JOBS_ENV, "").strip()
    if not raw:
        return max(1, cores)
    try:
        jobs = int(raw)
    except ValueError:
        raise ValueError(f"{JOBS_ENV}={raw!r} is not an integer") from None
    if jobs < 1:
        raise ValueError(f"{JOBS_ENV}={raw!r} must be >= 1")
    return max(1, cores // jobs)


def parallel_map(
    fn: Callable[[T], R],
    tasks: Sequence[T],
    workers: int | None = None,
    desc: str = "tasks",
    *,
    unit: str = "task",
    progress: bool | None = None,
    chunk_size: int | None = None,
    executor: str | None = None,
) -> list[R]:
    """[fn(task) for task in tasks], run by `workers` processes (None: default_workers()).

    workers=1 runs in this process (with the local executor). progress=None shows a bar only
    when stderr is a terminal (or $LOCOMO_PROGRESS=1). Tasks go to workers in chunks so that
    many short tasks stay cheap. executor=None: $LOCOMO_EXECUTOR, else "local".
    """
    workers = default_workers() if workers is None else workers
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers={workers!r} must be an int >= 1")
    executor = executor or chosen_executor()
    tasks = list(tasks)
    with tqdm(total=len(tasks), desc=_label(desc), unit=unit, disable=not _show(progress),
              file=sys.stderr, dynamic_ncols=True) as bar:
        if executor == "ray" and tasks:
            return _run_ray(fn, tasks, desc, bar, chunk_size)
        if workers == 1 or len(tasks) <= 1:
            return _run_here(fn, tasks, desc, bar)
        return _run_pool(fn, tasks, workers, desc, bar, chunk_size)


def chosen_executor() -> str:
    """$LOCOMO_EXECUTOR (local or ray), else local."""
    raw = os.environ.get(EXECUTOR_ENV, "").strip() or "local"
    if raw not in EXECUTORS:
        raise ValueError(f"{EXECUTOR_ENV}={raw!r} is not one of {', '.join(EXECUTORS)}")
    return raw


def _label(desc: str) -> str:
    prefix = os.environ.get(PROGRESS_LABEL_ENV, "").strip()
    return f"{prefix} {desc}" if prefix else desc


def _show(progress: bool | None) -> bool:
    if progress is not None:
        return progress
    return os.environ.get(PROGRESS_ENV) == "1" or sys.stderr.isatty()


def _run_here(fn: Callable[[T], R], tasks: list[T], desc: str, bar: tqdm) -> list[R]:
    results = []
    for index, task in enumerate(tasks):
        results.extend(_run_chunk(fn, index, [task], desc))
        bar.update(1)
    return results


def _run_pool(
    fn: Callable[[T], R],
    tasks: list[T],
    workers: int,
    desc: str,
    bar: tqdm,
    chunk_size: int | None,
) -> list[R]:
    _check_picklable(fn, desc)
    size = chunk_size or _chunk_size(len(tasks), workers)
    starts = range(0, len(tasks), size)
    workers = min(workers, len(starts))
    try:
        chunk_results = _collect_chunks(fn, tasks, workers, desc, bar, starts, size)
    except BrokenProcessPool:
        raise RuntimeError(
            f"{desc}: a worker process died (killed, out of memory, or the main module cannot "
            f"be re-imported by a spawned process, e.g. code read from stdin)"
        ) from None
    return [result for start in starts for result in chunk_results[start]]


PR_SET_PDEATHSIG = 1  # prctl option: signal to receive when the parent process dies


def die_with_parent() -> None:
    """Worker start-up: ask Linux to end this worker when the run that started it dies (a
    killed run must not leave workers simulating on); elsewhere there is no such call. Also
    used by sweep jobs running in a launcher's worker processes (joblib's loky)."""
    if sys.platform.startswith("linux"):
        ctypes.CDLL(None).prctl(PR_SET_PDEATHSIG, signal.SIGTERM)


def _collect_chunks(
    fn: Callable[[T], R],
    tasks: list[T],
    workers: int,
    desc: str,
    bar: tqdm,
    starts: range,
    size: int,
) -> dict[int, list[R]]:
    context = multiprocessing.get_context("spawn")
    chunk_results: dict[int, list[R]] = {}
    with ProcessPoolExecutor(max_workers=workers, mp_context=context,
                             initializer=die_with_parent) as pool:
        pending: dict[Future[list[R]], int] = {
            pool.submit(_run_chunk, fn, start, tasks[start : start + size], desc): start
            for start in starts
        }
        while pending:
            done, _ = wait(pending, return_when=FIRST_EXCEPTION)
            for future in done:
                start = pending.pop(future)
                if future.exception() is not None:
                    pool.shutdown(wait=True, cancel_futures=True)
                    raise future.exception()  # type: ignore[misc]
                chunk_results[start] = future.result()
                bar.update(len(chunk_results[start]))
    return chunk_results


def _chunk_size(n_tasks: int, slots: int) -> int:
    """Tasks per chunk: a few chunks per worker slot, so a slow chunk does not idle the rest."""
    return max(1, math.ceil(n_tasks / (slots * _CHUNKS_PER_WORKER)))


def connect_ray(ray: Any, init: dict[str, Any]) -> bool:
    """Join the Ray instance this process already has, else ray.init(**init) (which joins the
    cluster at init["address"] or $RAY_ADDRESS, or starts a local instance); True if a new
    connection was made here (and is the caller's to close)."""
    if ray.is_initialized():
        return False
    if not (init.get("address") or os.environ.get("RAY_ADDRESS")):
        # A new local instance needs no dashboard; an existing cluster refuses the option.
        init = {"include_dashboard": False, **init}
    ray.init(**init)
    return True


def _run_ray(
    fn: Callable[[T], R], tasks: list[T], desc: str, bar: tqdm, chunk_size: int | None
) -> list[R]:
    """Chunks as Ray tasks, sized for the whole cluster's CPUs; results in task order."""
    import ray

    connect_ray(ray, {"log_to_driver": False})
    cpus = max(1, int(ray.cluster_resources().get("CPU", 1)))
    size = chunk_size or _chunk_size(len(tasks), cpus)
    remote_chunk = ray.remote(_run_chunk)
    pending = {remote_chunk.remote(fn, start, tasks[start : start + size], desc): start
               for start in range(0, len(tasks), size)}
    chunk_results: dict[int, list[R]] = {}
    try:
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            start = pending.pop(done[0])
            chunk_results[start] = _ray_result(ray, done[0])
            bar.update(len(chunk_results[start]))
    finally:
        for ref in pending:
            ray.cancel(ref)
    return [result for start in sorted(chunk_results) for result in chunk_results[start]]


def _ray_result(ray: Any, ref: Any) -> Any:
    """The chunk's results; a task's own error (TaskError) rather than Ray's wrapper."""
    try:
        return ray.get(ref)
    except ray.exceptions.RayTaskError as error:
        raise error.cause from None


def _run_chunk(fn: Callable[[Any], R], first_index: int, chunk: list[Any], desc: str) -> list[R]:
    """Run consecutive tasks; runs in the worker, so a failure names its global task index."""
    results = []
    for offset, task in enumerate(chunk):
        try:
            results.append(fn(task))
        except Exception as error:
            index = first_index + offset
            raise TaskError(
                f"{desc}: task {index} failed: {type(error).__name__}: {error}"
            ) from error
    return results


def _check_picklable(fn: Callable[..., Any], desc: str) -> None:
    """Worker processes receive fn by reference; lambdas and closures cannot be sent."""
    try:
        pickle.dumps(fn)
    except (pickle.PicklingError, AttributeError, TypeError) as error:
        raise ValueError(
            f"{desc}: {fn!r} cannot be sent to worker processes (use a module-level "
            f"function or functools.partial of one): {error}"
        ) from None
