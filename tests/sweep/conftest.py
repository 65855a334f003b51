"""`finished_sweep` (once per test session) is a cold joblib sweep of two jobs; the other tests
reuse its lake, so only their own jobs' datasets are computed."""

from __future__ import annotations

import pytest
from sweep_runs import SLOPES, SweepRun, run_sweep


@pytest.fixture(scope="session")
def finished_sweep(tmp_path_factory: pytest.TempPathFactory) -> SweepRun:
    root = tmp_path_factory.mktemp("joblib_sweep")
    run = run_sweep(root / "lake", root / "sweep", SLOPES)
    assert run.returncode == 0, run.output()
    return run
