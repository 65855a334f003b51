"""Fixtures shared by every test folder."""

from __future__ import annotations

import importlib.util
import os
import shutil
from collections.abc import Callable, Sequence
from pathlib import Path
from types import ModuleType

import pytest
from _session import session_dir

BENCHMARKS = Path(__file__).resolve().parents[1] / "benchmarks"
# The files that take longest (per-file setup+call+teardown of a full run: runs/2026-12-18/
# suite_before.log, over 80 s there at load 9, about 20 s idle), run first: `make test` hands
# whole files to two workers in this order (--dist loadfile --no-loadscope-reorder), and a long
# file handed out last would keep one worker busy while the other idles. A file that builds a
# session build (tests/_session.py, the 24-motion training lake, shared_pipeline) comes well
# before the files that wait for it, so the other worker has work of its own meanwhile.
LONG_FILES_FIRST = (
    "tests/test_bad_input.py",
    "tests/stages/test_paper1_pipeline.py",  # builds the 24-motion training lake
    "tests/sweep/test_map_sweep.py",  # builds the joblib sweep
    "tests/lake/test_lake_features.py",  # builds the shared_pipeline runs
    "tests/test_replay.py",  # the 24-motion training lake
    "tests/plugins/test_registered.py",
    "tests/test_config.py",
    "tests/search/test_robust_acceptance.py",
    "tests/test_run_log.py",
    "tests/viz/test_replays.py",  # builds the paper-2 small run
    "tests/hardening/test_corruption.py",  # builds the hardening reference
    "tests/sweep/test_launcher_configs.py",
    "tests/sweep/test_resume_and_failure.py",  # the joblib sweep
    "tests/sweep/test_joblib_sweep.py",  # the joblib sweep
    "tests/hardening/test_concurrency.py",
    "tests/sim/test_servo_torque_model.py",
    "tests/stages/test_locomote.py",
    "tests/sim/test_perturb.py",
    "tests/motions/test_motions_recovery.py",
    "tests/stages/test_parallel_environments.py",
    "tests/motions/test_stock_motion_file.py",
    "tests/plugins/test_team_plugins.py",
    "tests/robots/test_robot_objects.py",
    "tests/hardening/test_crash.py",  # the hardening reference
    "tests/motions/test_robot_pieces.py",
    "tests/search/test_search_blow_up.py",
    "tests/test_docs_reuse.py",  # the shared_pipeline runs
    "tests/search/test_segment_early_stop.py",
    "tests/report/test_cli_rebuild.py",  # the paper-2 small run
    "tests/lake/test_mcap_schema_validation.py",  # the paper-2 small run
    "tests/export/test_export_lerobot.py",  # the shared_pipeline runs
    "tests/test_benchmark_floor.py",
    "tests/motions/test_motions_play.py",
)
# Paper 1's 24-motion training library: the generate, slice and learn datasets that
# tests/stages/test_paper1_pipeline.py and tests/test_replay.py both start from (their search
# settings differ; none of them enters these three stages' ids).
STANDUP_24_TRAINING = (
    "+experiment=standup",
    "motion.n_motions=24",
    "learner.guideposts.min_support=1",
    "workers=1",
)


@pytest.fixture(scope="session")
def load_benchmark() -> Callable[[str], ModuleType]:
    """benchmarks/<name>.py as a module, loaded from its file (as `python benchmarks/x.py` runs)."""

    def load(name: str) -> ModuleType:
        path = BENCHMARKS / f"{name}.py"
        spec = importlib.util.spec_from_file_location(f"{name}_benchmark", path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        return module

    return load


@pytest.fixture(scope="session")
def standup_24_training_lake(tmp_path_factory: pytest.TempPathFactory) -> Callable[[Path], Path]:
    """copy(root): a new lake at root holding STANDUP_24_TRAINING's generate, slice and learn
    datasets, computed once per session (~25 s) and copied (tests write into their lakes)."""
    from locomo.config import compose_config
    from locomo.lake import Lake
    from locomo.pipeline import run_pipeline

    base = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        # The session's folder, above every xdist worker's own: the lake's per-dataset locks let
        # one worker compute each dataset and the others reuse it.
        base = base.parent
    source = base / "standup_24_training" / "lake"
    cfg = compose_config([*STANDUP_24_TRAINING, f"lake.root={source}",
                          "pipeline=[generate,slice,learn]"])
    run_pipeline(cfg, Lake(source))

    def copy(root: Path) -> Path:
        # Datasets only: another worker may be locking and cleaning the source's dot folders.
        for stage in ("generate", "slice", "learn"):
            shutil.copytree(source / stage, root / stage)
        return root

    return copy


@pytest.fixture(scope="session")
def shared_pipeline(tmp_path_factory: pytest.TempPathFactory
                    ) -> Callable[[Sequence[str], Path], None]:
    """copy(overrides, root): the datasets run_pipeline makes for these overrides, put into the
    lake at root. They are computed in one lake of the whole session: a dataset's id is its
    config's, so tests asking for the same small run (paper 2's walk and hop, paper 1's
    2-motion library) share one build, and the lake's per-dataset locks let one xdist worker
    compute it while the other waits. Copied, since tests write into their lakes."""
    from locomo.config import compose_config
    from locomo.lake import Lake
    from locomo.pipeline import run_pipeline

    source = session_dir(tmp_path_factory) / "shared_pipeline" / "lake"

    def copy(overrides: Sequence[str], root: Path) -> None:
        result = run_pipeline(compose_config([*overrides, f"lake.root={source}"]), Lake(source))
        for by_env in result.outputs.values():
            for made in by_env.values():
                target = root / made.dataset.stage / made.dataset.id
                if not target.exists():  # an earlier copy's (the same training library)
                    shutil.copytree(made.dataset.path, target)

    return copy


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """LONG_FILES_FIRST first, in that order; the other files after them as collected."""
    rank = {path: i for i, path in enumerate(LONG_FILES_FIRST)}
    items.sort(key=lambda item: rank.get(item.nodeid.split("::", 1)[0], len(rank)))
