"""Lake: where datasets live; builds them safely, reuses verified ones, finds and scans them."""

from __future__ import annotations

import errno
import logging
import os
import time
import uuid
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import polars as pl

from locomo.lake.card import card_problems, file_checksums, key_config, make_card, read_card
from locomo.lake.dataset import Dataset
from locomo.lake.errors import LakeError
from locomo.lake.files import (
    folder_size,
    fsync_dir,
    remove_tree,
    write_bytes_durably,
)
from locomo.lake.ids import (
    ID_LENGTH,
    canonical_config,
    check_id,
    check_inputs,
    check_schema_version,
    check_stage,
    dataset_id,
    key_config_values,
)
from locomo.lake.locks import locked, remove_if_unlocked
from locomo.lake.writer import CARD_FILE, TIMING_FILE, DatasetWriter, stable_json

DEFAULT_ROOT = "data/lake"
ROOT_ENV = "LOCOMO_LAKE"
TMP_DIR, QUARANTINE_DIR, LOCKS_DIR = ".tmp", ".quarantine", ".locks"

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Materialized:
    """The outcome of `Lake.materialize`.

    lake_s is the time spent in lake code (lock wait, verification, writes, hashing, fsync),
    i.e. the wall time not spent in the stage's own computation.
    """

    dataset: Dataset
    reused: bool
    wall_s: float
    verified_determinism: bool | None
    lake_s: float = 0.0
    # What the stage's build measured of its own work (locomo.stages.base.StageContext.stats)
    stats: dict[str, Any] = field(default_factory=dict)

    def metrics(self) -> dict[str, Any]:
        """The per-stage entry a run writes into metrics.json."""
        return {
            "stage": self.dataset.stage,
            "dataset_id": self.dataset.id,
            "reused": self.reused,
            "verified_determinism": self.verified_determinism,
            "wall_s": round(self.wall_s, 6),
            "lake_s": round(self.lake_s, 6),
        }


@dataclass(frozen=True)
class _Listing:
    """The stage's catalogue keys and their values in the config (the card's key_config)."""

    keys: tuple[str, ...]
    values: dict[str, Any]


@dataclass(frozen=True)
class _Built:
    folder: Path
    card: dict[str, Any]
    build_s: float
    lake_s_in_build: float


class Lake:
    """A lake rooted at `root` (default: $LOCOMO_LAKE, else data/lake under the cwd)."""

    def __init__(self, root: str | Path | None = None):
        raw = root if root is not None else (os.environ.get(ROOT_ENV) or DEFAULT_ROOT)
        self.root = Path(raw).expanduser().absolute()
        check_root(self.root)

    def __repr__(self) -> str:
        return f"Lake({str(self.root)!r})"

    # -- building -------------------------------------------------------------------------

    def materialize(
        self,
        stage: str,
        schema_version: int,
        config: Any,
        inputs: Mapping[str, str],
        build: Callable[[DatasetWriter], None],
        reuse: bool = True,
        catalogue_keys: Sequence[str] = (),
    ) -> Materialized:
        """Return the dataset for (stage, config, inputs, schema), building it only if needed.

        With reuse=False an existing dataset is rebuilt and the new checksums must equal the
        old ones (a determinism check); on a mismatch the old dataset stays and LakeError says so.
        `catalogue_keys` (config paths, see locomo.lake.ids.catalogue_key) are the values the
        card's `key_config` records for `ls` and `scan`; they are not part of the id.
        """
        started = time.perf_counter()
        check_stage(stage)
        check_schema_version(schema_version)
        config = canonical_config(config)
        inputs = check_inputs(inputs)
        listing = _Listing(tuple(catalogue_keys), key_config_values(config, catalogue_keys))
        for role, input_id in inputs.items():
            if self._folder_of(input_id) is None:
                raise LakeError(f"input {role!r}: dataset {input_id} is not in lake {self.root}")
        ds_id = dataset_id(stage, schema_version, config, inputs)
        with locked(self._lock_path(ds_id)):
            self._remove_stale_builds(ds_id)
            existing = self._verified_or_quarantined(self.root / stage / ds_id)
            if existing is not None and reuse:
                wall = time.perf_counter() - started
                return Materialized(existing, True, wall, None, lake_s=wall)
            built = self._build(stage, schema_version, config, inputs, ds_id, build, listing)
            if existing is not None:
                self._check_determinism(existing, built)
                dataset, verified = existing, True
            else:
                dataset, verified = self._publish(built, self.root / stage / ds_id), None
        wall = time.perf_counter() - started
        lake_s = wall - built.build_s + built.lake_s_in_build
        return Materialized(dataset, False, wall, verified, lake_s=lake_s)

    def _build(
        self,
        stage: str,
        schema_version: int,
        config: Any,
        inputs: dict[str, str],
        ds_id: str,
        build: Callable[[DatasetWriter], None],
        listing: _Listing,
    ) -> _Built:
        folder = self.root / TMP_DIR / f"{ds_id}-{os.getpid()}-{uuid.uuid4().hex[:8]}"
        folder.mkdir(parents=True)
        try:
            writer = DatasetWriter(folder, stage, ds_id, config)
            build_started = time.perf_counter()
            build(writer)
            build_s = time.perf_counter() - build_started
            # The writer's time inside build is lake time hidden in build_s; what follows
            # (finish, hashing, card) is counted outside build_s already.
            lake_s_in_build = writer.lake_s
            rows = writer.finish()
            card = make_card(
                dataset_id=ds_id,
                stage=stage,
                schema_version=schema_version,
                config=config,
                inputs=inputs,
                rows=rows,
                files=file_checksums(folder),
                wall_s=time.perf_counter() - build_started,
                features=writer.features(),
                table_descriptions=writer.table_descriptions(),
                catalogue_keys=listing.keys,
                key_config=listing.values,
            )
            write_bytes_durably(folder / CARD_FILE, stable_json(card, CARD_FILE))
            fsync_dir(folder)
        except BaseException:
            remove_tree(folder)
            raise
        return _Built(folder, card, build_s, lake_s_in_build)

    def _publish(self, built: _Built, final: Path) -> Dataset:
        final.parent.mkdir(parents=True, exist_ok=True)
        try:
            os.rename(built.folder, final)
        except OSError as error:
            remove_tree(built.folder)
            if error.errno in (errno.EEXIST, errno.ENOTEMPTY):
                raise LakeError(f"{final} appeared while locked; refusing to overwrite") from None
            raise
        fsync_dir(final.parent)
        fsync_dir(built.folder.parent)
        return Dataset(final, built.card)

    def _check_determinism(self, existing: Dataset, built: _Built) -> None:
        try:
            old, new = (_reproducible(existing.card["files"]), _reproducible(built.card["files"]))
            if old != new:
                changed = sorted(
                    rel for rel in set(old) | set(new) if old.get(rel) != new.get(rel)
                )
                raise LakeError(
                    f"determinism check failed for {existing.stage}/{existing.id}: "
                    f"recomputed files differ ({', '.join(changed)}); old dataset kept at "
                    f"{existing.path}"
                )
        finally:
            remove_tree(built.folder)

    def _remove_stale_builds(self, ds_id: str) -> None:
        """Builds of this id left by killed runs; only the lock holder builds, so all are stale."""
        tmp = self.root / TMP_DIR
        if tmp.is_dir():
            for leftover in tmp.glob(f"{ds_id}-*"):
                log.info("removing leftover build %s", leftover)
                remove_tree(leftover)

    def _verified_or_quarantined(self, folder: Path) -> Dataset | None:
        if not folder.exists():
            return None
        problems = card_problems(folder)
        if problems:
            moved = self._quarantine(folder, problems)
            log.warning("dataset %s is corrupt (%s); moved to %s", folder, problems[0], moved)
            return None
        return Dataset(folder)

    def _quarantine(self, folder: Path, problems: list[str]) -> Path:
        stamp = datetime.now(UTC).strftime("%Y%m%dT%H%M%SZ")
        target = self.root / QUARANTINE_DIR / f"{folder.name}-{stamp}-{uuid.uuid4().hex[:6]}"
        target.parent.mkdir(parents=True, exist_ok=True)
        os.rename(folder, target)
        note = {"from": str(folder), "problems": problems, "quarantined": stamp}
        write_bytes_durably(target / "quarantine.json", stable_json(note, "quarantine.json"))
        fsync_dir(folder.parent)
        return target

    def _lock_path(self, ds_id: str) -> Path:
        return self.root / LOCKS_DIR / f"{ds_id}.lock"

    # -- reading --------------------------------------------------------------------------

    def resolve(self, id_or_prefix: str) -> str:
        """The full id of the one dataset whose id starts with `id_or_prefix`."""
        prefix = check_id(id_or_prefix, prefix_ok=True)
        matches = sorted({folder.name for folder in self._dataset_folders(prefix)})
        if not matches:
            raise LakeError(f"no dataset with id {prefix} in lake {self.root}")
        if len(matches) > 1:
            raise LakeError(f"id prefix {prefix} is ambiguous: {', '.join(matches[:5])}")
        return matches[0]

    def open(self, id: str, verify: bool = False) -> Dataset:
        """The dataset with this id (or unique id prefix); verify=True re-hashes its files."""
        folder = self._folder_of(self.resolve(id))
        assert folder is not None
        if verify:
            with locked(self._lock_path(folder.name)):
                dataset = self._verified_or_quarantined(folder)
            if dataset is None:
                raise LakeError(f"dataset {folder.name} was corrupt and has been quarantined")
            return dataset
        return Dataset(folder)

    def find(self, stage: str | None = None, id_prefix: str | None = None) -> list[Dataset]:
        """Datasets with a readable card (of one stage / id prefix if given), oldest first."""
        if stage is not None:
            check_stage(stage)
        prefix = "" if id_prefix is None else check_id(id_prefix, prefix_ok=True)
        found = []
        for folder in self._dataset_folders(prefix, stage):
            try:
                found.append(Dataset(folder))
            except LakeError as error:
                log.warning("skipping %s: %s (run `python -m locomo.lake verify`)", folder, error)
        return sorted(found, key=lambda ds: (str(ds.card.get("created", "")), ds.id))

    def scan(self, stage: str, table: str) -> pl.LazyFrame:
        """One LazyFrame over `table` in every dataset of `stage`, with dataset_id and key config.

        Columns added in front: dataset_id, then every label of the datasets' `key_config` (the
        values of the stage's catalogue keys; null where a dataset's card lacks one). Files are
        not re-hashed here; run `verify`.
        """
        datasets = [ds for ds in self.find(stage) if _has_table(ds, table)]
        if not datasets:
            raise LakeError(f"no {stage!r} dataset with table {table!r} in lake {self.root}")
        labels = list(dict.fromkeys(key for ds in datasets for key in key_config(ds.card)))
        frames = [_scan_one(ds, table, labels) for ds in datasets]
        return pl.concat(frames, how="diagonal_relaxed")

    def lineage(self, id: str) -> dict[str, Any]:
        """The dataset and its inputs, recursively: {id, stage, created, inputs: {role: {...}}}."""
        return self._lineage_node(self.resolve(id), frozenset())

    def _lineage_node(self, ds_id: str, above: frozenset[str]) -> dict[str, Any]:
        folder = self._folder_of(ds_id)
        if folder is None:
            return {"id": ds_id, "missing": True, "inputs": {}}
        if ds_id in above:  # only possible if a card was edited: ids hash their inputs
            return {"id": ds_id, "stage": folder.parent.name, "missing": False, "cycle": True,
                    "inputs": {}}
        try:
            card = read_card(folder)
        except LakeError:
            return {"id": ds_id, "stage": folder.parent.name, "missing": True, "inputs": {}}
        inputs = {
            role: self._lineage_node(input_id, above | {ds_id})
            for role, input_id in sorted(card["inputs"].items())
        }
        return {"id": ds_id, "stage": card["stage"], "created": card.get("created"),
                "missing": False, "inputs": inputs}

    # -- maintenance ----------------------------------------------------------------------

    def verify(self, id: str | None = None) -> list[str]:
        """Re-hash datasets against their cards; corrupt ones are quarantined. Returns problems.

        Entries of a stage folder that cannot be datasets (bad names, plain files) are reported
        but left where they are: the lake never reads them, and they may not be the lake's.
        """
        if id is not None:
            folders = [self._folder_of(self.resolve(id))]
            problems = []
        else:
            folders = list(self._dataset_folders(""))
            problems = [f"{entry}: not a dataset (ignored)" for entry in self._stray_entries()]
        for folder in folders:
            assert folder is not None
            with locked(self._lock_path(folder.name)):
                found = card_problems(folder) if folder.exists() else []
                if found:
                    moved = self._quarantine(folder, found)
                    where = f"{folder.parent.name}/{folder.name}"
                    problems += [f"{where}: {problem} (moved to {moved})" for problem in found]
        return problems

    def gc(self, dry_run: bool = False) -> list[tuple[Path, int]]:
        """Remove abandoned builds, quarantined data and unused locks; returns (path, bytes)."""
        removed = []
        for entry in _children(self.root / TMP_DIR):
            size = _size(entry)
            if self._remove_abandoned_build(entry, dry_run):
                removed.append((entry, size))
        for entry in _children(self.root / QUARANTINE_DIR):
            removed.append((entry, _size(entry)))
            if not dry_run:
                _remove(entry)
        if not dry_run:
            for lock in _children(self.root / LOCKS_DIR):
                if lock.suffix == ".lock" and remove_if_unlocked(lock):
                    removed.append((lock, 0))
        return removed

    def _remove_abandoned_build(self, entry: Path, dry_run: bool) -> bool:
        """A build folder is abandoned unless someone holds its id's lock right now."""
        ds_id = entry.name.split("-")[0]
        if len(ds_id) != ID_LENGTH or not _is_hex(ds_id):
            if not dry_run:
                _remove(entry)
            return True
        with locked(self._lock_path(ds_id), blocking=False) as acquired:
            if acquired and not dry_run:
                _remove(entry)
            return acquired

    def _folder_of(self, ds_id: str) -> Path | None:
        return next(iter(self._dataset_folders(check_id(ds_id))), None)

    def _dataset_folders(self, prefix: str, stage: str | None = None) -> Iterator[Path]:
        stages = [self.root / stage] if stage is not None else self._stage_folders()
        for stage_folder in stages:
            for folder in _children(stage_folder):
                if folder.name.startswith(prefix) and _is_dataset_folder(folder):
                    yield folder

    def _stage_folders(self) -> list[Path]:
        return [p for p in _children(self.root) if p.is_dir() and not p.name.startswith(".")]

    def _stray_entries(self) -> list[Path]:
        """Things in stage folders that cannot be datasets (bad names, plain files)."""
        return [
            entry
            for stage_folder in self._stage_folders()
            for entry in _children(stage_folder)
            if not _is_dataset_folder(entry)
        ]


def check_root(root: Path, write_probe: bool = False) -> None:
    """Raise LakeError unless `root` is a writable folder or a path where one can be made.

    With `write_probe` (a run, before it writes) the folder is made and a probe file written
    and removed: os.access says yes to root for folders root cannot write either (/proc, a
    read-only mount). Without it (opening a lake to read) nothing on disk is touched.
    """
    allowed = "allowed: a writable directory, or a path where one can be created"
    if root.exists() and not root.is_dir():
        raise LakeError(f"lake root {root} exists and is not a directory; {allowed}")
    if not write_probe:
        existing = root
        while not existing.exists():
            existing = existing.parent
        if not existing.is_dir() or not os.access(existing, os.W_OK | os.X_OK):
            raise LakeError(f"lake root {root} is not writable (checked {existing}); {allowed}")
        return
    try:
        root.mkdir(parents=True, exist_ok=True)
        _write_probe(root)
    except OSError as error:
        verb = "is not writable" if root.is_dir() else "cannot be created"
        raise LakeError(f"lake root {root} {verb} ({error.strerror}); {allowed}") from None


def _write_probe(folder: Path) -> None:
    """Write a file in `folder` and remove it (OSError if it cannot be written)."""
    if hasattr(os, "O_TMPFILE"):
        try:
            # An unnamed file leaves the folder as it was: no entry, not even a new mtime.
            os.close(os.open(folder, os.O_TMPFILE | os.O_WRONLY, 0o600))
            return
        except OSError as error:
            if error.errno != errno.EOPNOTSUPP:
                raise
    probe = folder / f".probe-{uuid.uuid4().hex}"
    os.close(os.open(probe, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o600))
    probe.unlink()


def _children(folder: Path) -> list[Path]:
    try:
        return sorted(folder.iterdir())
    except (FileNotFoundError, NotADirectoryError):
        return []


def _is_hex(text: str) -> bool:
    return all(c in "0123456789abcdef" for c in text)


def _is_dataset_folder(path: Path) -> bool:
    return len(path.name) == ID_LENGTH and _is_hex(path.name) and path.is_dir()


def _remove(path: Path) -> None:
    if path.is_dir():
        remove_tree(path)
    else:
        path.unlink(missing_ok=True)


def _scan_one(ds: Dataset, table: str, labels: list[str]) -> pl.LazyFrame:
    frame = ds.lazy(table)
    names = frame.collect_schema().names()
    values = key_config(ds.card)
    added = [pl.lit(ds.id, pl.String()).alias("dataset_id")] + [
        _key_column(values.get(label)).alias(label) for label in labels
    ]
    added = [column for column in added if column.meta.output_name() not in names]
    return frame.select(*added, *names)


def _key_column(value: Any) -> pl.Expr:
    """A key config value as a literal column: numbers as Float64 (a card may hold 120 or
    120.0), text as String; a list stays a list."""
    if isinstance(value, int | float) and not isinstance(value, bool):
        return pl.lit(float(value), pl.Float64())
    if isinstance(value, str):
        return pl.lit(value, pl.String())
    if isinstance(value, list):
        return pl.lit(pl.Series([value]))
    return pl.lit(value)


def _has_table(ds: Dataset, table: str) -> bool:
    return f"{table}.parquet" in ds.card["files"]


def _size(path: Path) -> int:
    return folder_size(path) if path.is_dir() else path.stat().st_size


def _reproducible(files: dict[str, Any]) -> dict[str, Any]:
    """The files a determinism check compares: all but measured timings (`timing.json`), which
    differ from run to run by nature; verify still checks them against the card."""
    return {rel: f for rel, f in files.items() if rel != TIMING_FILE}
