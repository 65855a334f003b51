"""A grid sweeper with failure isolation and a job list, on Hydra's public plugin API.

It sweeps as Hydra 1.3's basic sweeper does (same `params`, same grid: the product of every
swept key's values, the first key varying slowest; a command-line value replaces a `params`
entry of the same key in its place), but Hydra's re-raises the first failed job's error after
its batch, so the rest of the sweep and the `on_multirun_end` callbacks (the summary) never
run. This one logs each failed job in one line and goes on; the summary callback turns failures
into the exit status. Before launching it writes the sweep's job list (`sweep.json`), from
which the jobs count progress and the summary finds the jobs that never reported.

Only public Hydra API is used (`hydra.plugins.sweeper.Sweeper`, `hydra.core.plugins.Plugins`,
the override parser), as Hydra's own optuna and nevergrad sweepers do.
"""

from __future__ import annotations

import itertools
import logging
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.core.override_parser.types import Override
from hydra.core.plugins import Plugins
from hydra.core.utils import JobReturn, JobStatus
from hydra.errors import HydraException
from hydra.plugins.launcher import Launcher
from hydra.plugins.sweeper import Sweeper
from hydra.types import HydraContext, TaskFunction
from omegaconf import DictConfig, OmegaConf

from locomo.sweep.manifest import Swept, job_error, write_manifest

log = logging.getLogger(__name__)


class LocomoSweeper(Sweeper):
    def __init__(self, max_batch_size: int | None = None,
                 params: dict[str, str] | None = None) -> None:
        if max_batch_size is not None and max_batch_size <= 0:
            raise HydraException(f"hydra.sweeper.max_batch_size: {max_batch_size} is not > 0")
        self.max_batch_size = max_batch_size
        self.params = dict(params or {})
        self.hydra_context: HydraContext | None = None
        self.config: DictConfig | None = None
        self.launcher: Launcher | None = None

    def setup(self, *, hydra_context: HydraContext, task_function: TaskFunction,
              config: DictConfig) -> None:
        self.hydra_context, self.config = hydra_context, config
        self.launcher = Plugins.instance().instantiate_launcher(
            hydra_context=hydra_context, task_function=task_function, config=config)

    def sweep(self, arguments: list[str]) -> Any:
        assert self.config is not None and self.launcher is not None
        assert self.hydra_context is not None
        parser = OverridesParser.create(config_loader=self.hydra_context.config_loader)
        params = [f"{key}={value}" for key, value in self.params.items()]
        jobs = grid(parser.parse_overrides([*params, *arguments]))
        sweep_dir = Path(self.config.hydra.sweep.dir)
        sweep_dir.mkdir(parents=True, exist_ok=True)
        OmegaConf.save(self.config, sweep_dir / "multirun.yaml")
        write_manifest(sweep_dir, jobs)
        swept = Swept.of(jobs)
        returns: list[Sequence[JobReturn]] = []
        first_num = 0
        for batch in batches(jobs, self.max_batch_size):
            self.validate_batch_is_legal(batch)  # a bad override fails before any job runs
            results = self.launcher.launch(batch, initial_job_idx=first_num)
            for num, result in enumerate(results, start=first_num):
                if result.status == JobStatus.FAILED:
                    changed = " ".join(swept.part(num))  # none in a sweep of one job
                    log.error("job #%d%s failed: %s", num, f" ({changed})" if changed else "",
                              job_error(result))
            first_num += len(batch)
            returns.append(results)
        return returns


def grid(overrides: Sequence[Override]) -> list[list[str]]:
    """Every job's overrides: the product of the swept keys' values, in key order (a later
    override of a key replaces an earlier one in its place)."""
    choices: dict[str, list[str]] = {}
    for override in overrides:
        key = override.get_key_element()
        if not override.is_sweep_override():
            choices[key] = [f"{key}={override.get_value_element_as_str()}"]
        elif override.is_discrete_sweep():
            choices[key] = [f"{key}={value}" for value in override.sweep_string_iterator()]
        else:
            kind = override.value_type.name if override.value_type else "?"
            raise HydraException(f"hydra/sweeper=locomo: {key}: sweep type {kind} is not a "
                                 "list of values (use a,b,c or range(...))")
    return [list(job) for job in itertools.product(*choices.values())]


def batches(jobs: list[list[str]], max_batch_size: int | None) -> list[list[list[str]]]:
    """The jobs in launches of at most max_batch_size (None: one launch)."""
    size = max_batch_size or len(jobs) or 1
    return [jobs[start:start + size] for start in range(0, len(jobs), size)] or [[]]
