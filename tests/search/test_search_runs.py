"""The search stage's runs: the fallback order, the guided node count and the blind budget."""

from __future__ import annotations

from locomo.search.config import DfsConfig
from locomo.search.dfs import SearchResult
from locomo.stages.search import BLIND, blind_budget, chosen, fallback_order, guided_nodes, labels


def result(success: bool, nodes: int) -> SearchResult:
    return SearchResult(success, nodes, 5 if success else 0, 0.0)


def test_subsets_naming_more_guideposts_are_tried_first_after_all():
    dfs = DfsConfig(ablation=["all", "GP_1", "GP_1+GP_3+GP_4", "GP_2", "GP_1+GP_2"])
    assert fallback_order(dfs) == ["all", "GP_1+GP_3+GP_4", "GP_1+GP_2", "GP_1", "GP_2"]
    assert labels(dfs)[-1] == "unguided" and BLIND not in labels(dfs)


def test_a_fallback_motion_costs_every_search_tried_up_to_it():
    order = ["all", "GP_1+GP_2", "GP_1", "GP_2"]
    results = {"all": result(False, 400), "GP_1+GP_2": result(False, 250),
               "GP_1": result(True, 30), "GP_2": result(True, 5)}
    pick = chosen(results, order)
    assert pick == "GP_1"  # the first success in order, not the cheapest
    assert guided_nodes(results, order, pick) == 680
    results["GP_1"] = result(False, 400)
    assert chosen(results, order) == "GP_2" and guided_nodes(results, order, "GP_2") == 1055


def test_the_blind_budget_tests_the_tenfold_claim_exactly():
    dfs = DfsConfig(node_budget=400, blind_budget_factor=10.0)
    assert blind_budget(dfs, 130, True) == 1300
    assert blind_budget(dfs, 6, True) == 400  # never below the others' budget
    assert blind_budget(dfs, 3200, False) == 400  # guided failed: no ratio to test
