"""Session 11's levers of play_deferred, each pinned by what it does, not by a timing: a chunk's
values come from one Meter.values_of call (numpy's products stacked), the ticks after
defer_until_s are stepped STOP_CHUNK_TICKS at a time (a blow-up in the ticks stepped past the
record's end retires the world), and a target the tick before sent already is not sent again,
with the record of play (every target sent, every tick's values alone) bit for bit."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pybullet as p
import pytest
from blowing_up import BlowingUp

import locomo.episodes as episodes
from benchmarks.training import training_tasks
from locomo.episodes import (
    DEFERRED_CHUNK_TICKS,
    STOP_CHUNK_TICKS,
    StandupTask,
    play_deferred,
    repeated_rows,
)
from locomo.motions.interpolation import keyframe_trajectory
from locomo.motions.playback import Recording, play, tick_times
from locomo.robots.kinematics import quaternion_rows
from locomo.sim import World
from locomo.sim.measure import History, Meter
from locomo.sim.stability import StabilityValues
from locomo.sim.world import Tick

STOP_AFTER_S = 1.01  # the stop test's time: tick 253 (1.012 s), inside the chunk 251..258
BLOW_UP_TICK = 256  # after the stop, in the same chunk
STACKED_TICKS = 128  # the bit-for-bit test's ticks: whole stacks of 1, 8, 128, and 122 + 6


def assert_same(a: Recording, b: Recording) -> None:
    assert np.array_equal(a.t_s, b.t_s) and np.array_equal(a.q_cmd, b.q_cmd)
    assert np.array_equal(a.q, b.q) and a.values.keys() == b.values.keys()
    for name in a.values:
        assert np.array_equal(a.values[name], b.values[name]), name


def keyframes_of(task: StandupTask) -> list[tuple[float, np.ndarray]]:
    return [(t, np.array(q)) for t, q in task.keyframes]


class BlowingUpLate(BlowingUp):
    """BlowingUp at BLOW_UP_TICK: after the stop, in the same chunk."""

    blow_up_tick = BLOW_UP_TICK


@pytest.fixture(scope="module")
def tasks() -> list[StandupTask]:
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
    episodes.retire_world(episodes.world_for(*key))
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
        episodes.retire_world(episodes.world_for(*key))
    assert_same(blown, clean)


def blow_up_after_the_stop(world: BlowingUpLate, task: StandupTask) -> None:
    """An episode stopped at tick 253 whose unread tick 256 blows up (as in the test above)."""
    world.reset("seated")
    world.ticks = 0
    play_deferred(world, keyframes_of(task), task.duration_s,
                  lambda v: world.instability is not None or v.t_s > STOP_AFTER_S, 1.0)
    world.ticks = None


def test_a_restore_forgets_the_previous_episode_s_unread_ticks(
        tasks: list[StandupTask], caplog: pytest.LogCaptureFixture) -> None:
    """The unread ticks checked are the episode's own: after a restore (reset) or a placement
    another episode's leftovers are not reported, and a short deferred episode then logs no
    blow-up."""
    task = tasks[0]
    with BlowingUpLate(task.robot, task.env, seed=task.seed) as world:
        blow_up_after_the_stop(world, task)
        assert world.unread_instability() is not None
        world.reset("seated")
        assert world.unread_instability() is None
        blow_up_after_the_stop(world, task)
        world.reset("standing")  # a posture not placed before: _place, settling, a restore
        assert world.unread_instability() is None
        world.reset("seated")
        caplog.clear()
        short = play_deferred(world, keyframes_of(task), 0.1, lambda v: False, 1.0)
    assert len(short.t_s) == 25 and "blew up" not in caplog.text


def test_a_blow_up_in_a_caller_s_own_world_leaves_the_cached_world(
        tasks: list[StandupTask], caplog: pytest.LogCaptureFixture) -> None:
    """retire_world removes a world from world_for's cache only if it is that very world: an
    unread blow-up in a World the caller built leaves the cached one for the same (robot,
    env, seed), a different and healthy world, in use."""
    task = tasks[0]
    key = task.robot, task.env, task.seed
    cached = episodes.world_for(*key)
    with BlowingUpLate(task.robot, task.env, seed=task.seed) as world:
        blow_up_after_the_stop(world, task)
        episodes.retire_world(world)  # again, directly
    assert "blew up after" in caplog.text and episodes.world_for(*key) is cached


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


@pytest.fixture(scope="module")
def moving_ticks(tasks: list[StandupTask]) -> Iterator[tuple[World, History, list[Tick]]]:
    """A world, its meter's history after the reset, and STACKED_TICKS ticks advanced from
    there with every joint moving (the trunk turns and accelerates)."""
    task = tasks[0]
    with World(task.robot, task.env, seed=task.seed) as world:
        world.reset("seated")
        lean = world.servos.targets.copy()
        lean[:] += 0.4
        world.set_joint_targets(lean)
        start = world.meter.history.copy()
        yield world, start, [world.advance() for _ in range(STACKED_TICKS)]


def value_bits(values: list[StabilityValues]) -> tuple[np.ndarray, list[list[type]]]:
    """Every value's bytes (as uint64: -0.0 is not 0.0, a NaN equals itself) and its type (a
    bool is not a float)."""
    rows = [v.as_tuple() for v in values]
    return (np.array(rows, dtype=np.float64).view(np.uint64),
            [[type(x) for x in row] for row in rows])


@pytest.mark.parametrize("stack", [1, STOP_CHUNK_TICKS, 122, DEFERRED_CHUNK_TICKS])
def test_values_of_readings_are_each_reading_s_values_bit_for_bit(
        moving_ticks: tuple[World, History, list[Tick]], stack: int) -> None:
    """Stacked products (Meter.values_of) against one reading at a time (Meter.values), the
    ticks in consecutive stacks of `stack` (122: a last stack of 6), on a moving robot; the
    stacked trunk origins are those World computes from one reading (base COM position minus
    the rotated COM offset)."""
    world, start, ticks = moving_ticks
    meter = world.meter
    meter.history = start.copy()
    one_by_one = [meter.values(reading, t_s) for t_s, reading, _ in ticks]
    meter.history = start.copy()
    stacked: list[StabilityValues] = []
    for first in range(0, len(ticks), stack):
        chunk = ticks[first:first + stack]
        stacked += meter.values_of([t[1] for t in chunk], [t[0] for t in chunk])
        for (origin, base_pos, rot, rows), (_, reading, _) in zip(meter.frames, chunk,
                                                                    strict=True):
            alone = np.array(quaternion_rows(reading[2]))
            assert rows == quaternion_rows(reading[2])
            assert np.array_equal(rot.view(np.uint64), alone.view(np.uint64))
            assert np.array_equal(np.array(origin).view(np.uint64),
                                  (np.asarray(base_pos) - alone @ world._base_com).view(np.uint64))
    (bits, types), (bits_alone, types_alone) = value_bits(stacked), value_bits(one_by_one)
    assert types == types_alone and np.array_equal(bits, bits_alone)
