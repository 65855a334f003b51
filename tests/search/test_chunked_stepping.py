"""The search's replays that stop at a fall (robust acceptance) and its segments (which stop at
their first lost tick) are stepped in chunks (episodes.play_deferred) and record what playing
tick by tick records, bit for bit: the same outcome, values and joint angles, though the world
steps a few ticks past the stop."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from omegaconf import OmegaConf

from benchmarks.training import training_tasks
from locomo.config import compose_config
from locomo.episodes import STOP_CHUNK_TICKS, StandupTask, run_standup, world_for
from locomo.motions.playback import play
from locomo.motions.standup import fallen
from locomo.parallel import worker_pool
from locomo.search.acceptance import NominalMargins, RobustAcceptance
from locomo.search.simulator import LossWatch, WorldSegments


@pytest.fixture(scope="module")
def falling():
    """Motion 0 of the training library: it falls backward (about 1.8 s)."""
    return replace(training_tasks(1)[0], stop_fallen_after_s=None)


def _same(a, b) -> None:
    assert np.array_equal(a.t_s, b.t_s) and np.array_equal(a.q, b.q, equal_nan=True)
    assert a.values.keys() == b.values.keys()
    for name in a.values:
        assert np.array_equal(a.values[name], b.values[name], equal_nan=True), name


def test_replays_stopped_at_their_fall_record_what_tick_by_tick_play_records() -> None:
    overshoots = []
    with worker_pool(1):
        for task in training_tasks(6):
            task = replace(task, stop_fallen_after_s=None)
            world = world_for(task.robot, task.env, task.seed)
            world.reset("seated")
            keyframes = [(t, np.array(q)) for t, q in task.keyframes]
            reference = play(world, keyframes, task.duration_s,
                             stop_early=lambda v, w=world, t=task: (
                                 w.instability is not None or fallen(v, t.success)))
            steps_before = world.physics_steps
            stopped = run_standup(task, stop_at_fall=True)
            _same(stopped.recording, reference)
            if stopped.outcome.reason.startswith("fell"):
                stepped_ticks = (world.physics_steps - steps_before) // world.substeps
                overshoots.append(stepped_ticks - len(reference.t_s))
    assert len(overshoots) >= 2, "the first motions include falls"
    # Stepped in chunks: up to a chunk past the fall, not tick by tick.
    assert all(0 <= k < STOP_CHUNK_TICKS for k in overshoots) and any(overshoots)


def test_a_lost_segment_ends_as_tick_by_tick_play_ends_it(falling) -> None:
    cfg = compose_config(["+experiment=standup"])
    motion = OmegaConf.to_object(cfg.motion)
    robot, env = falling.robot, falling.env
    with worker_pool(1):
        world = world_for(robot, env, falling.seed)
        task = StandupTask(robot, env, falling.seed, (), 0.0, motion.success, 0.2)
        # A tight slip margin: the segment is lost at the tick its feet have slipped 1 mm.
        margins = NominalMargins(max_foot_slip_mm=1.0)
        segments = WorldSegments(world, robot, env.slope_deg, motion.success,
                                 RobustAcceptance(task, 1.0, (), margins))
        root, _, q_root = segments.root()
        q_to = np.array(falling.keyframes[-1][1])  # standing, in 1.6 s
        world.restore_state(root.state_id)
        watch = LossWatch(world, motion.success, margins, segments.feet_start_xy_m)
        reference = play(world, [(0.0, q_root), (1.6, q_to)], 1.6, stop_early=watch)
        steps_before = world.physics_steps
        made, end, lost, q_end = segments.segment(root, q_root, q_to, 1.6)
        stepped_ticks = (world.physics_steps - steps_before) // world.substeps
    assert lost and made is None and watch.lost, watch.broken
    assert len(reference.t_s) < round(1.6 / world.control_dt_s)
    assert end == {name: float(column[-1]) for name, column in reference.values.items()}
    assert np.array_equal(q_end, reference.q[-1])
    assert len(reference.t_s) < stepped_ticks < len(reference.t_s) + STOP_CHUNK_TICKS
