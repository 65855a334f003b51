"""Paper 1's training motion library: seated -> middle posture -> standing, two linear segments.

A motion is fixed by its middle posture (symmetric hip, knee and ankle pitch, found through the
robot's joint roles; every other joint held). The library samples middle postures in a box of
joint angles with a scrambled-free Halton sequence, so the same config always gives the same
motions and any prefix covers the box evenly. The box and the held joints are the robot's
(conf/motion/robot_standup/<robot>.yaml, `standup_library` outside Hydra).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np
import yaml

from locomo.ranges import Range, Rule
from locomo.robots.robot import piece_path
from locomo.robots.roles import STANDUP_ROLES, pitch_leg_joint_names, require_roles
from locomo.robots.spec import RobotSpec


@dataclass
class StandupSuccessConfig:
    """The success test of a stand-up (training, search and evaluation all use this one)."""

    # Trunk pitch and roll from vertical at the end of the settle time.
    upright_deg: float = 20.0
    # Hip axis height above the soles at the end, as a fraction of the standing one.
    hip_height_fraction: float = 0.85
    # Largest horizontal displacement of the feet frame during the motion.
    max_foot_slip_mm: float = 30.0
    # A trunk pitch beyond this at any tick is a fall.
    fall_pitch_deg: float = 60.0


@dataclass
class StandupLibraryConfig:
    name: str = "standup"
    n_motions: int = 477
    duration_ms: int = 2000
    middle_at_ms: int = 1000
    settle_ms: int = 1000
    # The robot's stand-up defaults (conf/motion/robot_standup/<robot>.yaml; empty: it has none).
    # Middle-posture box (deg); each range is [low, high].
    hip_pitch_deg: list[float] = field(default_factory=list)
    knee_deg: list[float] = field(default_factory=list)
    ankle_pitch_deg: list[float] = field(default_factory=list)
    # Joints held at these angles (deg) during the whole motion (e.g. arms reaching forward).
    hold_deg: dict[str, float] = field(default_factory=dict)
    # The seat height (mm) the robot's training library is executed on: `train_env` takes it.
    # Paper 1's 120 mm where a robot's stand-up defaults name none (a robot without them stops
    # at start for the missing posture box anyway).
    training_chair_height_mm: float = 120.0
    success: StandupSuccessConfig = field(default_factory=StandupSuccessConfig)
    # A motion that has fallen stops at its first tick from the end of its commanded motion
    # (duration_ms, the last instant slices and searches read) on: its label (the fall) is
    # certain and the rest is the robot on the floor. false keeps every whole settle time.
    early_stop: bool = True

    RANGES: ClassVar[dict[str, Rule]] = {
        "n_motions": Range(1, 100_000),
        "duration_ms": Range(0, None, low_open=True, unit="ms"),
        "settle_ms": Range(0, None, unit="ms"),
    }


BOX_KEYS = ("hip_pitch_deg", "knee_deg", "ankle_pitch_deg")


def standup_library(robot: str, **overrides: Any) -> StandupLibraryConfig:
    """The library with `robot`'s stand-up defaults and `overrides`, as Hydra composes it for
    `robot=<robot> motion=standup` (for code and tests that do not compose a config)."""
    path = piece_path(robot, "stand-up defaults")
    defaults = yaml.safe_load(path.read_text()) if path is not None else {}
    return StandupLibraryConfig(**{**defaults, **overrides})


def check_robot_has(library: StandupLibraryConfig, robot: RobotSpec) -> None:
    """Raise ValueError (one line naming the robot and the piece) if the robot lacks what the
    stand-up library needs: its defaults (the posture box) and the leg-pitch joint roles."""
    empty = [key for key in BOX_KEYS if not getattr(library, key)]
    if empty:
        raise ValueError(f"robot {robot.name} has no stand-up defaults (motion.{empty[0]} is "
                         f"empty: conf/motion/robot_standup/{robot.name}.yaml)")
    require_roles(robot.name, robot.joint_roles, STANDUP_ROLES, "the stand-up library")
    unknown = sorted(set(library.hold_deg) - set(robot.joint_names))
    if unknown:
        raise ValueError(f"motion.hold_deg: {unknown[0]!r} is not a joint of robot {robot.name}")
    _check_box_within_limits(library, robot)


def _check_box_within_limits(library: StandupLibraryConfig, robot: RobotSpec) -> None:
    """A box beyond a leg joint's limits asks for postures the servos clip without a word."""
    for key, pair in zip(BOX_KEYS, leg_pitch_indices(robot), strict=True):
        low_deg, high_deg = getattr(library, key)
        for index in pair:
            joint = robot.joints[index]
            if low_deg < joint.lower_deg or high_deg > joint.upper_deg:
                raise ValueError(
                    f"motion.{key}: [{low_deg}, {high_deg}] passes robot {robot.name}'s "
                    f"{joint.name} limits [{joint.lower_deg}, {joint.upper_deg}] deg")


def leg_pitch_indices(robot: RobotSpec) -> np.ndarray:
    """(3, 2) joint indices of [hip pitch, knee, ankle pitch] x [left, right]."""
    names = robot.joint_names
    return np.array([[names.index(n) for n in pair]
                     for pair in pitch_leg_joint_names(robot.joint_roles)])


def middle_postures_deg(library: StandupLibraryConfig) -> np.ndarray:
    """(n_motions, 3) hip, knee, ankle pitch (deg), a Halton sample of the middle-posture box."""
    # Imported here: scipy.stats is half of a pool worker's start-up, and workers never sample.
    from scipy.stats import qmc

    ranges = np.array([library.hip_pitch_deg, library.knee_deg, library.ankle_pitch_deg])
    unit = qmc.Halton(d=3, scramble=False).random(library.n_motions + 1)[1:]  # skip the corner
    return ranges[:, 0] + unit * (ranges[:, 1] - ranges[:, 0])


def with_legs(q: np.ndarray, robot: RobotSpec, legs_deg: np.ndarray) -> np.ndarray:
    """A copy of q with both legs' hip, knee and ankle pitch set to legs_deg."""
    out = q.copy()
    for pair, angle in zip(leg_pitch_indices(robot), legs_deg, strict=True):
        out[pair] = math.radians(float(angle))
    return out


def with_held(q: np.ndarray, joint_names: list[str], hold_deg: dict[str, float]) -> np.ndarray:
    out = q.copy()
    for name, angle in hold_deg.items():
        out[joint_names.index(name)] = math.radians(angle)
    return out


def training_keyframes(
    seated_q: np.ndarray, middle_q: np.ndarray, standing_q: np.ndarray,
    library: StandupLibraryConfig,
) -> list[tuple[float, np.ndarray]]:
    """Seated at 0, middle at middle_at_ms, standing at duration_ms (then held)."""
    return [
        (0.0, seated_q),
        (library.middle_at_ms / 1000, middle_q),
        (library.duration_ms / 1000, standing_q),
    ]


@dataclass(frozen=True)
class Outcome:
    success: bool
    reason: str  # "success", "fell_backward", "fell_forward", "stayed_seated", "slipped",
    #              "not_upright", "sim_unstable"


def fallen(values: object, test: StandupSuccessConfig) -> bool:
    """Whether one tick's stability values (locomo.sim.stability.StabilityValues) are a fall by
    fall_reason's rule."""
    return bool(_fall_mask({k: getattr(values, k) for k in FALL_KEYS}, test))


FALL_KEYS = ("body_pitch_rad", "floor_pelvis", "floor_other", "floor_l_hand", "floor_r_hand")


def _fall_mask(values: dict, test: StandupSuccessConfig) -> np.ndarray:
    """Per tick (or for one tick's scalars): the trunk tipped past the limit, or anything but
    the feet touches the floor."""
    # abs, not np.abs: the same for arrays, and no numpy scalars for one tick (fallen, per tick)
    return (abs(values["body_pitch_rad"]) > math.radians(test.fall_pitch_deg)) \
        | values["floor_pelvis"] | values["floor_other"] | values["floor_l_hand"] \
        | values["floor_r_hand"]


def fall_reason(values: dict[str, np.ndarray], test: StandupSuccessConfig) -> str | None:
    """"fell_forward"/"fell_backward" if the trunk tipped past the limit or anything but the
    feet touched the floor at some tick, else None."""
    mask = _fall_mask(values, test)
    if not mask.any():
        return None
    return "fell_forward" if values["body_pitch_rad"][int(np.argmax(mask))] > 0 \
        else "fell_backward"


def slipped(values: dict[str, np.ndarray], test: StandupSuccessConfig,
            start_xy_m: tuple[float, float]) -> bool:
    """Whether the feet moved more than the test allows from where they were at the start."""
    slip = np.hypot(values["feet_x_m"] - start_xy_m[0], values["feet_y_m"] - start_xy_m[1])
    return bool(slip.max() > test.max_foot_slip_mm / 1000)


def classify(values: dict[str, np.ndarray], test: StandupSuccessConfig,
             standing_trunk_z_m: float) -> Outcome:
    """Label a stand-up episode from its per-tick stability values (the settle time included)."""
    if not all(np.all(np.isfinite(v.astype(float))) for v in values.values()):
        return Outcome(False, "sim_unstable")
    fall = fall_reason(values, test)
    if fall is not None:
        return Outcome(False, fall)
    if slipped(values, test, (values["feet_x_m"][0], values["feet_y_m"][0])):
        return Outcome(False, "slipped")
    end = {k: v[-1] for k, v in values.items()}
    if end["pelvis_on_chair"] or end["trunk_z_m"] < test.hip_height_fraction * standing_trunk_z_m:
        return Outcome(False, "stayed_seated")
    upright = math.radians(test.upright_deg)
    touching = end["contact_pelvis"] or end["contact_other"] or end["contact_l_hand"] \
        or end["contact_r_hand"]
    if abs(end["body_pitch_rad"]) > upright or abs(end["body_roll_rad"]) > upright or touching:
        return Outcome(False, "not_upright")
    return Outcome(True, "success")


# Both feet are off the floor when even the lower sole's lowest corner is this far above the
# floor plane (locomo.sim.clearance): above pybullet's contact chatter while the arms swing
# (docs/scripts/feet_lift.py measures it), below any real lift.
FLIGHT_CLEARANCE_M = 0.002


def both_feet_off(lowest_sole_m: np.ndarray) -> np.ndarray:
    """Per tick: both feet lifted off the floor (by height, see FLIGHT_CLEARANCE_M)."""
    return lowest_sole_m > FLIGHT_CLEARANCE_M


def margins(values: dict[str, np.ndarray], standing_trunk_z_m: float,
            lowest_sole_m: np.ndarray) -> dict[str, float | int]:
    """How far a stand-up episode was from failing each part of the success test (the test
    itself is `classify`): the final trunk pitch and roll, the final hip height as a fraction of
    the standing one, the largest slip of the feet frame (between the two feet; the success
    test's measure), the largest trunk pitch at any tick; and its
    flights: ticks with both feet lifted off the floor (`lowest_sole_m`, per tick the lower
    sole's lowest point above the floor, from locomo.sim.clearance), ticks where neither foot
    has a floor contact (`both_feet_off_contact_ticks`, which also counts contact chatter), and
    the highest both feet were at once."""
    if not len(values["t_s"]):
        return {}
    slip = np.hypot(values["feet_x_m"] - values["feet_x_m"][0],
                    values["feet_y_m"] - values["feet_y_m"][0])
    no_contact = ~(values["floor_l_foot"] | values["floor_r_foot"])
    return {
        "final_trunk_pitch_deg": round(math.degrees(float(values["body_pitch_rad"][-1])), 3),
        "final_trunk_roll_deg": round(math.degrees(float(values["body_roll_rad"][-1])), 3),
        "max_trunk_pitch_deg": round(math.degrees(float(np.abs(values["body_pitch_rad"]).max())),
                                     3),
        "hip_height_ratio": round(float(values["trunk_z_m"][-1]) / standing_trunk_z_m, 4),
        "max_foot_slip_mm": round(float(slip.max()) * 1000, 2),
        "both_feet_off_ticks": int(both_feet_off(lowest_sole_m).sum()),
        "both_feet_off_contact_ticks": int(no_contact.sum()),
        "max_both_feet_lift_mm": round(float(max(lowest_sole_m.max(), 0.0)) * 1000, 2),
    }
