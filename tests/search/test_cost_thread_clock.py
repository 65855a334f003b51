"""The search's and the robust replays' CPU seconds are their own thread's: a busy thread beside
them in the process (the pipeline runs environments side by side; with one worker the tasks run
in the main process) does not count."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterator
from types import SimpleNamespace

import numpy as np

import locomo.search.acceptance as acceptance
import locomo.stages.evaluate as evaluate
from locomo.search.simulator import SearchCost, WorldSegments, _Memo

IDLE_S = 0.3  # the measured task waits this long while another thread spins


def waiting_beside_a_busy_thread(result: object) -> Callable[..., object]:
    """A task that uses no CPU itself while another thread of the process burns it."""

    def task(*_: object, **__: object) -> object:
        done = threading.Event()
        spinner = threading.Thread(target=lambda: [None for _ in iter(done.is_set, True)])
        spinner.start()
        time.sleep(IDLE_S)
        done.set()
        spinner.join()
        return result

    return task


def test_a_robust_replays_cpu_seconds_are_its_threads_only(monkeypatch) -> None:
    monkeypatch.setattr(evaluate, "replay_perturbed", waiting_beside_a_busy_thread("outcome"))
    outcome, seconds, cpu_s = evaluate.timed_replay((None, None))
    assert outcome == "outcome" and seconds >= IDLE_S
    assert cpu_s < IDLE_S / 3  # the spinner's CPU second(s) would be about IDLE_S


def test_a_search_replays_cpu_seconds_are_its_threads_only(monkeypatch) -> None:
    monkeypatch.setattr(acceptance, "replay_standup", waiting_beside_a_busy_thread("outcome"))
    robust = acceptance.RobustAcceptance(task=None, settle_s=0.0)  # type: ignore[arg-type]
    assert robust._timed(None) == "outcome"  # type: ignore[arg-type]
    assert robust.spent_s >= IDLE_S and robust.spent_cpu_s < IDLE_S / 3


def test_the_search_cost_counts_the_acceptance_timer() -> None:
    """One timer around a replay (RobustAcceptance._timed): the search's replay_cpu_s is what
    it counted, not a second clock's reading around the same call."""
    def replays(_: object) -> Iterator[Callable[[], bool]]:
        def check() -> bool:
            segments.acceptance.spent_cpu_s += 0.25  # what _timed counts of this replay
            return True
        yield check

    segments = SimpleNamespace(memo=_Memo(), cost=SearchCost(), label="all",
                               acceptance=SimpleNamespace(replays=replays, spent_cpu_s=1.0),
                               world=SimpleNamespace(instability=None,
                                                     unread_instability=lambda: None))
    assert WorldSegments.accept(segments, [(0.0, np.zeros(2))], lambda: None)  # type: ignore[arg-type]
    assert segments.cost.replays == 1 and segments.cost.replay_cpu_s == 0.25
