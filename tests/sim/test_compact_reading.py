"""Session 12's lever: a reading keeps only the fields of pybullet's answers that the values read
(Meter.read, World.advance), so the rest is freed right after the query. These tests pin that
the kept fields equal pybullet's own fields bit for bit (float.hex: -0.0 and NaN included), in
pybullet's order, with `touching`'s filter; that a deferred tick holds about 209 objects, not
pybullet's whole answers (1,109; docs/benchmarks.md, "Session 12"). That the stored values are
unchanged is pinned by tests/stages/test_generate_golden_ticks.py (digests of the code
before)."""

from __future__ import annotations

import math
from collections.abc import Iterator

import pybullet as p
import pytest

from benchmarks.training import training_tasks
from locomo.sim import World
from locomo.sim.measure import touching
from locomo.sim.world import Tick

TICKS = 100  # seated, hands and feet on chair and floor: contact points on several bodies
# Objects reachable from one deferred tick in the fixture's state: 209 with the lever (12
# contact points, 10 pushing), 1,109 when a tick kept pybullet's whole answers
MAX_TICK_OBJECTS = 220


@pytest.fixture(scope="module")
def world() -> Iterator[World]:
    task = training_tasks(1)[0]
    world = World(task.robot, task.env, seed=task.seed)
    world.reset("seated")
    for _ in range(TICKS):
        world.step()
    yield world
    world.close()


def bits(value: object) -> object:
    """`value` with every float as its float.hex, so that == compares bit for bit (0.0 and -0.0
    differ, NaN equals NaN) and a container's type counts."""
    if isinstance(value, float):
        return value.hex()
    if isinstance(value, tuple | list):
        return type(value).__name__, [bits(v) for v in value]
    return value


def reachable_objects(value: object, seen: dict[int, object] | None = None) -> int:
    """How many Python objects `value` holds through its tuples and lists, itself included, each
    counted once (by id; small ints are shared): how docs/benchmarks.md counts a tick."""
    seen = {} if seen is None else seen
    if id(value) not in seen:
        seen[id(value)] = value
        if isinstance(value, tuple | list):
            for item in value:
                reachable_objects(item, seen)
    return len(seen)


def advance_once(world: World) -> tuple[Tick, tuple[tuple[object, ...], ...]]:
    """One deferred tick from the fixture's state and getJointStates' answer right after it,
    the state restored after both."""
    saved = world.save_state()
    try:
        return world.advance(), p.getJointStates(world.body, world._joint_ids,
                                                 physicsClientId=world.client_id)
    finally:
        world.restore_state(saved)
        world.discard_state(saved)


def test_read_keeps_pybullet_s_fields_of_every_link_foot_and_pushing_contact(
        world: World) -> None:
    meter, body, cid = world.meter, world.body, world.client_id
    reading = meter.read()
    states = p.getLinkStates(body, meter._link_ids, computeForwardKinematics=1,
                             physicsClientId=cid)
    contacts = p.getContactPoints(bodyA=body, physicsClientId=cid)
    coms, base_pos, base_orn, lin_vel, ang_vel, touches, feet = reading
    assert bits(coms) == bits([s[0] for s in states]) and len(coms) == len(meter._link_ids)
    assert bits((base_pos, base_orn)) == bits(
        p.getBasePositionAndOrientation(body, physicsClientId=cid))
    assert bits((lin_vel, ang_vel)) == bits(p.getBaseVelocity(body, physicsClientId=cid))
    feet_rows = [meter._link_ids.index(world._link_ids[f.link]) for f in world.robot.feet]
    assert bits(feet) == bits(tuple((states[row][4], states[row][5]) for row in feet_rows))
    # The code's own predicate (a NaN force kept), spelled out
    pushing = [(c[2], c[3], c[6], c[9]) for c in contacts if not c[9] <= 0.0]
    assert bits(touches) == bits(pushing)
    # The scene exercises the filter: some points do not push, the rest touch floor and chair
    assert len(touches) < len(contacts)
    assert {t[0] for t in touches} == {world.scene.floor_id, world.scene.chair_id}


def test_advance_keeps_the_joint_angles_of_get_joint_states(world: World) -> None:
    (_, _, angles), states = advance_once(world)
    assert bits(angles) == bits([s[0] for s in states]) and len(angles) == len(world._joint_ids)


def test_a_deferred_tick_keeps_only_a_few_hundred_objects(world: World) -> None:
    tick, _ = advance_once(world)
    assert reachable_objects(tick) <= MAX_TICK_OBJECTS


def test_touching_keeps_pybullet_s_order_and_a_non_finite_force() -> None:
    def point(other: int, link: int, normal: float) -> tuple[object, ...]:
        return (0, 1, other, link, -1, (0.0, 0.0, 0.0), (link, 0.0, 0.0), (0.0, 0.0, 1.0),
                -0.001, normal, 0.0, (1.0, 0.0, 0.0), 0.0, (0.0, 1.0, 0.0))

    got = touching((point(2, 5, 3.0), point(0, 1, 0.0), point(2, 7, -1.0),
                    point(0, 3, math.nan), point(0, 4, 1.5), point(0, 6, -0.0),
                    point(0, 8, -math.inf)))
    assert [(other, link, position[0]) for other, link, position, _ in got] == [
        (2, 5, 5), (0, 3, 3), (0, 4, 4)]
    # A NaN force is kept: the values must carry it to the blow-up test
    assert got[0][3] == 3.0 and math.isnan(got[1][3]) and got[2][3] == 1.5
