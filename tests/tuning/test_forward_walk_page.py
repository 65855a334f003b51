"""The 4-beat forward crawl (page forward_walk, conf/tuning/forward_walk.yaml) by construction:
a lateral-sequence walk in which each limb is lifted at exactly one keyframe, in the order left
foot, left hand, right foot, right hand, so at every keyframe three limbs are down and only the
step into keyframe 0 (right hand planting, left foot lifting: a diagonal pair) has two limbs
in the air. Judged on the keyframes with a planar model of the limbs with the trunk level
(thigh 93, calf 93, upper arm 60, forearm 129 mm, conf/robot/darwin_op.yaml)."""

from __future__ import annotations

import math
from pathlib import Path

from locomo.motions.pages import load_page_library
from locomo.robots.spec import load_robot_spec

PAGES_YAML = Path(__file__).resolve().parents[2] / "conf" / "motion" / "pages" / "darwin_op.yaml"
THIGH_MM = CALF_MM = 93.0
UPPER_ARM_MM, FOREARM_MM = 60.0, 129.0
LIFT_MM = 5.0  # the lifted keyframe's tip is this much above the limb's every other keyframe
LIMBS = ("l_foot", "l_hand", "r_foot", "r_hand")  # the lateral sequence


def _tip_depth_mm(limb: str, targets_deg: dict[str, float]) -> float:
    """How far below its hip / shoulder the limb's tip is, the trunk level and chest down
    (pitch angles measured from the trunk's front axis, which then points at the floor)."""
    side = limb[0]
    if limb.endswith("foot"):
        hip, knee = targets_deg[f"{side}_hip_pitch"], targets_deg[f"{side}_knee"]
        return THIGH_MM * math.sin(math.radians(-hip)) + CALF_MM * math.sin(
            math.radians(-hip - knee))
    shoulder, elbow = targets_deg[f"{side}_shoulder_pitch"], targets_deg[f"{side}_elbow"]
    return UPPER_ARM_MM * math.sin(math.radians(-shoulder)) + FOREARM_MM * math.sin(
        math.radians(-shoulder - elbow))


def _keyframes_deg() -> list[dict[str, float]]:
    joints = load_robot_spec("darwin_op").joint_names
    page = load_page_library(PAGES_YAML, tuple(joints))["forward_walk"]
    pose: dict[str, float] = {}
    frames = []
    for _ in range(2):  # the second pass starts from the first pass's last keyframe
        for step in page.steps:
            pose |= {j: math.degrees(v) for j, v in step.targets_rad.items()}
            frames.append(dict(pose))
    return frames[len(page.steps):]


def _lifted_keyframe(limb: str, frames: list[dict[str, float]]) -> int:
    depths = [_tip_depth_mm(limb, frame) for frame in frames]
    lifted = min(range(len(depths)), key=depths.__getitem__)
    others = [d for i, d in enumerate(depths) if i != lifted]
    assert min(others) - depths[lifted] >= LIFT_MM, (limb, [round(d, 1) for d in depths])
    return lifted


def test_each_limb_is_lifted_at_one_keyframe_in_the_lateral_sequence() -> None:
    """Lifted at keyframes 0, 2, 4, 6 of 7: a limb is in the air on the steps into and out of
    its keyframe, so every step has one limb up but the step into keyframe 0 (r_hand, l_foot)."""
    frames = _keyframes_deg()
    assert len(frames) == 7
    assert [_lifted_keyframe(limb, frames) for limb in LIMBS] == [0, 2, 4, 6]

