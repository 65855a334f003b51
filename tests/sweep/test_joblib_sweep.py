"""A cold two-job sweep on the default (joblib) launcher: the summary, its lake dataset, the
shared datasets computed once, progress and the per-job share of the cores."""

from __future__ import annotations

import json
import os
import re

import polars as pl
from sweep_runs import SweepRun

from locomo.lake import Lake
from locomo.sweep.rows import FRONT, RESULTS


def job_metrics(run: SweepRun, num: int) -> dict:
    return json.loads((run.sweep_dir / str(num) / "metrics.json").read_text())


def test_summary_has_one_row_per_job(finished_sweep: SweepRun) -> None:
    summary = finished_sweep.summary
    # The swept key, then the evaluate stage's catalogue keys, between the job and its results.
    config = {"slope_deg": pl.Float64, "robot": pl.String, "chair_height_mm": pl.Float64,
              "friction": pl.Float64}
    assert summary.schema == pl.Schema({c.name: c.dtype for c in FRONT} | config
                                       | {c.name: c.dtype for c in RESULTS})
    assert summary["job"].to_list() == [0, 1]
    assert summary["slope_deg"].to_list() == [0.0, 5.0]
    assert summary["status"].to_list() == ["ok", "ok"]
    assert summary["error"].to_list() == [None, None]
    assert all("env.slope_deg=" in o for o in summary["overrides"])
    for row in summary.iter_rows(named=True):
        env = next(iter(job_metrics(finished_sweep, row["job"])["environments"].values()))
        assert row["nodes_expanded"] == env["nodes_expanded"] > 0
        assert row["guided_nodes_expanded"] == env["guided_nodes_expanded"] > 0
        assert row["blind_nodes_expanded"] == env["blind_nodes_expanded"] > 0
        for key in ("unguided_nodes_expanded", "unguided_success", "blind_success",
                    "robust_success_rate"):
            assert row[key] == env[key], key
        assert row["environment"] == ("chair_120" if row["slope_deg"] == 0 else "slope_+5")
        assert row["success"] == env["success"]
        assert row["search_s"] == env["search_s"]
        assert row["chair_height_mm"] == env["chair_height_mm"] == 120


def test_summary_documents_and_plots(finished_sweep: SweepRun) -> None:
    folder = finished_sweep.sweep_dir
    markdown = (folder / "summary.md").read_text()
    assert "| 1 | env.slope_deg=5 | 5 | hoap1 | 120 | 0.8 |" in markdown
    assert "figures/sweep_success.png" in markdown and "figures/sweep_nodes.png" in markdown
    assert "data:image/png;base64," in (folder / "summary.html").read_text()
    for name in ("sweep_success", "sweep_nodes"):
        assert (folder / "figures" / f"{name}.png").stat().st_size > 5000


def test_summary_is_a_lake_dataset(finished_sweep: SweepRun) -> None:
    (dataset,) = Lake(finished_sweep.lake).find("sweep")
    assert dataset.table("summary").equals(finished_sweep.summary)
    expected = {}
    for num in (0, 1):
        env = next(iter(job_metrics(finished_sweep, num)["environments"].values()))
        expected[f"job{num}_search"] = env["search_dataset_id"]
        expected[f"job{num}_evaluate"] = env["evaluate_dataset_id"]
    assert dataset.card["inputs"] == expected
    assert f"sweep/{dataset.id}" in (finished_sweep.sweep_dir / "summary.md").read_text()


def test_parallel_jobs_compute_the_shared_datasets_once(finished_sweep: SweepRun) -> None:
    lake = Lake(finished_sweep.lake)
    for stage in ("generate", "slice", "learn"):
        assert len(lake.find(stage)) == 1
        built = [not job_metrics(finished_sweep, n)["stages"][stage]["reused"] for n in (0, 1)]
        assert sum(built) == 1, f"{stage} was built by {sum(built)} jobs"
    assert len(lake.find("search")) == 2


def test_progress_and_core_share(finished_sweep: SweepRun) -> None:
    out = finished_sweep.output()
    # Each job logs the sweep's count once its own record is written. The two jobs run at
    # once, so both may find both records ("2/2" twice, no "1/2"): a full suite at load 4
    # did; only the last count is certain.
    counts = re.findall(r"sweep: (\d)/2 jobs done \(job #[01]", out)
    assert len(counts) == 2 and max(counts) == "2", counts
    cores = len(os.sched_getaffinity(0))
    jobs = min(2, cores)  # joblib n_jobs=-1: one job per core, at most the sweep's 2 jobs
    workers = max(1, cores // jobs)
    assert f"{workers} simulation workers ({cores} cores shared by {jobs} jobs at once)" in out
