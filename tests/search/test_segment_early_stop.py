"""A lost segment stops at its first lost tick and saves no state; every segment's verdict, and
a kept segment's end, equal those of the whole segment simulated and tested as before."""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator

import numpy as np
import pytest
from unguided_tasks import unguided_task

import locomo.search.simulator as simulator
from locomo.episodes import play_deferred, seated_posture, world_for
from locomo.motions.playback import play
from locomo.motions.standup import fall_reason, leg_pitch_indices, slipped, with_held
from locomo.parallel import worker_pool
from locomo.stages.search import SearchTask, _acceptance, run_search

DURATION_S = 0.4


def segments(task: SearchTask) -> simulator.WorldSegments:
    world = world_for(task.robot, task.env, task.seed)
    return simulator.WorldSegments(world, task.robot, task.env.slope_deg, task.library.success,
                                   _acceptance(task))


def moves(task: SearchTask) -> list[tuple[np.ndarray, np.ndarray]]:
    """(seated start, end posture) of 27 leg moves of +-20 deg: some slip, tip or lift a foot,
    some hold."""
    start = with_held(seated_posture(task.robot, task.env, task.seed), task.robot.joint_names,
                      task.library.hold_deg)
    joints = leg_pitch_indices(task.robot)
    out = []
    for steps in itertools.product((-2, 0, 2), repeat=3):
        end = start.copy()
        for k, step in enumerate(steps):
            end[joints[k]] += step * math.radians(10)
        out.append((start, end))
    return out


def segmented_moves(task: SearchTask) -> Iterator[tuple]:
    """Each of `moves` simulated as one segment from the seated root, in a one-worker pool:
    (sim, root, q_from, q_to, sim.segment's (state, end, lost, q))."""
    with worker_pool(1):
        sim = segments(task)
        root = sim.root()[0]
        for q_from, q_to in moves(task):
            yield sim, root, q_from, q_to, sim.segment(root, q_from, q_to, DURATION_S)


def whole_segment(sim: simulator.WorldSegments, state: simulator.SearchState,
                  q_from: np.ndarray, q_to: np.ndarray, duration_s: float):
    """The segment as simulated before early stop: every tick, then the whole test."""
    sim.world.restore_state(state.state_id)
    rec = play(sim.world, [(0.0, q_from), (duration_s, q_to)], duration_s)
    lost = fall_reason(rec.values, sim.test) is not None \
        or slipped(rec.values, sim.test, sim.feet_start_xy_m) \
        or sim.acceptance.nominal.broken_by(rec.values, sim.feet_start_xy_m,
                                            sim.clearance(rec.q, rec.values)) is not None \
        or sim.world.instability is not None
    return rec, lost


@pytest.fixture
def played(monkeypatch) -> list[int]:
    """The ticks each segment simulated (recorded: a segment is stepped in chunks,
    play_deferred, and its record ends at its stop)."""
    ticks = []

    def counted(*args, **kwargs):
        rec = play_deferred(*args, **kwargs)
        ticks.append(len(rec.t_s))
        return rec

    monkeypatch.setattr(simulator, "play_deferred", counted)
    return ticks


def test_a_lost_segment_stops_at_its_first_lost_tick_and_keeps_no_state(played):
    stopped = 0
    for sim, root, q_from, q_to, (state, _, lost, _) in segmented_moves(unguided_task()):
        ticks = played[-1]
        whole, whole_lost = whole_segment(sim, root, q_from, q_to, DURATION_S)
        assert lost == whole_lost
        full = len(whole.t_s)
        if not lost:
            assert state is not None and ticks == full
            continue
        assert state is None  # nothing saved for a pruned child
        stopped += ticks < full
        if ticks < full:  # at the first tick of the whole segment that loses it
            assert tipped_or_slipped(sim, whole.values, ticks)
            assert not tipped_or_slipped(sim, whole.values, ticks - 1)
    assert stopped >= 5  # the moves that tip or slip end early


def tipped_or_slipped(sim: simulator.WorldSegments, values: dict[str, np.ndarray],
                      ticks: int) -> bool:
    """Whether the first `ticks` of a segment fall or slip beyond a limit."""
    prefix = {k: v[:ticks] for k, v in values.items()}
    slip_m = np.hypot(prefix["feet_x_m"] - sim.feet_start_xy_m[0],
                      prefix["feet_y_m"] - sim.feet_start_xy_m[1])
    return fall_reason(prefix, sim.test) is not None \
        or slipped(prefix, sim.test, sim.feet_start_xy_m) \
        or any(sim.acceptance.nominal.slip_breaks(float(s)) for s in slip_m)


def test_a_kept_segment_ends_where_the_whole_segment_ends():
    kept = 0
    for sim, root, q_from, q_to, (state, end, lost, q) in segmented_moves(unguided_task()):
        if lost:
            continue
        kept += 1
        whole, _ = whole_segment(sim, root, q_from, q_to, DURATION_S)
        assert end == {k: float(v[-1]) for k, v in whole.values.items()}
        assert q.tobytes() == whole.q[-1].tobytes()
        # its saved end is a state to go on from: twice the same, bit for bit
        first, _ = whole_segment(sim, state, q_to, q_from, DURATION_S)
        second, _ = whole_segment(sim, state, q_to, q_from, DURATION_S)
        assert first.q.tobytes() == second.q.tobytes()
    assert kept >= 5


def test_the_search_finds_the_same_with_and_without_early_stop(monkeypatch, played):
    task = unguided_task(node_budget=40, library_moves="false")
    with worker_pool(1):
        early = run_search(task)
    early_ticks = sum(played)
    played.clear()
    monkeypatch.setattr(simulator.LossWatch, "__call__", lambda self, values: False)
    with worker_pool(1):  # a new pool: nothing remembered
        whole = run_search(task)
    assert (early.success, early.nodes_expanded, early.depth, early.budget_exhausted) == \
        (whole.success, whole.nodes_expanded, whole.depth, whole.budget_exhausted)
    assert [(t, q.tobytes()) for t, q in early.keyframes] == \
        [(t, q.tobytes()) for t, q in whole.keyframes]
    assert early_ticks < sum(played)
