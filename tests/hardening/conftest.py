"""Fixtures of the hardening tests: tiny real paper-1 runs (through the CLI, forked from one warm
interpreter) and a reference lake made by one uninterrupted run."""

from __future__ import annotations

import json
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

sys.path.insert(0, str(Path(__file__).parent))
from _forked import cli_case, run_forked  # noqa: E402
from _session import build_once, session_dir  # noqa: E402
from _tiny import ALL_POINTS, TRAINING, Reference, lake_contents  # noqa: E402


@pytest.fixture(scope="session")
def training_run() -> Callable[..., dict[str, Any]]:
    """training_run(case_id, lake, run_dir, *extra_args, **case_fields) -> a runner case."""
    def make(case_id: str, lake: Path, run_dir: Path, *extra: str, **fields: Any) -> dict:
        args = [*TRAINING, *extra, f"hydra.run.dir={run_dir}"]
        return cli_case(case_id, "locomo", args, lake, **fields)

    return make


@pytest.fixture(scope="session")
def reference(tmp_path_factory: pytest.TempPathFactory, training_run) -> Reference:
    """Made once per session by the first xdist worker asking (tests/_session.py); the tests
    damage or rerun copies of its lake, never the lake itself."""
    def run(root: Path) -> None:
        case = training_run("reference", root / "lake", root / "run",
                            count_calls=list(ALL_POINTS))
        result = run_forked([[case]], root / "runner")["reference"]
        assert result["returncode"] == 0, result["stderr"]
        (root / "calls.json").write_text(json.dumps(result["calls"]))

    root = build_once(session_dir(tmp_path_factory) / "hardening_reference", run)
    calls = json.loads((root / "calls.json").read_text())
    # Every kill point must be reached, or a crash test would silently drop it.
    missed = [point for point in ALL_POINTS if not calls.get(point)]
    assert not missed, f"kill points never called by a training run: {missed}"
    contents = lake_contents(root / "lake")
    assert sorted(key.split("/")[0] for key in contents) == ["generate", "learn", "slice"]
    return Reference(root / "lake", contents, calls)
