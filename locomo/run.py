"""One Hydra job: validate the config, run the pipeline through the lake, write the run's report."""

from __future__ import annotations

import sys
from pathlib import Path

from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig

from locomo.config import ConfigError, validate
from locomo.lake import Lake, LakeError
from locomo.pipeline import run_pipeline
from locomo.report import write_run_report


def run_dir() -> Path:
    return Path(HydraConfig.get().runtime.output_dir)


def fail(message: str) -> None:
    """Bad input ends the job with one line on stderr and a non-zero status, no traceback."""
    print(f"locomo: error: {message}", file=sys.stderr)
    sys.exit(2)


def run_experiment(cfg: DictConfig) -> None:
    try:
        validate(cfg)
        lake = Lake(cfg.lake.root)
        result = run_pipeline(cfg, lake)
        write_run_report(cfg, result, lake, run_dir())
    except (ConfigError, LakeError) as err:
        fail(str(err))
