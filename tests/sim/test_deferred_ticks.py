"""Deferred tick values (episodes.play_deferred, World.advance / ticks_values) record what play
records, bit for bit: with early stop deciding after the deferred ticks, with every tick
deferred, and when the physics blows up in the middle of the deferred ticks (which then step
no further than their chunk, and leave the world as fresh for the next episode)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from blowing_up import BlowingUp

from benchmarks.training import training_tasks
from locomo.episodes import DEFERRED_CHUNK_TICKS, play_deferred, run_standup
from locomo.motions.playback import Recording, play
from locomo.sim import World

BLOW_UP_TICK = BlowingUp.blow_up_tick  # well inside the deferred ticks




def assert_same(a: Recording, b: Recording) -> None:
    assert np.array_equal(a.t_s, b.t_s) and np.array_equal(a.q_cmd, b.q_cmd)
    assert np.array_equal(a.q, b.q, equal_nan=True)  # a blow-up's last tick is NaN
    assert a.values.keys() == b.values.keys()
    for name in a.values:
        assert np.array_equal(a.values[name], b.values[name], equal_nan=True), name


@pytest.fixture(scope="module")
def task():
    return training_tasks(1)[0]


def played(world: World, task, defer_until_s: float | None, deferred: bool) -> Recording:
    """The task's motion from seated (motion 0 falls backward), stopping at a blow-up or, from
    1.0 s on, once the trunk leans back (about 1.25 s)."""
    world.reset("seated")
    keyframes = [(t, np.array(q)) for t, q in task.keyframes]

    def stop(values) -> bool:
        return world.instability is not None or (values.t_s >= 1.0 and values.body_pitch_rad < 0.0)

    if deferred:
        return play_deferred(world, keyframes, task.duration_s, stop, defer_until_s)
    return play(world, keyframes, task.duration_s, stop_early=stop)


@pytest.mark.parametrize("defer_until_s", [1.0, None])
def test_deferred_ticks_record_what_play_records(task, defer_until_s) -> None:
    with World(task.robot, task.env, seed=task.seed) as world:
        reference = played(world, task, None, deferred=False)
        deferred = played(world, task, defer_until_s, deferred=True)
    assert 1.1 < reference.t_s[-1] < 1.5, "the stop decides after the deferred ticks"
    assert_same(deferred, reference)


def test_a_blow_up_among_the_deferred_ticks_ends_the_record_where_play_ends_it(task) -> None:
    recordings = []
    for deferred in (False, True):
        with BlowingUp(task.robot, task.env, seed=task.seed) as world:
            world.reset("seated")
            world.ticks = 0
            recordings.append(played(world, task, 1.0, deferred))
            assert world.instability is not None
    reference, deferred = recordings
    assert len(reference.t_s) == BLOW_UP_TICK
    assert_same(deferred, reference)


def test_a_deferred_blow_up_steps_no_further_than_its_chunk(task) -> None:
    """With every tick deferred, a blow-up at tick 40 steps the first chunk's ticks only."""
    with BlowingUp(task.robot, task.env, seed=task.seed) as world:
        world.reset("seated")
        steps = world.physics_steps
        world.ticks = 0
        blown = played(world, task, None, deferred=True)
        assert world.instability is not None and len(blown.t_s) == BLOW_UP_TICK
        assert world.physics_steps - steps == DEFERRED_CHUNK_TICKS * world.substeps


def test_after_a_blow_up_world_for_gives_a_fresh_world_s_episode(task, monkeypatch) -> None:
    """A fully deferred episode (early_stop=false) that blows up, then the task again: its
    result is the one before the blow-up (the world it blew up in would give another)."""
    import locomo.episodes as episodes

    key = task.robot, task.env, task.seed
    # none kept from other tests: world_for builds a BlowingUp
    episodes.retire_world(episodes.world_for(*key))
    monkeypatch.setattr(episodes, "World", BlowingUp)
    try:
        before = run_standup(task)
        world = episodes.world_for(*key)
        world.ticks = 0
        blown = run_standup(replace(task, early_stop=False))
        assert blown.stop == episodes.SIM_UNSTABLE and episodes.world_for(*key) is not world
        after = run_standup(task)
    finally:
        # no BlowingUp left for later tests
        episodes.retire_world(episodes.world_for(*key))
    assert after.outcome == before.outcome and after.stop == before.stop
    assert_same(after.recording, before.recording)


def test_a_retired_world_frees_its_client_once_nobody_holds_it(task) -> None:
    import gc

    import pybullet

    import locomo.episodes as episodes

    key = task.robot, task.env, task.seed
    world = episodes.world_for(*key)
    client = world.client_id
    episodes.retire_world(world)
    assert pybullet.isConnected(physicsClientId=client)  # still held here
    del world
    gc.collect()
    assert not pybullet.isConnected(physicsClientId=client)


def test_run_standup_defers_and_keeps_its_result(task, monkeypatch) -> None:
    """The generate episode takes the deferred path (its result is the golden one, see
    tests/stages/test_generate_golden_ticks.py), and the per-tick path gives the same
    result."""
    import locomo.episodes as episodes

    calls = []
    monkeypatch.setattr(episodes, "play_deferred",
                        lambda *a: calls.append(a) or play_deferred(*a))
    deferred = run_standup(task)
    assert len(calls) == 1
    monkeypatch.setattr(episodes, "play_deferred",
                        lambda world, k, d, stop, _: play(world, k, d, stop_early=stop))
    per_tick = run_standup(task)
    assert deferred.outcome == per_tick.outcome and deferred.stop == per_tick.stop
    assert_same(deferred.recording, per_tick.recording)
