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
    python docs/scripts/handstand_balance.py variants [OUT_DIR]
    python docs/scripts/handstand_balance.py acceptance [OUT_DIR]
    python docs/scripts/handstand_balance.py corrections [TICKS_PARQUET]

`variants` plays locomote's handstand mode (nominal world, the measurements of
locomo.motions.mode_metrics: `on_hands_held_s` = the longest stretch of cycle ticks inverted on
both hands with nothing else on the floor) as committed, without the balance (the pages'
`balance` removed), with the gains' sign flipped, and on the old hands (15 mm spheres, 30 mm
forearm boxes) with the balance; writes OUT_DIR/variants.json (default
runs/2026-12-18/handstand_balance). `acceptance` plays the committed mode in the perturbation
suite's acceptance worlds (the only worlds the gains were picked on, with nominal); writes
OUT_DIR/acceptance.json. The evaluation worlds are paper2's run (Table I robust). Prints the
numbers docs/paper2.md quotes ("Handstand page"). `corrections` replays the balance on the
stored ticks of paper2's nominal handstand run (default: run handstand_paper2's dataset) and
prints, per balanced page, how far it turned the shoulders.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np
from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.motions.hand_balance import HandBalance, hands_midpoint
from locomo.motions.runner import Trace
from locomo.motions.runs import RunTask, simulate_run
from locomo.robots.darwin_op import sphere_hands_overrides
from locomo.robots.kinematics import Kinematics, rot_y
from locomo.robots.spec import RobotSpec, load_robot_spec
from locomo.sim.perturb import PerturbationSuite, perturbed
from locomo.sim.world import World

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


def upright_over_hands(kin: Kinematics, q: np.ndarray) -> np.ndarray:
    """The link frames of pose q turned about y so that its COM is straight above the hands."""
    frames = kin.link_frames(q)
    v = kin.com_from_frames(frames) - hands_midpoint(kin, frames)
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
    pivot = hands_midpoint(kin, straight)
    out["straight_com_above_hands_m"] = float(kin.com_from_frames(straight)[2] - pivot[2])
    # pivoting on the hand spheres (the model's contact once a hand rolls off its face)
    out["efold_s_on_hand_spheres"] = efold_s(kin, straight, pivot, spec.hands[0].radius_m)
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


# The hands before issue 15 item 3 (locomo.robots.darwin_op.sphere_hands_overrides).
SPHERE_HANDS = sphere_hands_overrides()
FLIPPED = ("motion.hand_balance.kp_rad_per_m=-4.0", "motion.hand_balance.kd_rad_s_per_m=-0.2")
VARIANTS: dict[str, tuple[tuple[str, ...], bool]] = {
    "committed": ((), True),
    "no_balance": ((), False),
    "gains_sign_flipped": (FLIPPED, True),
    "sphere_hands": (SPHERE_HANDS, True),
}
REPORTED = ("on_hands_held_s", "is_handstand", "head_contact_tick_fraction", "held_s", "fell",
            "ended_standing", "time_to_stand_s", "down_on_way_back")


def handstand_run(overrides: tuple[str, ...], balanced: bool,
                  acceptance_world: str | None = None) -> dict[str, Any]:
    """locomote's handstand mode in the nominal world of +experiment=paper2 with `overrides`
    (or in one of the suite's acceptance worlds); balanced=False: the pages' `balance`
    removed."""
    cfg = compose_config(("+experiment=paper2", *overrides))
    motion = OmegaConf.to_object(cfg.motion)
    if not balanced:
        for page in motion.pages["pages"].values():
            page.pop("balance", None)
    robot, env, seed = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env), cfg.seed
    if acceptance_world is not None:
        suite: PerturbationSuite = OmegaConf.to_object(cfg.perturbations)
        robot, env, seed = perturbed(robot, env, seed, suite.acceptance[acceptance_world])
    with World(robot, env, seed=seed) as world:
        summary = simulate_run(RunTask("mode", "handstand", robot, env, motion, seed),
                               world, Trace(robot.joint_names))
    return {key: summary[key] for key in REPORTED}


def acceptance(out_dir: Path) -> None:
    suite: PerturbationSuite = OmegaConf.to_object(
        compose_config(("+experiment=paper2",)).perturbations)
    results = {}
    for name in suite.acceptance:
        results[name] = handstand_run((), True, name)
        print(name, json.dumps(results[name]), flush=True)
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "acceptance.json").write_text(json.dumps(results, indent=1))


def variants(out_dir: Path) -> None:
    results = {}
    for name, (overrides, balanced) in VARIANTS.items():
        results[name] = handstand_run(overrides, balanced)
        print(name, json.dumps(results[name]), flush=True)
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "variants.json").write_text(json.dumps(results, indent=1))


# The locomote dataset of run runs/2026-12-18/handstand_paper2 (docs/paper2.md, Table I).
DATASET_TICKS = Path("data/lake/locomote/b965eb633d1d3d61325f/ticks.parquet")
IMU_COLUMNS = ("acc_x_mps2", "acc_y_mps2", "acc_z_mps2", "gyro_x_rad_s", "gyro_y_rad_s",
               "gyro_z_rad_s")


def corrections(ticks: Path) -> None:
    """Replays the hand balance on the nominal handstand run's stored IMU and encoder columns
    (the run's own inputs, tick by tick): per balanced page, the range of the shoulder
    correction (deg) and of the COM offset over the hands (mm)."""
    import polars as pl

    spec = load_robot_spec("darwin_op")
    kin = Kinematics(spec)
    run = pl.read_parquet(ticks).filter(pl.col("run") == "handstand")
    q = run.select([f"q_{j}_rad" for j in spec.joint_names]).to_numpy()
    imu = run.select(IMU_COLUMNS).to_numpy()
    pages = run["segment"].to_numpy()
    dt_s = float(np.median(np.diff(run["timestamp"].to_numpy())))
    motion = OmegaConf.to_object(compose_config(("+experiment=paper2",)).motion)
    balance = HandBalance(kin, motion.hand_balance, dt_s)
    balanced = {name for name, page in motion.pages["pages"].items() if page.get("balance")}
    # the run's first name of handstand_up (docs/paper2.md)
    balanced.add("press_to_handstand")
    rows: dict[str, list[tuple[float, float]]] = {}
    for i, page in enumerate(pages):
        if page not in balanced:
            continue
        values = dict(zip(IMU_COLUMNS, imu[i], strict=True))
        u = next(iter(balance.correction(SimpleNamespace(**values), q[i]).values()))
        rows.setdefault(str(page), []).append((math.degrees(u), 1000 * balance.offset_m))
    for page, values in rows.items():
        deg, mm = np.array(values).T
        print(f"{page}: correction {deg.min():+.1f}..{deg.max():+.1f} deg, COM offset "
              f"{mm.min():+.1f}..{mm.max():+.1f} mm over {len(deg)} ticks")


def main(argv: list[str]) -> None:
    if argv[:1] == ["statics"]:
        old = OmegaConf.to_object(compose_config(("+experiment=paper2", *SPHERE_HANDS)).robot)
        for hands, spec in (("forearm-end hands", load_robot_spec("darwin_op")),
                            ("15 mm sphere hands", old)):
            print(f"# {hands}")
            for key, value in statics(spec).items():
                print(f"{key}: {value:.4g}")
    elif argv[:1] in (["variants"], ["acceptance"]):
        out_dir = Path(argv[1] if len(argv) > 1 else "runs/2026-12-18/handstand_balance")
        (variants if argv[0] == "variants" else acceptance)(out_dir)
    elif argv[:1] == ["corrections"]:
        corrections(Path(argv[1]) if len(argv) > 1 else DATASET_TICKS)
    else:
        raise SystemExit("usage: python docs/scripts/handstand_balance.py statics | variants "
                         "[OUT_DIR] | acceptance [OUT_DIR] | corrections [TICKS_PARQUET]")


if __name__ == "__main__":
    main(sys.argv[1:])
