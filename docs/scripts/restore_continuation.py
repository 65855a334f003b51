"""Can a replay continue from a saved pybullet state and stay the replay it would have been?

Issue 17's levers for the acceptance replays (continue the nominal replay from the search's
saved segment states; share saved states between replays with a common command prefix) keep
the search's results only if a replay that saves its state at a keyframe tick and restores it
goes on exactly as one that never stopped. This script replays paper 1's training-library
motions (the 120 mm chair or another of its environments) continuously, and again with the
state saved and restored (`World.save_state`, which restores what it saved, and raw
`pybullet.saveState` + `restoreState`) after `--tick` ticks, and prints the first tick whose
values differ, the largest joint-angle difference and the contact points pybullet reports
right after the restore and `--later` ticks on. It also counts the ticks whose commanded
angles differ between a motion's keyframes interpolated at once (the replay's commands) and
segment by segment (the search's segments, each from t = 0).

    python docs/scripts/restore_continuation.py [--environment chair_120] [--motions 6]
"""

from __future__ import annotations

import argparse
import itertools
from collections.abc import Callable

import numpy as np
import pybullet
from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.episodes import world_for
from locomo.motions.interpolation import keyframe_trajectory
from locomo.motions.playback import tick_times
from locomo.pipeline import environments
from locomo.sim.world import World
from locomo.standup_library import library_keyframes


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--environment", default="chair_120")
    parser.add_argument("--motions", type=int, default=6)
    parser.add_argument("--tick", type=int, default=250, help="save and restore after it")
    parser.add_argument("--later", type=int, default=100)
    args = parser.parse_args()
    cfg = compose_config(["+experiment=paper1"])
    robot = OmegaConf.to_object(cfg.robot)
    env = OmegaConf.to_object(environments(cfg)[args.environment])
    library = OmegaConf.to_object(cfg.motion)
    world = world_for(robot, env, cfg.seed)
    duration_s = library.duration_ms / 1000 + library.settle_ms / 1000
    times = tick_times(duration_s, world.control_dt_s)
    for n, keyframes in enumerate(library_keyframes(robot, env, library, cfg.seed)[1]
                                  [:args.motions]):
        commands = keyframe_trajectory(keyframes, times)
        continuous, contacts = _played(world, commands, args.tick, args.later, lambda: None)
        line = [f"motion {n}: {len(commands)} ticks, {_segment_ticks_differing(keyframes, world)}"
                f" ticks' commands differ segment by segment;"]
        for name, hook in (("World.save_state", _world_restore(world)),
                           ("pybullet save+restore", _raw_restore(world))):
            played, restored = _played(world, commands, args.tick, args.later, hook)
            differing = np.flatnonzero(np.any(played != continuous, axis=1))
            first = int(differing[0]) + 1 if len(differing) else None
            line.append(f"{name}: first differing tick {first}, max |dq| "
                        f"{np.abs(played - continuous).max():.2e} rad, contact points after "
                        f"the restore and {args.later} ticks on {restored} (continuous "
                        f"{contacts});")
        print(" ".join(line))


def _played(world: World, commands: np.ndarray, tick: int, later: int,
            hook: Callable[[], object]) -> tuple[np.ndarray, tuple[int, int]]:
    """Every tick's joint angles and the body's contact-point counts right after tick `tick`
    (after `hook`) and `later` ticks on."""
    world.reset("seated")
    angles, counts = [], []
    for k, q in enumerate(commands, start=1):
        world.set_joint_targets(q)
        world.step()
        angles.append(world.joint_positions())
        if k == tick:
            hook()
        if k in (tick, tick + later):
            counts.append(len(pybullet.getContactPoints(world.body,
                                                        physicsClientId=world.client_id)))
    return np.array(angles), tuple(counts)


def _world_restore(world: World) -> Callable[[], None]:
    def restore() -> None:
        # save_state restores what it saved; the snapshot is then freed, as the raw one is.
        world.discard_state(world.save_state())
    return restore


def _raw_restore(world: World) -> Callable[[], None]:
    def restore() -> None:
        state = pybullet.saveState(physicsClientId=world.client_id)
        pybullet.restoreState(stateId=state, physicsClientId=world.client_id)
        pybullet.removeState(state, physicsClientId=world.client_id)
    return restore


def _segment_ticks_differing(keyframes: list[tuple[float, np.ndarray]], world: World) -> int:
    """Ticks whose command differs between the whole motion's interpolation and the search's
    segments (each keyframe pair from t = 0: WorldSegments.segment)."""
    dt_s = world.control_dt_s
    whole = keyframe_trajectory(keyframes, tick_times(keyframes[-1][0], dt_s))
    pieces = [keyframe_trajectory([(0.0, q_from), (t_to - t_from, q_to)],
                                  tick_times(t_to - t_from, dt_s))
              for (t_from, q_from), (t_to, q_to) in itertools.pairwise(keyframes)]
    return int(np.any(np.concatenate(pieces) != whole, axis=1).sum())


if __name__ == "__main__":
    main()
