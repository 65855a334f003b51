"""Per-episode MCAP files: protobuf messages with the official Foxglove schemas.

The typed methods take a whole episode's arrays at once and write /joint_states,
/joint_commands, /stability, /tf and /scene (topics and schemas in mcap_schemas; wire encoding
in mcap_wire); `metadata` writes an MCAP metadata record. Messages are written in log-time
order when the file closes.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.metadata
import io
import logging
import os
import struct
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from types import TracebackType
from typing import IO, Any, TypeVar

import numpy as np
from google.protobuf import unknown_fields
from google.protobuf.message import DecodeError, Message
from mcap.opcode import Opcode
from mcap.records import MessageIndex
from mcap.writer import CompressionType, Writer

import locomo
from locomo.lake.errors import LakeError
from locomo.lake.files import check_name
from locomo.lake.ids import canonical_json
from locomo.lake.mcap_schemas import (
    FRAME_TRANSFORMS,
    JOINT_STATES,
    JOINT_STATES_TOPIC,
    SCENE_TOPIC,
    SCENE_UPDATE,
    STABILITY_SCHEMA_NAME,
    STABILITY_TOPIC,
    TF_TOPIC,
    check_value_names,
    message_class,
    official_schema,
    stability_schema,
)
from locomo.lake.mcap_wire import Layout, encode, length_prefix, timestamp_field

Method = TypeVar("Method", bound=Callable[..., None])
log = logging.getLogger(__name__)
METADATA_NAME = "locomo"


def _timed(method: Method) -> Method:
    """Add the call's duration to busy_s, so a stage can tell lake time from physics time."""

    @functools.wraps(method)
    def wrapper(self: McapEpisodeWriter, *args: Any, **kwargs: Any) -> None:
        started = time.perf_counter()
        try:
            method(self, *args, **kwargs)
        finally:
            self.busy_s += time.perf_counter() - started

    return wrapper  # type: ignore[return-value]


def dataset_metadata(dataset_id: str, stage: str, config: Any, robot: str,
                     env: str) -> dict[str, str]:
    """The metadata record of a dataset's episodes: who made them from what."""
    config_hash = hashlib.sha256(canonical_json(config).encode()).hexdigest()[:16]
    return {"dataset_id": dataset_id, "stage": stage, "robot": robot, "env": env,
            "config_hash": config_hash, "library": f"locomo/{locomo.__version__}"}


_JOINT_STATES_FIELDS = {f.name: f.number for f in JOINT_STATES.DESCRIPTOR.fields}
_JOINT_FIELDS = {f.name: f.number
                 for f in JOINT_STATES.DESCRIPTOR.fields_by_name["joints"].message_type.fields}
_TRANSFORMS_FIELD = FRAME_TRANSFORMS.DESCRIPTOR.fields_by_name["transforms"]
_TRANSFORM_FIELDS = {f.name: f.number for f in _TRANSFORMS_FIELD.message_type.fields}
_VECTOR_FIELDS = {f.name: f.number for f in
                  _TRANSFORMS_FIELD.message_type.fields_by_name["translation"].message_type.fields}
_QUATERNION_FIELDS = {f.name: f.number for f in
                      _TRANSFORMS_FIELD.message_type.fields_by_name["rotation"].message_type.fields}


class McapEpisodeWriter:
    """Writes one episode's MCAP file; use as a context manager so the file is finished.

    With path=None the file is built in memory (`data()` after closing): an episode function
    running in a worker process records its own MCAP and hands the bytes to
    `DatasetWriter.add_mcap_episode`, so encoding runs in parallel with the other episodes.
    """

    def __init__(
        self,
        path: Path | None = None,
        on_close: Callable[[McapEpisodeWriter], None] | None = None,
    ):
        self.path = path
        self._label = path.name if path is not None else "in-memory MCAP episode"
        self._on_close = on_close
        self._file: IO[bytes] = open(path, "wb") if path is not None else io.BytesIO()
        self._writer = Writer(self._file, compression=CompressionType.ZSTD)
        self._writer.start(profile="", library=f"locomo/{locomo.__version__}")
        self._schema_ids: dict[str, tuple[int, bytes]] = {}
        self._channels: dict[str, tuple[int, str]] = {}
        # (log time, order written, channel, data): sorted into log-time order on close
        self._pending: list[tuple[int, int, int, bytes]] = []
        self.closed = False
        self.busy_s = 0.0

    def __enter__(self) -> McapEpisodeWriter:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self.close()

    @_timed
    def metadata(self, values: Mapping[str, str], name: str = METADATA_NAME) -> None:
        """An MCAP metadata record (string keys and values), e.g. dataset_metadata(...)."""
        self._check_open()
        bad = [k for k, v in values.items() if not (isinstance(k, str) and isinstance(v, str))]
        if bad:
            raise LakeError(f"{self._label}: metadata {bad[0]!r} must map strings to strings")
        self._writer.add_metadata(name, dict(values))

    @_timed
    def joint_states(self, t_s: np.ndarray, names: Sequence[str], positions_rad: np.ndarray,
                     topic: str = JOINT_STATES_TOPIC) -> None:
        """foxglove.JointStates per tick: joint angles (n_ticks, n_joints), rad."""
        log_ns = self._log_times(t_s, topic)
        names = [str(name) for name in names]
        q = np.asarray(positions_rad, dtype=float)
        if q.shape != (len(log_ns), len(names)):
            raise LakeError(f"{self._label}: {topic} has positions of shape {q.shape} for "
                            f"{len(log_ns)} ticks and {len(names)} joints")

        body = Layout(len(log_ns))
        for j, name in enumerate(names):
            joint = Layout(len(log_ns)).string(_JOINT_FIELDS["name"], name).double(
                _JOINT_FIELDS["position"], q[:, j])
            body.message(_JOINT_STATES_FIELDS["joints"], joint)
        self._add(topic, "foxglove.JointStates", official_schema(JOINT_STATES), log_ns,
                  _stamped(encode(body), _JOINT_STATES_FIELDS["timestamp"], log_ns))

    @_timed
    def stability(self, t_s: np.ndarray, values: Mapping[str, np.ndarray]) -> None:
        """locomo.Stability per tick: named values (com_x_m, zmp_x_m, ...); NaN = undefined.
        Scalars (t_s and every value) write one message."""
        log_ns = self._log_times(t_s, STABILITY_TOPIC)
        names = tuple(values)
        for name in names:
            check_name("stability value", name)
        try:
            check_value_names(names)
        except ValueError as error:
            raise LakeError(f"{self._label}: {error}") from None
        columns = [np.asarray(values[name], dtype=float).reshape(-1) for name in names]
        if any(c.shape != (len(log_ns),) for c in columns):
            raise LakeError(f"{self._label}: every stability value needs {len(log_ns)} ticks")

        body = Layout(len(log_ns))
        for number, column in enumerate(columns, start=2):
            body.double(number, column)
        self._add(STABILITY_TOPIC, STABILITY_SCHEMA_NAME, stability_schema(names), log_ns,
                  _stamped(encode(body), 1, log_ns))

    @_timed
    def frame_transforms(self, t_s: np.ndarray, parents: Sequence[str], children: Sequence[str],
                         translations_m: np.ndarray, rotations_xyzw: np.ndarray) -> None:
        """foxglove.FrameTransforms per tick: frame k is `children[k]` in `parents[k]`, its
        origin (n_ticks, n_frames, 3) in m and orientation as a unit quaternion (..., 4)."""
        log_ns = self._log_times(t_s, TF_TOPIC)
        xyz, xyzw = np.asarray(translations_m, float), np.asarray(rotations_xyzw, float)
        shape = (len(log_ns), len(children))
        if len(parents) != len(children) or xyz.shape != (*shape, 3) or xyzw.shape != (*shape, 4):
            raise LakeError(f"{self._label}: {TF_TOPIC} needs translations {(*shape, 3)} and "
                            f"quaternions {(*shape, 4)} for {len(children)} frames, got "
                            f"{xyz.shape} and {xyzw.shape}")
        if not np.allclose(np.linalg.norm(xyzw, axis=-1), 1.0, atol=1e-6):
            raise LakeError(f"{self._label}: {TF_TOPIC} rotations must be unit quaternions")

        n = len(log_ns)
        frames = []  # per frame: its FrameTransform of every tick, without the timestamp
        for k, (parent, child) in enumerate(zip(parents, children, strict=True)):
            translation, rotation = Layout(n), Layout(n)
            for a, axis in enumerate("xyz"):
                translation.double(_VECTOR_FIELDS[axis], xyz[:, k, a])
            for a, part in enumerate("xyzw"):
                rotation.double(_QUATERNION_FIELDS[part], xyzw[:, k, a])
            frames.append(encode(Layout(n)
                                 .string(_TRANSFORM_FIELDS["parent_frame_id"], str(parent))
                                 .string(_TRANSFORM_FIELDS["child_frame_id"], str(child))
                                 .message(_TRANSFORM_FIELDS["translation"], translation)
                                 .message(_TRANSFORM_FIELDS["rotation"], rotation)))
        stamp_number, item = _TRANSFORM_FIELDS["timestamp"], _TRANSFORMS_FIELD.number
        # Every tick's transform of frame k has the same length (a fixed layout) before its
        # timestamp: each transform is length_prefix(item, its length) + frame[i] + stamp, the
        # prefix looked up by length instead of built per transform, the message joined once.
        sizes = [len(frame[0]) for frame in frames] if n else []
        messages = []
        for i, ns in enumerate(log_ns):
            stamp = timestamp_field(stamp_number, ns)
            parts = []
            for size, frame in zip(sizes, frames, strict=True):
                parts += (length_prefix(item, size + len(stamp)), frame[i], stamp)
            messages.append(b"".join(parts))
        self._add(TF_TOPIC, "foxglove.FrameTransforms", official_schema(FRAME_TRANSFORMS),
                  log_ns, messages)

    @_timed
    def scene_update(self, t_s: float, update: Message, topic: str = SCENE_TOPIC) -> None:
        """One foxglove.SceneUpdate (built with the official message classes)."""
        if not isinstance(update, SCENE_UPDATE):
            raise LakeError(f"{self._label}: {topic} takes a foxglove.SceneUpdate, got "
                            f"{type(update).__name__}")
        log_ns = self._log_times(np.array([t_s]), topic)
        self._add(topic, "foxglove.SceneUpdate", official_schema(SCENE_UPDATE), log_ns,
                  [update.SerializeToString()])

    def close(self) -> None:
        """Write the messages and the MCAP summary, and flush the file to disk."""
        if self.closed:
            return
        self._finish()
        if self._on_close is not None:
            self._on_close(self)

    @_timed
    def _finish(self) -> None:
        self.closed = True
        self._pending.sort(key=lambda item: (item[0], item[1]))
        add_messages(self._writer, self._pending)
        self._pending = []
        self._writer.finish()
        if self.path is not None:
            self._file.flush()
            os.fsync(self._file.fileno())
            self._file.close()

    def data(self) -> bytes:
        """The finished MCAP bytes of an in-memory episode."""
        if self.path is not None or not self.closed:
            raise LakeError("data() needs a closed in-memory episode (path=None)")
        assert isinstance(self._file, io.BytesIO)
        return self._file.getvalue()

    def _check_open(self) -> None:
        if self.closed:
            raise LakeError(f"{self._label}: MCAP episode already closed")

    def _log_times(self, t_s: np.ndarray, topic: str) -> list[int]:
        self._check_open()
        t = np.asarray(t_s, dtype=float).reshape(-1)
        bad = ~((t >= 0.0) & (t < 2**32))  # also catches NaN
        if bad.any():
            raise LakeError(f"{self._label}: {topic} timestamp {float(t[bad][0])!r} s must be "
                            "in [0, 2**32) s")
        return np.round(t * 1e9).astype(np.int64).tolist()

    def _add(self, topic: str, schema_name: str, schema_data: bytes, log_ns: list[int],
             messages: list[bytes]) -> None:
        if topic not in self._channels and messages:
            _check_protobuf(self._label, topic, schema_name, schema_data, messages[0])
        channel_id = self._channel(topic, schema_name, schema_data)
        self._queue(channel_id, log_ns, messages)

    def _queue(self, channel_id: int, log_ns: list[int], messages: list[bytes]) -> None:
        start = len(self._pending)
        self._pending += [(ns, start + i, channel_id, data)
                          for i, (ns, data) in enumerate(zip(log_ns, messages, strict=True))]

    def _channel(self, topic: str, schema_name: str, schema_data: bytes) -> int:
        schema_id = self._schema_id(schema_name, schema_data)
        known = self._channels.get(topic)
        if known is not None:
            if known[1] != schema_name:
                raise LakeError(
                    f"{self._label}: topic {topic} has schema {known[1]}, not {schema_name}"
                )
            return known[0]
        channel_id = self._writer.register_channel(topic, "protobuf", schema_id)
        self._channels[topic] = (channel_id, schema_name)
        return channel_id

    def _schema_id(self, schema_name: str, data: bytes) -> int:
        known = self._schema_ids.get(schema_name)
        if known is not None:
            if known[1] != data:
                raise LakeError(f"{self._label}: two different schemas named {schema_name}")
            return known[0]
        schema_id = self._writer.register_schema(schema_name, "protobuf", data)
        self._schema_ids[schema_name] = (schema_id, data)
        return schema_id


# The mcap versions whose Writer.add_message add_messages reproduces from the Writer's private
# state (tests/lake/test_mcap_bulk.py): another version may keep the state's names but change
# what add_message writes, so it takes add_message.
BULK_TESTED_MCAP_VERSIONS = frozenset({"1.6.0"})
_MCAP_VERSION = importlib.metadata.version("mcap")
_MESSAGE_HEADER = struct.Struct("<BQHIQQ")  # opcode, record length, channel, sequence, times
_MESSAGE_FIXED_BYTES = _MESSAGE_HEADER.size - 9  # the record's length counts what follows it


class _MessageIndex(MessageIndex):
    """A chunk's message index record, its (log time, offset) pairs packed at once: the
    library's MessageIndex.write, bit for bit, without two stream calls per message."""

    def write(self, stream: Any) -> None:
        stream.start_record(Opcode.MESSAGE_INDEX)
        stream.write2(self.channel_id)
        stream.write4(len(self.records) * 16)
        stream.write(struct.pack(f"<{2 * len(self.records)}Q",
                                 *(value for record in self.records for value in record)))
        stream.finish_record()


def add_messages(writer: Writer, pending: Sequence[tuple[int, int, int, bytes]]) -> None:
    """writer.add_message(channel, log time, data, publish time = log time, sequence) for each
    (log time ns, _, channel, data) of `pending` in order, sequences from 1: the same file bit
    for bit (tests/lake/test_mcap_bulk.py). The library's add_message builds a Message object
    and makes seven stream calls per message, for ~1200 messages of a 3 s HOAP-1 episode:
    this alone took an episode's recording to 0.77 of its CPU time (benchmarks/mcap_ab.py,
    docs/benchmarks.md "Session 13"). Here each
    message is one struct.pack and one write into the writer's chunk, with the bookkeeping
    add_message does (statistics, the chunk's message index and time range, a chunk finished
    once it outgrows the chunk size). That bookkeeping is the mcap Writer's own private state:
    an mcap version not in BULK_TESTED_MCAP_VERSIONS, or a Writer without that state (one
    writing no chunks), takes its add_message, message by message."""
    chunk = getattr(writer, "_Writer__chunk_builder", None)
    stats = getattr(writer, "_Writer__statistics", None)
    chunk_size = getattr(writer, "_Writer__chunk_size", None)
    finalize = getattr(writer, "_Writer__finalize_chunk", None)
    if _MCAP_VERSION not in BULK_TESTED_MCAP_VERSIONS or chunk is None or stats is None \
            or chunk_size is None or finalize is None \
            or not hasattr(getattr(chunk, "record_writer", None), "_buffer"):
        _warn_message_by_message()
        for sequence, (log_time, _, channel_id, data) in enumerate(pending, start=1):
            writer.add_message(channel_id, log_time, data, log_time, sequence=sequence)
        return
    pack, opcode, counts = _MESSAGE_HEADER.pack, Opcode.MESSAGE, stats.channel_message_counts
    for sequence, (log_time, _, channel_id, data) in enumerate(pending, start=1):
        stats.message_start_time = log_time if stats.message_count == 0 \
            else min(log_time, stats.message_start_time)
        stats.message_end_time = max(log_time, stats.message_end_time)
        counts[channel_id] += 1
        stats.message_count += 1
        chunk.message_start_time = log_time if chunk.num_messages == 0 \
            else min(chunk.message_start_time, log_time)
        chunk.message_end_time = max(chunk.message_end_time, log_time)
        buffer = chunk.record_writer._buffer  # a new one after every finished chunk
        offset = buffer.tell()
        index = chunk.message_indices.get(channel_id)
        if index is None:
            index = chunk.message_indices[channel_id] = _MessageIndex(channel_id, [])
        index.records.append((log_time, offset))
        chunk.num_messages += 1
        buffer.write(pack(opcode, _MESSAGE_FIXED_BYTES + len(data), channel_id, sequence,
                          log_time, log_time))
        buffer.write(data)
        if buffer.tell() > chunk_size:
            finalize()


@functools.cache
def _warn_message_by_message() -> None:
    """Once per process: the bulk path's saving is lost (docs/benchmarks.md "Session 13")."""
    log.warning("MCAP messages written one add_message at a time (mcap %s; the bulk path is "
                "tested with %s)", _MCAP_VERSION, ", ".join(sorted(BULK_TESTED_MCAP_VERSIONS)))


def _stamped(bodies: list[bytes], number: int, log_ns: list[int]) -> list[bytes]:
    """Each message's fixed part followed by its timestamp field (see mcap_wire)."""
    return [body + timestamp_field(number, ns) for body, ns in zip(bodies, log_ns, strict=True)]


def _check_protobuf(label: str, topic: str, schema_name: str, schema_data: bytes,
                    data: bytes) -> None:
    """Decode a message with the class a reader builds from the registered schema: it must
    parse, with no field the schema does not know."""
    try:
        decoded = message_class(schema_name, schema_data).FromString(data)
    except DecodeError as error:
        raise LakeError(f"{label}: message on {topic} does not decode as {schema_name}: "
                        f"{error}") from None
    if len(unknown_fields.UnknownFieldSet(decoded)):
        raise LakeError(f"{label}: message on {topic} has fields {schema_name} lacks")
