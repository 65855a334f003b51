"""The same sweep on the Ray launcher (a local Ray instance), its jobs' episodes spread as Ray
tasks too (executor=ray), from a lake holding only the shared training datasets: the summary is
the joblib sweep's (bar the measured search times) and the datasets are the same, bit for bit.
Slow (Ray start-up); the default suite's Ray test is the resumed sweep."""

from __future__ import annotations

import polars as pl
import pytest
from sweep_runs import SLOPES, SweepRun, copy_shared_datasets, run_sweep

from locomo.lake import Lake
from locomo.sweep.rows import frame_sweep

TIMING_FILE = "timing.json"


@pytest.fixture(scope="module")
def ray_sweep(finished_sweep: SweepRun, tmp_path_factory: pytest.TempPathFactory) -> SweepRun:
    root = tmp_path_factory.mktemp("ray_sweep")
    copy_shared_datasets(finished_sweep.lake, root / "lake")
    run = run_sweep(root / "lake", root / "sweep", SLOPES, "hydra/launcher=ray", "executor=ray")
    assert run.returncode == 0, run.output()
    return run


def reproducible_files(lake: Lake, stage: str) -> dict[str, dict]:
    return {ds.id: {k: v for k, v in ds.card["files"].items() if k != TIMING_FILE}
            for ds in lake.find(stage)}


@pytest.mark.slow
def test_ray_sweep_computes_the_joblib_summary(finished_sweep: SweepRun, ray_sweep: SweepRun
                                            ) -> None:
    assert "Started a local Ray instance" in ray_sweep.output()
    assert "sweep: 2/2 jobs done" in ray_sweep.output()
    # Only the measured search times differ, and the fixed overrides (lake, executor).
    differ = pl.col("search_s", "overrides")
    assert ray_sweep.summary.drop(differ).equals(finished_sweep.summary.drop(differ))
    assert frame_sweep(ray_sweep.summary).overrides == ["env.slope_deg=0", "env.slope_deg=5"]
    assert ray_sweep.summary["search_s"].is_not_null().all()
    joblib_lake, ray_lake = Lake(finished_sweep.lake), Lake(ray_sweep.lake)
    for stage in ("search", "evaluate"):
        ray_built = reproducible_files(ray_lake, stage)
        assert len(ray_built) == 2
        assert ray_built == reproducible_files(joblib_lake, stage)
