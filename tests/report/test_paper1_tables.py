"""Paper 1's ablation table says, for each subset that found a stand-up, which of its guideposts
the motion met (a subset search may succeed with all of them skipped)."""

from __future__ import annotations

from locomo.report.paper1 import ablation_table


def test_ablation_cells_name_the_guideposts_met():
    ablation = {"chair_100": {"GP_1": False, "GP_3+GP_4": True, "GP_5": True},
                "slope_+10": {"GP_1": True}}
    tracked = {"chair_100": {"GP_3+GP_4": "GP_4", "GP_5": ""}, "slope_+10": {"GP_1": "GP_1"}}
    table = ablation_table(ablation, tracked)
    assert table.columns == ["environment", "GP_1", "GP_3+GP_4", "GP_5"]
    assert table.rows == [["chair_100", "no", "yes (GP_4)", "yes (none met)"],
                          ["slope_+10", "yes (GP_1)", None, None]]
