"""What a sweep's folder holds besides the jobs' own outputs.

`<sweep dir>/sweep.json`: {sweep_id, launcher_pid, jobs: [{num, overrides}]}, written before any
job starts.
`<job dir>/job.json`: {sweep_id, num, overrides, status: ok|failed, error}, written when the job
ends (also when it failed), so the summary needs no answer from the launcher.
"""

from __future__ import annotations

import json
import os
import uuid
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.core.utils import JobReturn, JobStatus

SWEEP_FILE = "sweep.json"
JOB_FILE = "job.json"
OK, FAILED = "ok", "failed"


@dataclass(frozen=True)
class JobRecord:
    sweep_id: str
    num: int
    overrides: list[str]
    status: str  # OK or FAILED
    error: str | None = None


def write_manifest(sweep_dir: Path, jobs: Sequence[Sequence[str]]) -> str:
    """Write sweep.json for these jobs (overrides per job, in job-number order); the new id."""
    sweep_id = uuid.uuid4().hex
    body = {"sweep_id": sweep_id, "launcher_pid": os.getpid(),
            "jobs": [{"num": num, "overrides": list(job)} for num, job in enumerate(jobs)]}
    _write_json(sweep_dir / SWEEP_FILE, body)
    return sweep_id


def read_manifest(sweep_dir: Path) -> dict[str, Any] | None:
    """sweep.json, or None when the sweep was not run by the locomo sweeper."""
    path = sweep_dir / SWEEP_FILE
    return json.loads(path.read_text()) if path.is_file() else None


@dataclass(frozen=True)
class Swept:
    """What a sweep varies: the override keys that its jobs set to more than one value, or
    that some job does not set (a sweep of one job varies none), in the order of the
    overrides. The one rule for the sweeper's and the jobs' log lines and the summary's
    columns; each job's overrides are parsed once (Hydra's override parser)."""

    keys: tuple[str, ...]
    jobs: tuple[dict[str, tuple[str, Any]], ...]  # per job: key -> (override, value)

    @classmethod
    def of(cls, jobs: Sequence[Sequence[str]]) -> Swept:
        parser = OverridesParser.create()
        parsed = tuple({o.key_or_group: (text, o.value()) for text, o in
                        zip(job, parser.parse_overrides(list(job)), strict=True)}
                       for job in jobs)
        seen: dict[str, set[str]] = {}
        for job in parsed:
            for key, (_, value) in job.items():
                seen.setdefault(key, set()).add(repr(value))
        keys = tuple(key for key, values in seen.items()
                     if len(values) > 1 or any(key not in job for job in parsed))
        return cls(keys, parsed)

    @classmethod
    def of_manifest(cls, manifest: dict[str, Any]) -> Swept:
        return cls.of([job["overrides"] for job in manifest["jobs"]])

    def part(self, num: int) -> list[str]:
        """Job `num`'s overrides of the swept keys (what the sweep changed for it)."""
        return [text for key, (text, _) in self.jobs[num].items() if key in self.keys]

    def values(self, num: int) -> dict[str, Any]:
        """Job `num`'s value of each swept key (None where it does not set it)."""
        job = self.jobs[num]
        return {key: job[key][1] if key in job else None for key in self.keys}


def write_job_record(job_dir: Path, record: JobRecord) -> None:
    _write_json(job_dir / JOB_FILE, asdict(record))


def read_job_records(sweep_dir: Path) -> list[tuple[Path, JobRecord]]:
    """(job dir, record) of every job folder directly under the sweep dir that has job.json."""
    found = []
    for path in sorted(sweep_dir.glob(f"*/{JOB_FILE}")):
        found.append((path.parent, JobRecord(**json.loads(path.read_text()))))
    return found


def _write_json(path: Path, body: dict[str, Any]) -> None:
    """Write then rename: a reader (another job counting progress) never sees half a file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(json.dumps(body, indent=2) + "\n")
    os.replace(tmp, path)


def error_line(error: BaseException) -> str:
    """How a job's error is shown everywhere (metrics.json, job.json, the sweep's log and
    summary): its type and the first line of its message."""
    return f"{type(error).__name__}: {error}".splitlines()[0]


def job_error(job_return: JobReturn) -> str | None:
    """error_line of a Hydra JobReturn's error; None for a completed job."""
    if job_return.status == JobStatus.COMPLETED:
        return None
    return error_line(job_return._return_value)  # .return_value would raise it
