"""The MCAP episode recording's cost in two checkouts of locomo, side by side: the CPU seconds
of recording the library's first training motions' MCAP episodes (what generate records per
episode with `lake.mcap=true`: joint states, stability values, every link's frame, the scene;
locomo.episodes.write_episode), with a digest of the files' bytes, so a speed-up is seen to
change no bit.

    python benchmarks/mcap_ab.py OLD_CHECKOUT NEW_CHECKOUT [--rounds 5] [--motions 8]

Each round runs OLD then NEW, each in a fresh process importing its own `locomo`: the motions
are simulated first (not timed), then their episodes recorded in memory 3 times, timed in
process CPU seconds (user + sys). Other processes on a loaded machine slow both sides alike
but add noise: compare the median of several rounds, with the load average printed beside
each. Not part of `python -m benchmarks`: it measures code changes, not the code.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

REPEATS = 3  # recordings of every episode per side and round (the first warms imports)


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


def measure(checkout: Path, n_motions: int) -> dict[str, Any]:
    """recording_cost in a fresh process importing the checkout's locomo (this file is run
    from the new checkout: an old one may not have it)."""
    here = Path(__file__).resolve()
    code = (f"import json, runpy; cost = runpy.run_path({str(here)!r})['recording_cost']; "
            f"print(json.dumps(cost({n_motions})))")
    env = {**os.environ, "PYTHONPATH": str(checkout)}
    out = subprocess.run([sys.executable, "-c", code], cwd=checkout, env=env, check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old", type=Path)
    parser.add_argument("new", type=Path)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--motions", type=int, default=8)
    args = parser.parse_args(argv)
    ratios, same = [], True
    for k in range(args.rounds):
        old = measure(args.old.resolve(), args.motions)
        new = measure(args.new.resolve(), args.motions)
        ratio = new["cpu_s_per_episode"] / old["cpu_s_per_episode"]
        ratios.append(ratio)
        same = same and old["digest"] == new["digest"]
        print(f"round {k + 1}: old {1000 * old['cpu_s_per_episode']:.1f} ms, new "
              f"{1000 * new['cpu_s_per_episode']:.1f} ms CPU per episode "
              f"({new['ticks']} ticks in {args.motions}), new/old {ratio:.3f}, digests "
              f"{old['digest']} {new['digest']}, load {os.getloadavg()[0]:.2f}", flush=True)
    ratios.sort()
    print(f"MCAP recording: median new/old CPU {ratios[len(ratios) // 2]:.3f} over "
          f"{args.rounds} rounds; files {'identical' if same else 'DIFFER'}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
