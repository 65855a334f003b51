"""How often search.retarget's relative reading clips a library middle posture at a joint limit:
per seat height, the share of the library's motions whose hip, knee or ankle pitch (this seat's
seated angle plus the motion's offset from the training seat's) lies beyond the robot's limit
and is clipped to it. Quoted in docs/paper1.md ("Library moves relative to the seated posture").
With `--slopes`, the arguments are floor slopes instead, and the shares are those that
search.retarget_slope's upright_trunk and upright_ankles clip (the hip or the ankle pitch turned
by the slope; "A middle posture upright on the slope").

    python docs/scripts/retarget_clipping.py [CHAIR_HEIGHT_MM ...]   (default: 80 100)
    python docs/scripts/retarget_clipping.py --slopes SLOPE_DEG ...
"""

from __future__ import annotations

import sys
from dataclasses import replace

import numpy as np
from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.episodes import seated_posture
from locomo.motions.standup import leg_pitch_indices, middle_postures_deg
from locomo.standup_library import SLOPE_TURNED_JOINT


def main(heights_mm: list[float]) -> None:
    cfg = compose_config(["+experiment=paper1"])
    robot, library = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.motion)
    train_env = OmegaConf.to_object(cfg.train_env)
    legs = leg_pitch_indices(robot)[:, 0]
    limits = [robot.joint(robot.joint_names[j]) for j in legs]
    lower = np.array([j.lower_deg for j in limits])
    upper = np.array([j.upper_deg for j in limits])
    middles_deg = middle_postures_deg(library)
    trained_q = seated_posture(robot, train_env, cfg.seed)
    print(f"{len(middles_deg)} library motions; training seat {train_env.chair_height_mm:g} mm; "
          f"joints {[robot.joint_names[j] for j in legs]}, limits {lower} .. {upper} deg")
    for height_mm in heights_mm:
        env = replace(train_env, chair_height_mm=height_mm)
        offset_deg = np.degrees(seated_posture(robot, env, cfg.seed)[legs] - trained_q[legs])
        wanted_deg = middles_deg + offset_deg
        clipped = (wanted_deg < lower) | (wanted_deg > upper)
        shares = ", ".join(f"{robot.joint_names[j]} {100 * clipped[:, i].mean():.1f} %"
                           for i, j in enumerate(legs))
        print(f"{height_mm:g} mm: offset {np.round(offset_deg, 1)} deg; clipped: {shares}; "
              f"any joint {100 * clipped.any(axis=1).mean():.1f} %")


def slopes(slopes_deg: list[float]) -> None:
    cfg = compose_config(["+experiment=paper1"])
    robot, library = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.motion)
    legs = leg_pitch_indices(robot)[:, 0]
    middles_deg = middle_postures_deg(library)
    for slope_deg in slopes_deg:
        shares = []
        for rule, i in SLOPE_TURNED_JOINT.items():
            joint = robot.joint(robot.joint_names[legs[i]])
            wanted_deg = middles_deg[:, i] - slope_deg
            clipped = (wanted_deg < joint.lower_deg) | (wanted_deg > joint.upper_deg)
            shares.append(f"{rule} ({joint.name}) {100 * clipped.mean():.1f} %")
        print(f"slope {slope_deg:+g} deg, {len(middles_deg)} library motions clipped: "
              f"{', '.join(shares)}")


if __name__ == "__main__":
    if sys.argv[1:2] == ["--slopes"]:
        slopes([float(s) for s in sys.argv[2:]])
    else:
        main([float(h) for h in sys.argv[1:]] or [80.0, 100.0])
