"""The sweep's Hydra callback (`hydra.callbacks.sweep` in conf/config.yaml).

In each job (in the job's own process, whatever the launcher): before it runs, cap its
simulation pool at its share of the cores and label its progress bars `job N`; when it ends,
write its job.json and log how many of the sweep's jobs are done. At the end of the multirun
(in the process that launched it): write the summary and register it in the lake, then exit
non-zero if any job failed. Single runs are left alone.
"""

from __future__ import annotations

import ctypes
import gc
import logging
import os
import sys
from pathlib import Path
from typing import Any

from hydra.core.utils import JobReturn, JobStatus
from hydra.experimental.callback import Callback
from hydra.types import RunMode
from omegaconf import DictConfig, OmegaConf

from locomo.parallel import (
    JOBS_ENV,
    PROGRESS_LABEL_ENV,
    default_workers,
    die_with_parent,
    usable_cores,
)
from locomo.sweep.cores import RAY_LAUNCHER, concurrent_jobs
from locomo.sweep.manifest import (
    FAILED,
    OK,
    JobRecord,
    Swept,
    job_error,
    read_job_records,
    read_manifest,
    write_job_record,
)

log = logging.getLogger("locomo.sweep")
# What each sweep varies, by sweep id: a launcher's worker process runs many jobs of a sweep,
# and each job's end would parse every job's overrides again (Hydra's override parser).
_SWEPT: dict[str, Swept] = {}


def _in_sweep(config: DictConfig) -> bool:
    return config.hydra.mode == RunMode.MULTIRUN


class SweepCallback(Callback):
    def __init__(self) -> None:
        self._saved_env: dict[str, str | None] = {}

    def on_job_start(self, config: DictConfig, **kwargs: Any) -> None:
        if not _in_sweep(config):
            return
        manifest = read_manifest(Path(config.hydra.sweep.dir))
        total = len(manifest["jobs"]) if manifest else None
        if manifest and os.getppid() == manifest["launcher_pid"]:
            die_with_parent()  # a worker process of the sweep (joblib): killed sweep, no job
        self._saved_env = {key: os.environ.get(key) for key in (JOBS_ENV, PROGRESS_LABEL_ENV)}
        if not os.environ.get(JOBS_ENV):  # a value the user exported wins
            jobs = concurrent_jobs(config.hydra.launcher, total, usable_cores())
            os.environ[JOBS_ENV] = str(jobs)
        os.environ[PROGRESS_LABEL_ENV] = f"job {config.hydra.job.num}"
        log.info("job #%d: %d simulation workers (%d cores shared by %s jobs at once)",
                 config.hydra.job.num, default_workers(), usable_cores(), os.environ[JOBS_ENV])

    def on_job_end(self, config: DictConfig, job_return: JobReturn, **kwargs: Any) -> None:
        if not _in_sweep(config):
            return
        self._restore_env()
        sweep_dir = Path(config.hydra.sweep.dir)
        manifest = read_manifest(sweep_dir) or {"sweep_id": "", "jobs": []}
        record = JobRecord(sweep_id=manifest["sweep_id"], num=int(config.hydra.job.num),
                           overrides=list(job_return.overrides or []),
                           status=OK if job_return.status == JobStatus.COMPLETED else FAILED,
                           error=job_error(job_return))
        write_job_record(Path(config.hydra.runtime.output_dir), record)
        release_freed_memory()
        # Under Ray this runs in a worker whose log lines may not reach the terminal; the Ray
        # launcher logs the progress in the driver instead.
        if OmegaConf.select(config, "hydra.launcher._target_") != RAY_LAUNCHER:
            log_progress(sweep_dir, manifest, swept_of(manifest), record.num, record.status)

    def on_multirun_end(self, config: DictConfig, **kwargs: Any) -> None:
        from locomo.sweep.summary import write_summary  # polars, matplotlib: only at the end

        sweep_dir = Path(config.hydra.sweep.dir)
        try:
            summary = write_summary(sweep_dir, config)
        except Exception as error:  # Hydra would only warn, and the sweep would exit 0
            print(f"locomo: error: sweep: no summary of {sweep_dir}: {type(error).__name__}: "
                  f"{error}", file=sys.stderr)
            sys.exit(1)
        log.info("sweep summary: %s (lake dataset sweep/%s)", sweep_dir / "summary.md",
                 summary.dataset_id)
        if summary.failed:
            print(f"locomo: error: sweep: {summary.failed} of {summary.total} jobs failed "
                  f"({summary.first_error}); see {sweep_dir / 'summary.md'}", file=sys.stderr)
            sys.exit(1)

    def _restore_env(self) -> None:
        for key, value in self._saved_env.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value
        self._saved_env = {}


def release_freed_memory() -> None:
    """Give the memory a finished job freed back to the system (glibc's malloc_trim; elsewhere
    nothing). A launcher that reuses its worker processes for several jobs (joblib's loky)
    replaces a worker whose resident memory has grown by 300 MB since its first job, as a leak:
    the freed heap a long search leaves behind looked like one, and the new worker's spawn and
    imports stalled its slot of the sweep for seconds."""
    gc.collect()
    trim = getattr(ctypes.CDLL(None), "malloc_trim", None) if sys.platform.startswith("linux") \
        else None
    if trim is not None:
        trim(0)


def swept_of(manifest: dict[str, Any]) -> Swept:
    """Swept.of_manifest, parsed once per sweep in this process (a sweep id names one job
    list; a rerun into the same dir writes a new one)."""
    sweep_id = manifest["sweep_id"]
    if sweep_id not in _SWEPT:
        _SWEPT[sweep_id] = Swept.of_manifest(manifest)
    return _SWEPT[sweep_id]


def log_progress(sweep_dir: Path, manifest: dict[str, Any], swept: Swept, num: int,
                 status: str) -> None:
    """One line per finished job: 'sweep: k/N jobs done[, F failed] (job #n[ its swept
    overrides]: status)'; `swept` is what the manifest's jobs vary."""
    changed = swept.part(num) if num < len(swept.jobs) else []  # no job list: nothing varies
    log.info("sweep: %s (job #%d%s: %s)", _progress(sweep_dir, manifest), num,
             "".join(f" {override}" for override in changed), status)


def _progress(sweep_dir: Path, manifest: dict[str, Any]) -> str:
    """'k/N jobs done[, F failed]' over the jobs of this sweep (a rerun into the same dir
    starts again at 0)."""
    done = [r for _, r in read_job_records(sweep_dir) if r.sweep_id == manifest["sweep_id"]]
    failed = sum(r.status == FAILED for r in done)
    total = len(manifest["jobs"]) or "?"
    return f"{len(done)}/{total} jobs done" + (f", {failed} failed" if failed else "")
