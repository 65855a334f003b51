"""The search's segments are remembered per world: a search repeated in the same process
simulates nothing again and finds the same motion as with nothing remembered."""

from __future__ import annotations

import dataclasses

from unguided_tasks import unguided_task

import locomo.search.simulator as simulator
from locomo.parallel import worker_pool
from locomo.stages.search import run_search


def recorded(monkeypatch) -> list:
    """Every segment's start, end posture and what it gave, as the search saw it."""
    seen = []
    segment = simulator.WorldSegments.segment

    def record(self, state, q_from, q_to, duration_s):
        out = segment(self, state, q_from, q_to, duration_s)
        seen.append((q_from.tobytes(), q_to.tobytes(), sorted(out[1].items()), out[2],
                     out[3].tobytes()))
        return out

    monkeypatch.setattr(simulator.WorldSegments, "segment", record)
    return seen


def test_a_repeated_search_is_remembered_and_sees_what_the_simulation_gives(monkeypatch):
    task = unguided_task(node_budget=20, library_moves="false")
    seen = recorded(monkeypatch)
    with worker_pool(1):  # the memos live as long as the run's pool
        first = run_search(task)
        assert first.nodes_expanded == 20 and len(seen) >= 15
        simulated, hits = list(seen), simulator.search_memos().hits
        seen.clear()
        again = run_search(task)
        assert seen == simulated and again.nodes_expanded == first.nodes_expanded
        # every segment and test remembered
        assert simulator.search_memos().hits - hits == again.nodes_expanded
    with worker_pool(1):  # another run's pool: nothing remembered, simulated afresh, the same
        assert simulator.search_memos().world is None
        seen.clear()
        run_search(task)
        assert seen == simulated


def test_searching_another_environment_frees_the_first_ones_memo():
    task = unguided_task(node_budget=20, library_moves="false")
    with worker_pool(1):
        run_search(task)
        memos = simulator.search_memos()
        first_world = memos.world
        held = set().union(*(memo.states for memo in memos._memos.values()))
        assert len(held) >= 2  # the start and the end of a child kept
        ids = {state.state_id for state in held}
        higher = type(task.env).from_dict({**task.env.to_dict(), "chair_height_mm": 140.0})
        run_search(dataclasses.replace(task, env=higher))
        assert memos.world not in (None, first_world)
        assert not set(first_world._saved) & ids  # discarded
        assert {state.state_id for state in held} == {None}  # and forgotten
        second_world = memos.world
    assert memos.world is None and second_world.client_id == -1  # the pool closed both


def test_the_memo_says_which_search_simulated_what_it_answered_for_another():
    """run_search labels its WorldSegments: a search repeated under another label is answered
    wholly from the first one's segments and verdicts (docs/scripts/search_memo_sharing.py)."""
    task = unguided_task(node_budget=20, library_moves="false")
    with worker_pool(1):
        run_search(task)
        memos = simulator.search_memos()
        assert memos.answered() == {}  # a first search finds nothing remembered
        again = run_search(dataclasses.replace(task, label="all"))
        answered = memos.answered()
        assert set(answered) <= {("unguided", "all", "segments"),
                                 ("unguided", "all", "verdicts")}
        assert sum(answered.values()) == memos.hits == again.cost["segments_remembered"] \
            + again.cost["verdicts_remembered"] > 0
        memos.close()
        assert memos.answered() == {}
