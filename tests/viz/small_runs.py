"""Small real runs of `python -m locomo`, made once per test session and shared by the viz,
report and lake tests (imported by name: pytest puts this folder on sys.path, other folders
add it). Each run is a subprocess writing to one lake in the session's temp folder, made by the
first xdist worker that asks (tests/_session.py); the tests only read the runs."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from _session import build_once, session_dir

REPO = Path(__file__).resolve().parents[2]
TIMEOUT_S = 600
# Paper 2 with every table and a few figures, ~10 s of physics: three 0.6 s walks, one hop.
PAPER2_SHORT = (
    "+experiment=paper2",
    *(f"motion.walk_runs.{w}.{k}" for w in ("forward", "turn", "strafe")
      for k in ("duration_s=0.6", "stop_s=0.3")),
    "~motion.walk_runs.phase_kick",
    "motion.modes.in_place_hop.cycles=1",
    *(f"~motion.modes.{m}" for m in ("forward_crawl", "backward_crawl", "handstand",
                                     "forward_hop")),
    *(f"~motion.basics.{b}" for b in ("get_up_prone", "get_up_supine", "sit_stand")),
    "motion.stock_runs=false",
    "motion.snapshots.frames=3",
    "motion.robust_perturbations=[]",  # Table I robust: tests/test_replay.py runs one world
)
# Paper 2's smallest run with ticks of both kinds (LeRobot export, docs/reuse.md): one 0.4 s
# forward walk and one in-place hop cycle, nominal only.
PAPER2_WALK_AND_HOP = (
    "+experiment=paper2", "workers=1", "motion.walk_runs.forward.duration_s=0.4",
    "motion.walk_runs.forward.stop_s=0.2",
    *(f"~motion.walk_runs.{w}" for w in ("turn", "strafe", "phase_kick")),
    "motion.modes.in_place_hop.cycles=1",
    *(f"~motion.modes.{m}" for m in ("forward_crawl", "backward_crawl", "handstand",
                                     "forward_hop")),
    *(f"~motion.basics.{b}" for b in ("get_up_prone", "get_up_supine", "sit_stand")),
    "motion.stock_runs=false",
    "motion.snapshots.frames=2",
    "motion.robust_perturbations=[]",
)
# Paper 1's pipeline on a 24-motion library with a small search budget (~25 s).
PAPER1_TINY = (
    "+experiment=standup",
    "motion.n_motions=24",
    "learner.guideposts.min_support=1",
    "search.node_budget=40",
    "search.ablation=[all,GP_1]",
)


def small_run(tmp_path_factory: pytest.TempPathFactory, name: str, overrides: tuple[str, ...]
              ) -> Path:
    """Run directory of `python -m locomo <overrides>`, run on first use in this session."""
    root = session_dir(tmp_path_factory) / "small_runs"

    def run(run_dir: Path) -> None:
        command = [sys.executable, "-m", "locomo", *overrides, "workers=1",
                   f"lake.root={root / 'lake'}", f"hydra.run.dir={run_dir}"]
        env = {**os.environ, "LOCOMO_LAKE": str(root / "lake")}
        result = subprocess.run(command, cwd=REPO, env=env, capture_output=True, text=True,
                                timeout=TIMEOUT_S)
        assert result.returncode == 0, result.stderr[-3000:]

    return build_once(root / name, run)


def lake_root(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return session_dir(tmp_path_factory) / "small_runs" / "lake"
