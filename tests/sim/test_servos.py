"""Position servos: the spec's position loop, speed limit, torque limit and joint limits."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest

from locomo.robots import get_robot
from locomo.sim import World, load_env_config


def standing_world(robot: str) -> World:
    world = World(get_robot(robot).spec, load_env_config("flat"))
    world.reset("standing")
    return world


def physics_steps(world: World, ticks: int, joint: int) -> tuple[list[float], list[float]]:
    """Joint velocity and applied torque after every control tick."""
    velocities, torques = [], []
    for _ in range(ticks):
        world.step()
        velocities.append(world.joint_velocities()[joint])
        torques.append(world.joint_torques()[joint])
    return velocities, torques


def test_small_error_velocity_is_kp_times_error() -> None:
    with standing_world("hoap1") as world:
        joint = world.kinematics.joint_names.index("l_shoulder_pitch")
        servo = world.robot.joints[joint].servo
        error = 0.05
        q = world.servos.targets.copy()
        q[joint] -= error
        world.set_joint_targets(q)
        world.step()
        velocity = world.joint_velocities()[joint]
        remaining = q[joint] - world.joint_positions()[joint]
        assert velocity == pytest.approx(servo.kp_per_s * remaining, rel=0.1)


@pytest.mark.parametrize("robot", ["hoap1", "darwin_op"])
def test_speed_limit_is_the_servo_no_load_speed(robot: str) -> None:
    with standing_world(robot) as world:
        joint = world.kinematics.joint_names.index("l_shoulder_pitch")
        q = world.servos.targets.copy()
        q[joint] = -math.radians(120)  # far: the position loop asks for much more than max
        world.set_joint_targets(q)
        velocities, _ = physics_steps(world, 60, joint)
        limit = world.robot.joints[joint].servo.max_velocity_rad_s
        assert max(np.abs(velocities)) <= limit * 1.02
        assert max(np.abs(velocities)) >= limit * 0.95


def test_torque_limit_caps_the_servo() -> None:
    """A shoulder limited to 0.2 N m cannot lift HOAP-1's arm (about 0.4 N m of gravity torque
    when horizontal): it pushes with exactly its limit and stalls short of the target."""
    spec = copy.deepcopy(get_robot("hoap1").spec)  # the registry's spec is shared: not in place
    joint = spec.joint_names.index("l_shoulder_pitch")
    spec.joints[joint].servo.max_torque_nm = 0.2
    with World(spec, load_env_config("flat")) as world:
        world.reset("standing")
        world.set_joint_targets({"l_shoulder_pitch": -math.pi / 2})
        velocities, torques = physics_steps(world, 500, joint)
        assert max(np.abs(torques)) <= 0.2 + 1e-9
        assert np.abs(torques[-50:]).min() >= 0.199
        assert np.abs(velocities[-50:]).max() < 0.05  # stalled ...
        assert world.joint_positions()[joint] > -math.radians(70)  # ... well below horizontal


def test_darwin_servos_get_the_mx28_limits() -> None:
    with standing_world("darwin_op") as world:
        assert world.servos.max_torque == [2.5] * 20
        assert world.servos.max_velocity == [5.76] * 20


def test_targets_are_clipped_to_joint_limits() -> None:
    with standing_world("hoap1") as world:
        world.set_joint_targets({"l_knee": math.radians(200), "l_elbow": -math.radians(300)})
        names = world.kinematics.joint_names
        assert math.degrees(world.servos.targets[names.index("l_knee")]) == pytest.approx(120)
        assert math.degrees(world.servos.targets[names.index("l_elbow")]) == pytest.approx(-90)
