"""DatasetWriter: what a stage's build function uses to put files into its (temporary) dataset."""

from __future__ import annotations

import json
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import polars as pl

from locomo.lake.errors import LakeError
from locomo.lake.files import check_name, fsync_dir, fsync_file, write_bytes_durably
from locomo.lake.mcap_episode import McapEpisodeWriter

CARD_FILE = "dataset.json"
INFO_FILE = "info.json"
EPISODES_DIR = "episodes"
ROW_GROUP_ROWS = 131_072
# Measured timings (e.g. per-search wall time): kept and verified, but left out of the
# determinism check of lake.reuse=false, since no two runs take the same time.
TIMING_FILE = "timing.json"
_RESERVED_JSON = {"dataset", "info"}
MCAP_MAGIC = b"\x89MCAP0\r\n"


def stable_json(obj: Any, where: str) -> bytes:
    """Sorted keys, repr floats, no NaN: the same object always gives the same bytes."""
    try:
        text = json.dumps(obj, sort_keys=True, indent=2, allow_nan=False, default=_plain)
    except (TypeError, ValueError) as error:
        raise LakeError(f"{where}: not JSON-able: {error}") from None
    return (text + "\n").encode()


def _plain(value: Any) -> Any:
    if hasattr(value, "tolist"):  # numpy arrays and scalars
        return value.tolist()
    raise TypeError(f"{type(value).__name__} {value!r} is not JSON-able")


class DatasetWriter:
    """Collects one dataset's files in its build folder; the lake makes it visible afterwards."""

    def __init__(self, folder: Path, stage: str, dataset_id: str, config: Any):
        self.path = folder
        self.stage = stage
        self.id = dataset_id
        self.config = config
        self.rows: dict[str, int] = {}
        self.lake_s = 0.0
        self._schemas: dict[str, pl.Schema] = {}
        self._json_names: set[str] = set()
        self._episode_names: set[str] = set()
        self._open_episodes: dict[str, McapEpisodeWriter] = {}
        self._features: dict[str, dict[str, dict[str, Any]]] | None = None

    def write_table(self, name: str, df: pl.DataFrame) -> None:
        """Write `<name>.parquet` (zstd) and flush it to disk."""
        started = time.perf_counter()
        check_name("table", name)
        if not isinstance(df, pl.DataFrame):
            raise LakeError(f"table {name!r}: expected a polars DataFrame, got {type(df).__name__}")
        if name in self.rows:
            raise LakeError(f"table {name!r} written twice in dataset {self.id}")
        path = self.path / f"{name}.parquet"
        # One chunk and a fixed row-group size: the file's bytes then depend only on the data,
        # not on how the frame happened to be chunked in memory (reuse=false compares bytes).
        df.rechunk().write_parquet(path, compression="zstd", compression_level=3,
                                   statistics=True, row_group_size=ROW_GROUP_ROWS)
        fsync_file(path)
        self.rows[name] = df.height
        self._schemas[name] = df.schema
        self.lake_s += time.perf_counter() - started

    def write_json(self, name: str, obj: Any) -> None:
        """Write `<name>.json` with sorted keys and stable floats."""
        started = time.perf_counter()
        check_name("json", name)
        if name in _RESERVED_JSON or name in self._json_names:
            raise LakeError(f"json {name!r} is reserved or already written in dataset {self.id}")
        write_bytes_durably(self.path / f"{name}.json", stable_json(obj, f"json {name!r}"))
        self._json_names.add(name)
        self.lake_s += time.perf_counter() - started

    def mcap_episode(self, name: str) -> McapEpisodeWriter:
        """Open `episodes/<name>.mcap`; close it (or leave its `with` block) before build ends."""
        check_name("episode", name)
        if name in self._episode_names:
            raise LakeError(f"episode {name!r} written twice in dataset {self.id}")
        folder = self.path / EPISODES_DIR
        folder.mkdir(exist_ok=True)
        episode = McapEpisodeWriter(folder / f"{name}.mcap", on_close=self._episode_closed)
        self._episode_names.add(name)
        self._open_episodes[name] = episode
        return episode

    def add_mcap_episode(self, name: str, data: bytes) -> None:
        """Store `episodes/<name>.mcap` from the bytes of a finished in-memory McapEpisodeWriter."""
        started = time.perf_counter()
        check_name("episode", name)
        if name in self._episode_names:
            raise LakeError(f"episode {name!r} written twice in dataset {self.id}")
        if not (isinstance(data, bytes) and data[:8] == MCAP_MAGIC and data[-8:] == MCAP_MAGIC):
            raise LakeError(f"episode {name!r}: not a complete MCAP file (was it closed?)")
        folder = self.path / EPISODES_DIR
        folder.mkdir(exist_ok=True)
        write_bytes_durably(folder / f"{name}.mcap", data)
        self._episode_names.add(name)
        self.lake_s += time.perf_counter() - started

    def set_info(self, features: Mapping[str, Mapping[str, Mapping[str, Any]]]) -> None:
        """Describe tables for info.json: {table: {column: {unit, description, [dtype, shape]}}}.

        Every column of a described table must be described; dtype is filled in from the data.
        """
        self._features = _check_features(features)

    def finish(self) -> dict[str, int]:
        """Check the dataset is complete, write info.json, flush folders; return row counts."""
        started = time.perf_counter()
        if self._open_episodes:
            names = ", ".join(sorted(self._open_episodes))
            raise LakeError(f"dataset {self.id}: MCAP episodes not closed: {names}")
        if self._features is not None:
            info = {"features": self._complete_features(), "rows": dict(sorted(self.rows.items()))}
            write_bytes_durably(self.path / INFO_FILE, stable_json(info, INFO_FILE))
        if self._episode_names:
            fsync_dir(self.path / EPISODES_DIR)
        fsync_dir(self.path)
        self.lake_s += time.perf_counter() - started
        return dict(sorted(self.rows.items()))

    def _episode_closed(self, episode: McapEpisodeWriter) -> None:
        self._open_episodes.pop(episode.path.stem, None)
        self.lake_s += episode.busy_s

    def _complete_features(self) -> dict[str, dict[str, dict[str, Any]]]:
        assert self._features is not None
        complete: dict[str, dict[str, dict[str, Any]]] = {}
        for table, columns in self._features.items():
            schema = self._schemas.get(table)
            if schema is None:
                raise LakeError(f"info describes table {table!r}, which was not written")
            _check_columns_match(table, columns, schema)
            complete[table] = {
                column: {**spec, "dtype": str(schema[column])} for column, spec in columns.items()
            }
        return complete


def _check_features(features: Any) -> dict[str, dict[str, dict[str, Any]]]:
    if not isinstance(features, Mapping):
        raise LakeError("set_info: features must map table -> column -> spec")
    checked: dict[str, dict[str, dict[str, Any]]] = {}
    for table, columns in features.items():
        if not isinstance(columns, Mapping):
            raise LakeError(f"set_info: table {table!r} must map column -> spec")
        checked[table] = {str(col): _check_spec(table, col, spec) for col, spec in columns.items()}
    return checked


def _check_spec(table: str, column: str, spec: Any) -> dict[str, Any]:
    where = f"set_info: {table}.{column}"
    if not isinstance(spec, Mapping):
        raise LakeError(f"{where}: spec must be a mapping with unit and description")
    if "unit" not in spec or not (spec["unit"] is None or isinstance(spec["unit"], str)):
        raise LakeError(f"{where}: needs 'unit' (a string, or null for unitless values)")
    if not isinstance(spec.get("description"), str) or not spec["description"]:
        raise LakeError(f"{where}: needs a non-empty 'description'")
    shape = spec.get("shape")
    if shape is not None and not (
        isinstance(shape, list | tuple) and all(isinstance(n, int) for n in shape)
    ):
        raise LakeError(f"{where}: 'shape' must be a list of ints")
    unknown = set(spec) - {"unit", "description", "dtype", "shape"}
    if unknown:
        raise LakeError(f"{where}: unknown spec keys {sorted(unknown)}")
    return dict(spec) if shape is None else {**spec, "shape": list(shape)}


def _check_columns_match(table: str, columns: dict[str, dict[str, Any]], schema: pl.Schema) -> None:
    missing = [name for name in schema if name not in columns]
    extra = [name for name in columns if name not in schema]
    if missing or extra:
        raise LakeError(
            f"info for table {table!r}: undescribed columns {missing}, unknown columns {extra}"
        )
    for name, spec in columns.items():
        given = spec.get("dtype")
        if given is not None and str(given).lower() != str(schema[name]).lower():
            raise LakeError(
                f"info for table {table!r}: column {name!r} is {schema[name]}, info says {given}"
            )
