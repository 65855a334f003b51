"""Worker pools: the speed-up of `workers=2` over `workers=1` on the training library's first
episodes (the real HOAP-1 stand-up motions, early stop as in generation), worker start-up
included, the start-up (spawn, imports) on its own, and the load balance of the pool's chunks:
the chunk order replayed on the serial side's episode times, for equal chunks and for the
pool's shrinking ones (how much longer than a perfect split of the work they take).

    python benchmarks/pool.py [--quick]

Each side runs as a run does: one pool (locomo.parallel.worker_pool) for all its episodes; with
1 worker they run in this process. The sides alternate (serial, pooled, serial, ...) and each
figure is the median of its rounds, with the load average after it. Results must be identical.
Target on 2 cores: >= 1.8x on 100+ episodes. `--quick`: 1 round instead of 3.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run as a script too
from benchmarks import table  # noqa: E402

N_EPISODES = 120
TARGET = 1.8


def timed_pool(tasks: list[Any], workers: int) -> tuple[float, float, list[Any], list[float]]:
    """Wall time of the episodes with a fresh pool (start-up included), its start-up, results,
    each episode's seconds."""
    from benchmarks.training import timed_standup
    from locomo.parallel import parallel_map, worker_pool

    started = time.perf_counter()
    with worker_pool(workers) as pool:
        startup_s = pool.start() if workers > 1 else 0.0
        timed = parallel_map(timed_standup, tasks, workers, desc=f"{workers} worker(s)")
    return time.perf_counter() - started, startup_s, [r for r, _ in timed], [s for _, s in timed]


def makespan_s(episode_s: list[float], bounds: list[tuple[int, int]], workers: int) -> float:
    """When the last worker is done if each takes the next chunk (start, end) as it gets free,
    as the pool's workers do."""
    free_at = [0.0] * workers
    for start, end in bounds:
        first = free_at.index(min(free_at))
        free_at[first] += sum(episode_s[start:end])
    return max(free_at)


def schedule_shortfall(episode_s: list[float], workers: int) -> tuple[float, float]:
    """How much longer than a perfect split (total / workers) the episodes take in the pool's
    chunks, for equal chunks (before issue 17's last lever) and for its shrinking chunks."""
    from locomo.parallel import _chunk_bounds, _chunk_size

    n, ideal = len(episode_s), sum(episode_s) / workers
    equal = _chunk_bounds(n, workers, _chunk_size(n, workers))
    return (makespan_s(episode_s, equal, workers) / ideal - 1,
            makespan_s(episode_s, _chunk_bounds(n, workers, None), workers) / ideal - 1)


def identical(a: list[Any], b: list[Any]) -> bool:
    return all(x.outcome == y.outcome and x.stop == y.stop
               and np.array_equal(x.recording.q, y.recording.q)
               and all(np.array_equal(v, y.recording.values[k])
                       for k, v in x.recording.values.items()) for x, y in zip(a, b, strict=True))


def run(quick: bool) -> list[dict[str, Any]]:
    from benchmarks.training import training_tasks

    tasks = training_tasks(N_EPISODES)
    rounds = 1 if quick else 3
    serial_s, pooled_s, startup_s, loads, same, shortfalls = [], [], [], [], True, []
    for _ in range(rounds):
        wall, _, serial, episode_s = timed_pool(tasks, 1)
        serial_s.append(wall)
        shortfalls.append(schedule_shortfall(episode_s, 2))
        wall, startup, pooled, _ = timed_pool(tasks, 2)
        pooled_s.append(wall)
        startup_s.append(startup)
        loads.append(table.load_average())
        same = same and identical(serial, pooled)
    ratio = table.median(serial_s) / table.median(pooled_s)
    equal, shrinking = (table.median([s[i] for s in shortfalls]) for i in (0, 1))
    mode = " (quick)" if quick else ""
    load = f"load average {', '.join(map(str, loads))}"
    return [
        {"figure": f"speed-up of workers=2 over workers=1, {len(tasks)} episodes{mode}",
         "value": round(ratio, 2), "target": f">= {TARGET}x on 2 cores",
         "met": ratio >= TARGET and same,
         "note": f"{table.median(serial_s):.1f} s vs {table.median(pooled_s):.1f} s incl. "
                 f"start-up; results {'identical' if same else 'DIFFER'}; median of {rounds}; "
                 f"{load}"},
        {"figure": f"worker start-up, 2 workers (spawn + imports){mode}",
         "value": round(table.median(startup_s), 2), "target": "reported", "met": True,
         "note": f"s, paid once per run; median of {rounds}; {load}"},
        {"figure": f"2 workers' time over a perfect split of the episodes, shrinking chunks{mode}",
         "value": round(shrinking, 4), "target": "reported", "met": True,
         "note": f"equal chunks (before): {equal:.4f}; the pool's chunk order replayed on the "
                 f"serial side's episode times (no start-up); median of {rounds}"},
    ]


def main(argv: list[str] | None = None) -> int:
    return table.main(run, __doc__, argv, "1 round instead of 3")


if __name__ == "__main__":
    sys.exit(main())
