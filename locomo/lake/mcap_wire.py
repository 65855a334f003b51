"""Protobuf wire encoding of a whole episode's per-tick messages at once, with numpy.

Building one protobuf object per tick costs ~50 us for the 21 transforms of a HOAP-1 /tf
message, ~20 us for its joint states: more than the 5 % of generation time MCAP may take.
Messages of one topic differ only in their numbers, so they share one wire layout: constant
bytes (field keys, lengths, names) around fixed-size values (doubles, the timestamp). A
`Layout` lists those parts; `encode` fills an (n_messages, n_bytes) array column by column.
The field numbers come from the official message descriptors (mcap_schemas), and the writer
decodes the first message of each topic with the schema it registers.

Only a timestamp's length varies (varints), so it is appended after the fixed part: protobuf
fields may come in any order on the wire.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np

_VARINT, _FIXED64, _LENGTH = 0, 1, 2
NS_PER_S = 1_000_000_000


def varint(value: int) -> bytes:
    out = bytearray()
    while value > 0x7F:
        out.append(value & 0x7F | 0x80)
        value >>= 7
    out.append(value)
    return bytes(out)


@functools.cache
def key(number: int, wire_type: int) -> bytes:
    return varint(number << 3 | wire_type)


@dataclass
class Layout:
    """Constant bytes and per-message columns ((n, width) uint8) in wire order."""

    n: int
    parts: list[bytes | np.ndarray] = field(default_factory=list)

    @property
    def size(self) -> int:
        return sum(len(p) if isinstance(p, bytes) else p.shape[1] for p in self.parts)

    def const(self, data: bytes) -> Layout:
        if self.parts and isinstance(self.parts[-1], bytes):
            self.parts[-1] += data  # fewer, larger copies in encode()
        else:
            self.parts.append(data)
        return self

    def column(self, values: np.ndarray) -> Layout:
        if values.shape[0] != self.n:
            raise ValueError(f"column of {values.shape[0]} values for {self.n} messages")
        self.parts.append(values)
        return self

    def double(self, number: int, values: np.ndarray) -> Layout:
        """A double field (wire type fixed64, little-endian), one value per message."""
        raw = np.ascontiguousarray(values, dtype="<f8").view(np.uint8).reshape(self.n, 8)
        return self.const(key(number, _FIXED64)).column(raw)

    def string(self, number: int, text: str) -> Layout:
        data = text.encode()
        return self.const(key(number, _LENGTH) + varint(len(data)) + data)

    def message(self, number: int, inner: Layout) -> Layout:
        """A sub-message field; its layout is fixed, so its length is one constant."""
        self.const(key(number, _LENGTH) + varint(inner.size))
        for part in inner.parts:
            self.const(part) if isinstance(part, bytes) else self.column(part)
        return self


@functools.lru_cache(maxsize=8192)
def timestamp_field(number: int, ns: int) -> bytes:
    """A google.protobuf.Timestamp{seconds, nanos} field; zero parts left out, as protobuf
    does. Cached: an episode's topics share their tick times."""
    seconds, nanos = divmod(ns, NS_PER_S)
    stamp = ((key(1, _VARINT) + varint(seconds) if seconds else b"")
             + (key(2, _VARINT) + varint(nanos) if nanos else b""))
    return key(number, _LENGTH) + varint(len(stamp)) + stamp


@functools.cache
def length_prefix(number: int, length: int) -> bytes:
    """The key and length of a length-delimited field (sub-message or string) of field
    `number` holding `length` bytes, which follow it (cached: a topic's messages repeat the
    same few lengths)."""
    return key(number, _LENGTH) + varint(length)


def encode(layout: Layout) -> list[bytes]:
    """The layout's n messages."""
    size = layout.size
    rows = np.empty((layout.n, size), np.uint8)
    offset = 0
    for part in layout.parts:
        width = len(part) if isinstance(part, bytes) else part.shape[1]
        rows[:, offset:offset + width] = (np.frombuffer(part, np.uint8)
                                          if isinstance(part, bytes) else part)
        offset += width
    data = rows.tobytes()
    return [data[i * size:(i + 1) * size] for i in range(layout.n)]
