"""Write the pitched walking trot's pages (to_pitch_trot, pitched_trot) from a few gait
numbers by planar inverse kinematics (docs/paper2.md, the forward crawl;
docs/scripts/crawl_reach_bound.py says why the trunk is pitched nose up).

The trunk is held at `pitch_deg` nose up with the hips `hip_height_mm` above the floor. Each foot
(sole flat, heel rolled up by `roll_back_deg` on its toe edge at the back) moves under the hip
between `foot_centre_mm` +- stride/2 (+ = ahead of the hip), each hand (centre 15 mm above the
floor) between `hand_centre_mm` +- stride/2 ahead of the shoulder. A cycle is one stride of each
limb, two diagonal halves: the pair A (left hand, right foot) lifted on its way forward while B
(right hand, left foot) pushes back (`keyframes_per_half` - 1 keyframes), then A planted in
front and B at the back of its stance (all four at floor height; `overlap_s` pause); then the
mirror. Simulated, the pause does not put all four down: the planted foot lands only as the
other pair lifts, each foot's duty factor is under 0.5 and all four touch on 1 of the 996
nominal cycle ticks (docs/paper2.md, "What the modes are, physically"). The entry is
to_crawl's, then a slow settle into the last keyframe.

    python docs/scripts/pitched_trot_pages.py [KEY=VALUE ...] [--into PAGES_YAML]

PAGES_YAML: conf/motion/pages/darwin_op.yaml (the block at its end is replaced).
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

THIGH_MM = CALF_MM = 93.0
ANKLE_TO_SOLE_MM, HALF_SOLE_MM = 33.5, 52.5
TRUNK_MM = 122.2  # hip pitch axis to shoulder pitch axis
UPPER_ARM_MM, FOREARM_MM, HAND_RADIUS_MM = 76.0, 114.0, 15.0  # shoulder->elbow->hand centre

DEFAULTS = {"pitch_deg": 30.0, "hip_height_mm": 130.0, "stride_mm": 110.0,
            "foot_centre_mm": -60.0, "hand_centre_mm": 0.0, "foot_lift_mm": 25.0,
            "hand_lift_mm": 25.0, "swing_s": 0.25, "plant_s": 0.15, "overlap_s": 0.05,
            "arm_spread_deg": 10.0, "settle_s": 0.8, "roll_back_deg": 0.0,
            "hand_press_mm": 0.0, "foot_press_mm": 0.0,
            "leg_extra_mm": 0.0, "arm_extra_mm": 0.0,
            "keyframes_per_half": 2.0, "back_press_mm": 0.0}


def _two_link(x: float, z: float, l1: float, l2: float) -> tuple[float, float]:
    """World angles (deg from straight down, + toward +x) of the two links reaching (x, z)
    from the joint, with the middle joint behind the line (knee flexed, elbow flexed)."""
    r = math.hypot(x, z)
    if r > l1 + l2 - 1e-6:
        raise ValueError(f"target ({x:.0f}, {z:.0f}) mm out of reach ({r:.0f} > {l1 + l2:.0f})")
    gamma = math.atan2(x, -z)
    e1 = math.acos((l1 * l1 + r * r - l2 * l2) / (2 * l1 * r))
    e2 = math.acos((l2 * l2 + r * r - l1 * l1) / (2 * l2 * r))
    return math.degrees(gamma + e1), math.degrees(gamma - e2)


def leg_deg(g: dict, foot_x_mm: float, lift_mm: float, roll_deg: float = 0.0
            ) -> tuple[float, float, float]:
    """(hip pitch, knee, ankle pitch) of a foot whose flat-sole ankle position is foot_x ahead
    of the hip, lifted lift_mm, or rolled heel up by roll_deg about its toe edge (which stays
    where the flat sole had it: rolling is no slip)."""
    th = math.radians(roll_deg)
    x = foot_x_mm + HALF_SOLE_MM * (1.0 - math.cos(th)) + ANKLE_TO_SOLE_MM * math.sin(th)
    ankle_above_floor = HALF_SOLE_MM * math.sin(th) + ANKLE_TO_SOLE_MM * math.cos(th)
    # leg_extra_mm: the legs reach this much further down than the trunk's design height (the
    # servos' sag under load leaves the hips higher than their targets say)
    z = -(g["hip_height_mm"] + g["leg_extra_mm"] - ankle_above_floor - lift_mm)
    thigh, calf = _two_link(x, z, THIGH_MM, CALF_MM)  # knee flexed: the thigh ahead
    return -thigh - 90.0 + g["pitch_deg"], thigh - calf, calf + roll_deg


def arm_deg(g: dict, hand_x_mm: float, lift_mm: float) -> tuple[float, float]:
    """(shoulder pitch, elbow) with the hand centre hand_x ahead of the shoulder, lift_mm above
    its floor height, the elbow flexed (the forearm ahead of the upper arm)."""
    # arm_extra_mm: the arms reach this much further down than the design (the loaded elbow
    # sags under the servo's P gain and the front of the trunk drops)
    shoulder_z = (g["hip_height_mm"] + g["arm_extra_mm"]
                  + TRUNK_MM * math.sin(math.radians(g["pitch_deg"])))
    spread = math.cos(math.radians(g["arm_spread_deg"]))  # the arm's share in the sagittal plane
    x, z = hand_x_mm / spread, (HAND_RADIUS_MM + lift_mm - shoulder_z) / spread
    r = math.hypot(x, z)
    if r > UPPER_ARM_MM + FOREARM_MM - 0.5:
        raise ValueError(f"hand at ({hand_x_mm:.0f}, {lift_mm:.0f}) mm out of reach: "
                         f"{r:.0f} > {UPPER_ARM_MM + FOREARM_MM:.0f} mm")
    gamma = math.atan2(x, -z)
    eu = math.acos((UPPER_ARM_MM ** 2 + r * r - FOREARM_MM ** 2) / (2 * UPPER_ARM_MM * r))
    ef = math.acos((FOREARM_MM ** 2 + r * r - UPPER_ARM_MM ** 2) / (2 * FOREARM_MM * r))
    upper, fore = math.degrees(gamma - eu), math.degrees(gamma + ef)
    return -upper - 90.0 + g["pitch_deg"], upper - fore


HIP_DEG, KNEE_DEG, ANKLE_DEG = (-100.0, 34.0), (0.0, 130.0), (-72.0, 72.0)  # the library's


def _check_limits(frame: str, pair: str, hip: float, knee: float, ankle: float) -> None:
    for name, value, (low, high) in (("hip pitch", hip, HIP_DEG), ("knee", knee, KNEE_DEG),
                                     ("ankle pitch", ankle, ANKLE_DEG)):
        if not low - 0.05 <= value <= high + 0.05:
            raise SystemExit(f"pitched_trot_pages: keyframe {frame}, pair {pair}: {name} "
                             f"{value:.1f} deg outside {low:g}..{high:g}")


LIMBS = {"A": ("l", "r"), "B": ("r", "l")}  # pair: (its hand's side, its foot's side)


def keyframe(g: dict, swing: str, u: float) -> dict[str, float]:
    """Joint targets (deg) a fraction u (1/3, 2/3, 1) through the half cycle in which pair
    `swing` swings: the swing pair lifted at 1/3 and 2/3 of its way forward and planted in
    front at 1; the other pair the same fraction back through its stance, at 1 at the back of
    it with the heel up by roll_back_deg (toe edge on the floor)."""
    half = g["stride_mm"] / 2.0
    joints: dict[str, float] = {}
    for pair, (hand, foot) in LIMBS.items():
        if pair == swing and u < 1.0:  # lifted, on its way forward
            x = -half + 2.0 * half * u
            hx, hl, fx, fl, roll = x, g["hand_lift_mm"], x, g["foot_lift_mm"], 0.0
        elif pair == swing:  # just planted in front, aimed *_press_mm into the floor
            hx, hl, fx, fl, roll = half, -g["hand_press_mm"], half, -g["foot_press_mm"], 0.0
        else:  # in stance, u of the way back
            x = half - 2.0 * half * u
            # at the back, the foot aimed back_press_mm into the floor: it lost the floor there
            # while the front foot was still landing (airborne ticks)
            back = u == 1.0
            hx, hl, fx, fl = x, 0.0, x, -g["back_press_mm"] if back else 0.0
            roll = g["roll_back_deg"] if back else 0.0
        shoulder, elbow = arm_deg(g, g["hand_centre_mm"] + hx, hl)
        hip, knee, ankle = leg_deg(g, g["foot_centre_mm"] + fx, fl, roll)
        if fl > 0:  # a lifted foot need not be flat: its toes hang inside the limit
            ankle = max(ankle, ANKLE_DEG[0])
        _check_limits(f"{swing} {u:.2f}", pair, hip, knee, ankle)
        joints.update({f"{hand}_shoulder_pitch": shoulder, f"{hand}_elbow": elbow,
                       f"{foot}_hip_pitch": hip, f"{foot}_knee": knee,
                       f"{foot}_ankle_pitch": ankle})
    joints["l_shoulder_roll"], joints["r_shoulder_roll"] = g["arm_spread_deg"], -g["arm_spread_deg"]
    return {name: round(value, 1) for name, value in sorted(joints.items())}


def fractions(g: dict) -> tuple[float, ...]:
    """The keyframes of a half cycle: half way and planted (2), or thirds (3: joint-space moves
    between keyframes 51 mm apart bulge a stance foot ~3-4 mm into the floor, which lifts the
    hips; thirds bulge ~4/9 of that; measured: more airborne ticks nominally, 1.4 % vs 0.0 %)."""
    if g["keyframes_per_half"] not in (2.0, 3.0):
        raise SystemExit("pitched_trot_pages: keyframes_per_half must be 2 or 3")
    return (0.5, 1.0) if g["keyframes_per_half"] == 2.0 else (1.0 / 3.0, 2.0 / 3.0, 1.0)


def pages_text(g: dict) -> str:
    """The two pages as YAML blocks for the end of conf/motion/pages/darwin_op.yaml."""
    parts = fractions(g)
    frames = [keyframe(g, pair, u) for pair in ("A", "B") for u in parts]
    swing = g["swing_s"] / (len(parts) - 1)  # swing_s: from lift-off to the last lifted keyframe
    times = ([(swing, 0.0)] * (len(parts) - 1) + [(g["plant_s"], g["overlap_s"])]) * 2
    steps = "".join(
        f"    - move_s: {m:.3f}\n" + (f"      pause_s: {p:.3f}\n" if p else "")
        + f"      joints_deg: {json.dumps(f)}\n".replace('"', "")
        for f, (m, p) in zip(frames, times, strict=True))
    settle = json.dumps(frames[-1]).replace('"', "")
    made = " ".join(f"{k}={v:g}" for k, v in g.items())
    return (
        "  # --- The pitched walking trot (issue 15, session 9; docs/paper2.md, forward crawl).\n"
        f"  # Written by python docs/scripts/pitched_trot_pages.py {made}\n"
        "  # to_crawl's entry, then a slow settle into the trot's last keyframe (nose up).\n"
        "  to_pitch_trot:\n    next: pitched_trot\n    steps:\n"
        "    - move_s: 0.8\n      joints_deg: *leaning_squat\n"
        "    - move_s: 0.6\n      joints_deg: *hands_and_feet\n"
        "    - move_s: 0.6\n      joints_deg: *crawl_pose\n"
        f"    - move_s: {g['settle_s']:.3f}\n      pause_s: 0.2\n      joints_deg: {settle}\n\n"
        "  # A diagonal trot with the trunk pitched nose up (a longer foot sweep under the hip):\n"
        "  # the left hand and right foot swing while the others push, a pause with all four at\n"
        "  # floor height (simulated they are not all down: docs/paper2.md), the mirror.\n"
        "  pitched_trot:\n    repeat: 6\n    next: from_crawl\n    exit: from_crawl\n"
        f"    steps:\n{steps}")


def write_into(path: Path, text: str) -> None:
    """Replace the two pages' block at the end of the library file, or append it."""
    old = path.read_text()
    marker = "  # --- The pitched walking trot"
    if marker in old:
        old = old[:old.index(marker)].rstrip("\n") + "\n"
    path.write_text(old.rstrip("\n") + "\n\n" + text)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("values", nargs="*", help="KEY=VALUE (keys: " + ", ".join(DEFAULTS) + ")")
    parser.add_argument("--into", help="the page-library file to write the pages into")
    args = parser.parse_args()
    g = dict(DEFAULTS)
    for item in args.values:
        key, _, value = item.partition("=")
        if key not in g:
            raise SystemExit(f"pitched_trot_pages: unknown key '{key}' (keys: {', '.join(g)})")
        g[key] = float(value)
    text = pages_text(g)
    if args.into:
        write_into(Path(args.into), text)
    else:
        print(text)


if __name__ == "__main__":
    main()
