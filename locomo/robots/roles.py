"""Joint roles: which of a robot's joints is its left hip pitch, right knee, ... .

Motion code (the CPG walk, the stand-up library, named postures) addresses joints by role, and
each robot's config (`joint_roles:` in conf/robot/<name>.yaml) maps roles to its own joint
names, so a robot whose joints are called `r_sho_pitch` or `l_ank_roll` needs no code change.
A motion that needs roles the robot has not declared stops at start (`require_roles`).

Roles follow the project's joint convention (docs/robots.md): pitch about +y (hip flexion < 0,
knee flexion > 0, ankle dorsiflexion < 0), roll about +x, yaw about +z.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING, Literal

if TYPE_CHECKING:  # spec.py imports this module
    from locomo.robots.spec import RobotSpec

Side = Literal["l", "r"]
SIDES: tuple[Side, Side] = ("l", "r")
# Leg joints from the hip down, in the order of locomo.motions.leg_ik's angle vectors.
LEG_ROLES = ("hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll")
ARM_ROLES = ("shoulder_pitch", "shoulder_roll", "elbow")
HEAD_ROLES = ("head_pan", "head_tilt")
ROLES: tuple[str, ...] = (
    *(f"{side}_{role}" for side in SIDES for role in (*LEG_ROLES, *ARM_ROLES)), *HEAD_ROLES)
# The sagittal leg joints the stand-up library and the seated posture drive.
PITCH_LEG_ROLES = ("hip_pitch", "knee", "ankle_pitch")


class MissingRole(ValueError):
    """A motion needs a joint role the robot's config does not declare; str() is one line."""


def check_roles(roles: Mapping[str, str], joint_names: Iterable[str]) -> str | None:
    """Why a role map is invalid (unknown role, unknown joint, a joint in two roles), or None."""
    names = set(joint_names)
    seen: dict[str, str] = {}
    for role, joint in roles.items():
        if role not in ROLES:
            return f"joint_roles.{role}: unknown role (roles: {', '.join(ROLES)})"
        if joint not in names:
            return f"joint_roles.{role}: {joint!r} is not a joint of this robot"
        if joint in seen:
            return f"joint_roles.{role}: {joint!r} already has the role {seen[joint]}"
        seen[joint] = role
    return None


def legacy_roles(joint_names: Iterable[str]) -> dict[str, str]:
    """The roles of a robot config written before robots declared them (datasets older than
    generate 7, search 8, evaluate 7, locomote 7): HOAP-1's and DARwIn-OP's joints were named
    by their roles, so each role is the joint of its own name."""
    names = set(joint_names)
    return {role: role for role in ROLES if role in names}


def side_role(side: Side, role: str) -> str:
    """The role name of `role` ("knee", "hip_pitch", ...) on one side."""
    if side not in SIDES:
        raise ValueError(f"side: {side!r} is not 'l' or 'r'")
    return f"{side}_{role}"


def require_roles(robot: str, roles: Mapping[str, str], needed: Iterable[str],
                  needed_by: str) -> None:
    """Raise MissingRole naming the robot, the first undeclared role and who needs it."""
    missing = [role for role in needed if role not in roles]
    if missing:
        raise MissingRole(f"robot {robot} has no joint role {missing[0]} "
                          f"({needed_by} needs it; declare it in joint_roles)")


def pitch_leg_joint_names(roles: Mapping[str, str]) -> list[list[str]]:
    """[[l, r] hip pitch, [l, r] knee, [l, r] ankle pitch] joint names (PITCH_LEG_ROLES order)."""
    return [[roles[side_role(side, role)] for side in SIDES] for role in PITCH_LEG_ROLES]


def knee_joint_names(robot: str, roles: Mapping[str, str], needed_by: str) -> tuple[str, str]:
    """The (left, right) knee joints (MissingRole naming the robot if a knee role is missing)."""
    knees = tuple(side_role(side, "knee") for side in SIDES)
    require_roles(robot, roles, knees, needed_by)
    return roles[knees[0]], roles[knees[1]]


def hop_knees(robot: RobotSpec) -> tuple[str, str]:
    """The knees whose peak speed a hop's summary reports (locomo.motions.mode_metrics)."""
    return knee_joint_names(robot.name, robot.joint_roles, "a hop's peak knee speed")


STANDUP_ROLES: tuple[str, ...] = tuple(side_role(side, role) for side in SIDES
                                       for role in PITCH_LEG_ROLES)
