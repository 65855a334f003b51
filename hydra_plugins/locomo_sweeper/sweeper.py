"""Hydra's basic sweeper with failure isolation and a job list.

Hydra 1.3's BasicSweeper re-raises the first failed job's error after its batch, so the rest of
the sweep and the `on_multirun_end` callbacks (the summary) never run. This one logs each failed
job in one line and goes on; the summary callback turns failures into the exit status. Before
launching it writes the sweep's job list (`sweep.json`), from which the jobs count progress and
the summary finds the jobs that never reported.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from hydra._internal.core_plugins.basic_sweeper import BasicSweeper
from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.core.utils import JobReturn, JobStatus
from omegaconf import OmegaConf

from locomo.sweep.manifest import job_error, read_manifest, swept_part, write_manifest

log = logging.getLogger(__name__)


class LocomoSweeper(BasicSweeper):
    def sweep(self, arguments: list[str]) -> Any:
        assert self.config is not None and self.launcher is not None
        assert self.hydra_context is not None
        parser = OverridesParser.create(config_loader=self.hydra_context.config_loader)
        overrides = parser.parse_overrides([*self._parse_config(), *arguments])
        self.overrides = self.split_arguments(overrides, self.max_batch_size)
        sweep_dir = Path(self.config.hydra.sweep.dir)
        sweep_dir.mkdir(parents=True, exist_ok=True)
        OmegaConf.save(self.config, sweep_dir / "multirun.yaml")
        write_manifest(sweep_dir, [job for batch in self.overrides for job in batch])
        manifest = read_manifest(sweep_dir)
        returns: list[Sequence[JobReturn]] = []
        first_num = 0
        while not self.is_done():
            batch = self.get_job_batch()
            self.validate_batch_is_legal(batch)
            results = self.launcher.launch(batch, initial_job_idx=first_num)
            for num, result in enumerate(results, start=first_num):
                if result.status == JobStatus.FAILED:
                    swept = swept_part(manifest, batch[num - first_num])
                    log.error("job #%d (%s) failed: %s", num, " ".join(swept), job_error(result))
            first_num += len(batch)
            returns.append(results)
        return returns
