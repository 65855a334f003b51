"""A separate producer process for the lake's concurrency tests (run as a script, not collected).

    python _producer.py ROOT race BARRIER_DIR N_PROCS BUILD_LOG
        wait until N_PROCS producers are ready, then materialize one id; each build appends
        a line to BUILD_LOG. Prints {"id", "reused", "wall_s"} as JSON.
    python _producer.py ROOT hang READY_FILE
        start building (a table and an unfinished MCAP episode), create READY_FILE, then hang
        until killed.
"""

from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path

import polars as pl

from locomo.lake import DatasetWriter, Lake

RACE_CONFIG = {"env": {"slope_deg": 3.0}, "episodes": 4}
HANG_CONFIG = {"env": {"chair_height_mm": 120}, "episodes": 2}


def race_table() -> pl.DataFrame:
    return pl.DataFrame({"episode": [0, 1, 2, 3], "duration_s": [1.0, 1.5, 2.0, 2.5]})


def hang_table() -> pl.DataFrame:
    return pl.DataFrame({"episode": [0, 1], "com_x_m": [0.01, 0.02]})


def _wait_for_peers(barrier: Path, n_procs: int) -> None:
    (barrier / f"ready-{os.getpid()}").touch()
    deadline = time.monotonic() + 60
    while len(list(barrier.glob("ready-*"))) < n_procs:
        if time.monotonic() > deadline:
            raise SystemExit("peers never became ready")
        time.sleep(0.005)


def race(root: Path, barrier: Path, n_procs: int, build_log: Path) -> None:
    def build(writer: DatasetWriter) -> None:
        with open(build_log, "a") as log:
            log.write(f"{os.getpid()}\n")
        time.sleep(0.5)  # long enough that every peer is waiting on the lock
        writer.write_table("episodes", race_table())

    lake = Lake(root)
    _wait_for_peers(barrier, n_procs)
    result = lake.materialize("race", 1, RACE_CONFIG, {}, build)
    print(json.dumps({"id": result.dataset.id, "reused": result.reused, "wall_s": result.wall_s}))


def hang(root: Path, ready: Path) -> None:
    def build(writer: DatasetWriter) -> None:
        writer.write_table("episodes", hang_table())
        episode = writer.mcap_episode("ep0000")
        episode.stability(0.0, {"com_x_m": 0.01})
        ready.touch()
        time.sleep(600)

    Lake(root).materialize("hang", 1, HANG_CONFIG, {}, build)


if __name__ == "__main__":
    root_arg, mode, *rest = sys.argv[1:]
    if mode == "race":
        race(Path(root_arg), Path(rest[0]), int(rest[1]), Path(rest[2]))
    elif mode == "hang":
        hang(Path(root_arg), Path(rest[0]))
    else:
        raise SystemExit(f"unknown mode {mode!r}")
