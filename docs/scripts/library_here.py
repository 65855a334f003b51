"""The training library played whole in one of paper 1's environments, outside the search: how
many of its motions stand up there nominally within the search's margins, and how many of those
also pass every world of the acceptance set (what the search's robust acceptance asks). Quoted
in docs/paper1.md ("Library moves relative to the seated posture").

    python docs/scripts/library_here.py ENVIRONMENT RETARGET [--slope RULE] [--levels] [--stride N]
                                        [--successes] [--episodes I,J,...] [--set KEY=VALUE ...]

RETARGET is a `search.retarget` rule (lower_seat_relative, seated_relative, absolute: see
locomo.standup_library.seated_relative_middles), `--slope` a `search.retarget_slope` rule
(trained, the default, upright_trunk, upright_ankles: slope_upright_middles). `--levels`
samples each motion at the search's level times (every search.step_ms, and the library's own
keyframe times with search.library_levels; `--set search.library_levels=false` for the step_ms
levels alone) and plays those keyframes, as the search would follow the motion; without it the
motion keeps its own keyframes (the middle posture at middle_at_ms).
`--stride N` plays every Nth motion, `--successes` only the training library's successes (the
generate dataset's labels, built in the lake if missing), `--episodes` only the motions listed
(e.g. the robust ones a run without `--levels` printed).
"""

from __future__ import annotations

import argparse
import collections
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from omegaconf import DictConfig, OmegaConf

from locomo.config import compose_config
from locomo.episodes import StandupTask, freeze, perturbed_task, replay_standup, standing_trunk_z
from locomo.lake import Lake
from locomo.motions.interpolation import keyframe_trajectory
from locomo.pipeline import config_for_environment, environments, run_pipeline
from locomo.search.config import RETARGETS, SLOPE_RETARGETS
from locomo.stages.search import acceptance_set, library_levels_ms, seated_relative
from locomo.standup_library import library_keyframes


@dataclass(frozen=True)
class LibraryHere:
    """paper1's config scoped to one environment, and the training library's motions
    retargeted there (each a list of (t_s, posture) keyframes)."""

    scoped: DictConfig
    robot: Any
    env: Any
    library: Any
    dfs: Any
    motions: list


def library_here(environment: str, overrides: list[str], retarget: str | None,
                 slope: str) -> LibraryHere:
    """The library in `environment` as the search reads it with `retarget` (None: the
    config's search.retarget) and the slope rule `slope`."""
    cfg = compose_config(["+experiment=paper1", *overrides])
    scoped = config_for_environment(cfg, environments(cfg)[environment])
    robot, env = OmegaConf.to_object(scoped.robot), OmegaConf.to_object(scoped.env)
    library, dfs = OmegaConf.to_object(scoped.motion), OmegaConf.to_object(scoped.search)
    train_env = OmegaConf.to_object(scoped.train_env)
    relative = train_env if seated_relative(retarget or dfs.retarget, env, train_env) else None
    motions = library_keyframes(robot, env, library, scoped.seed, relative, slope)[1]
    return LibraryHere(scoped, robot, env, library, dfs, motions)


def at_levels(keyframes: list, dfs: Any, library: Any) -> list:
    """A motion sampled at the search's level times (its postures there, as keyframes)."""
    times_s = np.array([0, *library_levels_ms(dfs, library)]) / 1000
    return list(zip(times_s.tolist(), keyframe_trajectory(keyframes, times_s), strict=True))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("environment")
    parser.add_argument("retarget", choices=RETARGETS)
    parser.add_argument("--levels", action="store_true")
    parser.add_argument("--stride", type=int, default=1)
    parser.add_argument("--successes", action="store_true")
    parser.add_argument("--slope", default="trained", choices=SLOPE_RETARGETS)
    parser.add_argument("--episodes", type=lambda text: [int(i) for i in text.split(",")])
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a config override, e.g. search.library_levels=false")
    args = parser.parse_args()
    here = library_here(args.environment, args.set, args.retarget, args.slope)
    scoped, robot, env, library, dfs, motions = (here.scoped, here.robot, here.env,
                                                 here.library, here.dfs, here.motions)
    episodes = list(range(len(motions)))
    if args.successes:
        episodes = [i for i in episodes if _labels(scoped)[i]]
    if args.episodes is not None:
        episodes = [i for i in episodes if i in set(args.episodes)]
    episodes = episodes[::args.stride]
    trunk_z_m = standing_trunk_z(robot, env, scoped.seed)
    duration_s = (library.duration_ms + library.settle_ms) / 1000
    worlds, outcomes, robust = None, collections.Counter(), []
    for i in episodes:
        keyframes = at_levels(motions[i], dfs, library) if args.levels else motions[i]
        task = StandupTask(robot, env, scoped.seed, freeze(keyframes), duration_s,
                           library.success, trunk_z_m)
        outcome = replay_standup(task, stop_at_fall=True)
        m = outcome.margins
        if not outcome.success:
            outcomes[outcome.reason] += 1
            continue
        if m["max_foot_slip_mm"] > dfs.accept_max_foot_slip_mm \
                or m["both_feet_off_ticks"] > dfs.accept_both_feet_off_ticks:
            outcomes["success, beyond the search's margins"] += 1
            continue
        if worlds is None:
            worlds = [perturbed_task(task, p) for p in acceptance_set(scoped)]
        failed = [k for k, w in enumerate(worlds) if not replay_standup(
            replace(w, keyframes=task.keyframes, duration_s=duration_s), True).success]
        outcomes["robust on the acceptance set" if not failed
                 else "success, fails an acceptance world"] += 1
        if not failed:
            robust.append(i)
    print(f"{args.environment}, retarget {args.retarget}, slope {args.slope}, "
          f"{'sampled at the search levels' if args.levels else 'own keyframes'}: "
          f"{len(episodes)} motions: {dict(outcomes)}")
    print(f"robust: {robust}")


def _labels(scoped: DictConfig) -> list[bool]:
    training = scoped.copy()
    OmegaConf.set_readonly(training, False)
    training.pipeline = ["generate"]
    built = run_pipeline(training, Lake(scoped.lake.root))
    motions = built.single("generate").dataset.table("motions").sort("episode_index")
    return motions["success"].to_list()


if __name__ == "__main__":
    main()
