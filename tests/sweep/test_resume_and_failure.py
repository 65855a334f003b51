"""Running a finished sweep again with one more job that fails, on the Ray launcher (and, slow,
on joblib): the finished jobs recompute nothing (every dataset reused) and give the first
sweep's rows, the same summary whichever launcher ran it; the failing job does not stop the
others, the summary lists it with its error, and the sweep exits non-zero."""

from __future__ import annotations

import json
import shutil

import polars as pl
import pytest
from sweep_runs import SweepRun, dataset_folders, run_sweep

LAUNCHERS = {"ray": ("hydra/launcher=ray",), "joblib": ()}


@pytest.fixture(scope="module", params=[
    "ray", pytest.param("joblib", marks=pytest.mark.slow)])
def resumed(request: pytest.FixtureRequest, finished_sweep: SweepRun,
            tmp_path_factory: pytest.TempPathFactory) -> tuple[SweepRun, set[str]]:
    # A copy: the finished sweep's lake is the whole session's (the other tests count its
    # datasets), and this sweep adds its own summary dataset.
    root = tmp_path_factory.mktemp(request.param)
    lake = shutil.copytree(finished_sweep.lake, root / "lake")
    before = dataset_folders(lake)
    # 45 deg passes composition but not locomo's range check: that job fails inside its run.
    run = run_sweep(lake, root / "sweep", "env.slope_deg=0,5,45", *LAUNCHERS[request.param])
    return run, before


def test_finished_jobs_recompute_nothing(finished_sweep: SweepRun, resumed) -> None:
    run, before = resumed
    for num in (0, 1):
        stages = json.loads((run.sweep_dir / str(num) / "metrics.json").read_text())["stages"]
        assert all(stage["reused"] for stage in stages.values()), stages
    new = dataset_folders(run.lake) - before
    assert {folder.split("/")[0] for folder in new} == {"sweep"}, new
    # The rows of the first sweep; the job overrides name this sweep's lake (its copy).
    rows = run.summary.head(2).with_columns(pl.col("overrides").str.replace(
        str(run.lake), str(finished_sweep.lake), literal=True))
    assert rows.equals(finished_sweep.summary)


def test_failed_job_is_summarised_and_fails_the_sweep(resumed) -> None:
    run, _ = resumed
    assert run.returncode == 1, run.output()
    assert "sweep: 3/3 jobs done, 1 failed (job #" in run.output()
    summary = run.summary
    assert summary["status"].to_list() == ["ok", "ok", "failed"]
    failed = summary.row(2, named=True)
    assert failed["slope_deg"] == 45
    assert failed["error"] == ("ConfigError: env.slope_deg=45.0 is out of range; "
                               "allowed: -30..30 deg")
    assert failed["nodes_expanded"] is None
    metrics = json.loads((run.sweep_dir / "2" / "metrics.json").read_text())
    assert metrics["status"] == "failed" and metrics["error"] == failed["error"]
    last = run.stderr.strip().splitlines()[-1]
    assert last.startswith("locomo: error: sweep: 1 of 3 jobs failed (job #2: ConfigError"), last
    assert "| failed | ConfigError" in (run.sweep_dir / "summary.md").read_text()
