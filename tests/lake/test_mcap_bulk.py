"""The MCAP episode writer's bulk message path (mcap_episode.add_messages) writes the file the
mcap library's Writer.add_message writes, bit for bit: chunk boundaries, message indexes,
statistics and summary included."""

from __future__ import annotations

import importlib.metadata
import io
import logging

import numpy as np
from mcap.reader import make_reader
from mcap.writer import CompressionType, Writer

from locomo.lake import mcap_episode
from locomo.lake.mcap_episode import BULK_TESTED_MCAP_VERSIONS, add_messages


def _pending(n: int, channels: int, seed: int) -> list[tuple[int, int, int, bytes]]:
    """(log time ns, order, channel id, data) in log-time order, as McapEpisodeWriter sorts
    its messages: several channels per tick, sizes varying, some ticks repeated."""
    rng = np.random.default_rng(seed)
    times = np.sort(rng.integers(0, 3 * 10**9, n))
    return [(int(t), i, 1 + i % channels, rng.bytes(int(rng.integers(0, 3000))))
            for i, t in enumerate(times)]


def _file(pending: list[tuple[int, int, int, bytes]], bulk: bool, chunk_size: int,
          use_chunking: bool = True) -> bytes:
    out = io.BytesIO()
    writer = Writer(out, chunk_size=chunk_size, compression=CompressionType.ZSTD,
                    use_chunking=use_chunking)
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


def test_the_bulk_path_runs_without_add_message_under_the_pinned_mcap(monkeypatch) -> None:
    """Under the mcap the bulk path is tested with, it writes every message itself: with
    Writer.add_message failing it still writes the library's file."""
    assert importlib.metadata.version("mcap") in BULK_TESTED_MCAP_VERSIONS
    pending = _pending(300, 3, seed=5)
    library = _file(pending, False, 20_000)

    def refused(*args, **kwargs):
        raise AssertionError("the bulk path called Writer.add_message")

    monkeypatch.setattr(Writer, "add_message", refused)
    assert _file(pending, True, 20_000) == library


def test_a_writer_without_chunks_takes_add_message_the_same_bytes(caplog) -> None:
    """A Writer writing no chunks has no chunk builder: add_messages falls back to
    add_message, message by message, and says so; the file is the library's."""
    pending = _pending(200, 3, seed=6)
    mcap_episode._warn_message_by_message.cache_clear()  # it warns once per process
    with caplog.at_level(logging.WARNING, logger="locomo.lake.mcap_episode"):
        assert _file(pending, True, 1024, use_chunking=False) == \
            _file(pending, False, 1024, use_chunking=False)
    assert "one add_message at a time" in caplog.text


def test_an_untested_mcap_version_takes_add_message_the_same_bytes(monkeypatch) -> None:
    """Another mcap version may keep the Writer's private names but write otherwise: the
    bulk path is not taken, and the file is what add_message writes."""
    pending = _pending(300, 3, seed=7)
    library = _file(pending, False, 20_000)
    calls = []
    add_message = Writer.add_message
    monkeypatch.setattr(Writer, "add_message",
                        lambda self, *a, **k: calls.append(1) or add_message(self, *a, **k))
    monkeypatch.setattr(mcap_episode, "_MCAP_VERSION", "1.7.0")
    assert _file(pending, True, 20_000) == library
    assert len(calls) == len(pending)
