"""Paper 1's report tables: the ablation table says, for each subset that found a stand-up, which
of its guideposts the motion met (a subset search may succeed with all of them skipped); Table 1
shows each guidepost's bounds with enough digits to tell them apart; the trees come in time
order."""

from __future__ import annotations

from locomo.report.paper1 import (
    ablation_table,
    baseline_table,
    document,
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
    base = {"success": True, "guided_nodes_expanded": 12, "unguided_success": True,
            "unguided_nodes_expanded": 12, "blind_success": False, "blind_nodes_expanded": 32,
            "blind_node_budget": 400, "blind_space_exhausted": True}
    envs = {"stopped": base,
            "budget": base | {"blind_nodes_expanded": 400, "blind_space_exhausted": False},
            "ok": base | {"blind_success": True, "blind_nodes_expanded": 180,
                          "blind_space_exhausted": False},
            "old": base | {"blind_node_budget": None, "blind_nodes_expanded": 0,
                           "blind_space_exhausted": False}}
    rows = {r[0]: r for r in baseline_table(envs).rows}
    assert rows["stopped"][5:] == ["none within its limits (inconclusive)", 32, 400, None]
    assert rows["budget"][5:] == ["budget used (lower bound)", 400, 400, 33.3]
    assert rows["ok"][5:] == ["ok", 180, 400, 15.0]
    assert rows["old"][5] == "not run" and rows["old"][8] is None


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
