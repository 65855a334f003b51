"""The runner's per-world facts (which links are the feet) belong to the world object, not to
its pybullet client id, which a later world reuses once the first is closed."""

from __future__ import annotations

import pybullet as p

from locomo.robots.spec import load_robot_spec
from locomo.sim.config import load_env_config
from locomo.sim.world import World


def feet_of(world: World) -> dict[int, str]:
    """The feet's link indices, asked of pybullet afresh."""
    links = {p.getJointInfo(world.body, i, physicsClientId=world.client_id)[12].decode(): i
             for i in range(p.getNumJoints(world.body, physicsClientId=world.client_id))}
    return {links[foot.link]: foot.part[0] for foot in world.robot.feet}


def test_a_reused_client_id_gets_the_new_worlds_feet() -> None:
    flat = load_env_config("flat")
    with World(load_robot_spec("darwin_op"), flat) as first:
        client, darwin_feet = first.client_id, feet_of(first)
        assert first.foot_sides == darwin_feet
    with World(load_robot_spec("hoap1"), flat) as second:
        assert second.client_id == client  # pybullet gave the closed world's id out again
        assert feet_of(second) != darwin_feet
        assert second.foot_sides == feet_of(second)
