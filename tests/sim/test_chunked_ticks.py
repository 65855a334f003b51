"""Session 11's levers of play_deferred, each pinned by what it does, not by a timing: a chunk's
values come from one Meter.values_of call (numpy's products stacked), the ticks after
defer_until_s are stepped STOP_CHUNK_TICKS at a time (a blow-up in the ticks stepped past the
record's end retires the world), and a target the tick before sent already is not sent again,
with the record of play (every target sent, every tick's values alone) bit for bit."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p
import pytest

import locomo.episodes as episodes
from benchmarks.training import training_tasks
from locomo.episodes import (
    DEFERRED_CHUNK_TICKS,
    STOP_CHUNK_TICKS,
    play_deferred,
    repeated_rows,
)
from locomo.motions.interpolation import keyframe_trajectory
from locomo.motions.playback import Recording, play, tick_times
from locomo.robots.kinematics import quaternion_rows
from locomo.sim import World
from locomo.sim.measure import Meter

STOP_AFTER_S = 1.01  # the stop test's time: tick 253 (1.012 s), inside the chunk 251..258
BLOW_UP_TICK = 256  # after the stop, in the same chunk


def assert_same(a: Recording, b: Recording) -> None:
    assert np.array_equal(a.t_s, b.t_s) and np.array_equal(a.q_cmd, b.q_cmd)
    assert np.array_equal(a.q, b.q) and a.values.keys() == b.values.keys()
    for name in a.values:
        assert np.array_equal(a.values[name], b.values[name]), name


def keyframes_of(task) -> list[tuple[float, np.ndarray]]:
    return [(t, np.array(q)) for t, q in task.keyframes]


class BlowingUpLate(World):
    """A world whose base velocity turns NaN before the physics of tick BLOW_UP_TICK after
    `ticks` is set to 0."""

    ticks: int | None = None

    def step_physics(self) -> None:
        if self.ticks is not None:
            self.ticks += 1
            if self.ticks == BLOW_UP_TICK:
                p.resetBaseVelocity(self.body, [math.nan] * 3, [0.0] * 3,
                                    physicsClientId=self.client_id)
        super().step_physics()


@pytest.fixture(scope="module")
def tasks():
    return training_tasks(2)  # motion 0 falls, motion 1 stands up (holds 2.0-3.0 s)


def test_a_chunk_s_values_come_from_one_meter_call(tasks, monkeypatch) -> None:
    """Deferred chunks, then chunks of STOP_CHUNK_TICKS from defer_until_s on, each one
    values_of call; the record is play's."""
    task, sizes = tasks[0], []
    values_of = Meter.values_of
    monkeypatch.setattr(Meter, "values_of",
                        lambda self, r, t: sizes.append(len(r)) or values_of(self, r, t))
    with World(task.robot, task.env, seed=task.seed) as world:
        world.reset("seated")
        deferred = play_deferred(world, keyframes_of(task), task.duration_s,
                                 lambda v: v.t_s > STOP_AFTER_S, 1.0)
        world.reset("seated")
        reference = play(world, keyframes_of(task), task.duration_s,
                         stop_early=lambda v: v.t_s > STOP_AFTER_S)
    assert_same(deferred, reference)
    assert sizes[:3] == [DEFERRED_CHUNK_TICKS, 250 - DEFERRED_CHUNK_TICKS, STOP_CHUNK_TICKS]
    assert len(deferred.t_s) == 253


def test_a_blow_up_stepped_past_the_record_retires_the_world(tasks, monkeypatch) -> None:
    """The stop at tick 253 leaves ticks 254..258 stepped but unread; tick 256 blows up: the
    record is the one without the blow-up, and world_for builds a fresh world after."""
    task = tasks[0]
    key = task.robot, task.env, task.seed
    episodes.retire_world(*key)
    monkeypatch.setattr(episodes, "World", BlowingUpLate)
    try:
        world = episodes.world_for(*key)
        world.reset("seated")
        clean = play(world, keyframes_of(task), task.duration_s,
                     stop_early=lambda v: v.t_s > STOP_AFTER_S)
        world.reset("seated")
        world.ticks = 0
        steps = world.physics_steps
        blown = play_deferred(world, keyframes_of(task), task.duration_s,
                              lambda v: world.instability is not None or v.t_s > STOP_AFTER_S,
                              1.0)
        assert world.physics_steps - steps == 258 * world.substeps
        assert world.instability is None and world.unread_instability() is not None
        assert episodes.world_for(*key) is not world
    finally:
        episodes.retire_world(*key)
    assert_same(blown, clean)


def test_a_held_target_is_sent_once_and_the_record_is_play_s(tasks, monkeypatch) -> None:
    """Motion 1 stands up and holds its last keyframe from 2.0 s: those ticks send nothing,
    and every tick's values are those of play, which sends every target."""
    task = tasks[1]
    sent = []
    send = p.setJointMotorControlArray
    with World(task.robot, task.env, seed=task.seed) as world:
        world.reset("seated")
        reference = play(world, keyframes_of(task), task.duration_s)
        world.reset("seated")
        monkeypatch.setattr(p, "setJointMotorControlArray",
                            lambda *a, **k: sent.append(1) or send(*a, **k))
        deferred = play_deferred(world, keyframes_of(task), task.duration_s,
                                 lambda v: world.instability is not None, 2.0)
        targets = world.servos.clipped(keyframe_trajectory(
            keyframes_of(task), tick_times(task.duration_s, world.control_dt_s)))
    held = int(repeated_rows(targets).sum())
    assert held >= 249 and len(sent) == len(targets) - held
    assert_same(deferred, reference)


def test_repeated_rows_compare_bits() -> None:
    rows = np.array([[0.0, 1.0], [0.0, 1.0], [-0.0, 1.0], [-0.0, 1.0], [math.nan, 1.0],
                     [math.nan, 1.0]])
    assert repeated_rows(rows).tolist() == [False, True, False, True, False, True]


def test_values_of_readings_are_each_reading_s_values_bit_for_bit(tasks) -> None:
    """Stacked products (Meter.values_of) against one reading at a time (Meter.values), on 60
    ticks of a moving robot; the stacked trunk origins are those World computes from one
    reading (base COM position minus the rotated COM offset)."""
    task = tasks[0]
    with World(task.robot, task.env, seed=task.seed) as world:
        world.reset("seated")
        lean = world.servos.targets.copy()
        lean[:] += 0.4  # every joint moves: the trunk turns and accelerates
        world.set_joint_targets(lean)
        meter, start = world.meter, world.meter.history.copy()
        ticks = [world.advance() for _ in range(60)]
        one_by_one = [meter.values(reading, t_s).as_tuple() for t_s, reading, _ in ticks]
        meter.history = start.copy()
        stacked = meter.values_of([t[1] for t in ticks], [t[0] for t in ticks])
        assert [v.as_tuple() for v in stacked] == one_by_one
        for (origin, base_pos, rot, rows), (_, reading, _) in zip(meter.frames, ticks,
                                                                    strict=True):
            alone = np.array(quaternion_rows(reading[2]))
            assert rows == quaternion_rows(reading[2]) and np.array_equal(rot, alone)
            assert origin == (np.asarray(base_pos) - alone @ world._base_com).tolist()
