"""The MCAP episode recording's cost in two checkouts of locomo, side by side: the CPU seconds
of recording the library's first training motions' MCAP episodes (what generate records per
episode with `lake.mcap=true`: joint states, stability values, every link's frame, the scene;
locomo.episodes.write_episode), with a digest of the files' bytes, so a speed-up is seen to
change no bit.

    python benchmarks/mcap_ab.py OLD_CHECKOUT NEW_CHECKOUT [--rounds 5] [--motions 8]

Each round runs OLD and NEW (OLD first in odd rounds, NEW first in even ones), each in a fresh
process importing its own `locomo` (checked: benchmarks/ab.py): the motions are simulated first
(not timed), their episodes recorded once untimed, then REPEATS times, timed in process CPU
seconds (user + sys). Other processes on a loaded machine slow both sides alike but add noise:
compare several rounds (median, mean and range printed), with the load average beside each.
Not part of `python -m benchmarks`: it measures code changes, not the code.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import sys
from pathlib import Path
from typing import Any

REPEATS = 3  # timed recordings of every episode per side and round (after one untimed warm-up)


def recording_cost(n_motions: int) -> dict[str, Any]:
    """In this process (its `locomo`): CPU seconds per MCAP episode of the first n training
    motions, and a digest of their bytes."""
    from benchmarks.training import training_tasks
    from locomo.episodes import run_standup, world_for, write_episode
    from locomo.lake import McapEpisodeWriter

    metadata = {"dataset_id": "benchmark", "stage": "bench_generate", "robot": "hoap1",
                "env": "chair", "config_hash": "benchmark"}
    tasks = training_tasks(n_motions)
    played = [(task, run_standup(task).recording) for task in tasks]

    def record_all() -> list[bytes]:
        files = []
        for task, recording in played:
            with McapEpisodeWriter() as episode:
                write_episode(episode, world_for(task.robot, task.env, task.seed), recording,
                              metadata)
            files.append(episode.data())
        return files

    files = record_all()  # imports, schemas and caches warmed before timing
    started = os.times()
    for _ in range(REPEATS):
        record_all()
    ended = os.times()
    cpu_s = (ended.user - started.user) + (ended.system - started.system)
    digest = hashlib.sha256(b"".join(files)).hexdigest()[:16]
    return {"cpu_s_per_episode": cpu_s / (REPEATS * len(played)), "digest": digest,
            "ticks": sum(len(recording.t_s) for _, recording in played)}


def main(argv: list[str] | None = None) -> int:
    from benchmarks.ab import rounds, run_in_checkout, summary  # (not in an old checkout)

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old", type=Path)
    parser.add_argument("new", type=Path)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--motions", type=int, default=8)
    args = parser.parse_args(argv)
    here = Path(__file__)
    ratios, same = rounds(
        args.old, args.new, args.rounds,
        lambda checkout: run_in_checkout(checkout, here, "recording_cost", args.motions),
        lambda side: side["cpu_s_per_episode"],
        lambda old, new: (f"old {1000 * old['cpu_s_per_episode']:.1f} ms, new "
                          f"{1000 * new['cpu_s_per_episode']:.1f} ms CPU per episode "
                          f"({new['ticks']} ticks in {args.motions})"))
    print(f"MCAP recording: {summary(ratios)}; files {'identical' if same else 'DIFFER'}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
