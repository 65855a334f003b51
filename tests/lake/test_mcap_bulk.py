"""The MCAP episode writer's bulk message path (mcap_episode.add_messages) writes the file the
mcap library's Writer.add_message writes, bit for bit: chunk boundaries, message indexes,
statistics and summary included."""

from __future__ import annotations

import io

import numpy as np
from mcap.reader import make_reader
from mcap.writer import CompressionType, Writer

from locomo.lake.mcap_episode import add_messages


def _pending(n: int, channels: int, seed: int) -> list[tuple[int, int, int, bytes]]:
    """(log time ns, order, channel id, data) in log-time order, as McapEpisodeWriter sorts
    its messages: several channels per tick, sizes varying, some ticks repeated."""
    rng = np.random.default_rng(seed)
    times = np.sort(rng.integers(0, 3 * 10**9, n))
    return [(int(t), i, 1 + i % channels, rng.bytes(int(rng.integers(0, 3000))))
            for i, t in enumerate(times)]


def _file(pending: list[tuple[int, int, int, bytes]], bulk: bool, chunk_size: int) -> bytes:
    out = io.BytesIO()
    writer = Writer(out, chunk_size=chunk_size, compression=CompressionType.ZSTD)
    writer.start(profile="", library="test")
    schema = writer.register_schema("s", "protobuf", b"schema")
    for k in range(3):
        writer.register_channel(f"/topic{k}", "protobuf", schema)
    if bulk:
        add_messages(writer, pending)
    else:
        for sequence, (log_time, _, channel, data) in enumerate(pending, start=1):
            writer.add_message(channel, log_time, data, log_time, sequence=sequence)
    writer.finish()
    return out.getvalue()


def test_bulk_messages_write_the_library_file_bit_for_bit() -> None:
    pending = _pending(1500, 3, seed=3)
    # A small chunk size: many chunks, each finished where the library finishes it.
    for chunk_size in (20_000, 1024 * 1024):
        library, bulk = _file(pending, False, chunk_size), _file(pending, True, chunk_size)
        assert bulk == library
    messages = list(make_reader(io.BytesIO(bulk)).iter_messages())
    assert [(m.log_time, m.sequence, m.channel_id, m.data) for _, _, m in messages] == \
        [(t, s, c, d) for s, (t, _, c, d) in enumerate(pending, start=1)]


def test_bulk_messages_with_one_message_and_none() -> None:
    for pending in ([], _pending(1, 1, seed=4)):
        assert _file(pending, True, 1024) == _file(pending, False, 1024)
