"""A search whose world blows up (in a segment, or in its nominal acceptance replay) retires
that world and goes on in a fresh one: a state it reached before the blow-up gives, after it,
what a fresh process's search gives from the same state. The states it simulates again there
are freed as the search releases them or with the memo, and the worlds it left are freed. So
does a blow-up in a tick stepped past a lost segment's end or a nominal replay's fall (stepped
in chunks, episodes.play_deferred: never read)."""

from __future__ import annotations

import gc
import math
import weakref

import numpy as np
import pybullet as p
import pytest
from blowing_up import BlowingUp
from unguided_tasks import unguided_task

import locomo.episodes as episodes
import locomo.search.acceptance as acceptance
import locomo.search.simulator as simulator
from locomo.episodes import seated_posture, world_for
from locomo.motions.standup import leg_pitch_indices, with_held
from locomo.parallel import worker_pool
from locomo.stages.search import SearchTask, _acceptance

BLOW_UP_TICK = BlowingUp.blow_up_tick  # of a 0.4 s segment's 100 ticks, or of a replay's
DURATION_S = 0.4

Segment = tuple[simulator.SearchState | None, dict[str, float], bool, np.ndarray]




@pytest.fixture
def task(monkeypatch: pytest.MonkeyPatch) -> SearchTask:
    monkeypatch.setattr(episodes, "World", BlowingUp)  # world_for builds BlowingUp worlds
    return unguided_task()


def segments(task: SearchTask) -> simulator.WorldSegments:
    return simulator.WorldSegments(world_for(task.robot, task.env, task.seed), task.robot,
                                   task.env.slope_deg, task.library.success, _acceptance(task))


def postures(task: SearchTask) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The seated start and three leans forward from it, each 5 degrees more (kept segments)."""
    start = with_held(seated_posture(task.robot, task.env, task.seed), task.robot.joint_names,
                      task.library.hold_deg)
    hip = leg_pitch_indices(task.robot)[0]
    leans = []
    for degrees in (5, 10, 15):
        lean = start.copy()
        lean[hip] -= math.radians(degrees)
        leans.append(lean)
    return start, *leans


def from_the_root(task: SearchTask, chain: tuple[np.ndarray, ...]) -> Segment:
    """A fresh process's search: the segments chain[0] -> chain[1] -> ... from the root, the
    last one's result."""
    with worker_pool(1):
        sim = segments(task)
        state = sim.root()[0]
        for q_from, q_to in zip(chain[:-2], chain[1:-1], strict=True):
            state, _, lost, _ = sim.segment(state, q_from, q_to, DURATION_S)
            assert not lost
        return sim.segment(state, chain[-2], chain[-1], DURATION_S)


def assert_same(a: Segment, b: Segment) -> None:
    (state_a, end_a, lost_a, q_a), (state_b, end_b, lost_b, q_b) = a, b
    assert end_a == end_b and lost_a == lost_b and np.array_equal(q_a, q_b)
    assert (state_a is None) == (state_b is None)


def blow_up(sim: simulator.WorldSegments, task: SearchTask) -> None:
    """A segment from the root that blows up in the search's world: the search leaves it."""
    start, _, further, _ = postures(task)
    left = sim.cost.worlds_left
    sim.world.ticks = 0
    blown = sim.segment(sim.root()[0], start, further, DURATION_S)
    assert blown[0] is None and blown[2]  # lost, nothing saved
    assert sim.cost.worlds_left == left + 1 and sim.world.ticks is None


def unremembered(sim: simulator.WorldSegments) -> set[int]:
    """The states saved in the search's world that neither its memo nor the world's postures
    hold: those the search still holds."""
    world = sim.world
    return (set(world._saved) - {s.state_id for s in sim.memo.states}
            - set(world._postures.values()))


def leaning(task: SearchTask, start: np.ndarray, lean: np.ndarray, armed: bool = False
            ) -> tuple[simulator.WorldSegments, simulator.SearchState]:
    """A search of `task` and the state its first segment (start to lean) reaches; `armed`:
    its world then blows up BLOW_UP_TICK ticks into what it simulates next."""
    sim = segments(task)
    leaned, _, _, _ = sim.segment(sim.root()[0], start, lean, DURATION_S)
    if armed:
        sim.world.ticks = 0
    return sim, leaned


def release_all(sim: simulator.WorldSegments, *states: simulator.SearchState) -> None:
    """Release the states the search holds: then none of them is left in its world."""
    for state in states:
        sim.release(state)
    assert not unremembered(sim) and not sim.memo.held


def test_a_segment_that_blows_up_retires_the_world_and_the_search_goes_on_in_a_fresh_one(
        task: SearchTask) -> None:
    start, lean, further, _ = postures(task)
    reference = from_the_root(task, (start, lean, further))
    with worker_pool(1):
        sim, leaned = leaning(task, start, lean, armed=True)
        old = sim.world
        blown = sim.segment(sim.root()[0], start, further, DURATION_S)
        assert blown[0] is None and blown[2]  # lost, nothing saved
        assert old.instability is not None
        fresh = world_for(task.robot, task.env, task.seed)
        assert fresh is not old and sim.world is fresh and fresh.ticks is None
        assert sim.cost.worlds_left == 1 and simulator.search_memos().world is fresh
        after = sim.segment(leaned, lean, further, DURATION_S)  # `leaned` was old's
        assert sim.cost.states_rebuilt == 1
        assert_same(after, reference)
        assert unremembered(sim) == {leaned.state_id}
        release_all(sim, leaned)


def test_a_search_whose_nominal_replay_blew_up_leaves_its_world(task: SearchTask) -> None:
    start, lean, further, _ = postures(task)
    reference = from_the_root(task, (start, lean, further))
    with worker_pool(1):
        sim, leaned = leaning(task, start, lean, armed=True)
        old = sim.world
        paid = []
        assert not sim.accept([(0.0, start), (DURATION_S, lean), (2.0, further)],
                              lambda: paid.append(1))
        assert paid == [1]  # the nominal replay, which blew up
        fresh = world_for(task.robot, task.env, task.seed)
        assert fresh is not old and sim.world is fresh and sim.cost.worlds_left == 1
        assert_same(sim.segment(leaned, lean, further, DURATION_S), reference)
        release_all(sim, leaned)


def test_a_chain_of_two_segments_is_simulated_again_from_the_root(task: SearchTask) -> None:
    start, lean, further, furthest = postures(task)
    reference = from_the_root(task, (start, lean, further, furthest))
    with worker_pool(1):
        sim, leaned = leaning(task, start, lean)
        leaned_further, _, _, _ = sim.segment(leaned, lean, further, DURATION_S)
        blow_up(sim, task)
        assert_same(sim.segment(leaned_further, further, furthest, DURATION_S), reference)
        assert sim.cost.states_rebuilt == 2  # both steps, the root being the fresh world's
        assert unremembered(sim) == {leaned.state_id, leaned_further.state_id}
        release_all(sim, leaned_further, leaned)


def test_a_second_blow_up_moves_the_states_again(task: SearchTask) -> None:
    start, lean, further, _ = postures(task)
    reference = from_the_root(task, (start, lean, further))
    with worker_pool(1):
        sim, leaned = leaning(task, start, lean)
        blow_up(sim, task)
        assert_same(sim.segment(leaned, lean, further, DURATION_S), reference)
        second = sim.world
        blow_up(sim, task)
        assert sim.world is not second and sim.cost.worlds_left == 2
        assert_same(sim.segment(leaned, lean, further, DURATION_S), reference)
        assert sim.cost.states_rebuilt == 2 and leaned.world is sim.world
        release_all(sim, leaned)


def test_a_segment_from_a_state_simulated_again_is_remembered(task: SearchTask) -> None:
    start, lean, further, _ = postures(task)
    with worker_pool(1):
        sim, leaned = leaning(task, start, lean)
        blow_up(sim, task)
        first = sim.segment(leaned, lean, further, DURATION_S)
        remembered = sim.cost.segments_remembered
        assert_same(sim.segment(leaned, lean, further, DURATION_S), first)
        assert sim.cost.segments_remembered == remembered + 1 and sim.cost.states_rebuilt == 1


def test_states_simulated_again_and_never_released_go_with_the_memo(task: SearchTask) -> None:
    """A found path's states are never released: the memo frees those simulated again."""
    start, lean, further, _ = postures(task)
    with worker_pool(1):
        sim, leaned = leaning(task, start, lean)
        blow_up(sim, task)
        sim.segment(leaned, lean, further, DURATION_S)
        fresh, rebuilt = sim.world, leaned.state_id
        assert rebuilt in unremembered(sim)
        simulator.search_memos().close()
        assert rebuilt not in fresh._saved and leaned.state_id is None


def connected_clients() -> int:
    return sum(p.getConnectionInfo(client)["isConnected"] for client in range(1024))


def test_the_worlds_a_search_left_are_freed(task: SearchTask) -> None:
    """Three blow-ups while the search holds a state of each world: no client piles up."""
    start, lean, further, _ = postures(task)
    with worker_pool(1):
        sim = segments(task)
        clients = connected_clients()
        leaned, _, _, _ = sim.segment(sim.root()[0], start, lean, DURATION_S)
        left = []
        for _ in range(3):
            left.append(weakref.ref(sim.world))
            blow_up(sim, task)
            sim.segment(leaned, lean, further, DURATION_S)  # `leaned` simulated again
        gc.collect()
        assert [world() for world in left] == [None, None, None]
        assert connected_clients() == clients


def test_a_state_that_does_not_come_out_the_same_again_is_an_error(task: SearchTask) -> None:
    start, lean, further, _ = postures(task)
    with worker_pool(1):
        sim, leaned = leaning(task, start, lean)
        blow_up(sim, task)
        leaned.q_end_rad[0] = np.nextafter(leaned.q_end_rad[0], math.inf)  # one bit off
        with pytest.raises(RuntimeError, match=r"a 0.4 s segment simulated again in a fresh "
                                               r"world ends [0-9.e-]+ rad from where it was "
                                               r"reached$"):
            sim.segment(leaned, lean, further, DURATION_S)


def test_closing_the_memos_forgets_the_ids_pybullet_reuses(task: SearchTask) -> None:
    """A state the memo freed is not freed again by a release: pybullet has given its id to
    a later state."""
    with worker_pool(1):
        sim = segments(task)
        root = sim.root()[0]
        freed = root.state_id
        simulator.search_memos().close()
        assert root.state_id is None
        later = sim.world.save_state()
        assert later == freed  # the premise: pybullet reuses the freed id
        sim.release(root)
        sim.world.restore_state(later)  # still saved


def past_the_stop(task: SearchTask, run) -> tuple[object, int, int]:
    """In a fresh search: run(sim, postures)'s result, the ticks it recorded (`recorded`
    appends them) and the ticks its world stepped, the blow-up off."""
    recorded: list[int] = []
    with worker_pool(1):
        sim = segments(task)
        settled(sim)
        steps = sim.world.physics_steps
        result = run(sim, recorded)
        stepped = (sim.world.physics_steps - steps) // sim.world.substeps
    return result, recorded[-1], stepped


def settled(sim: simulator.WorldSegments) -> None:
    """The root and the replays' seated posture placed: nothing steps but what is measured
    (or armed) next."""
    sim.root()
    sim.world.reset("seated")


def slipping(task: SearchTask) -> np.ndarray:
    """A lean backward from the seated start so large that its 0.4 s segment is lost at a
    slip a few ticks into a chunk (the world steps on to the chunk's end, unread)."""
    start = postures(task)[0]
    slip = start.copy()
    slip[leg_pitch_indices(task.robot)[0]] += math.radians(45)
    return slip


def test_a_blow_up_stepped_past_a_lost_segment_s_end_leaves_the_world(
        task: SearchTask, monkeypatch: pytest.MonkeyPatch) -> None:
    start, lean, further, _ = postures(task)
    slip = slipping(task)
    reference = from_the_root(task, (start, lean, further))
    deferred = simulator.play_deferred

    def recording(*args, recorded: list[int] | None = None, **kwargs):
        rec = deferred(*args, **kwargs)
        if recorded is not None:
            recorded.append(len(rec.t_s))
        return rec

    def lost_segment(sim, recorded):
        monkeypatch.setattr(simulator, "play_deferred",
                            lambda *a, **k: recording(*a, recorded=recorded, **k))
        try:
            return sim.segment(sim.root()[0], start, slip, DURATION_S)
        finally:
            monkeypatch.setattr(simulator, "play_deferred", deferred)

    clean, recorded, stepped = past_the_stop(task, lost_segment)
    assert clean[2] and recorded < stepped  # lost, stopped inside a chunk
    with worker_pool(1):
        sim, leaned = leaning(task, start, lean)
        settled(sim)
        old = sim.world
        old.ticks, old.blow_up_tick = 0, stepped  # the chunk's last tick, never read
        blown = sim.segment(sim.root()[0], start, slip, DURATION_S)
        assert_same(blown, clean)  # the record is the one without the blow-up
        assert old.instability is None
        assert sim.world is not old and sim.cost.worlds_left == 1
        assert sim.world is world_for(task.robot, task.env, task.seed)
        assert_same(sim.segment(leaned, lean, further, DURATION_S), reference)
        assert sim.cost.states_rebuilt == 1
        release_all(sim, leaned)


def test_a_blow_up_stepped_past_a_nominal_replay_s_fall_leaves_the_world(
        task: SearchTask, monkeypatch: pytest.MonkeyPatch) -> None:
    start, lean, further, _ = postures(task)
    slip = slipping(task)
    falls = [(0.0, start), (DURATION_S, slip), (2.0, slip)]
    reference = from_the_root(task, (start, lean, further))
    replay = acceptance.replay_standup

    def nominal(sim, recorded):
        def counted(*args, **kwargs):
            outcome = replay(*args, **kwargs)
            recorded.append(outcome.ticks_played)
            return outcome

        monkeypatch.setattr(acceptance, "replay_standup", counted)
        try:
            return sim.accept(falls, lambda: None)
        finally:
            monkeypatch.setattr(acceptance, "replay_standup", replay)

    passed, recorded, stepped = past_the_stop(task, nominal)
    assert not passed and recorded < stepped  # stopped at its fall, inside a chunk
    with worker_pool(1):
        sim, leaned = leaning(task, start, lean)
        settled(sim)
        old = sim.world
        old.ticks, old.blow_up_tick = 0, stepped  # the chunk's last tick, never read
        assert not sim.accept(falls, lambda: None)
        assert old.instability is None
        assert sim.world is not old and sim.cost.worlds_left == 1
        assert_same(sim.segment(leaned, lean, further, DURATION_S), reference)
        release_all(sim, leaned)
