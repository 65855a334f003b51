"""The per-tick meter and record compute in Python floats where the arithmetic is elementwise
and keep numpy's products: these tests pin that the values stay those of the array code, bit
for bit (a written-out 3x3 product would not: numpy's BLAS rounds differently). The IMU's two
vector products run as one (2,3)@(3,3) product. On the sessions 10-12 machine its rows were bit
for bit each vector's own product; on an AMD EPYC with fma (2026-12-18) they differ in the last
bits (4612 of 5000 random cases), so the meter is pinned to the stacked product and that to
each alone within rounding."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p

from locomo.robots import get_robot
from locomo.robots.kinematics import matrix_to_quaternion, quaternion_to_matrix
from locomo.sim import World, load_env_config


def array_quaternion(m: np.ndarray) -> tuple[float, float, float, float]:
    """matrix_to_quaternion as it was, on the array's entries (the reference)."""
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0:
        s = 2.0 * math.sqrt(trace + 1.0)
        return ((m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, s / 4)
    i = int(np.argmax([m[0, 0], m[1, 1], m[2, 2]]))
    j, k = (i + 1) % 3, (i + 2) % 3
    s = 2.0 * math.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
    q = [0.0, 0.0, 0.0, (m[k, j] - m[j, k]) / s]
    q[i] = s / 4
    q[j] = (m[j, i] + m[i, j]) / s
    q[k] = (m[k, i] + m[i, k]) / s
    return q[0], q[1], q[2], q[3]


def random_rotations(n: int) -> np.ndarray:
    quats = np.random.default_rng(7).normal(size=(n, 4))
    return np.array([quaternion_to_matrix(q / np.linalg.norm(q)) for q in quats])


def test_matrix_to_quaternion_equals_the_array_arithmetic_in_both_branches() -> None:
    rotations = random_rotations(2000)
    traces = np.trace(rotations, axis1=1, axis2=2)
    assert (traces > 0).any() and (traces <= 0).any()  # both branches run
    for m in rotations:
        expected = array_quaternion(m)
        assert matrix_to_quaternion(m) == expected
        assert matrix_to_quaternion(m.tolist()) == expected


def rounding_close(stacked: np.ndarray, alone: np.ndarray, vector: np.ndarray) -> bool:
    """Equal up to the rounding of a 3-term dot product of `vector` with a rotation's column
    (a few ulps of |vector|, the size of every term's sum)."""
    return bool(np.all(np.abs(stacked - alone) <= 4 * np.spacing(np.linalg.norm(vector))))


def test_two_vector_products_in_one_equal_each_alone_within_rounding() -> None:
    rng = np.random.default_rng(3)
    for rot in random_rotations(5000):
        acc, gyro = rng.normal(scale=9.8, size=3), rng.normal(scale=2.0, size=3)
        both = np.array((acc.tolist(), gyro.tolist())) @ rot
        assert rounding_close(both[0], acc @ rot, acc)
        assert rounding_close(both[1], gyro @ rot, gyro)


def test_trunk_pose_and_imu_equal_the_array_code_every_tick() -> None:
    """World.trunk_pose is base_pose's origin and its rotation's quaternion; the meter's IMU
    values are the array formula's (both vectors in one product), on the same pybullet readings."""
    with World(get_robot("hoap1").spec, load_env_config("chair")) as world:
        world.reset("seated")
        meter, lean = world.meter, world.servos.targets.copy()
        lean[:] += 0.4  # every joint moves: the trunk turns and accelerates
        world.set_joint_targets(lean)
        velocity = None
        for _ in range(60):
            values = world.step()
            base = world.base_pose()
            assert world.trunk_pose() == (*base[:3, 3].tolist(), *array_quaternion(base[:3, :3]))
            lin, ang = p.getBaseVelocity(world.body, physicsClientId=world.client_id)
            rot = base[:3, :3]
            r = rot @ meter._imu_offset
            v = np.array([lin[0] + ang[1] * r[2] - ang[2] * r[1],
                          lin[1] + ang[2] * r[0] - ang[0] * r[2],
                          lin[2] + ang[0] * r[1] - ang[1] * r[0]])
            if velocity is not None:  # the first tick's difference is from before the loop
                acc = (v - velocity) / world.control_dt_s
                acc[2] += meter._g
                imu = np.array((acc.tolist(), list(ang))) @ rot
                assert [values.acc_x_mps2, values.acc_y_mps2, values.acc_z_mps2] == imu[0].tolist()
                assert [values.gyro_x_rad_s, values.gyro_y_rad_s, values.gyro_z_rad_s] \
                    == imu[1].tolist()
                assert rounding_close(imu[0], acc @ rot, acc)
            assert rounding_close(np.array([values.gyro_x_rad_s, values.gyro_y_rad_s,
                                            values.gyro_z_rad_s]), np.asarray(ang) @ rot,
                                  np.asarray(ang))
            velocity = v
