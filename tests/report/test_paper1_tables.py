"""Paper 1's report tables: the ablation table says, for each subset that found a stand-up, which
of its guideposts the motion met (a subset search may succeed with all of them skipped); Table 1
shows each guidepost's bounds with enough digits to tell them apart; the trees come in time
order; a motion from the optimiser fallback is no guided success."""

from __future__ import annotations

from typing import Any

import polars as pl

from locomo.report.paper1 import (
    ablation_table,
    baseline_table,
    document,
    environment_metrics,
    environment_table,
    robot_title,
    table1,
    tree_texts,
)


def test_ablation_cells_name_the_guideposts_met():
    ablation = {"chair_100": {"GP_1": False, "GP_3+GP_4": True, "GP_5": True},
                "slope_+10": {"GP_1": True, "GP_5": False}}
    tracked = {"chair_100": {"GP_3+GP_4": "GP_4", "GP_5": ""}, "slope_+10": {"GP_1": "GP_1"}}
    not_searched = {"chair_100": [], "slope_+10": ["GP_5"]}  # e.g. GP_5 marked unusable
    table = ablation_table(ablation, tracked, not_searched)
    assert table.columns == ["environment", "GP_1", "GP_3+GP_4", "GP_5"]
    assert table.rows == [["chair_100", "no", "yes (GP_4)", "yes (none met)"],
                          ["slope_+10", "yes (GP_1)", None, "not searched"]]


def test_table1_shows_enough_digits_to_tell_the_bounds_apart():
    gp_5 = {"name": "GP_5", "t_ms": 2000, "accuracy": 1.0, "support": 40, "successes": 40,
            "conditions": [{"attr": "COM_z", "op": ">", "value": 0.24172},
                           {"attr": "COM_z", "op": "<=", "value": 0.24208},
                           {"attr": "COM_x", "op": "<=", "value": 0.01804}]}
    gp_f = {"name": "GP_F", "t_ms": 2400,
            "conditions": [{"attr": "COM_x", "op": "=", "value": 0.0176},
                           {"attr": "COM_z", "op": "=", "value": 0.2422}]}
    rows = table1([gp_5, gp_f]).rows
    assert rows[0][2] == "COM_z > 0.2417, COM_z <= 0.2421, COM_x <= 0.018"
    assert rows[1][2] == "COM_x = 0.0176, COM_z = 0.2422"


def test_trees_are_listed_in_time_order():
    trees = {"1200": "b", "1600": "c", "2000": "d", "400": "x", "800": "a"}
    texts = [section.text for section in tree_texts(trees)]
    assert [text.split(" ms")[0] for text in texts] == [
        "t = 400", "t = 800", "t = 1200", "t = 1600", "t = 2000"]
    assert texts[0] == "t = 400 ms:\nx"


def test_the_baseline_table_says_what_each_blind_search_shows():
    base = {"success": True, "guided_success": True, "guided_nodes_expanded": 12,
            "unguided_success": True, "unguided_nodes_expanded": 12, "optimiser_success": None,
            "optimiser_replays": None, "blind_success": False, "blind_nodes_expanded": 32,
            "blind_node_budget": 400, "blind_space_exhausted": True}
    envs = {"stopped": base,
            "budget": base | {"blind_nodes_expanded": 400, "blind_space_exhausted": False},
            "ok": base | {"blind_success": True, "blind_nodes_expanded": 180,
                          "blind_space_exhausted": False},
            "old": base | {"blind_node_budget": None, "blind_nodes_expanded": 0,
                           "blind_space_exhausted": False}}
    rows = {r[0]: r for r in baseline_table(envs).rows}
    assert rows["stopped"][7:] == ["none within its limits (inconclusive)", 32, 400, None]
    assert rows["budget"][7:] == ["budget used (lower bound)", 400, 400, 33.3]
    assert rows["ok"][7:] == ["ok", 180, 400, 15.0]
    assert rows["old"][7] == "not run" and rows["old"][10] is None


def test_the_title_names_the_datasets_robot(tmp_path):
    """Paper 1's name for its own robot (HOAP-1), any other robot's config name."""
    metrics = {"training": {"n_motions": 24, "n_success": 0, "success_rate": 0.0,
                            "reasons": {"fell": 24}, "chair_height_mm": 120.0},
               "guideposts": [{"name": "GP_F", "t_ms": 2400, "conditions": []}],
               "guidepost_consistency": 0, "environments": {}, "ablation": {},
               "ablation_tracked": {}, "ablation_not_searched": {}}
    titles = [document(metrics, {"trees_text": {}}, {}, tmp_path, robot_title(name)).title
              for name in ("hoap1", "op3")]
    assert titles == [
        "Paper 1: HOAP-1 stands up from a chair (concept learning + guided DFS)",
        "Paper 1: op3 stands up from a chair (concept learning + guided DFS)"]


def test_the_environment_table_says_which_search_the_motion_came_from():
    """A stand-up from an ablation fallback names the subset, and its guided cost (every search
    tried up to it) stands beside the fallback's own nodes."""
    env = {"chair_height_mm": 120, "slope_deg": 10, "success": True, "search_run": "GP_1+GP_2",
           "tracked": "", "skipped": "GP_1+GP_2", "nodes_expanded": 167,
           "guided_nodes_expanded": 967, "unguided_nodes_expanded": 400,
           "unguided_success": False, "search_s": 40.2, "final_body_pitch_deg": 0.5}
    table = environment_table({"slope_+10": env})
    row = dict(zip(table.columns, table.rows[0], strict=True))
    assert row["search_run"] == "GP_1+GP_2"
    assert (row["nodes_expanded"], row["guided_nodes_expanded"]) == (167, 967)


class FakeDataset:
    """What environment_metrics reads of a dataset: its card, tables and JSON files."""

    def __init__(self, config: dict[str, Any], tables: dict[str, pl.DataFrame] | None = None,
                 files: dict[str, Any] | None = None) -> None:
        self.card = {"config": config, "files": [f"{k}.json" for k in files or {}]}
        self.id = "0" * 20
        self._tables, self._files = tables or {}, files or {}

    def table(self, name: str) -> pl.DataFrame:
        return self._tables[name]

    def json(self, name: str) -> Any:
        return self._files[name]


def test_an_optimiser_motion_is_no_guided_success():
    """Every guided search failed at its 400 nodes, the optimiser's motion (79 replays) stood
    up: guided_success is false, the optimiser's columns say what it did, no blind/guided ratio
    is given (as in runs/2026-12-18/map_opt_80_0, reported as a guided success before)."""
    row = {"success": False, "depth": 0, "tracked": "", "skipped": "",
           "budget_exhausted": True, "node_budget": 400}
    searches = pl.DataFrame([row | {"label": "all", "nodes_expanded": 400},
                             row | {"label": "unguided", "nodes_expanded": 400},
                             row | {"label": "optimiser", "success": True, "depth": 6,
                                    "nodes_expanded": 79, "budget_exhausted": False,
                                    "node_budget": 700},
                             row | {"label": "blind", "nodes_expanded": 400}])
    chosen = {"run": "optimiser", "success": True, "nodes_expanded": 79, "tracked": "",
              "skipped": "", "guided_nodes": 400}
    timing = {"search_s": dict.fromkeys(("all", "unguided", "optimiser", "blind"), 1.0),
              "acceptance_s": {}}
    search = FakeDataset({"env": {"chair_height_mm": 80, "slope_deg": 0}},
                         {"searches": searches}, {"search": chosen, "timing": timing})
    evaluate = FakeDataset({}, files={"outcome": {"success": True, "reason": "success",
                                                  "final_body_pitch_deg": 1.0}})
    e = environment_metrics("chair_80", search, evaluate, FakeDataset({}))
    assert e["success"] and e["search_run"] == "optimiser"
    assert not e["guided_success"]
    assert (e["optimiser_success"], e["optimiser_replays"]) == (True, 79)
    table = baseline_table({"chair_80": e})
    cells = dict(zip(table.columns, table.rows[0], strict=True))
    assert cells["guided_success"] is False and cells["guided_nodes"] == 400
    assert (cells["optimiser_success"], cells["optimiser_replays"]) == (True, 79)
    assert cells["blind_over_guided"] is None
    guided = environment_metrics("chair_80", search, evaluate, FakeDataset({})) | {
        "search_run": "all", "guided_success": True}
    assert baseline_table({"chair_80": guided}).rows[0][-1] == 1.0  # a guided motion: a ratio
