"""One Hydra job: validate the config, run the pipeline through the lake, write the run's report
and (viz.rerun) the rerun replays of its episodes."""

from __future__ import annotations

import json
import logging
import sys
import traceback
from pathlib import Path

from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig, OmegaConf

from locomo.config import ConfigError, check_robot_file, validate
from locomo.lake import Lake, LakeError
from locomo.pipeline import check_stage_order, environments, run_checked
from locomo.report import METRICS_FILE, write_run_report
from locomo.report.prerequisites import NO_REPORT, check_report
from locomo.sweep.manifest import error_line

log = logging.getLogger(__name__)


def run_dir() -> Path:
    return Path(HydraConfig.get().runtime.output_dir)


def fail(message: str) -> None:
    """Bad input ends the job with one line on stderr and a non-zero status, no traceback."""
    print(f"locomo: error: {message}", file=sys.stderr)
    sys.exit(2)


def write_failure(cfg: DictConfig, error: BaseException, folder: Path) -> None:
    """metrics.json of a failed run: status, the error and the environment it was given, so a
    sweep's summary can list the job beside the others."""
    metrics = {
        "experiment": cfg.experiment, "status": "failed",
        "error": error_line(error),
        "env": {key: OmegaConf.select(cfg, f"env.{key}", default=None)
                for key in ("chair_height_mm", "slope_deg")},
        "traceback": traceback.format_exception(error),
    }
    try:
        folder.mkdir(parents=True, exist_ok=True)
        (folder / METRICS_FILE).write_text(json.dumps(metrics, indent=2) + "\n")
    except OSError as io_error:  # the run's own error is the one to report
        print(f"locomo: warning: cannot write {folder / METRICS_FILE}: {io_error}",
              file=sys.stderr)


def in_sweep() -> bool:
    return HydraConfig.initialized() and HydraConfig.get().mode == RunMode.MULTIRUN


def check_prerequisites(cfg: DictConfig) -> None:
    """What the pipeline and the report need from each other, before any stage runs: every
    stage's inputs run before it, and the report's declared stages and config entries exist."""
    check_stage_order(list(cfg.pipeline))
    check_report(cfg)


def start_line(cfg: DictConfig, lake: Lake) -> str:
    envs = ", ".join(environments(cfg)) if cfg.pipeline else "-"
    return (f"experiment {cfg.experiment}: pipeline [{', '.join(cfg.pipeline)}], "
            f"environments {envs}, report {cfg.report}, lake {lake.root}")


def end_line(cfg: DictConfig, lake: Lake, folder: Path) -> str:
    """The run's last log line: where its outputs are."""
    report = folder / "report.md" if cfg.report != NO_REPORT else "none"
    return (f"done: run dir {folder}; report {report}; metrics {folder / METRICS_FILE}; "
            f"lake {lake.root}")


def run_experiment(cfg: DictConfig) -> None:
    try:
        check_robot_file(cfg, HydraConfig.get().runtime.choices.get("robot"))
        validate(cfg)
        # Imported here: rerun-sdk takes ~0.5 s to import, which bad-config errors need not pay.
        from locomo.viz.runs import write_run_replays

        check_prerequisites(cfg)
        lake = Lake(cfg.lake.root)
        log.info(start_line(cfg, lake))
        result = run_checked(cfg, lake)  # checked above (run_pipeline would check again)
        write_run_report(cfg, result, lake, run_dir())
        if cfg.viz.rerun:
            write_run_replays(cfg, result.stage_metrics(), lake, run_dir())
        log.info(end_line(cfg, lake, run_dir()))
    except Exception as err:
        write_failure(cfg, err, run_dir())
        # In a sweep the error goes to the sweeper, which records it and runs the other jobs
        # (sys.exit in a job would end the whole sweep).
        if isinstance(err, ConfigError | LakeError) and not in_sweep():
            fail(str(err))
        raise
