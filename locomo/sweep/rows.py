"""The summary table: one row per sweep job, from the files the jobs left in the sweep dir.

A job is listed by the sweep's job list (sweep.json) when there is one, so a job that never
reported (killed, crashed hard) still gets a row, as failed. Values come from the job's
metrics.json: its one entry in `environments` when it succeeded, its `env` when it failed.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import polars as pl

from locomo.report import METRICS_FILE
from locomo.sweep.manifest import (
    FAILED,
    OK,
    JobRecord,
    read_job_records,
    read_manifest,
    swept_part,
)

SCHEMA: dict[str, pl.DataType] = {
    "job": pl.Int64(),
    "overrides": pl.String(),
    "environment": pl.String(),
    "chair_height_mm": pl.Float64(),
    "slope_deg": pl.Float64(),
    "success": pl.Boolean(),
    "robust_success_rate": pl.Float64(),
    "nodes_expanded": pl.Int64(),
    "guided_nodes_expanded": pl.Int64(),
    "unguided_nodes_expanded": pl.Int64(),
    "unguided_success": pl.Boolean(),
    "blind_nodes_expanded": pl.Int64(),
    "blind_success": pl.Boolean(),
    "blind_space_exhausted": pl.Boolean(),
    "search_s": pl.Float64(),
    "status": pl.String(),
    "error": pl.String(),
    "search_dataset_id": pl.String(),
    "evaluate_dataset_id": pl.String(),
}
# Columns not read from the keys of the job's environment entry in metrics.json.
JOB_KEYS = ("job", "overrides", "environment", "status", "error")
# Swept environment keys, in the order a plot prefers them as its x axis.
SWEPT_KEYS = ("slope_deg", "chair_height_mm")
NOT_REPORTED = "the job did not report (killed, or crashed before its end)"


def summary_frame(sweep_dir: Path) -> pl.DataFrame:
    """The sweep's jobs in job order, with SCHEMA's columns."""
    manifest = read_manifest(sweep_dir)
    records = read_job_records(sweep_dir)
    if manifest is not None:
        by_num = {r.num: (d, r) for d, r in records if r.sweep_id == manifest["sweep_id"]}
        jobs = [(job["num"], job["overrides"], by_num.get(job["num"])) for job in
                manifest["jobs"]]
    else:
        jobs = [(r.num, r.overrides, (d, r)) for d, r in records]
    rows = [job_row(num, overrides, found) for num, overrides, found in sorted(jobs)]
    return pl.DataFrame(rows, schema=SCHEMA, orient="row") if rows else pl.DataFrame(
        schema=SCHEMA)


def job_row(num: int, overrides: list[str],
            found: tuple[Path, JobRecord] | None) -> dict[str, Any]:
    row: dict[str, Any] = dict.fromkeys(SCHEMA)
    row.update(job=num, overrides=" ".join(overrides), status=FAILED, error=NOT_REPORTED)
    if found is None:
        return row
    job_dir, record = found
    row.update(status=record.status, error=record.error)
    metrics_path = job_dir / METRICS_FILE
    if not metrics_path.is_file():
        return row
    metrics = json.loads(metrics_path.read_text())
    if record.status == OK:
        row.update(_environment_values(metrics))
    else:
        row.update({key: metrics.get("env", {}).get(key) for key in SWEPT_KEYS})
        row["error"] = record.error or metrics.get("error")
    return row


def _environment_values(metrics: dict[str, Any]) -> dict[str, Any]:
    """The columns from the job's one environment; a key the job's metrics lack (written by an
    older locomo) stays null."""
    environments = metrics.get("environments") or {}
    if len(environments) != 1:  # not a one-environment job: nothing to put in the columns
        return {}
    ((name, env),) = environments.items()
    values = {key: env.get(key) for key in SCHEMA if key not in JOB_KEYS}
    return values | {"environment": name}


def swept_columns(frame: pl.DataFrame) -> list[str]:
    """The environment keys that vary across the jobs, in SWEPT_KEYS order."""
    return [key for key in SWEPT_KEYS if frame[key].drop_nulls().n_unique() > 1]


def swept_column(frame: pl.DataFrame) -> str:
    """The first environment key that varies across the jobs (a plot's x axis), else `job`."""
    return next(iter(swept_columns(frame)), "job")


def varying_overrides(frame: pl.DataFrame) -> list[str]:
    """Per job, only the overrides that differ between jobs (what the sweep changed)."""
    jobs = [{"overrides": o.split(" ") if o else []} for o in frame["overrides"]]
    return [" ".join(swept_part({"jobs": jobs}, job["overrides"])) for job in jobs]
