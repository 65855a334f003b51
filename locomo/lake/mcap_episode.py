"""Per-episode MCAP files: JSON messages with jsonschema schemas that Foxglove can display.

The typed helpers write /joint_states, /stability and /tf (schemas in mcap_schemas); `log`
writes any other topic with a schema of the caller's.
"""

from __future__ import annotations

import functools
import io
import json
import os
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from types import TracebackType
from typing import IO, Any, TypeVar

import jsonschema
from mcap.writer import CompressionType, Writer

import locomo
from locomo.lake.errors import LakeError
from locomo.lake.files import check_name
from locomo.lake.mcap_schemas import (
    FRAME_TRANSFORMS_SCHEMA,
    JOINT_STATE_SCHEMA,
    JOINT_STATES_TOPIC,
    STABILITY_SCHEMA,
    STABILITY_TOPIC,
    TF_TOPIC,
)

Transform = tuple[str, str, Sequence[float], Sequence[float]]
Method = TypeVar("Method", bound=Callable[..., None])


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


def time_fields(t_s: float) -> tuple[int, dict[str, int]]:
    """Log time in ns and the {sec, nsec} message timestamp for a simulation time in s."""
    if not (t_s >= 0.0 and t_s < 2**32):  # also rejects NaN
        raise LakeError(f"MCAP timestamp {t_s!r} s must be in [0, 2**32) s")
    ns = round(t_s * 1e9)
    return ns, {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}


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
        self._schema_ids: dict[str, tuple[int, str]] = {}
        self._channels: dict[str, tuple[int, str]] = {}
        self._sequence = 0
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
    def log(
        self,
        topic: str,
        schema_name: str,
        schema: Mapping[str, Any],
        t_s: float,
        message: Mapping[str, Any],
    ) -> None:
        """Write one JSON message; the first message on a topic is checked against its schema."""
        self._log(topic, schema_name, schema, t_s, message)

    def _log(
        self,
        topic: str,
        schema_name: str,
        schema: Mapping[str, Any],
        t_s: float,
        message: Mapping[str, Any],
    ) -> None:
        if self.closed:
            raise LakeError(f"{self._label}: MCAP episode already closed")
        channel_id = self._channel(topic, schema_name, schema, message)
        log_time, _ = time_fields(t_s)
        try:
            data = json.dumps(message, separators=(",", ":"), allow_nan=False).encode()
        except (TypeError, ValueError) as error:
            raise LakeError(f"{self._label}: message on {topic} is not JSON: {error}") from None
        self._sequence += 1
        self._writer.add_message(channel_id, log_time, data, log_time, sequence=self._sequence)

    @_timed
    def joint_state(
        self,
        t_s: float,
        names: Sequence[str],
        positions_rad: Sequence[float],
        velocities: Sequence[float] | None = None,
        efforts: Sequence[float] | None = None,
    ) -> None:
        """Joint angles (rad), velocities (rad/s) and torques (N·m) at time t_s."""
        names = [str(name) for name in names]
        columns = {"position": positions_rad, "velocity": velocities, "effort": efforts}
        message: dict[str, Any] = {"timestamp": time_fields(t_s)[1], "name": names}
        for field, values in columns.items():
            message[field] = [] if values is None else [float(v) for v in values]
            if values is not None and len(message[field]) != len(names):
                raise LakeError(
                    f"{self._label}: joint_state {field} has {len(message[field])} values "
                    f"for {len(names)} joints"
                )
        self._log(JOINT_STATES_TOPIC, "locomo.JointState", JOINT_STATE_SCHEMA, t_s, message)

    @_timed
    def stability(self, t_s: float, values: Mapping[str, float | None]) -> None:
        """Named stability values, e.g. com_x_m, zmp_x_m, body_gradient_rad; None = undefined."""
        message: dict[str, Any] = {"timestamp": time_fields(t_s)[1]}
        for name, value in values.items():
            check_name("stability value", name)
            if name == "timestamp":
                raise LakeError(f"{self._label}: 'timestamp' is not a stability value name")
            message[name] = None if value is None else float(value)
        self._log(STABILITY_TOPIC, "locomo.Stability", STABILITY_SCHEMA, t_s, message)

    @_timed
    def frame_transforms(self, t_s: float, transforms: Iterable[Transform]) -> None:
        """Link poses: (parent frame, child frame, translation xyz in m, quaternion xyzw)."""
        _, stamp = time_fields(t_s)
        items = [self._transform(stamp, *transform) for transform in transforms]
        self._log(TF_TOPIC, "foxglove.FrameTransforms", FRAME_TRANSFORMS_SCHEMA, t_s,
                 {"transforms": items})

    def close(self) -> None:
        """Write the MCAP summary and flush the file to disk."""
        if self.closed:
            return
        self._finish()
        if self._on_close is not None:
            self._on_close(self)

    @_timed
    def _finish(self) -> None:
        self.closed = True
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

    def _transform(
        self,
        stamp: dict[str, int],
        parent: str,
        child: str,
        xyz: Sequence[float],
        xyzw: Sequence[float],
    ) -> dict[str, Any]:
        if len(xyz) != 3 or len(xyzw) != 4:
            raise LakeError(
                f"{self._label}: transform {parent}->{child} needs 3 translation and "
                f"4 quaternion values, got {len(xyz)} and {len(xyzw)}"
            )
        return {
            "timestamp": stamp,
            "parent_frame_id": str(parent),
            "child_frame_id": str(child),
            "translation": dict(zip("xyz", map(float, xyz), strict=True)),
            "rotation": dict(zip("xyzw", map(float, xyzw), strict=True)),
        }

    def _channel(
        self, topic: str, schema_name: str, schema: Mapping[str, Any], message: Mapping[str, Any]
    ) -> int:
        known = self._channels.get(topic)
        if known is not None:
            if known[1] != schema_name:
                raise LakeError(
                    f"{self._label}: topic {topic} has schema {known[1]}, not {schema_name}"
                )
            return known[0]
        text = json.dumps(schema, sort_keys=True)
        self._check_first_message(topic, text, message)
        schema_id = self._schema_id(schema_name, text)
        channel_id = self._writer.register_channel(topic, "json", schema_id)
        self._channels[topic] = (channel_id, schema_name)
        return channel_id

    def _schema_id(self, schema_name: str, text: str) -> int:
        known = self._schema_ids.get(schema_name)
        if known is not None:
            if known[1] != text:
                raise LakeError(f"{self._label}: two different schemas named {schema_name}")
            return known[0]
        schema_id = self._writer.register_schema(schema_name, "jsonschema", text.encode())
        self._schema_ids[schema_name] = (schema_id, text)
        return schema_id

    def _check_first_message(
        self, topic: str, schema_text: str, message: Mapping[str, Any]
    ) -> None:
        try:
            _validator(schema_text).validate(message)
        except jsonschema.exceptions.SchemaError as error:
            raise LakeError(f"{self._label}: bad schema for {topic}: {error.message}") from None
        except jsonschema.exceptions.ValidationError as error:
            raise LakeError(
                f"{self._label}: message on {topic} does not match its schema: {error.message}"
            ) from None


@functools.lru_cache(maxsize=64)
def _validator(schema_text: str) -> jsonschema.protocols.Validator:
    """Checking a schema costs milliseconds; episodes of one dataset share a few schemas."""
    schema = json.loads(schema_text)
    validator_class = jsonschema.validators.validator_for(schema)
    validator_class.check_schema(schema)
    return validator_class(schema)
