"""Robotis DARwIn-OP (paper 2): spec from conf/robot/darwin_op.yaml and its named postures; its
page library is conf/motion/pages/darwin_op.yaml, its CPG walking defaults
conf/motion/robot_walk/darwin_op.yaml."""

from __future__ import annotations

from locomo.robots.postures import Postures, SeatedParams
from locomo.robots.robot import Robot
from locomo.robots.spec import RobotSpec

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
ROBOT = Robot(NAME, POSTURES)


def default_config() -> RobotSpec:
    return ROBOT.default_config()


# The hands before issue 15 item 3 (conf/robot/darwin_op.yaml up to commit cc0a5f5): 15 mm
# spheres 114 mm below the elbow, each forearm a 30 x 30 x 100 mm box.
SPHERE_HAND_FOREARMS = ("l_forearm", "r_forearm")


def sphere_hands_overrides() -> tuple[str, ...]:
    """Config overrides that give the model its old sphere hands (docs/scripts/
    handstand_balance.py's variant, the stock `f up` fall-rule test). Lists are overridden by
    position, so the positions are looked up by the forearm links' names."""
    spec = default_config()
    links = [link.name for link in spec.links]
    hands = [hand.link for hand in spec.hands]
    out: list[str] = []
    for name in SPHERE_HAND_FOREARMS:
        link, hand = links.index(name), hands.index(name)
        out += [f"robot.links.{link}.geoms.0.size_m=[0.03,0.03,0.1]",
                f"robot.links.{link}.geoms.0.xyz_m=[0,0,-0.05]",
                f"robot.hands.{hand}.radius_m=0.015", f"robot.hands.{hand}.xyz_m=[0,0,-0.114]"]
    return tuple(out)
