"""A search whose world blows up (in a segment, or in its nominal acceptance replay) retires
that world and goes on in a fresh one: a state it reached before the blow-up gives, after it,
what a fresh process's search gives from the same state."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pytest
from unguided_tasks import unguided_task

import locomo.episodes as episodes
import locomo.search.simulator as simulator
from locomo.episodes import seated_posture, world_for
from locomo.motions.standup import leg_pitch_indices, with_held
from locomo.parallel import worker_pool
from locomo.sim import World
from locomo.stages.search import SearchTask, _acceptance

BLOW_UP_TICK = 40  # of a 0.4 s segment's 100 ticks, or of a replay's
DURATION_S = 0.4


class BlowingUp(World):
    """A world whose base velocity turns NaN before the physics of tick BLOW_UP_TICK after
    `ticks` is set to 0 (None: never)."""

    ticks: int | None = None

    def step_physics(self) -> None:
        if self.ticks is not None:
            self.ticks += 1
        if self.ticks == BLOW_UP_TICK:
            p.resetBaseVelocity(self.body, [math.nan] * 3, [0.0] * 3,
                                physicsClientId=self.client_id)
        super().step_physics()


@pytest.fixture
def task(monkeypatch) -> SearchTask:
    monkeypatch.setattr(episodes, "World", BlowingUp)  # world_for builds BlowingUp worlds
    return unguided_task()


def segments(task: SearchTask) -> simulator.WorldSegments:
    return simulator.WorldSegments(world_for(task.robot, task.env, task.seed), task.robot,
                                   task.env.slope_deg, task.library.success, _acceptance(task))


def postures(task: SearchTask) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The seated start, a small lean forward from it (a kept segment) and one more."""
    start = with_held(seated_posture(task.robot, task.env, task.seed), task.robot.joint_names,
                      task.library.hold_deg)
    hip = leg_pitch_indices(task.robot)[0]
    lean, further = start.copy(), start.copy()
    lean[hip] -= math.radians(5)
    further[hip] -= math.radians(10)
    return start, lean, further


def after_the_lean(task: SearchTask) -> tuple:
    """A fresh process's search: start -> lean, then lean -> further from there."""
    start, lean, further = postures(task)
    with worker_pool(1):
        sim = segments(task)
        leaned, _, lost, _ = sim.segment(sim.root()[0], start, lean, DURATION_S)
        assert not lost
        return sim.segment(leaned, lean, further, DURATION_S)


def assert_same(a: tuple, b: tuple) -> None:
    (state_a, end_a, lost_a, q_a), (state_b, end_b, lost_b, q_b) = a, b
    assert end_a == end_b and lost_a == lost_b and np.array_equal(q_a, q_b)
    assert (state_a is None) == (state_b is None)


def test_a_segment_that_blows_up_retires_the_world_and_the_search_goes_on_in_a_fresh_one(task):
    reference = after_the_lean(task)
    start, lean, further = postures(task)
    with worker_pool(1):
        sim = segments(task)
        old = sim.world
        leaned, _, _, _ = sim.segment(sim.root()[0], start, lean, DURATION_S)
        old.ticks = 0
        blown = sim.segment(sim.root()[0], start, further, DURATION_S)
        assert blown[0] is None and blown[2]  # lost, nothing saved
        assert old.instability is not None
        fresh = world_for(task.robot, task.env, task.seed)
        assert fresh is not old and sim.world is fresh and fresh.ticks is None
        assert sim.cost.worlds_left == 1 and simulator.search_memos().world is fresh
        after = sim.segment(leaned, lean, further, DURATION_S)  # `leaned` was old's
        assert sim.cost.states_rebuilt == 1
        assert_same(after, reference)
        sim.release(leaned)


def test_a_search_whose_nominal_replay_blew_up_leaves_its_world(task):
    reference = after_the_lean(task)
    start, lean, further = postures(task)
    with worker_pool(1):
        sim = segments(task)
        old = sim.world
        leaned, _, _, _ = sim.segment(sim.root()[0], start, lean, DURATION_S)
        old.ticks = 0
        paid = []
        assert not sim.accept([(0.0, start), (DURATION_S, lean), (2.0, further)],
                              lambda: paid.append(1))
        assert paid == [1]  # the nominal replay, which blew up
        fresh = world_for(task.robot, task.env, task.seed)
        assert fresh is not old and sim.world is fresh and sim.cost.worlds_left == 1
        assert_same(sim.segment(leaned, lean, further, DURATION_S), reference)
