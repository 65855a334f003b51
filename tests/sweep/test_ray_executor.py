"""executor=ray: a stage's episodes as Ray tasks give the process pool's dataset, bit for bit."""

from __future__ import annotations

from pathlib import Path

import pytest
import ray

from locomo.config import compose_config, validate
from locomo.lake import Lake
from locomo.parallel import EXECUTOR_ENV, parallel_map
from locomo.pipeline import run_pipeline


def generate_files(lake_root: Path) -> dict:
    cfg = compose_config([
        "+experiment=standup", "pipeline=[generate]", "motion.n_motions=4", "workers=2",
        f"lake.root={lake_root}"])
    validate(cfg)
    dataset = run_pipeline(cfg, Lake(cfg.lake.root)).single("generate").dataset
    return {k: v for k, v in dataset.card["files"].items() if k != "timing.json"}


@pytest.mark.slow
def test_ray_executor_matches_the_process_pool(tmp_path: Path,
                                               monkeypatch: pytest.MonkeyPatch) -> None:
    pool = generate_files(tmp_path / "pool")
    monkeypatch.setenv(EXECUTOR_ENV, "ray")
    try:
        on_ray = generate_files(tmp_path / "ray")
        assert ray.is_initialized(), "the episodes did not go to Ray"
    finally:
        ray.shutdown()
    assert "ticks.parquet" in pool
    assert on_ray == pool


def test_unknown_executor_is_refused(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(EXECUTOR_ENV, "dask")
    with pytest.raises(ValueError, match="LOCOMO_EXECUTOR='dask' is not one of local, ray"):
        parallel_map(abs, [-1, 2])
