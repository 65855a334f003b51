"""The per-tick stability values: COM, feet frame, ZMP (paper 2 Eq. 5), body gradient, IMU,
contacts and the support polygon."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pytest

from locomo.robots import get_robot
from locomo.sim import FIELDS, World, inside_polygon, load_env_config


@pytest.fixture(scope="module")
def hoap_flat() -> Iterator[World]:
    with World(get_robot("hoap1").spec, load_env_config("flat")) as world:
        yield world


@pytest.fixture(scope="module")
def hoap_slope() -> Iterator[World]:
    with World(get_robot("hoap1").spec, load_env_config("slope")) as world:
        yield world


def squat(world: World, depth_deg: float = 25.0, period_s: float = 3.0) -> list:
    """A slow knee bend and back, feet flat; returns the stability values of every tick."""
    world.reset("standing")
    stand = world.servos.targets.copy()
    names = world.kinematics.joint_names
    values = []
    for k in range(round(period_s / world.control_dt_s)):
        bend = math.radians(depth_deg) * math.sin(math.pi * k * world.control_dt_s / period_s)
        q = stand.copy()
        for side in "lr":
            q[names.index(f"{side}_hip_pitch")] -= bend
            q[names.index(f"{side}_knee")] += 2 * bend
            q[names.index(f"{side}_ankle_pitch")] -= bend
        world.set_joint_targets(q)
        values.append(world.step())
    return values


def test_at_rest_imu_reads_gravity_and_zmp_is_com(hoap_flat: World) -> None:
    v = hoap_flat.reset("standing")
    g = hoap_flat.env.physics.gravity_mps2
    assert np.allclose([v.acc_x_mps2, v.acc_y_mps2, v.acc_z_mps2], [0, 0, g], atol=0.1)
    assert np.allclose([v.gyro_x_rad_s, v.gyro_y_rad_s, v.gyro_z_rad_s], 0.0, atol=0.01)
    assert (v.zmp_x_m, v.zmp_y_m) == pytest.approx((v.com_x_m, v.com_y_m), abs=1e-3)
    assert v.force_l_foot_n + v.force_r_foot_n == pytest.approx(
        hoap_flat.kinematics.total_mass * g, rel=0.02)


def test_hoap1_standing_com_relative_to_feet(hoap_flat: World) -> None:
    """Paper 1's GP_F: COM_z 0.237 m above the sole and COM_x 0.008 m ahead of the ankles."""
    v = hoap_flat.reset("standing")
    assert v.com_z_m == pytest.approx(0.237, rel=0.15)
    assert v.com_x_m == pytest.approx(0.008, abs=0.004)
    assert abs(v.com_y_m) < 1e-3
    assert v.feet_z_m == pytest.approx(0.0, abs=2e-3)  # the soles rest on the floor
    assert v.com_z_m == pytest.approx(v.com_world_z_m - v.feet_z_m)


def test_com_agrees_with_numpy_kinematics(hoap_flat: World) -> None:
    values = squat(hoap_flat, period_s=0.4)
    v = values[-1]
    kin = hoap_flat.kinematics
    com = kin.com(hoap_flat.joint_positions(), hoap_flat.base_pose())
    assert com == pytest.approx([v.com_world_x_m, v.com_world_y_m, v.com_world_z_m], abs=1e-6)
    left, right = (hoap_flat.link_frames()[kin.link_index(f"{s}_foot"), :3, 3] for s in "lr")
    assert (v.feet_x_m, v.feet_y_m) == pytest.approx(tuple((left + right)[:2] / 2), abs=1e-9)
    assert v.com_x_m == pytest.approx(v.com_world_x_m - v.feet_x_m, abs=1e-4)  # heading ~ +x


def test_zmp_is_eq5_with_finite_difference_acceleration(hoap_flat: World) -> None:
    values = squat(hoap_flat, period_s=0.6)
    dt, g = hoap_flat.control_dt_s, hoap_flat.env.physics.gravity_mps2
    com = np.array([[v.com_world_x_m, v.com_world_y_m] for v in values])
    acc = (com[2:] - 2 * com[1:-1] + com[:-2]) / dt**2
    for v, a in zip(values[2:], acc, strict=True):
        c, s = math.cos(v.feet_yaw_rad), math.sin(v.feet_yaw_rad)
        expected_x = v.com_x_m - v.com_z_m / g * (c * a[0] + s * a[1])
        expected_y = v.com_y_m - v.com_z_m / g * (-s * a[0] + c * a[1])
        assert (v.zmp_x_m, v.zmp_y_m) == pytest.approx((expected_x, expected_y), abs=1e-9)
    assert max(abs(v.zmp_x_m - v.com_x_m) for v in values) > 1e-3  # it does move


def test_zmp_stays_in_the_support_polygon_of_a_slow_squat(hoap_flat: World) -> None:
    for v in squat(hoap_flat)[10:]:
        assert v.floor_l_foot and v.floor_r_foot
        assert inside_polygon((v.zmp_x_m, v.zmp_y_m), hoap_flat.support_polygon(), 0.005)


def test_support_polygon_spans_both_soles(hoap_flat: World) -> None:
    hoap_flat.reset("standing")
    hull = np.array(hoap_flat.support_polygon())
    foot = hoap_flat.robot.foot("l_foot")
    hip_y = hoap_flat.robot.joint("l_hip_yaw").origin_xyz_m[1]
    half_x, half_y = foot.sole_size_m[0] / 2, foot.sole_size_m[1] / 2
    x0 = foot.sole_xyz_m[0]
    assert hull[:, 0].min() == pytest.approx(x0 - half_x, abs=2e-3)
    assert hull[:, 0].max() == pytest.approx(x0 + half_x, abs=2e-3)
    assert hull[:, 1].max() == pytest.approx(hip_y + half_y, abs=2e-3)
    assert hull[:, 1].min() == pytest.approx(-hip_y - half_y, abs=2e-3)


def test_body_gradient_and_imu_on_a_slope(hoap_slope: World) -> None:
    seated = hoap_slope.reset("seated")
    slope = math.radians(hoap_slope.env.slope_deg)
    g = hoap_slope.env.physics.gravity_mps2
    assert seated.body_pitch_rad == pytest.approx(-slope, abs=math.radians(0.5))
    assert seated.acc_x_mps2 == pytest.approx(g * math.sin(slope), abs=0.1)
    assert seated.acc_z_mps2 == pytest.approx(g * math.cos(slope), abs=0.1)
    standing = hoap_slope.reset("standing")
    assert standing.body_pitch_rad == pytest.approx(0.0, abs=math.radians(1.0))


def test_contacts_split_the_weight_between_chair_and_floor(hoap_slope: World) -> None:
    v = hoap_slope.reset("seated")
    weight = hoap_slope.kinematics.total_mass * hoap_slope.env.physics.gravity_mps2
    assert v.pelvis_on_chair and v.force_pelvis_chair_n == v.force_pelvis_n > 0
    normal_sum = v.force_chair_n + v.force_floor_n
    # Normal forces carry the weight's component along the floor normal (friction the rest).
    assert normal_sum == pytest.approx(weight * math.cos(math.radians(10.0)), rel=0.03)
    assert v.force_floor_n == pytest.approx(v.force_l_foot_n + v.force_r_foot_n)


def test_values_as_dict_uses_the_documented_names(hoap_flat: World) -> None:
    v = hoap_flat.reset("standing")
    row = v.as_dict()
    assert tuple(row) == FIELDS
    assert {"t_s", "com_x_m", "com_z_m", "zmp_x_m", "body_pitch_rad", "acc_z_mps2",
            "gyro_y_rad_s", "contact_l_hand", "force_pelvis_chair_n"} <= set(row)
