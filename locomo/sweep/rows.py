"""The summary table: one row per sweep job, from the files the jobs left in the sweep dir.

A job is listed by the sweep's job list (sweep.json) when there is one, so a job that never
reported (killed, crashed hard) still gets a row, as failed. Its config columns are the keys the
sweep varies (from its overrides: `env.chair.armrest_height_mm=30` gives `armrest_height_mm`),
then the catalogue keys its stages declare (the key config of its evaluate or search dataset,
e.g. robot, chair_height_mm, slope_deg). The results come from the job's metrics.json: its one
entry in `environments` when it succeeded.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import polars as pl

from locomo.lake import Lake, LakeError
from locomo.lake.card import key_config
from locomo.lake.features import Column, TableSchema
from locomo.lake.ids import catalogue_key
from locomo.report import METRICS_FILE
from locomo.sweep.manifest import (
    FAILED,
    OK,
    JobRecord,
    Swept,
    read_job_records,
    read_manifest,
)

TABLE, DESCRIPTION = "summary", "one row per sweep job: its config keys and results"
FRONT = (
    Column("job", pl.Int64, None, "the job's number in the sweep"),
    Column("overrides", pl.String, None, "the job's Hydra overrides, space-separated"),
    Column("environment", pl.String, None, "the job's environment name (null: failed)"),
)
# The config columns (swept and declared keys) come between FRONT and RESULTS.
RESULTS = (
    Column("success", pl.Boolean, None, "the chosen motion passed the nominal success test"),
    Column("robust_success_rate", pl.Float64, None, "share of held-out perturbations passed"),
    Column("search_run", pl.String, None, "the search the motion came from: all, the "
                                          "ablation subset of the fallback it came from, or "
                                          "optimiser (the optimiser fallback, not guided: "
                                          "search.optimiser_replays) (null: no search found a "
                                          "motion)"),
    Column("tracked", pl.String, None, "+-joined guideposts the motion met (null: no motion)"),
    Column("skipped", pl.String, None, "+-joined guideposts of its search the motion did not "
                                       "meet (all of them: the library-unguided search in "
                                       "effect; null: no motion)"),
    Column("nodes_expanded", pl.Int64, None, "nodes of the search the motion came from"),
    Column("guided_nodes_expanded", pl.Int64, None, "nodes of every guided search tried"),
    Column("unguided_nodes_expanded", pl.Int64, None, "nodes of the library-unguided search"),
    Column("unguided_success", pl.Boolean, None, "the library-unguided search succeeded"),
    Column("blind_nodes_expanded", pl.Int64, None, "nodes of the blind search"),
    Column("blind_success", pl.Boolean, None, "the blind search succeeded"),
    Column("blind_space_exhausted", pl.Boolean, None, "the blind search failed having "
                                                      "exhausted its space"),
    Column("search_s", pl.Float64, "s", "wall time of the chosen search"),
    Column("status", pl.String, None, "the job's status (ok or failed)"),
    Column("error", pl.String, None, "the failed job's error (null when ok)"),
    Column("search_dataset_id", pl.String, None, "the job's search dataset id"),
    Column("evaluate_dataset_id", pl.String, None, "the job's evaluate dataset id"),
)
FIXED: dict[str, Column] = {c.name: c for c in (*FRONT, *RESULTS)}
# Columns not read from the keys of the job's environment entry in metrics.json.
JOB_KEYS = ("job", "overrides", "environment", "status", "error")
# The evaluate stage's reason when no search found a motion (locomo.replay.NO_MOTION; not
# imported: that module loads the simulator).
NO_MOTION = "no_motion_found"
# Columns that describe the motion: the search stage names `all` when there is none.
MOTION_KEYS = ("search_run", "tracked", "skipped")
# A config key's unit, from the last part of its name (names carry units: `slope_deg`).
UNIT_SUFFIXES = ("mm", "m", "deg", "rad", "s", "ms", "kg", "n", "nm", "hz")
# The datasets whose key config gives a job's declared columns, the first one found.
DECLARING_DATASETS = ("evaluate_dataset_id", "search_dataset_id")
NOT_REPORTED = "the job did not report (killed, or crashed before its end)"


def summary_frame(sweep_dir: Path, lake: Lake | None = None) -> pl.DataFrame:
    """The sweep's jobs in job order: FRONT, the config columns, RESULTS. Without `lake` the
    config columns are the swept keys only."""
    manifest = read_manifest(sweep_dir)
    records = read_job_records(sweep_dir)
    if manifest is not None:
        by_num = {r.num: (d, r) for d, r in records if r.sweep_id == manifest["sweep_id"]}
        jobs = [(job["num"], job["overrides"], by_num.get(job["num"])) for job in
                manifest["jobs"]]
    else:
        jobs = [(r.num, r.overrides, (d, r)) for d, r in records]
    jobs = sorted(jobs, key=lambda job: job[0])
    swept = Swept.of([overrides for _, overrides, _ in jobs])
    labels = column_labels(swept.keys)
    rows = [job_row(num, overrides, found, dict(zip(labels, swept.values(i).values(),
                                                    strict=True)), lake)
            for i, (num, overrides, found) in enumerate(jobs)]
    return pl.DataFrame(rows, schema=frame_schema(rows, labels), orient="row")


def job_row(num: int, overrides: list[str], found: tuple[Path, JobRecord] | None,
            swept_values: dict[str, Any], lake: Lake | None = None) -> dict[str, Any]:
    """The job's row; `swept_values`: its value of each swept key by column label."""
    row: dict[str, Any] = dict.fromkeys(FIXED)
    row.update(job=num, overrides=" ".join(overrides), status=FAILED, error=NOT_REPORTED)
    row.update(swept_values)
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
        row.update({k: v for k, v in _declared_values(row, lake).items() if k not in row})
    else:
        row["error"] = record.error or metrics.get("error")
    return row


def _environment_values(metrics: dict[str, Any]) -> dict[str, Any]:
    """The results of the job's one environment; a key the job's metrics lack (written by an
    older locomo) stays null."""
    environments = metrics.get("environments") or {}
    if len(environments) != 1:  # not a one-environment job: nothing to put in the columns
        return {}
    ((name, env),) = environments.items()
    values = {key: env.get(key) for key in FIXED if key not in JOB_KEYS}
    if env.get("reason") == NO_MOTION:
        values |= dict.fromkeys(MOTION_KEYS)
    return values | {"environment": name}


def _declared_values(row: dict[str, Any], lake: Lake | None) -> dict[str, Any]:
    """The key config of the job's first dataset in DECLARING_DATASETS (its stages' catalogue
    keys); {} without a lake."""
    if lake is None:
        return {}
    for column in DECLARING_DATASETS:
        if row.get(column):
            try:
                return key_config(lake.open(row[column]).card)
            except LakeError as error:
                raise LakeError(f"sweep job #{row['job']}: {column} {row[column]}: "
                                f"{error}") from None
    return {}


def column_labels(keys: Sequence[str]) -> list[str]:
    """The column label of each swept key (Swept.keys): its last part (`env.slope_deg` ->
    `slope_deg`); keys whose labels clash keep their whole key."""
    labels = [_label(key) for key in keys]
    return [key if labels.count(label) > 1 else label
            for key, label in zip(keys, labels, strict=True)]


def _label(key: str) -> str:
    try:
        return catalogue_key(key).label
    except LakeError:  # not a dotted path (e.g. a group with a package): the key itself
        return key


def frame_schema(rows: list[dict[str, Any]], swept: Sequence[str]) -> dict[str, pl.DataType]:
    """FRONT, then the config columns (swept first, in override order), then RESULTS."""
    config = [*swept, *(k for row in rows for k in row if k not in FIXED and k not in swept)]
    config = list(dict.fromkeys(config))
    return ({c.name: c.dtype for c in FRONT}
            | {key: _dtype([row.get(key) for row in rows]) for key in config}
            | {c.name: c.dtype for c in RESULTS})


def _dtype(values: list[Any]) -> pl.DataType:
    present = [v for v in values if v is not None]
    if present and all(isinstance(v, bool) for v in present):
        return pl.Boolean()
    if all(isinstance(v, int | float) and not isinstance(v, bool) for v in present):
        return pl.Float64()
    return pl.String()


def config_columns(frame: pl.DataFrame) -> list[str]:
    """The frame's config columns (swept and declared keys), in order."""
    return [name for name in frame.columns if name not in FIXED]


def summary_table(frame: pl.DataFrame) -> TableSchema:
    """The summary's declaration: the fixed columns, and a config column per key, its unit
    read from its name."""
    config = [Column(name, frame.schema[name], unit_of(name),
                     f"the job's config value {name} (swept, or a catalogue key of its stages)")
              for name in config_columns(frame)]
    return TableSchema(TABLE, DESCRIPTION, (*FRONT, *config, *RESULTS))


def unit_of(name: str) -> str | None:
    suffix = name.rsplit("_", 1)[-1]
    return suffix if "_" in name and suffix in UNIT_SUFFIXES else None


@dataclass(frozen=True)
class FrameSweep:
    """What the jobs of a summary frame vary (Swept's rule), from its `overrides` column
    parsed once: the swept config columns whose values differ across the frame's jobs, in
    the order of the overrides, and each job's overrides of the swept keys."""

    columns: list[str]
    overrides: list[str]

    @property
    def x_column(self) -> str:
        """The last swept column (Hydra varies it fastest: a plot's x axis), else `job`."""
        return self.columns[-1] if self.columns else "job"


def frame_sweep(frame: pl.DataFrame) -> FrameSweep:
    swept = Swept.of([overrides.split(" ") if overrides else []
                      for overrides in frame["overrides"]])
    columns = [label for label in column_labels(swept.keys)
               if label in frame.columns and frame[label].drop_nulls().n_unique() > 1]
    return FrameSweep(columns, [" ".join(swept.part(i)) for i in range(frame.height)])
