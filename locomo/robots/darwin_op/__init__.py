"""Robotis DARwIn-OP (paper 2): spec from conf/robot/darwin_op.yaml and its named postures."""

from __future__ import annotations

from locomo.robots.postures import Postures, RobotModel, SeatedParams
from locomo.robots.spec import RobotSpec, load_robot_spec

NAME = "darwin_op"

# Standing straight with the arms down (joint zero). Robotis' own "walk ready" crouch is a
# motion page (page 9), not a named posture here. Seated: ankles under the knees, arms out
# 20 deg so the hands (which hang below the seat) clear its sides.
POSTURES = Postures(
    standing_deg={},
    seated=SeatedParams(ankle_ahead_of_hip_m=0.08,
                        joints_deg={"l_shoulder_roll": 20.0, "r_shoulder_roll": -20.0}),
    lying_deg={},
)


def default_config() -> RobotSpec:
    return load_robot_spec(NAME)


def build() -> RobotModel:
    return RobotModel(default_config(), POSTURES)
