"""Motion stability values of one control tick, and the support-polygon check.

Feet frame (where COM_x/COM_z and the ZMP live), gravity aligned:
- z is up (against gravity); x is the feet's heading: the mean of the two foot x axes projected
  on the horizontal plane; y = z cross x (left);
- origin: horizontally, the midpoint of the two ankle axes (foot link origins); vertically, the
  centre of the lower sole. So COM_x is "forward of the ankle axis" and COM_z "above the sole".

ZMP follows paper 2's Eq. 5: zmp = com - com_z / g * com_acc (x and y), with the COM
acceleration from second differences of the world COM over control ticks, expressed in the feet
frame. Body gradient (paper 1 Fig. 10): trunk pitch (forward lean > 0) and roll (lean to the
left > 0) relative to gravity. The IMU sits on the trunk and reports in the trunk frame: specific
force (reads +g upward at rest) and angular velocity.
"""

from __future__ import annotations

import math
import operator
from dataclasses import dataclass, fields

import polars as pl

from locomo.lake.features import Column

PARTS = ("l_foot", "r_foot", "l_hand", "r_hand", "pelvis", "other")


@dataclass(slots=True)
class StabilityValues:
    """All values of one control tick (SI units; `contact_*`/`floor_*` are booleans)."""

    t_s: float
    com_world_x_m: float
    com_world_y_m: float
    com_world_z_m: float
    com_x_m: float
    com_y_m: float
    com_z_m: float
    zmp_x_m: float
    zmp_y_m: float
    body_pitch_rad: float
    body_roll_rad: float
    acc_x_mps2: float
    acc_y_mps2: float
    acc_z_mps2: float
    gyro_x_rad_s: float
    gyro_y_rad_s: float
    gyro_z_rad_s: float
    feet_x_m: float  # feet-frame origin in the world ...
    feet_y_m: float
    feet_z_m: float
    feet_yaw_rad: float  # ... and its heading
    contact_l_foot: bool  # the part touches anything (floor or chair)
    contact_r_foot: bool
    contact_l_hand: bool
    contact_r_hand: bool
    contact_pelvis: bool
    contact_other: bool
    force_l_foot_n: float  # summed normal force on the part
    force_r_foot_n: float
    force_l_hand_n: float
    force_r_hand_n: float
    force_pelvis_n: float
    force_other_n: float
    floor_l_foot: bool  # the part touches the floor
    floor_r_foot: bool
    floor_l_hand: bool
    floor_r_hand: bool
    floor_pelvis: bool
    floor_other: bool
    pelvis_on_chair: bool
    force_pelvis_chair_n: float
    force_floor_n: float  # all robot-floor normal force
    force_chair_n: float  # all robot-chair normal force

    def as_dict(self) -> dict[str, float | bool]:
        return dict(zip(FIELDS, _ALL_FIELDS(self), strict=True))

    def as_tuple(self) -> tuple[float | bool, ...]:
        """Every value in FIELDS order (one C-level attribute fetch: it runs every tick)."""
        return _ALL_FIELDS(self)


FIELDS: tuple[str, ...] = tuple(f.name for f in fields(StabilityValues))
_ALL_FIELDS = operator.attrgetter(*FIELDS)


# A physics state beyond these is a numerical blow-up, not motion: a humanoid's COM falling
# from its standing height reaches ~3 m/s and its trunk turns at a few tens of rad/s when it
# hits the floor, while a diverging solver gives NaN, or speeds of 100 m/s, 100 rad/s and more.
MAX_COM_SPEED_MPS = 20.0
MAX_ANGULAR_SPEED_RAD_S = 200.0


def instability(values: StabilityValues, previous: StabilityValues | None,
                dt_s: float) -> str | None:
    """Why this tick's state cannot be physical (a non-finite value, an exploding COM or trunk
    speed), or None if it can. `previous` is the tick before (None at the first)."""
    # One C-level sum every tick: it is finite if every value is (an overflow of a sum of
    # finite values only sends it to the search below, which then finds none); the search
    # names the value.
    if not math.isfinite(sum(values.as_tuple())):
        for name in FIELDS:
            value = getattr(values, name)
            if not math.isfinite(value):
                return f"{name} is {value!r} at t={values.t_s:.3f} s"
    spin = max(abs(values.gyro_x_rad_s), abs(values.gyro_y_rad_s), abs(values.gyro_z_rad_s))
    if spin > MAX_ANGULAR_SPEED_RAD_S:
        return (f"trunk angular speed {spin:.3g} rad/s > {MAX_ANGULAR_SPEED_RAD_S:g} at "
                f"t={values.t_s:.3f} s")
    if previous is not None:
        speed = math.dist((values.com_world_x_m, values.com_world_y_m, values.com_world_z_m),
                          (previous.com_world_x_m, previous.com_world_y_m,
                           previous.com_world_z_m)) / dt_s
        if speed > MAX_COM_SPEED_MPS:
            return f"COM speed {speed:.3g} m/s > {MAX_COM_SPEED_MPS:g} at t={values.t_s:.3f} s"
    return None


def _part_columns() -> tuple[Column, ...]:
    names = {"l_foot": "left foot", "r_foot": "right foot", "l_hand": "left hand",
             "r_hand": "right hand", "pelvis": "pelvis", "other": "any other link"}
    contact = tuple(Column(f"contact_{p}", pl.Boolean, None,
                           f"the {names[p]} touches anything (floor or chair)") for p in PARTS)
    force = tuple(Column(f"force_{p}_n", pl.Float64, "N",
                         f"summed normal contact force on the {names[p]}") for p in PARTS)
    floor = tuple(Column(f"floor_{p}", pl.Boolean, None, f"the {names[p]} touches the floor")
                  for p in PARTS)
    return contact + force + floor


_G = "world frame (x forward, z up)"
_F = "feet frame (gravity aligned, origin between the ankles)"
# The table columns of StabilityValues (all fields but t_s, which tables store as `timestamp`),
# in field order: the one declaration of these values for every per-tick lake table.
STABILITY_COLUMNS: tuple[Column, ...] = (
    Column("com_world_x_m", pl.Float64, "m", f"whole-body centre of mass x, {_G}"),
    Column("com_world_y_m", pl.Float64, "m", f"whole-body centre of mass y, {_G}"),
    Column("com_world_z_m", pl.Float64, "m", f"whole-body centre of mass z, {_G}"),
    Column("com_x_m", pl.Float64, "m", f"COM forward of the ankle axis (COM_x), {_F}"),
    Column("com_y_m", pl.Float64, "m", f"COM to the left of the feet midpoint, {_F}"),
    Column("com_z_m", pl.Float64, "m", f"COM above the lower sole (COM_z), {_F}"),
    Column("zmp_x_m", pl.Float64, "m", f"zero moment point x (paper 2 Eq. 5), {_F}"),
    Column("zmp_y_m", pl.Float64, "m", f"zero moment point y (paper 2 Eq. 5), {_F}"),
    Column("body_pitch_rad", pl.Float64, "rad",
           "trunk pitch relative to gravity, forward lean > 0 (body gradient)"),
    Column("body_roll_rad", pl.Float64, "rad",
           "trunk roll relative to gravity, lean to the left > 0"),
    Column("acc_x_mps2", pl.Float64, "m/s^2", "IMU specific force x, trunk frame"),
    Column("acc_y_mps2", pl.Float64, "m/s^2", "IMU specific force y, trunk frame"),
    Column("acc_z_mps2", pl.Float64, "m/s^2", "IMU specific force z, trunk frame (+g at rest)"),
    Column("gyro_x_rad_s", pl.Float64, "rad/s", "IMU angular velocity x, trunk frame"),
    Column("gyro_y_rad_s", pl.Float64, "rad/s", "IMU angular velocity y, trunk frame"),
    Column("gyro_z_rad_s", pl.Float64, "rad/s", "IMU angular velocity z, trunk frame"),
    Column("feet_x_m", pl.Float64, "m", f"feet-frame origin x, {_G}"),
    Column("feet_y_m", pl.Float64, "m", f"feet-frame origin y, {_G}"),
    Column("feet_z_m", pl.Float64, "m", f"feet-frame origin z (lower sole), {_G}"),
    Column("feet_yaw_rad", pl.Float64, "rad", "feet-frame heading about the world z axis"),
    *_part_columns(),
    Column("pelvis_on_chair", pl.Boolean, None, "the pelvis touches the chair"),
    Column("force_pelvis_chair_n", pl.Float64, "N", "normal force between pelvis and chair"),
    Column("force_floor_n", pl.Float64, "N", "all robot-floor normal force"),
    Column("force_chair_n", pl.Float64, "N", "all robot-chair normal force"),
)
# The trunk link's pose in the world, as tables store it beside the stability values.
TRUNK_POSE_COLUMNS: tuple[Column, ...] = (
    Column("trunk_x_m", pl.Float64, "m", f"trunk link origin x, {_G}"),
    Column("trunk_y_m", pl.Float64, "m", f"trunk link origin y, {_G}"),
    Column("trunk_world_z_m", pl.Float64, "m", f"trunk link origin z, {_G}"),
    *(Column(f"trunk_q{k}", pl.Float64, None,
             f"trunk orientation in the world, unit quaternion component {k}") for k in "xyzw"),
)
