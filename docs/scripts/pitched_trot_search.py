"""Cross-entropy search over the pitched walking trot's gait numbers (the keys of
docs/scripts/pitched_trot_pages.py), scored as locomo.tuning.pages scores a page: the tuning
config's objective (physical penalties included) over the nominal world and the perturbation
suite's acceptance set (never its evaluation set), aggregated as the config says. Each
candidate's pages are written by the generator's inverse kinematics (so the search moves gait
numbers, not joint angles) and played from the start of the entry page to_pitch_trot, the
start state saved once per process and world. A candidate the generator refuses (a target out
of reach or outside the joint limits) scores BLOWN_UP_SCORE.

    python docs/scripts/pitched_trot_search.py conf/tuning/forward_pitched_trot.yaml \\
        --workers 2 [KEY=VALUE ...]   # start values; prints the best keys as KEY=VALUE
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import pitched_trot_pages as gen  # noqa: E402

from locomo.motions.locomotion import page_library, with_cycles  # noqa: E402
from locomo.parallel import parallel_map, worker_pool  # noqa: E402
from locomo.tuning import pages as tp  # noqa: E402
from locomo.tuning.cem import cem_maximise  # noqa: E402

LIBRARY = Path(__file__).resolve().parents[2] / "conf/motion/pages/darwin_op.yaml"
ENTRY = "to_pitch_trot"
# The searched keys and their bounds (mm, deg, s): inside them the generator's keyframes are
# mostly inside the joint limits (docs/scripts/crawl_reach_bound.py: the flat-foot window at
# 15 deg nose up and 156 mm is -139.5..-45.5 mm behind the hip).
BOUNDS = {"stride_mm": (96.0, 120.0), "foot_centre_mm": (-106.0, -94.0),
          "roll_back_deg": (0.0, 20.0), "pitch_deg": (12.0, 18.0),
          "hip_height_mm": (152.0, 158.0), "foot_lift_mm": (10.0, 35.0),
          "hand_lift_mm": (10.0, 35.0), "swing_s": (0.15, 0.4), "plant_s": (0.1, 0.35),
          "overlap_s": (0.05, 0.3), "arm_spread_deg": (0.0, 15.0)}


def library_of(g: dict, motion, joint_names):
    """The page library with this candidate's pitched trot pages."""
    text = gen.pages_text(g)
    old = LIBRARY.read_text()
    marker = "  # --- The pitched walking trot"
    if marker in old:
        old = old[:old.index(marker)].rstrip("\n") + "\n"
    raw = yaml.safe_load(old.rstrip("\n") + "\n\n" + text)
    return page_library(replace(motion, pages=raw), joint_names)


def rollout(task: tuple[str, dict, str]) -> float:
    """One candidate's score in one world (worker process)."""
    config, g, world = task
    tuning = tp.load_tuning(config)
    tuning.tune.page = ENTRY
    b = tp.bench(tuning, None, world)
    run = tp.run_of(tuning, b.motion)
    run = type(run)(**{**run.__dict__, "cycles": tuning.cycles})
    try:
        library = library_of(g, b.motion, b.world.robot.joint_names)
    except (SystemExit, ValueError):
        return tp.BLOWN_UP_SCORE
    library = tp._without_next(with_cycles(library, run), run.cycle_page)
    summary = tp.evaluate_library(tuning, b, run, library, ENTRY)
    return tp.score(tuning.objective, run.direction, summary)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("config")
    parser.add_argument("values", nargs="*")
    parser.add_argument("--workers", type=int, default=1)
    args = parser.parse_intermixed_args()
    tuning = tp.load_tuning(args.config)
    worlds = tp.world_names(tuning)
    g0 = dict(gen.DEFAULTS)
    for item in args.values:
        key, _, value = item.partition("=")
        g0[key] = float(value)
    keys = list(BOUNDS)
    low = np.array([BOUNDS[k][0] for k in keys])
    high = np.array([BOUNDS[k][1] for k in keys])
    x0 = np.clip([g0[k] for k in keys], low, high)

    def as_g(x: np.ndarray) -> dict:
        return {**g0, **{k: float(v) for k, v in zip(keys, x, strict=True)}}

    def many(xs: list[np.ndarray]) -> list[float]:
        tasks = [(args.config, as_g(x), w) for x in xs for w in worlds]
        flat = parallel_map(rollout, tasks, args.workers, desc="search", progress=False)
        return [tp.aggregate_worlds(tuning, flat[i * len(worlds):(i + 1) * len(worlds)])
                for i in range(len(xs))]

    with worker_pool(args.workers):
        result = cem_maximise(lambda x: many([x])[0], x0, low, high, tuning.search, many,
                              lambda m: print(m, file=sys.stderr, flush=True))
    best = as_g(result.best_x)
    print(json.dumps({"score": result.best_score, "history": result.history}), file=sys.stderr)
    print(" ".join(f"{k}={best[k]:.4g}" for k in keys))


if __name__ == "__main__":
    main()
