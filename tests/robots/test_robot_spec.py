"""RobotSpec loading, validation and the DARwIn-OP servo value mapping."""

from __future__ import annotations

import copy
import math

import pytest
import yaml

from locomo.robots import get_robot, load_robot_spec
from locomo.robots.schema import SchemaError
from locomo.robots.spec import CONF_ROBOT_DIR, RobotSpec

HOAP1_JOINTS = [f"{s}_{j}" for j in ("hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch",
                                     "ankle_roll", "shoulder_pitch", "shoulder_roll",
                                     "upper_arm_yaw", "elbow") for s in ("r", "l")]
DARWIN_JOINTS_BY_ID = [
    "r_shoulder_pitch", "l_shoulder_pitch", "r_shoulder_roll", "l_shoulder_roll", "r_elbow",
    "l_elbow", "r_hip_yaw", "l_hip_yaw", "r_hip_roll", "l_hip_roll", "r_hip_pitch",
    "l_hip_pitch", "r_knee", "l_knee", "r_ankle_pitch", "l_ankle_pitch", "r_ankle_roll",
    "l_ankle_roll", "head_pan", "head_tilt",
]


def raw(name: str) -> dict:
    with (CONF_ROBOT_DIR / f"{name}.yaml").open() as f:
        data = yaml.safe_load(f)
    data.pop("defaults")  # Hydra's schema link, not a RobotSpec field
    return data


def test_joint_names_follow_the_shared_convention() -> None:
    assert load_robot_spec("hoap1").joint_names == HOAP1_JOINTS
    darwin = load_robot_spec("darwin_op")
    assert darwin.joint_names == DARWIN_JOINTS_BY_ID
    assert [j.servo_id for j in darwin.joints] == list(range(1, 21))


def test_darwin_servos_are_mx28() -> None:
    for joint in load_robot_spec("darwin_op").joints:
        assert joint.servo.max_torque_nm == 2.5
        assert joint.servo.max_velocity_rad_s == 5.76


def test_registry_builds_spec_and_postures() -> None:
    for name in ("hoap1", "darwin_op"):
        model = get_robot(name)
        assert model.spec.name == name
        assert model.spec == load_robot_spec(name)
    with pytest.raises(KeyError, match="unknown robot 'asimo'"):
        get_robot("asimo")


def test_from_dict_round_trips() -> None:
    spec = load_robot_spec("darwin_op")
    assert RobotSpec.from_dict(spec.to_dict()) == spec
    assert RobotSpec.from_dict(spec.to_dict()).spec_hash() == spec.spec_hash()


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (lambda d: d.update(colour="red"), r"^colour: unknown key"),
        (lambda d: d["joints"][3]["servo"].update(kp=1.0), r"^joints\[3\]\.servo\.kp: unknown"),
        (lambda d: d["links"][0].pop("mass_kg"), r"^links\[0\]\.mass_kg: missing required key"),
        (lambda d: d["joints"][0].update(lower_deg="low"), r"joints\[0\]\.lower_deg: expected a"),
        (lambda d: d["joints"][5].update(parent="tail"), r"joints\[5\]\.parent: 'tail' is not"),
        (lambda d: d["joints"][1].update(child=d["joints"][0]["child"]),
         r"joints\[1\]\.child: link .* already has a parent"),
        (lambda d: d["links"][2].update(inertia_diag_kgm2=[1.0, 0.1, 0.1]),
         r"links\[2\]\.inertia_diag_kgm2: .* not a physical inertia"),
        (lambda d: d["joints"][2].update(lower_deg=10.0, upper_deg=-10.0),
         r"joints\[2\]: lower_deg 10.0 must be < upper_deg"),
        (lambda d: d["joints"][4].update(servo_direction=2), r"servo_direction: must be 1 or -1"),
        (lambda d: d["feet"].pop(), r"feet: need exactly one l_foot and one r_foot"),
        (lambda d: d["links"][1]["geoms"][0].update(shape="cone"),
         r"links\[1\]\.geoms\[0\]\.shape: 'cone' is not one of"),
    ],
)
def test_bad_specs_fail_naming_the_key(edit, message: str) -> None:
    data = copy.deepcopy(raw("darwin_op"))
    edit(data)
    with pytest.raises(SchemaError, match=message):
        RobotSpec.from_dict(data)


def test_hash_changes_with_content() -> None:
    data = raw("hoap1")
    spec = RobotSpec.from_dict(data)
    data["links"][0]["mass_kg"] += 0.001
    assert RobotSpec.from_dict(data).spec_hash() != spec.spec_hash()


def test_unknown_robot_file() -> None:
    with pytest.raises(FileNotFoundError, match="known robots: .*hoap1"):
        load_robot_spec("nao")


def test_servo_value_maps_to_joint_angle() -> None:
    darwin = load_robot_spec("darwin_op")
    # Robotis IK convention (Walking.cpp): right knee value = 2048 + angle/0.088 deg.
    knee = darwin.joint("r_knee")
    assert knee.angle_from_servo(2048 + 1024) == pytest.approx(math.pi / 2)
    # Mirrored servo on the left: the same flexion is 2048 - 1024.
    assert darwin.joint("l_knee").angle_from_servo(2048 - 1024) == pytest.approx(math.pi / 2)
    # Robotis arm zero: shoulder roll abducted 45 deg, elbow bent 90 deg.
    assert math.degrees(darwin.joint("r_shoulder_roll").angle_from_servo(2048)) == -45.0
    assert math.degrees(darwin.joint("l_shoulder_roll").angle_from_servo(2048)) == 45.0
    assert math.degrees(darwin.joint("r_elbow").angle_from_servo(2048)) == -90.0
    for joint in darwin.joints:
        for value in (0, 1000, 2048, 3001, 4095):
            assert joint.servo_from_angle(joint.angle_from_servo(value)) == pytest.approx(value)


@pytest.mark.parametrize("name", ["hoap1", "darwin_op"])
def test_limits_are_mirrored_left_right(name: str) -> None:
    spec = load_robot_spec(name)
    for joint in spec.joints:
        if not joint.name.startswith("r_"):
            continue
        left = spec.joint("l_" + joint.name[2:])
        mirrored = joint.axis[1] == 0  # roll and yaw joints flip sign under the mirror
        expected = (-joint.upper_deg, -joint.lower_deg) if mirrored else (joint.lower_deg,
                                                                          joint.upper_deg)
        assert (left.lower_deg, left.upper_deg) == expected, joint.name
