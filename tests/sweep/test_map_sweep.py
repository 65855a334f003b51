"""A tiny 2x2 generalisation map (`+experiment=generalisation` over two chairs x two slopes)
from a copy of the joblib sweep's lake (its chair-120 cells are reused): every cell has its own
environment name, and the summary shows the heatmaps."""

from __future__ import annotations

import json
import shutil

import pytest
from sweep_runs import SweepRun, run_sweep

CHAIRS, SLOPES = "env.chair_height_mm=100,120", "env.slope_deg=0,5"


@pytest.fixture(scope="module")
def map_sweep(finished_sweep: SweepRun, tmp_path_factory: pytest.TempPathFactory) -> SweepRun:
    root = tmp_path_factory.mktemp("map")
    shutil.copytree(finished_sweep.lake, root / "lake")  # the other tests count its datasets
    run = run_sweep(root / "lake", root / "sweep", CHAIRS, SLOPES, experiment="generalisation")
    assert run.returncode == 0, run.output()
    return run


def test_map_cells_are_named_apart(map_sweep: SweepRun) -> None:
    summary = map_sweep.summary
    assert summary["environment"].to_list() == [
        "chair_100", "chair_100_slope_+5", "chair_120", "slope_+5"]
    for row in summary.iter_rows(named=True):
        metrics = json.loads((map_sweep.sweep_dir / str(row["job"]) / "metrics.json").read_text())
        assert list(metrics["environments"]) == [row["environment"]]
        reused = all(stage["reused"] for stage in metrics["stages"].values())
        assert reused == (row["chair_height_mm"] == 120), metrics["stages"]


def test_map_summary_has_heatmaps(map_sweep: SweepRun) -> None:
    markdown = (map_sweep.sweep_dir / "summary.md").read_text()
    for name in ("sweep_robust_map", "sweep_node_ratio_map", "sweep_success_map"):
        assert f"figures/{name}.png" in markdown
        assert (map_sweep.sweep_dir / "figures" / f"{name}.png").is_file()
