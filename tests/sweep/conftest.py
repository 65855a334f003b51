"""`finished_sweep` (once per test session, by whichever xdist worker asks first) is a cold
joblib sweep of two jobs; the other tests reuse its lake, so only their own jobs' datasets are
computed. Both workers share it: a test that runs another sweep on its lake copies it first."""

from __future__ import annotations

from pathlib import Path

import pytest
from _session import build_once, session_dir
from sweep_runs import SLOPES, SweepRun, run_sweep


@pytest.fixture(scope="session")
def finished_sweep(tmp_path_factory: pytest.TempPathFactory) -> SweepRun:
    def sweep(root: Path) -> None:
        run = run_sweep(root / "lake", root / "sweep", SLOPES)
        assert run.returncode == 0, run.output()
        # The console output, for the worker that did not run it (the progress test reads it).
        (root / "stdout.txt").write_text(run.stdout)
        (root / "stderr.txt").write_text(run.stderr)

    root = build_once(session_dir(tmp_path_factory) / "joblib_sweep", sweep)
    return SweepRun(0, (root / "stdout.txt").read_text(), (root / "stderr.txt").read_text(),
                    root / "sweep", root / "lake")
