"""Can the DARwIn-OP model hold a handstand (issue 15 item 3)? Statics first, from the model's
link masses and COMs (conf/robot/darwin_op.yaml), the MX-28 torque the servo model uses
(2.5 N m, `servo.max_torque_nm`, times `torque_scale`) and the arm geometry:

- the straight inverted pose (shoulders -175..-180 deg, elbows, hips and knees 0) with the COM
  straight above the hands: how far the COM of everything beyond the shoulders may sit from the
  shoulder axis before the two shoulders saturate, per evaluation torque and mass scale;
- the bent-arm press pose (elbows -90 deg, forearms vertical): the elbow and shoulder torques;
- the e-fold time of the inverted body pivoting on the hands (linearised rigid body: inertia
  about the hands' contact line over m g h);
- the support polygon of two hands: today's 15 mm spheres touch at two points (a line segment
  across the body: no sagittal extent), the forearm ends of ROBOTIS' CAD / the Webots DARwIn-OP
  model (Darwin-op.proto, ArmLower boundingObject: box 27 x 113 x 36 mm, its end 129.5 mm from
  the elbow axis) give a 36 mm deep face per hand.

    python docs/scripts/handstand_balance.py statics

Prints the numbers docs/paper2.md quotes ("Handstand page").
"""

from __future__ import annotations

import math
import sys

import numpy as np

from locomo.robots.kinematics import Kinematics, rot_y
from locomo.robots.spec import RobotSpec, load_robot_spec

G_MPS2 = 9.81
ARM_PARTS = ("shoulder", "upper_arm", "forearm")
# The forearm end of the CAD model (docs/robots.md, "not taken from the CAD"): box 36 mm along
# the forearm's x (sagittal when the arm hangs), 27 mm along y, its end face 129.5 mm below
# the elbow axis.
CAD_FACE_DEPTH_M = 0.036
CAD_FACE_WIDTH_M = 0.027
CAD_FACE_BELOW_ELBOW_M = 0.1295
CAD_FACE_OUTBOARD_M = 0.0075
# The evaluation worlds' torque and mass scales (conf/perturbations/default.yaml).
WORLD_SCALES = {"nominal": (1.0, 1.0), "torque_90pct": (0.9, 1.0), "mass_105pct": (1.0, 1.05)}


def joint_vector(spec: RobotSpec, degrees: dict[str, float]) -> np.ndarray:
    """Joint angles (rad, spec order) from {joint or both-sides name: deg}."""
    q = np.zeros(len(spec.joint_names))
    for name, value in degrees.items():
        for joint in ([name] if name in spec.joint_names else [f"l_{name}", f"r_{name}"]):
            q[spec.joint_names.index(joint)] = math.radians(value)
    return q


def hand_centre(kin: Kinematics, frames: np.ndarray) -> np.ndarray:
    """Midpoint of the two hand spheres' centres (the contact line's middle)."""
    return np.mean([frames[kin.link_index(h.link)] @ np.array([*h.xyz_m, 1.0])
                    for h in kin.spec.hands], axis=0)[:3]


def upright_over_hands(kin: Kinematics, q: np.ndarray) -> np.ndarray:
    """The link frames of pose q turned about y so that its COM is straight above the hands."""
    frames = kin.link_frames(q)
    v = kin.com_from_frames(frames) - hand_centre(kin, frames)
    turn = np.eye(4)
    turn[:3, :3] = rot_y(-math.atan2(v[0], v[2]))
    return turn @ frames


def beyond_shoulders(kin: Kinematics) -> np.ndarray:
    """Mask of the links the shoulders carry in a handstand (all but the arms)."""
    return np.array([not any(part in name for part in ARM_PARTS) for name in kin.link_names])


def efold_s(kin: Kinematics, frames: np.ndarray, pivot: np.ndarray, sphere_r_m: float) -> float:
    """E-fold time of the rigid inverted body pivoting about the y line through `pivot` (a
    sphere's centre; the body rolls on spheres of radius sphere_r_m): sqrt(I_contact / (m g L))
    with L the COM's height above the pivot."""
    coms = kin.link_coms(frames)
    inertia = 0.0
    for i, link in enumerate(kin.spec.links):
        rot = frames[i][:3, :3]
        r = coms[i] - pivot
        inertia += (rot @ np.diag(link.inertia_diag_kgm2) @ rot.T)[1, 1] \
            + kin.masses[i] * (r[0] ** 2 + r[2] ** 2)
    height = float(kin.com_from_frames(frames)[2] - pivot[2])
    inertia += kin.total_mass * (sphere_r_m ** 2 + 2 * sphere_r_m * height)
    return math.sqrt(inertia / (kin.total_mass * G_MPS2 * height))


def statics(spec: RobotSpec) -> dict[str, float]:
    kin = Kinematics(spec)
    torque_nm = spec.joint("l_shoulder_pitch").servo.max_torque_nm
    carried = beyond_shoulders(kin)
    carried_kg = float(kin.masses[carried].sum())
    out: dict[str, float] = {"total_mass_kg": kin.total_mass, "carried_by_shoulders_kg": carried_kg,
                             "mx28_stall_nm": torque_nm}
    for world, (torque_scale, mass_scale) in WORLD_SCALES.items():
        out[f"max_com_offset_from_shoulders_mm_{world}"] = 1000 * 2 * torque_nm * torque_scale \
            / (carried_kg * mass_scale * G_MPS2)
    straight = upright_over_hands(kin, joint_vector(spec, {"shoulder_pitch": -180}))
    pivot = hand_centre(kin, straight)
    out["straight_com_above_hands_m"] = float(kin.com_from_frames(straight)[2] - pivot[2])
    out["efold_s_spheres"] = efold_s(kin, straight, pivot, spec.hands[0].radius_m)
    # Bent-arm press: elbows -90 deg, forearms vertical: the upper arms are horizontal, so the
    # elbows carry everything but the forearms at the upper arm's length, the shoulders the
    # carried links' COM at its horizontal distance from the shoulder axis.
    upper_arm_m = abs(spec.joint("l_elbow").origin_xyz_m[2])
    forearms_kg = sum(link.mass_kg for link in spec.links if "forearm" in link.name)
    out["press_elbow_nm_each"] = (kin.total_mass - forearms_kg) * G_MPS2 * upper_arm_m / 2
    out["press_shoulder_nm_each"] = carried_kg * G_MPS2 * upper_arm_m / 2
    shoulders_apart_m = 2 * abs(spec.joint("l_shoulder_pitch").origin_xyz_m[1])
    out["sphere_support_depth_mm"] = 0.0
    out["sphere_support_width_mm"] = 1000 * shoulders_apart_m
    out["cad_face_support_depth_mm"] = 1000 * CAD_FACE_DEPTH_M
    out["cad_face_support_width_mm"] = 1000 * (shoulders_apart_m + 2 * CAD_FACE_OUTBOARD_M
                                               + CAD_FACE_WIDTH_M)
    return out


def main(argv: list[str]) -> None:
    if argv[:1] != ["statics"]:
        raise SystemExit("usage: python docs/scripts/handstand_balance.py statics")
    for key, value in statics(load_robot_spec("darwin_op")).items():
        print(f"{key}: {value:.4g}")


if __name__ == "__main__":
    main(sys.argv[1:])
