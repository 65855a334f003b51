"""A search run's cost (SearchResult.cost): every node is a segment simulated, a segment the
memo answered or a whole-motion replay, and a repeated run simulates nothing."""

from __future__ import annotations

from unguided_tasks import unguided_task

from locomo.parallel import worker_pool
from locomo.stages.search import run_search


def test_every_node_is_a_segment_or_a_replay_and_a_repeat_is_remembered():
    with worker_pool(1):
        first = run_search(unguided_task(node_budget=25, library_moves="false"))
        again = run_search(unguided_task(node_budget=25, library_moves="false"))
    cost = first.cost
    assert cost["segments_simulated"] > 10 and cost["segments_remembered"] == 0
    assert first.nodes_expanded == cost["segments_simulated"] + cost["replays"]
    assert cost["segment_ticks"] > 0 and 0 < cost["segment_cpu_s"] <= cost["cpu_s"]
    assert again.nodes_expanded == first.nodes_expanded
    assert again.cost["segments_simulated"] == 0 and again.cost["replays"] == 0
    assert again.cost["segments_remembered"] == cost["segments_simulated"]


def test_the_benchmark_splits_the_search_compute(load_benchmark):
    bench = load_benchmark("paper1")
    costs = {"cpu_s": 10.0, "segment_cpu_s": 6.0, "replay_cpu_s": 3.0,
             "segments_simulated": 40, "segments_remembered": 60, "segment_ticks": 4000,
             "replays": 7, "verdicts_remembered": 2, "evaluate_cpu_s": 5.0}
    row = bench.search_split(costs, "")
    assert row["value"] == 10.0
    assert "segments 6 s (40 simulated" in row["note"] and "other 1 s" in row["note"]
    assert "60 answered by the memo" in row["note"]


def test_the_robustness_share_is_of_cpu_seconds(load_benchmark):
    costs = {"cpu_s": 10.0, "replay_cpu_s": 3.0, "evaluate_cpu_s": 5.0}
    row = load_benchmark("paper1").robustness_share(costs, "")
    assert row["value"] == round(8 / 15, 3)
