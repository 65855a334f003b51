"""The search's segments are remembered per world: a search repeated in the same process
simulates nothing again and finds the same motion as with nothing remembered."""

from __future__ import annotations

import dataclasses

from omegaconf import OmegaConf

import locomo.search.simulator as simulator
from locomo.config import compose_config
from locomo.stages.search import SearchTask, run_search

GP_F = {"name": "GP_F", "t_ms": 2000, "conditions": [
    {"attr": "COM_x", "op": "=", "value": 0.0085}, {"attr": "COM_z", "op": "=", "value": 0.237}]}


def unguided_task() -> SearchTask:
    cfg = compose_config(["+experiment=standup", "search.node_budget=20",
                          "search.library_moves=false"])
    return SearchTask("unguided", OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env),
                      OmegaConf.to_object(cfg.motion), OmegaConf.to_object(cfg.search),
                      cfg.seed, (), GP_F)


def memo_hits() -> int:
    return sum(m.hits for per_test in simulator._MEMOS.values() for m in per_test.values())


def outcome(result) -> tuple:
    return (result.success, result.nodes_expanded, result.budget_exhausted,
            [(t, q.tobytes()) for t, q in result.keyframes])


def test_a_repeated_search_is_remembered_and_finds_the_same_motion():
    task = unguided_task()
    simulator._MEMOS.clear()
    first = run_search(task)
    assert first.nodes_expanded == 20
    hits = memo_hits()
    again = run_search(task)
    assert outcome(again) == outcome(first)
    assert memo_hits() - hits == again.nodes_expanded  # every segment and test remembered
    simulator._MEMOS.clear()  # the same world, nothing remembered
    fresh = run_search(task)
    assert outcome(fresh) == outcome(first)


def test_searching_another_environment_frees_the_first_ones_memo():
    task = unguided_task()
    simulator._MEMOS.clear()
    run_search(task)
    (first_world,) = list(simulator._MEMOS)
    kept = set(first_world._saved)
    higher = type(task.env).from_dict({**task.env.to_dict(), "chair_height_mm": 140.0})
    run_search(dataclasses.replace(task, env=higher))
    assert first_world not in simulator._MEMOS and len(simulator._MEMOS) == 1
    assert len(set(first_world._saved) & kept) < len(kept) - 15  # its states were discarded
