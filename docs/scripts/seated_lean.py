"""How far forward HOAP-1 can bring its COM while still seated, per chair height and slope.

The seated posture of each environment (as the world places it), arms held forward as in every
stand-up motion, then the hips flexed to their limit with thighs, shanks and feet as seated (the
trunk leans; the seat still carries the pelvis). Prints COM_x along gravity relative to the
ankle, seated -> leaning, in mm, against the sole's heel and toe: a quasi-static lift-off needs
the COM over the sole, so a leaning COM behind the heel leaves only a launch (momentum: slipping
feet or a flight). Quoted in docs/paper1.md.

    python docs/scripts/seated_lean.py
"""

from __future__ import annotations

import math

from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.motions.standup import with_held
from locomo.robots import postures
from locomo.robots.kinematics import Kinematics
from locomo.robots.registry import postures_for
from locomo.search.simulator import FootPlantedCom

CHAIRS_MM = (80, 100, 120, 140, 160)
SLOPES_DEG = (-15.0, -7.5, 0.0, 7.5, 15.0)


def main() -> None:
    cfg = compose_config(["+experiment=standup"])
    robot, library = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.motion)
    kin, names = Kinematics(robot), robot.joint_names
    hip_limit = math.radians(robot.joint("l_hip_pitch").lower_deg)
    heel, toe = FootPlantedCom(robot, 0.0).support_x
    print(f"COM_x (mm, ankle = 0; sole {heel * 1000:.0f}..{toe * 1000:.0f}), seated -> hips at "
          f"{math.degrees(hip_limit):.0f} deg")
    print("chair_mm " + " ".join(f"{s:>+14g}" for s in SLOPES_DEG))
    for chair in CHAIRS_MM:
        seated = postures.seated(kin, postures_for(robot.name).seated, chair / 1000,
                                 cfg.env.chair.front_edge_ahead_of_hip_mm / 1000)
        q = with_held(seated.q, names, library.hold_deg)
        lean = q.copy()
        for side in ("l", "r"):
            lean[names.index(f"{side}_hip_pitch")] = hip_limit
        cells = []
        for slope in SLOPES_DEG:
            com = FootPlantedCom(robot, slope)
            cells.append(f"{com(q[None])[0, 0] * 1000:6.1f} -> {com(lean[None])[0, 0] * 1000:5.1f}")
        print(f"{chair:8d} " + " ".join(f"{c:>14}" for c in cells))


if __name__ == "__main__":
    main()
