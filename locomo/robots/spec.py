"""Robot description: links, joints, servos and contact geometry, as typed dataclasses.

One `RobotSpec` describes a robot completely (`conf/robot/<name>.yaml`). The same classes are
the Hydra schema of the `robot` group, so they are plain mutable dataclasses (Hydra cannot merge
into frozen ones); treat instances as read-only.

Units are SI unless the key says otherwise (`*_deg`). Frames follow the project convention:
x forward, y left, z up; every link frame sits on the axis of the joint that moves it, and a
foot link frame sits on the ankle axis (so its origin is "the ankle").
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar

from locomo.plugins import ROBOTS
from locomo.ranges import OneOf, Registered, Rule
from locomo.robots.roles import check_roles, require_roles
from locomo.robots.schema import SchemaError, from_dict, load_yaml_config, to_dict

GEOM_SHAPES = ("box", "sphere", "cylinder")
# locomo.sim.servos implements each; the default, every dataset before session 11, is also
# the value locomo.reads leaves out of the stages' dataset ids
DEFAULT_SERVO_MODEL = "velocity"
SERVO_MODELS = (DEFAULT_SERVO_MODEL, "torque")
SERVO_CENTRE = 2048
SERVO_UNITS_PER_TURN = 4096
CONF_ROBOT_DIR = Path(__file__).resolve().parents[2] / "conf" / "robot"


def _zeros() -> list[float]:
    return [0.0, 0.0, 0.0]


@dataclass
class ServoSpec:
    """A position servo: torque and speed limits and its position loop.

    The servo drives the joint velocity towards ``kp_per_s * (target - angle)`` (clamped to
    ``max_velocity_rad_s``) with at most ``max_torque_nm``; ``kd`` is how fully the velocity
    loop removes the velocity error each physics step (1 = fully, as a stiff servo does).
    """

    max_torque_nm: float
    max_velocity_rad_s: float
    kp_per_s: float
    kd: float = 1.0


@dataclass
class GeomSpec:
    """A primitive shape on a link. size_m: box [x, y, z] edge lengths; sphere [radius];
    cylinder [radius, length] (along the geom's z)."""

    shape: str
    size_m: list[float]
    xyz_m: list[float] = field(default_factory=_zeros)
    rpy_deg: list[float] = field(default_factory=_zeros)
    rgba: list[float] = field(default_factory=lambda: [0.7, 0.7, 0.7, 1.0])
    collision: bool = True


@dataclass
class LinkSpec:
    """A rigid body: mass, centre of mass and principal inertia in the link frame, shapes."""

    name: str
    mass_kg: float
    com_xyz_m: list[float]
    inertia_diag_kgm2: list[float]
    geoms: list[GeomSpec] = field(default_factory=list)


@dataclass
class JointSpec:
    """A revolute joint. The child link frame is the joint frame (URDF convention).

    DARwIn-OP servos: a Robotis position value v (0..4095, centre 2048) means the joint angle
    ``servo_direction * (v - 2048) * 360/4096 deg + servo_offset_deg`` (see `angle_from_servo`).
    """

    name: str
    parent: str
    child: str
    axis: list[float]
    origin_xyz_m: list[float]
    lower_deg: float
    upper_deg: float
    servo: ServoSpec
    origin_rpy_deg: list[float] = field(default_factory=_zeros)
    servo_id: int | None = None
    servo_direction: int = 1
    servo_offset_deg: float = 0.0

    def angle_from_servo(self, value: float) -> float:
        """Joint angle (rad) for a Robotis position value."""
        deg = self.servo_direction * (value - SERVO_CENTRE) * 360.0 / SERVO_UNITS_PER_TURN
        return math.radians(deg + self.servo_offset_deg)

    def servo_from_angle(self, angle_rad: float) -> float:
        """Robotis position value (not rounded) for a joint angle (rad)."""
        deg = (math.degrees(angle_rad) - self.servo_offset_deg) / self.servo_direction
        return SERVO_CENTRE + deg * SERVO_UNITS_PER_TURN / 360.0


@dataclass
class FootSpec:
    """A foot's sole: a box on the foot link (added as a collision shape)."""

    part: str
    link: str
    sole_size_m: list[float]
    sole_xyz_m: list[float]

    def sole_corners_m(self) -> list[tuple[float, float, float]]:
        """The sole's four bottom corners in the foot link's frame."""
        (cx, cy, cz), (sx, sy, sz) = self.sole_xyz_m, self.sole_size_m
        return [(cx + dx * sx / 2, cy + dy * sy / 2, cz - sz / 2)
                for dx in (-1, 1) for dy in (-1, 1)]


@dataclass
class HandSpec:
    """A hand's contact shape: a sphere on the hand (forearm) link."""

    part: str
    link: str
    radius_m: float
    xyz_m: list[float]


@dataclass
class RobotSpec:
    """A whole robot. `total_mass_kg` and `standing_height_m` are the published figures the
    model is checked against, not values used to build it."""

    name: str
    trunk_link: str
    control_dt_s: float
    total_mass_kg: float
    standing_height_m: float
    links: list[LinkSpec]
    joints: list[JointSpec]
    feet: list[FootSpec]
    hands: list[HandSpec]
    imu_xyz_m: list[float] = field(default_factory=_zeros)
    # Role (locomo.robots.roles.ROLES: "l_hip_pitch", "r_knee", ...) -> this robot's joint name:
    # how motion code finds its joints. Roles a robot lacks are simply not listed.
    joint_roles: dict[str, str] = field(default_factory=dict)
    # Perturbations of the built model (locomo.sim.perturb): every link's mass and inertia, and
    # every servo's torque limit (not its motor damping), scaled by these factors.
    mass_scale: float = 1.0
    torque_scale: float = 1.0
    # How the servos are simulated (SERVO_MODELS; locomo.sim.servos): "velocity", pybullet's
    # position motor (a velocity law at up to max_torque_nm; every dataset before session 11),
    # or "torque", the DC-motor law of a Dynamixel MX-28 (torque = stall x (duty - speed /
    # no-load speed), duty from the position error) evaluated every physics step. The default
    # is left out of the stages' dataset ids (locomo.reads), so older ids stay valid.
    servo_model: str = DEFAULT_SERVO_MODEL

    # A robot config's name is a registered robot (its package's ROBOT: postures, page library),
    # checked at start (locomo.config.validate) rather than when the first world is built.
    RANGES: ClassVar[dict[str, Rule]] = {"name": Registered(ROBOTS),
                                         "servo_model": OneOf(SERVO_MODELS)}

    @classmethod
    def from_dict(cls, data: object) -> RobotSpec:
        spec = from_dict(cls, data)
        spec.validate()
        return spec

    def to_dict(self) -> dict:
        return to_dict(self)

    @property
    def joint_names(self) -> list[str]:
        return [j.name for j in self.joints]

    def link(self, name: str) -> LinkSpec:
        for link in self.links:
            if link.name == name:
                return link
        raise KeyError(f"robot {self.name}: no link named {name!r}")

    def joint(self, name: str) -> JointSpec:
        for joint in self.joints:
            if joint.name == name:
                return joint
        raise KeyError(f"robot {self.name}: no joint named {name!r}")

    def foot(self, part: str) -> FootSpec:
        return next(f for f in self.feet if f.part == part)

    def spec_hash(self) -> str:
        """Content hash (hex) of the spec; equal specs give equal hashes in any process."""
        text = json.dumps(self.to_dict(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    def validate(self) -> None:
        """Raise SchemaError (one line naming the key) if the spec is not a valid robot."""
        _check_positive("control_dt_s", self.control_dt_s)
        _check_positive("mass_scale", self.mass_scale)
        _check_positive("torque_scale", self.torque_scale)
        if self.servo_model not in SERVO_MODELS:
            raise SchemaError(f"servo_model: {self.servo_model!r} is not one of {SERVO_MODELS}")
        _check_links(self.links)
        link_names = {link.name for link in self.links}
        if self.trunk_link not in link_names:
            raise SchemaError(f"trunk_link: {self.trunk_link!r} is not a link")
        _check_joints(self.joints, link_names, self.trunk_link)
        _check_contacts(self, link_names)
        _check_vector("imu_xyz_m", self.imu_xyz_m, 3)
        problem = check_roles(self.joint_roles, self.joint_names)
        if problem:
            raise SchemaError(problem)

    def role(self, role: str, needed_by: str = "a motion") -> str:
        """The joint with this role; MissingRole (require_roles' line, naming the robot, the
        role and `needed_by`) if the robot declares none."""
        require_roles(self.name, self.joint_roles, (role,), needed_by)
        return self.joint_roles[role]


def load_robot_spec(name_or_path: str | Path) -> RobotSpec:
    """Load `conf/robot/<name>.yaml`, or a YAML file at the given path."""
    return load_yaml_config(RobotSpec, name_or_path, CONF_ROBOT_DIR, "robot")


def _check_positive(key: str, value: float) -> None:
    if not value > 0:
        raise SchemaError(f"{key}: must be > 0, got {value!r}")


def _check_vector(key: str, value: list[float], n: int) -> None:
    if len(value) != n:
        raise SchemaError(f"{key}: expected {n} numbers, got {len(value)}")


def _check_links(links: list[LinkSpec]) -> None:
    seen: set[str] = set()
    for i, link in enumerate(links):
        key = f"links[{i}]"
        if link.name in seen:
            raise SchemaError(f"{key}.name: duplicate link name {link.name!r}")
        seen.add(link.name)
        _check_positive(f"{key}.mass_kg", link.mass_kg)
        _check_vector(f"{key}.com_xyz_m", link.com_xyz_m, 3)
        _check_inertia(f"{key}.inertia_diag_kgm2", link.inertia_diag_kgm2)
        for g, geom in enumerate(link.geoms):
            _check_geom(f"{key}.geoms[{g}]", geom)


def _check_inertia(key: str, diag: list[float]) -> None:
    _check_vector(key, diag, 3)
    a, b, c = diag
    if min(diag) <= 0 or a + b < c or b + c < a or a + c < b:
        raise SchemaError(f"{key}: {diag} is not a physical inertia (positive, triangle rule)")


def _check_geom(key: str, geom: GeomSpec) -> None:
    sizes = {"box": 3, "sphere": 1, "cylinder": 2}
    if geom.shape not in sizes:
        raise SchemaError(f"{key}.shape: {geom.shape!r} is not one of {GEOM_SHAPES}")
    _check_vector(f"{key}.size_m", geom.size_m, sizes[geom.shape])
    if min(geom.size_m) <= 0:
        raise SchemaError(f"{key}.size_m: sizes must be > 0, got {geom.size_m}")
    _check_vector(f"{key}.xyz_m", geom.xyz_m, 3)
    _check_vector(f"{key}.rpy_deg", geom.rpy_deg, 3)
    _check_vector(f"{key}.rgba", geom.rgba, 4)


def _check_joints(joints: list[JointSpec], link_names: set[str], trunk: str) -> None:
    children: set[str] = set()
    names: set[str] = set()
    servo_ids: set[int] = set()
    for i, joint in enumerate(joints):
        key = f"joints[{i}]"
        if joint.name in names:
            raise SchemaError(f"{key}.name: duplicate joint name {joint.name!r}")
        names.add(joint.name)
        for end in ("parent", "child"):
            if getattr(joint, end) not in link_names:
                raise SchemaError(f"{key}.{end}: {getattr(joint, end)!r} is not a link")
        if joint.child in children or joint.child == trunk:
            raise SchemaError(f"{key}.child: link {joint.child!r} already has a parent")
        children.add(joint.child)
        _check_vector(f"{key}.axis", joint.axis, 3)
        if math.dist(joint.axis, (0, 0, 0)) < 1e-9:
            raise SchemaError(f"{key}.axis: must not be zero")
        _check_vector(f"{key}.origin_xyz_m", joint.origin_xyz_m, 3)
        _check_vector(f"{key}.origin_rpy_deg", joint.origin_rpy_deg, 3)
        if not joint.lower_deg < joint.upper_deg:
            raise SchemaError(f"{key}: lower_deg {joint.lower_deg} must be < upper_deg")
        for attr in ("max_torque_nm", "max_velocity_rad_s", "kp_per_s", "kd"):
            _check_positive(f"{key}.servo.{attr}", getattr(joint.servo, attr))
        if joint.servo_direction not in (-1, 1):
            raise SchemaError(f"{key}.servo_direction: must be 1 or -1")
        if joint.servo_id is not None:
            if joint.servo_id in servo_ids:
                raise SchemaError(f"{key}.servo_id: duplicate id {joint.servo_id}")
            servo_ids.add(joint.servo_id)
    orphans = link_names - children - {trunk}
    if orphans:
        raise SchemaError(f"links: {sorted(orphans)} are not attached by any joint")
    _check_acyclic(joints, trunk)


def _check_acyclic(joints: list[JointSpec], trunk: str) -> None:
    parent_of = {j.child: j.parent for j in joints}
    for link in parent_of:
        seen = {link}
        while link != trunk:
            link = parent_of[link]
            if link in seen:
                raise SchemaError(f"joints: link {link!r} is part of a cycle")
            seen.add(link)


def _check_contacts(spec: RobotSpec, link_names: set[str]) -> None:
    if sorted(f.part for f in spec.feet) != ["l_foot", "r_foot"]:
        raise SchemaError("feet: need exactly one l_foot and one r_foot")
    if sorted(h.part for h in spec.hands) != ["l_hand", "r_hand"]:
        raise SchemaError("hands: need exactly one l_hand and one r_hand")
    for key, contacts in (("feet", spec.feet), ("hands", spec.hands)):
        for i, c in enumerate(contacts):
            if c.link not in link_names:
                raise SchemaError(f"{key}[{i}].link: {c.link!r} is not a link")
    for i, foot in enumerate(spec.feet):
        _check_vector(f"feet[{i}].sole_size_m", foot.sole_size_m, 3)
        _check_vector(f"feet[{i}].sole_xyz_m", foot.sole_xyz_m, 3)
    for i, hand in enumerate(spec.hands):
        _check_positive(f"hands[{i}].radius_m", hand.radius_m)
        _check_vector(f"hands[{i}].xyz_m", hand.xyz_m, 3)
