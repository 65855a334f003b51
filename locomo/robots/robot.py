"""A robot as one registered object (its spec and named postures; the joint roles and the leg
geometry come from the spec), and where its per-experiment defaults live (`piece_path`).

Each robot is a package `locomo/robots/<name>/` whose `ROBOT` is registered in
`locomo.plugins.ROBOTS`. The spec (with its `joint_roles`) is `conf/robot/<name>.yaml`; what an
experiment needs beyond the spec is a conf file named after the robot, which Hydra composes
into `motion` when `robot=<name>` is chosen, and which a robot may lack:

- its page library (paper 2's modes and basics): conf/motion/pages/<name>.yaml;
- its CPG walking defaults (walk runs): conf/motion/robot_walk/<name>.yaml;
- its stand-up library defaults (posture box, held joints): conf/motion/robot_standup/<name>.yaml.

A run whose robot lacks one of them stops at start with one line naming the robot and the piece
(locomo.motions.locomotion.check_robot_has, locomo.motions.standup.check_robot_has).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

from locomo.robots.postures import Postures
from locomo.robots.spec import CONF_ROBOT_DIR, RobotSpec, load_robot_spec

CONF_MOTION_DIR = CONF_ROBOT_DIR.parent / "motion"
# The conf/motion sub-folder of each per-robot piece, by what it is called in error messages.
PIECE_DIRS = {"page library": "pages", "walking defaults": "robot_walk",
              "stand-up defaults": "robot_standup"}


def piece_path(robot: str, piece: str) -> Path | None:
    """The conf file of one of a robot's per-experiment pieces (a PIECE_DIRS key), None if the
    robot has none."""
    path = CONF_MOTION_DIR / PIECE_DIRS[piece] / f"{robot}.yaml"
    return path if path.is_file() else None


@dataclass(frozen=True)
class Robot:
    """One robot: `name` (its conf/robot/<name>.yaml) and its named postures."""

    name: str
    postures: Postures

    def default_config(self) -> RobotSpec:
        """The robot's spec as conf/robot/<name>.yaml describes it (a fresh copy)."""
        return load_robot_spec(self.name)

    @functools.cached_property
    def spec(self) -> RobotSpec:
        """The default spec, loaded once; treat as read-only."""
        return self.default_config()
