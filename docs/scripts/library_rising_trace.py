"""One training-library motion played whole in one of paper 1's environments, nominally and in
an acceptance world, traced every 100 ms: trunk pitch, COM forward of the ankles against the
sole (gravity frame), the pelvis on the seat, both feet's lift and slip, and the measured
ankle pitch. Shows how a rising-floor stand-up fails (docs/paper1.md, "A middle posture upright
on the slope").

    python docs/scripts/library_rising_trace.py ENVIRONMENT EPISODE [--slope RULE]
                                                [--world NAME] [--levels]

EPISODE is a library motion's index, `--slope` a search.retarget_slope rule (default trained),
`--world` names an acceptance world (default friction_85pct), `--levels` samples the motion at
the search's level times.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import replace

from library_here import at_levels, library_here
from omegaconf import OmegaConf

from locomo.episodes import (
    StandupTask,
    freeze,
    perturbed_task,
    run_standup,
    standing_trunk_z,
)
from locomo.search.config import SLOPE_RETARGETS
from locomo.search.simulator import FootPlantedCom


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("environment")
    parser.add_argument("episode", type=int)
    parser.add_argument("--slope", default="trained", choices=SLOPE_RETARGETS)
    parser.add_argument("--world", default="friction_85pct")
    parser.add_argument("--levels", action="store_true")
    args = parser.parse_args()
    here = library_here(args.environment, [], None, args.slope)
    scoped, robot, env, library, dfs = here.scoped, here.robot, here.env, here.library, here.dfs
    keyframes = here.motions[args.episode]
    if args.levels:
        keyframes = at_levels(keyframes, dfs, library)
    duration_s = (library.duration_ms + library.settle_ms) / 1000
    task = StandupTask(robot, env, scoped.seed, freeze(keyframes), duration_s, library.success,
                       standing_trunk_z(robot, env, scoped.seed))
    world = OmegaConf.to_object(scoped.perturbations).acceptance[args.world]
    heel_m, toe_m = FootPlantedCom(robot, env.slope_deg).support_x
    ankle = robot.joint_names.index(robot.role("l_ankle_pitch"))
    for name, played in (("nominal", task), (args.world, replace(
            perturbed_task(task, world), keyframes=task.keyframes))):
        result = run_standup(played)
        v, q = result.recording.values, result.recording.q
        start = (v["feet_x_m"][0], v["feet_y_m"][0])
        print(f"{args.environment} motion {args.episode}, {name}: {result.outcome.reason}; "
              f"sole {heel_m * 1000:.0f}..{toe_m * 1000:.0f} mm about the ankle")
        print("t_ms trunk_pitch_deg com_x_mm com_z_mm pelvis_on_chair feet_slip_mm "
              "l_ankle_deg")
        for k in range(0, len(result.recording.t_s), 25):
            slip_mm = 1000 * math.hypot(v["feet_x_m"][k] - start[0], v["feet_y_m"][k] - start[1])
            print(f"{1000 * result.recording.t_s[k]:5.0f} "
                  f"{math.degrees(v['body_pitch_rad'][k]):6.1f} {1000 * v['com_x_m'][k]:6.1f} "
                  f"{1000 * v['com_z_m'][k]:6.1f} {int(v['pelvis_on_chair'][k])} "
                  f"{slip_mm:5.1f} {math.degrees(q[k, ankle]):6.1f}")


if __name__ == "__main__":
    main()
