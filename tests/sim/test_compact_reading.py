"""Session 12's lever: a reading keeps only the fields of pybullet's answers that the values read
(Meter.read, World.advance), the same objects, so the rest is freed at once. These tests pin
that the kept fields are pybullet's own, bit for bit, in pybullet's order; that the stored
values are unchanged is pinned by tests/stages/test_generate_golden_ticks.py (digests of the
code before)."""

from __future__ import annotations

import math
from collections.abc import Iterator

import pybullet as p
import pytest

from benchmarks.training import training_tasks
from locomo.sim import World
from locomo.sim.measure import touching

TICKS = 100  # seated, hands and feet on chair and floor: contact points on several bodies


@pytest.fixture(scope="module")
def world() -> Iterator[World]:
    task = training_tasks(1)[0]
    world = World(task.robot, task.env, seed=task.seed)
    world.reset("seated")
    for _ in range(TICKS):
        world.step()
    yield world
    world.close()


def test_read_keeps_pybullet_s_fields_of_every_link_foot_and_pushing_contact(
        world: World) -> None:
    meter, body, cid = world.meter, world.body, world.client_id
    reading = meter.read()
    states = p.getLinkStates(body, meter._link_ids, computeForwardKinematics=1,
                             physicsClientId=cid)
    contacts = p.getContactPoints(bodyA=body, physicsClientId=cid)
    coms, base_pos, base_orn, lin_vel, ang_vel, touches, feet = reading
    assert coms == [s[0] for s in states] and len(coms) == len(meter._link_ids)
    assert (base_pos, base_orn) == p.getBasePositionAndOrientation(body, physicsClientId=cid)
    assert (lin_vel, ang_vel) == p.getBaseVelocity(body, physicsClientId=cid)
    feet_links = [world._link_ids[f.link] for f in world.robot.feet]
    assert feet == tuple((states[meter._link_ids.index(link)][4],
                          states[meter._link_ids.index(link)][5]) for link in feet_links)
    pushing = [(c[2], c[3], c[6], c[9]) for c in contacts if c[9] > 0.0]
    assert touches == pushing
    assert {t[0] for t in touches} == {world.scene.floor_id, world.scene.chair_id}


def test_advance_keeps_the_joint_angles_of_get_joint_states(world: World) -> None:
    saved = world.save_state()
    try:
        _, _, angles = world.advance()
        states = p.getJointStates(world.body, world._joint_ids, physicsClientId=world.client_id)
        assert angles == [s[0] for s in states] and len(angles) == len(world._joint_ids)
    finally:
        world.restore_state(saved)
        world.discard_state(saved)


def test_touching_keeps_pybullet_s_order_and_a_non_finite_force() -> None:
    def point(other: int, link: int, normal: float) -> tuple[object, ...]:
        return (0, 1, other, link, -1, (0.0, 0.0, 0.0), (link, 0.0, 0.0), (0.0, 0.0, 1.0),
                -0.001, normal, 0.0, (1.0, 0.0, 0.0), 0.0, (0.0, 1.0, 0.0))

    got = touching((point(2, 5, 3.0), point(0, 1, 0.0), point(2, 7, -1.0),
                    point(0, 3, math.nan), point(0, 4, 1.5)))
    assert [(other, link, position[0]) for other, link, position, _ in got] == [
        (2, 5, 5), (0, 3, 3), (0, 4, 4)]
    # A NaN force is kept: the values must carry it to the blow-up test
    assert got[0][3] == 3.0 and math.isnan(got[1][3]) and got[2][3] == 1.5
