"""World.base_pose reuses the base pose its last step measured: it must equal a fresh query bit
for bit, and never outlive the state it was read from (a restore, a new placement)."""

from __future__ import annotations

import numpy as np
import pybullet as p

from locomo.robots import get_robot
from locomo.robots.kinematics import pose, quaternion_to_matrix
from locomo.sim import World, load_env_config


def queried_pose(world: World) -> np.ndarray:
    pos, orn = p.getBasePositionAndOrientation(world.body, physicsClientId=world.client_id)
    rot = quaternion_to_matrix(orn)
    return pose(np.asarray(pos) - rot @ world._base_com, rot)


def test_base_pose_after_steps_restores_and_resets_is_the_queried_one() -> None:
    with World(get_robot("hoap1").spec, load_env_config("chair")) as world:
        world.reset("seated")
        start = world.save_state()
        lean = world.servos.targets.copy()
        lean[:] += 0.3  # every joint moves: the trunk is pushed around
        world.set_joint_targets(lean)
        for _ in range(40):
            world.step()
            assert np.array_equal(world.base_pose(), queried_pose(world))
        moved = world.base_pose()
        world.restore_state(start)
        assert np.array_equal(world.base_pose(), queried_pose(world))
        assert not np.array_equal(world.base_pose(), moved)
        world.reset("standing")
        assert np.array_equal(world.base_pose(), queried_pose(world))
