"""The Ray launcher: every job of a batch is submitted as one Ray task running Hydra's
`run_job`, and the batch's JobReturns come back in job order."""

from __future__ import annotations

import logging
import os
from collections.abc import Callable, Sequence
from functools import partial
from pathlib import Path
from typing import Any

from hydra.core.hydra_config import HydraConfig
from hydra.core.singleton import Singleton
from hydra.core.utils import (
    JobReturn,
    JobStatus,
    configure_log,
    filter_overrides,
    run_job,
    setup_globals,
)
from hydra.plugins.launcher import Launcher
from hydra.types import HydraContext, TaskFunction
from omegaconf import DictConfig, OmegaConf, open_dict

from locomo.parallel import connect_ray
from locomo.sweep.callback import log_progress
from locomo.sweep.manifest import FAILED, OK, Swept, read_manifest

log = logging.getLogger(__name__)


class RayLauncher(Launcher):
    def __init__(self, ray: DictConfig) -> None:
        self.ray_cfg = ray
        self.config: DictConfig | None = None
        self.task_function: TaskFunction | None = None
        self.hydra_context: HydraContext | None = None

    def setup(self, *, hydra_context: HydraContext, task_function: TaskFunction,
              config: DictConfig) -> None:
        self.config = config
        self.task_function = task_function
        self.hydra_context = hydra_context

    def launch(self, job_overrides: Sequence[Sequence[str]],
               initial_job_idx: int) -> Sequence[JobReturn]:
        # Ray folds worker log lines that differ only in numbers ("job #1: 1 simulation
        # workers", "job #2: ...") into one; each job's lines should show. Read at import.
        os.environ.setdefault("RAY_DEDUP_LOGS", "0")
        import ray

        assert self.config is not None and self.hydra_context is not None
        setup_globals()
        configure_log(self.config.hydra.hydra_logging, self.config.hydra.verbose)
        sweep_dir = Path(str(self.config.hydra.sweep.dir))
        sweep_dir.mkdir(parents=True, exist_ok=True)
        manifest = read_manifest(sweep_dir) or {"sweep_id": "", "jobs": []}
        progress = partial(log_progress, sweep_dir, manifest, Swept.of_manifest(manifest))
        started_here = connect_ray(ray, OmegaConf.to_container(self.ray_cfg.init, resolve=True))
        try:
            remote_job = ray.remote(**OmegaConf.to_container(self.ray_cfg.remote,
                                                              resolve=True))(execute_job)
            refs = [remote_job.remote(self.hydra_context, self._job_config(overrides, num),
                                      self.task_function, Singleton.get_state())
                    for num, overrides in enumerate(job_overrides, start=initial_job_idx)]
            return [_collected(ray, ref, overrides, num, progress) for num, (ref, overrides)
                    in enumerate(zip(refs, job_overrides, strict=True), start=initial_job_idx)]
        finally:
            if started_here:
                ray.shutdown()

    def _job_config(self, overrides: Sequence[str], num: int) -> DictConfig:
        """The job's config, composed here: the workers may not see this machine's conf/."""
        assert self.config is not None and self.hydra_context is not None
        sweep_config = self.hydra_context.config_loader.load_sweep_config(self.config,
                                                                          list(overrides))
        with open_dict(sweep_config):
            sweep_config.hydra.job.id = f"{sweep_config.hydra.job.name}_{num}"
            sweep_config.hydra.job.num = num
        log.info("\t#%d : %s", num, " ".join(filter_overrides(overrides)))
        return sweep_config


def _collected(ray: Any, ref: Any, overrides: Sequence[str], num: int,
               progress: Callable[[int, str], None]) -> JobReturn:
    """The job's result, and the sweep's progress logged here in the driver (`progress(num,
    status)`): the workers' own progress lines reach this terminal through Ray's log
    forwarding, which may drop them when the sweep ends."""
    result = collect(ray, ref, overrides)
    progress(num, OK if result.status == JobStatus.COMPLETED else FAILED)
    return result


def collect(ray: Any, ref: Any, overrides: Sequence[str]) -> JobReturn:
    """The job's JobReturn; a job whose worker died (killed, out of memory, a lost node) is a
    failed job like any other, so the rest of the sweep and its summary go on."""
    try:
        return ray.get(ref)
    except ray.exceptions.RayError as error:
        lost = JobReturn(overrides=list(overrides), status=JobStatus.FAILED)
        lost.return_value = error
        return lost


def execute_job(hydra_context: HydraContext, sweep_config: DictConfig,
                task_function: TaskFunction, singleton_state: dict[Any, Any]) -> JobReturn:
    """Runs in the Ray worker: restore Hydra's global state, then run the job as Hydra does."""
    setup_globals()
    Singleton.set_state(singleton_state)
    HydraConfig.instance().set_config(sweep_config)
    return run_job(hydra_context=hydra_context, config=sweep_config, task_function=task_function,
                   job_dir_key="hydra.sweep.dir", job_subdir_key="hydra.sweep.subdir")
