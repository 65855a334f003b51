"""ROBOTIS OP3 (conf/robot/op3.yaml): the spec against ROBOTIS' published figures, its URDF in
pybullet, and its standing and seated postures in the worlds the motions use."""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np
import pybullet as p
import pytest
import yaml

from locomo.motions.cpg import CpgWalker, CpgWalkParams, WalkerBody
from locomo.polygon import convex_hull, inside_polygon
from locomo.robots import Kinematics, get_robot, load_robot_spec, urdf_path
from locomo.robots import postures as named
from locomo.robots.op3 import POSTURES
from locomo.robots.op3.figures import model_figures
from locomo.robots.spec import RobotSpec
from locomo.sim import StabilityValues, World, load_env_config

# ROBOTIS' OP3 servo IDs 1..20 and names (op3_manager/config/OP3.robot).
ROBOTIS_IDS = ("r_sho_pitch", "l_sho_pitch", "r_sho_roll", "l_sho_roll", "r_el", "l_el",
               "r_hip_yaw", "l_hip_yaw", "r_hip_roll", "l_hip_roll", "r_hip_pitch", "l_hip_pitch",
               "r_knee", "l_knee", "r_ank_pitch", "l_ank_pitch", "r_ank_roll", "l_ank_roll",
               "head_pan", "head_tilt")
PUBLISHED_MASS_KG = 3.5  # e-manual: "about 3.5 kg (without skin cover)"
PUBLISHED_HEIGHT_M = 0.51  # e-manual: "about 510 mm"
CAD_MASS_KG = 3.1407997  # op3_description/doc/OP3 mass property.docx, "all"
# ROBOTIS' CAD (the model) has no battery (3-cell 3300 mAh LiPo) or cables: it is 10 % short
# of the published weight, so the published figure is met within 12 %.
PUBLISHED_MASS_REL_TOL = 0.12
# op3_base_module/data/ini_pose.yaml, tar_pose (deg, ROBOTIS' angles): its crouch, in ID order.
ROBOTIS_INIT_POSE_DEG = (15, -15, -45, 45, 45, -45, 0, 0, 0, 0, 70, -70, -142, 142, -70, 70,
                         0, 0, 0, -10)
STAND_S, SEATED_HOLD_S = 2.0, 1.0
REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def spec() -> RobotSpec:
    return load_robot_spec("op3")


def test_spec_has_robotis_joint_names_and_servo_ids(spec: RobotSpec) -> None:
    spec.validate()
    assert tuple(spec.joint_names) == ROBOTIS_IDS
    assert [j.servo_id for j in spec.joints] == list(range(1, 21))
    assert get_robot("op3").spec == spec
    assert get_robot("op3").postures == POSTURES


def test_total_mass_matches_published_and_cad_figures(spec: RobotSpec) -> None:
    mass = sum(link.mass_kg for link in spec.links)
    assert spec.total_mass_kg == PUBLISHED_MASS_KG
    assert mass == pytest.approx(PUBLISHED_MASS_KG, rel=PUBLISHED_MASS_REL_TOL)
    assert mass == pytest.approx(CAD_MASS_KG, rel=0.005)  # the URDF's rounded link masses


def test_standing_height_matches_published_figure(spec: RobotSpec) -> None:
    figures = model_figures(spec)  # the numbers docs/robots.md quotes
    assert spec.standing_height_m == PUBLISHED_HEIGHT_M
    assert figures["height_m"] == pytest.approx(PUBLISHED_HEIGHT_M, rel=0.02)
    assert figures["ankle_height_m"] == pytest.approx(0.0305, abs=1e-9)  # ROBOTIS' leg end


def test_servos_are_xm430_w350_at_robotis_p_gain(spec: RobotSpec) -> None:
    no_load_rad_s = 46 * 2 * math.pi / 60  # e-manual, 12 V
    full_pwm_error_rad = 885 / (800 / 128) * 2 * math.pi / 4096  # P gain 800, PWM limit 885
    for joint in spec.joints:
        assert joint.servo.max_torque_nm == 4.1
        assert joint.servo.max_velocity_rad_s == pytest.approx(no_load_rad_s, rel=0.002)
        assert joint.servo.kp_per_s == pytest.approx(no_load_rad_s / full_pwm_error_rad,
                                                     rel=0.002)


def test_robotis_init_pose_maps_to_a_symmetric_crouch(spec: RobotSpec) -> None:
    """ROBOTIS' init pose (its angles) through servo_direction / servo_offset_deg: legs in the
    project convention (hip flexion < 0, knee flexion > 0), both arms 15 deg forward, 45 deg out
    (left abduction > 0) and the forearms turned 45 deg back in, head 10 deg down."""
    angles = {j.name: math.degrees(j.angle_from_servo(2048 + deg * 4096 / 360))
              for j, deg in zip(spec.joints, ROBOTIS_INIT_POSE_DEG, strict=True)}
    expected = {"hip_pitch": -70, "knee": 142, "ank_pitch": -70, "sho_pitch": -15}
    for side in "lr":
        for joint, angle in expected.items():
            assert angles[f"{side}_{joint}"] == pytest.approx(angle), f"{side}_{joint}"
    assert (angles["l_sho_roll"], angles["r_sho_roll"]) == pytest.approx((45, -45))
    assert (angles["l_el"], angles["r_el"]) == pytest.approx((-45, 45))
    assert angles["head_tilt"] == pytest.approx(10)


@dataclass
class Loaded:
    """The spec's URDF loaded alone in a DIRECT pybullet client."""

    client: int
    body: int
    joint_index: dict[str, int]
    masses: np.ndarray  # base first, then every link


@pytest.fixture(scope="module")
def loaded(spec: RobotSpec) -> Iterator[Loaded]:
    client = p.connect(p.DIRECT)
    body = p.loadURDF(str(urdf_path(spec)), flags=p.URDF_USE_INERTIA_FROM_FILE,
                      physicsClientId=client)
    n = p.getNumJoints(body, physicsClientId=client)
    names = [p.getJointInfo(body, i, physicsClientId=client)[1].decode() for i in range(n)]
    masses = np.array([p.getDynamicsInfo(body, i, physicsClientId=client)[0]
                       for i in range(-1, n)])
    yield Loaded(client, body, {name: i for i, name in enumerate(names)}, masses)
    p.disconnect(client)


def test_urdf_builds_in_pybullet(spec: RobotSpec, loaded: Loaded) -> None:
    assert sorted(loaded.joint_index) == sorted(ROBOTIS_IDS)
    assert loaded.masses.sum() == pytest.approx(sum(link.mass_kg for link in spec.links),
                                                rel=1e-9)


def test_numpy_com_matches_pybullet(spec: RobotSpec, loaded: Loaded) -> None:
    """The spec's kinematics and the URDF pybullet loads agree on the COM in random postures."""
    rng = np.random.default_rng(18)
    lower = np.radians([j.lower_deg for j in spec.joints])
    upper = np.radians([j.upper_deg for j in spec.joints])
    kin = Kinematics(spec)
    trunk_com = np.asarray(spec.link(spec.trunk_link).com_xyz_m)
    for _ in range(20):
        q = rng.uniform(lower, upper)
        for name, angle in zip(spec.joint_names, q, strict=True):
            p.resetJointState(loaded.body, loaded.joint_index[name], angle,
                              physicsClientId=loaded.client)
        base = p.getBasePositionAndOrientation(loaded.body, physicsClientId=loaded.client)[0]
        links = [p.getLinkState(loaded.body, i, computeForwardKinematics=1,
                                physicsClientId=loaded.client)[0]
                 for i in range(len(loaded.joint_index))]
        bullet_com = loaded.masses @ np.array([base, *links]) / loaded.masses.sum()
        ours = kin.com(q) - trunk_com + np.asarray(base)  # pybullet's base is the trunk COM
        assert ours == pytest.approx(bullet_com, abs=1e-9)


def test_standing_com_lies_over_the_feet(spec: RobotSpec) -> None:
    kin = Kinematics(spec)
    stand = named.standing(kin, POSTURES, 0.0)
    frames = kin.link_frames(stand.q, stand.base)
    corners = [frames[kin.link_index(f.link)] @ [*c, 1.0]
               for f in spec.feet for c in f.sole_corners_m()]
    hull = convex_hull([(c[0], c[1]) for c in corners])
    com = kin.com(stand.q, stand.base)
    assert inside_polygon((com[0], com[1]), hull, margin_m=0.03)  # 3 cm inside every edge


@pytest.fixture(scope="module")
def standing_run(spec: RobotSpec) -> Iterator[tuple[StabilityValues, list[StabilityValues]]]:
    with World(spec, load_env_config("flat"), postures=POSTURES) as world:
        start = world.reset("standing")
        world.set_joint_targets(np.zeros(len(spec.joints)))
        yield start, [world.step() for _ in range(round(STAND_S / world.control_dt_s))]


def test_stands_on_the_flat_floor_for_2s_with_the_servos_at_zero(
        spec: RobotSpec, standing_run: tuple[StabilityValues, list[StabilityValues]]) -> None:
    start, run = standing_run
    assert all(v.floor_l_foot and v.floor_r_foot for v in run)
    assert not any(v.contact_pelvis or v.contact_other or v.contact_l_hand or v.contact_r_hand
                   for v in run)
    assert max(abs(math.degrees(v.body_pitch_rad)) for v in run) < 1.0
    assert max(abs(math.degrees(v.body_roll_rad)) for v in run) < 1.0
    assert run[-1].com_z_m == pytest.approx(start.com_z_m, abs=0.002)
    weight_n = sum(link.mass_kg for link in spec.links) * 9.81
    assert run[-1].force_floor_n == pytest.approx(weight_n, rel=0.02)


@pytest.mark.parametrize(("chair_mm", "slope_deg"), [(120.0, 0.0), (80.0, -15.0), (160.0, 15.0)])
def test_seated_on_the_chair_holds_for_1s(spec: RobotSpec, chair_mm: float,
                                          slope_deg: float) -> None:
    """The training chair, and the lowest and highest chairs on the steepest slopes."""
    env = replace(load_env_config("chair"), chair_height_mm=chair_mm, slope_deg=slope_deg)
    with World(spec, env, postures=POSTURES) as world:
        start = world.reset("seated")
        world.set_joint_targets(world.servos.targets.copy())
        run = [world.step() for _ in range(round(SEATED_HOLD_S / world.control_dt_s))]
    assert start.pelvis_on_chair and start.floor_l_foot and start.floor_r_foot
    assert not (start.contact_l_hand or start.contact_r_hand)  # the arms clear the seat
    assert all(v.pelvis_on_chair and v.floor_l_foot and v.floor_r_foot for v in run)
    assert not any(v.floor_pelvis or v.floor_other for v in run)
    assert max(abs(v.body_pitch_rad - start.body_pitch_rad) for v in run) < math.radians(2.0)
    com_drift_m = max(math.dist((v.com_world_x_m, v.com_world_y_m, v.com_world_z_m),
                                (start.com_world_x_m, start.com_world_y_m, start.com_world_z_m))
                      for v in run)
    assert com_drift_m < 0.005


def test_walk_defaults_are_cpg_walk_keys_with_robotis_values(spec: RobotSpec) -> None:
    """conf/motion/robot_walk/op3.yaml: op3_walking_module's param.yaml in cpg_walk keys."""
    path = REPO / "conf" / "motion" / "robot_walk" / "op3.yaml"
    params = CpgWalkParams.from_config(yaml.safe_load(path.read_text()))
    CpgWalker(params, WalkerBody.from_spec(spec))  # its pose: arm joints of the OP3, not legs
    assert params.period_s == pytest.approx(0.6) and params.dsp_ratio == pytest.approx(0.2)
    assert (params.x_offset_m, params.y_offset_m, params.z_offset_m) == pytest.approx(
        (-0.02, 0.015, 0.035))
    assert params.foot_height_m == pytest.approx(0.06)
    assert math.degrees(params.hip_pitch_offset_rad) == pytest.approx(7.0)
    assert params.tick_s == spec.control_dt_s


@pytest.mark.parametrize(("posture", "pitch_deg"), [("prone", 90.0), ("supine", -90.0)])
def test_lies_face_down_and_face_up(spec: RobotSpec, posture: str, pitch_deg: float) -> None:
    """The get-ups start lying on the flat floor (no leg roles needed, so the spec as it is)."""
    with World(spec, load_env_config("flat"), postures=POSTURES) as world:
        start = world.reset(posture)
        world.set_joint_targets(world.servos.targets.copy())
        end = [world.step() for _ in range(round(1.0 / world.control_dt_s))][-1]
        assert world.instability is None
    assert start.floor_pelvis or start.floor_other
    assert math.degrees(end.body_pitch_rad) == pytest.approx(pitch_deg, abs=5.0)
    assert end.body_pitch_rad == pytest.approx(start.body_pitch_rad, abs=math.radians(1.0))
    assert end.com_world_z_m < 0.08


def test_crouches_into_robotis_init_pose_on_its_feet(spec: RobotSpec) -> None:
    """ROBOTIS' own init pose (knees 142 deg), reached from standing in 3 s and held 2 s, as
    the real OP3 does at start-up: both feet stay down, the trunk upright, the COM over the
    ankles, and the servos track it with torque to spare."""
    crouch = np.array([j.angle_from_servo(2048 + deg * 4096 / 360)
                       for j, deg in zip(spec.joints, ROBOTIS_INIT_POSE_DEG, strict=True)])
    with World(spec, load_env_config("flat"), postures=POSTURES) as world:
        world.reset("standing")
        ramp = round(3.0 / world.control_dt_s)
        peak_torque_nm = 0.0
        for tick in range(ramp + round(2.0 / world.control_dt_s)):
            world.set_joint_targets(min(1.0, tick / ramp) * crouch)
            end = world.step()
            assert end.floor_l_foot and end.floor_r_foot and not end.floor_pelvis
            peak_torque_nm = max(peak_torque_nm, float(np.abs(world.joint_torques()).max()))
        tracking_deg = float(np.degrees(np.abs(world.joint_positions() - crouch)).max())
    assert abs(math.degrees(end.body_pitch_rad)) < 5.0
    assert abs(end.com_x_m) < 0.02 and end.com_z_m < 0.17  # lowered from 0.265 m
    assert tracking_deg < 1.0
    assert peak_torque_nm < 0.5 * spec.joints[0].servo.max_torque_nm
