"""Robot models: RobotSpec (conf/robot/*.yaml) -> URDF, forward kinematics and COM in numpy.

Nothing here knows about Hydra, the lake or stages; everything takes plain values.
"""

from locomo.robots.kinematics import Kinematics
from locomo.robots.postures import Postures, RobotModel, SeatedParams
from locomo.robots.registry import ROBOTS, get_robot, postures_for
from locomo.robots.spec import (
    FootSpec,
    GeomSpec,
    HandSpec,
    JointSpec,
    LinkSpec,
    RobotSpec,
    ServoSpec,
    load_robot_spec,
)
from locomo.robots.urdf import urdf_path

__all__ = [
    "ROBOTS",
    "FootSpec",
    "GeomSpec",
    "HandSpec",
    "JointSpec",
    "Kinematics",
    "LinkSpec",
    "Postures",
    "RobotModel",
    "RobotSpec",
    "SeatedParams",
    "ServoSpec",
    "get_robot",
    "load_robot_spec",
    "postures_for",
    "urdf_path",
]
