"""Every registered robot is one object: its spec's joint roles are valid, its leg geometry comes
from the spec, and the pieces its conf files give (page library, walking and stand-up defaults)
are the ones locomo.robots.robot.piece_path finds."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from locomo.config import ConfigError, check_robot_file, compose_config, validate
from locomo.motions.cpg import WalkerBody
from locomo.plugins import ROBOTS
from locomo.registry import UnknownPlugin
from locomo.robots import LegGeometry, get_robot, load_robot_spec
from locomo.robots.legs import LegShapeError, check_leg_shape
from locomo.robots.robot import PIECE_DIRS, piece_path
from locomo.robots.roles import STANDUP_ROLES, MissingRole
from locomo.robots.schema import SchemaError

REPO = Path(__file__).resolve().parents[2]
PIECES = {"hoap1": {"stand-up defaults"},
          "darwin_op": {"page library", "walking defaults", "stand-up defaults"},
          "op3": {"walking defaults", "stand-up defaults"}}


def test_the_registry_knows_the_three_robots_and_names_them_when_asked_for_another() -> None:
    assert ROBOTS.names() == sorted(PIECES)
    known = re.escape(", ".join(sorted(PIECES)))
    with pytest.raises(UnknownPlugin, match=f"unknown robot 'asimo'; known: {known}$"):
        get_robot("asimo")


@pytest.mark.parametrize("name", sorted(PIECES))
def test_robot_object_carries_spec_roles_legs_and_pieces(name: str) -> None:
    robot = get_robot(name)
    assert robot.spec.name == name and robot.default_config() == robot.spec
    assert set(STANDUP_ROLES) <= set(robot.spec.joint_roles)
    legs = LegGeometry.from_spec(robot.spec)
    assert legs.thigh_m > 0.05 and legs.shank_m > 0.05 and legs.hip_offset_z_m <= 0.0
    assert {piece for piece in PIECE_DIRS if piece_path(name, piece)} == PIECES[name]


@pytest.mark.parametrize("name", ROBOTS.names())
def test_hydra_composes_the_pieces_piece_path_finds(name: str) -> None:
    """`robot=<name>` composes exactly the conf files `piece_path` names."""
    walk = compose_config(["+experiment=walk", f"robot={name}"]).motion
    standup = compose_config(["+experiment=standup", f"robot={name}"]).motion
    assert bool(walk.walk) == (piece_path(name, "walking defaults") is not None)
    assert bool(walk.pages) == (piece_path(name, "page library") is not None)
    assert bool(standup.hip_pitch_deg) == (piece_path(name, "stand-up defaults") is not None)


def test_darwin_op_legs_from_the_spec_are_the_old_constants() -> None:
    """The walker used these figures (robots.md) as defaults before they came from the spec."""
    legs = LegGeometry.from_spec(load_robot_spec("darwin_op"))
    assert (legs.hip_offset_y_m, legs.hip_offset_z_m, legs.thigh_m, legs.shank_m,
            legs.ankle_to_sole_m) == (0.037, -0.1222, 0.093, 0.093, 0.0335)


def test_op3_roles_map_to_robotis_joint_names() -> None:
    spec = load_robot_spec("op3")
    body = WalkerBody.from_spec(spec)
    assert spec.role("l_ankle_pitch") == "l_ank_pitch" and spec.role("r_shoulder_pitch") == \
        "r_sho_pitch"
    assert "l_ank_roll" in body.leg_joints and "l_sho_pitch" not in body.leg_joints
    assert body.leg.thigh_m == pytest.approx(0.11015) and body.leg.shank_m == pytest.approx(0.11)


def test_bad_role_maps_fail_when_the_spec_is_loaded() -> None:
    data = load_robot_spec("op3").to_dict()
    for roles, message in (({"l_kneee": "l_knee"}, "joint_roles.l_kneee: unknown role"),
                           ({"l_knee": "l_kne"}, "joint_roles.l_knee: 'l_kne' is not a joint"),
                           ({"l_knee": "l_knee", "r_knee": "l_knee"},
                            "joint_roles.r_knee: 'l_knee' already has the role l_knee")):
        with pytest.raises(SchemaError, match=message):
            type(load_robot_spec("op3")).from_dict({**data, "joint_roles": roles})


def test_a_missing_role_names_the_robot_the_role_and_who_needs_it() -> None:
    spec = load_robot_spec("op3")
    spec.joint_roles = {k: v for k, v in spec.joint_roles.items() if k != "r_knee"}
    with pytest.raises(MissingRole, match=r"^robot op3 has no joint role r_knee \(the CPG walk "):
        WalkerBody.from_spec(spec)


def test_a_role_asked_of_the_spec_is_the_same_missing_role_error() -> None:
    """RobotSpec.role (postures, leg geometry) and require_roles (the motions' checks) raise
    one error with one wording."""
    spec = load_robot_spec("op3")
    spec.joint_roles = {k: v for k, v in spec.joint_roles.items() if k != "r_knee"}
    with pytest.raises(MissingRole, match=r"^robot op3 has no joint role r_knee \(a motion "
                                          r"needs it; declare it in joint_roles\)$"):
        spec.role("r_knee")
    with pytest.raises(MissingRole, match=r"^robot op3 has no joint role r_knee \(the seated "
                                          r"posture needs it; declare it in joint_roles\)$"):
        spec.role("r_knee", "the seated posture")


@pytest.mark.parametrize("name", ROBOTS.names())
def test_every_robot_has_the_leg_shape_the_leg_geometry_assumes(name: str) -> None:
    check_leg_shape(load_robot_spec(name))


@pytest.mark.parametrize(("joint", "key", "value", "message"), [
    ("l_knee", "origin_xyz_m", [0.01, 0.0, -0.11015], r"joint l_knee \(l_knee\) origin_xyz_m "
     r"\[0.01, 0.0, -0.11015\] is not straight below the joint above"),
    ("l_knee", "origin_xyz_m", [0.0, 0.0, 0.11015], "joint l_knee .* is not below"),
    ("l_hip_pitch", "origin_xyz_m", [0.0, 0.0, -0.01], "joint l_hip_pitch .* not on the axes"),
    ("l_hip_yaw", "origin_xyz_m", [0.02, 0.035, -0.0285], r"joint l_hip_yaw .* not at x = 0"),
    ("r_hip_yaw", "origin_xyz_m", [0.0, -0.04, -0.0285], r"joint r_hip_yaw .* does not mirror"),
    ("r_ank_pitch", "axis", [0.0, -1.0, 0.0], r"joint r_ank_pitch \(r_ankle_pitch\) turns about"),
    ("l_hip_roll", "origin_rpy_deg", [0.0, 0.0, 90.0], "joint l_hip_roll .* unrotated"),
    ("l_ank_roll", "parent", "l_knee_link", "joint l_ank_roll .* hangs from 'l_knee_link'"),
])
def test_a_leg_of_another_shape_fails_naming_the_robot_and_the_joint(
        joint: str, key: str, value: object, message: str) -> None:
    """docs/robots.md's leg shape, broken one joint at a time on OP3's spec."""
    spec = load_robot_spec("op3")
    LegGeometry.from_spec(spec)
    setattr(spec.joint(joint), key, value)
    with pytest.raises(LegShapeError, match=f"^robot op3: {message}") as error:
        LegGeometry.from_spec(spec, "the CPG walk")
    assert "\n" not in str(error.value) and "the CPG walk needs it" in str(error.value)


def test_a_robot_config_naming_an_unregistered_robot_fails_validation() -> None:
    cfg = compose_config(["+experiment=walk", "robot=op3", "robot.name=toy"])
    allowed = re.escape(", ".join(ROBOTS.names()))
    with pytest.raises(ConfigError, match=f"^robot.name: unknown robot 'toy'; allowed: {allowed}$"):
        validate(cfg)


def test_a_robot_config_named_otherwise_than_its_file_stops_at_start(tmp_path: Path) -> None:
    """A copy of op3.yaml that keeps `name: op3` (so it would run OP3's postures and defaults
    under another file name) stops before any stage, naming the key and the file."""
    (tmp_path / "conf" / "robot").mkdir(parents=True)
    shutil.copy(REPO / "conf" / "robot" / "op3.yaml", tmp_path / "conf" / "robot" / "op3x.yaml")
    done = subprocess.run(
        [sys.executable, "-m", "locomo", "--config-dir", str(tmp_path / "conf"),
         "+experiment=walk", "robot=op3x", f"lake.root={tmp_path / 'lake'}",
         f"hydra.run.dir={tmp_path / 'run'}"],
        cwd=REPO, capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 2, done.stderr[-2000:]
    assert done.stderr.strip().splitlines() == [
        "locomo: error: robot.name='op3' differs from its config file robot/op3x.yaml; a robot "
        "config's name is its file's name"]
    with pytest.raises(ConfigError, match="differs from its config file robot/op3x.yaml"):
        check_robot_file(compose_config(["robot=op3"]), "op3x")
    check_robot_file(compose_config(["robot=op3"]), "op3")
