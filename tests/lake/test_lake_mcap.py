"""MCAP episodes read back with `mcap`'s reader, with schemas Foxglove understands."""

from __future__ import annotations

import json
import math
from pathlib import Path

import jsonschema
import pytest
from mcap.reader import make_reader

from locomo.lake import DatasetWriter, Lake, LakeError, McapEpisodeWriter

JOINTS = ["r_hip_pitch", "r_knee", "r_ankle_pitch"]
DT_S = 0.02


def _episode_build(n_samples: int):
    def build(writer: DatasetWriter) -> None:
        with writer.mcap_episode("ep0000") as episode:
            for i in range(n_samples):
                t_s = i * DT_S
                q = [-0.5 * math.sin(t_s), math.sin(t_s), -0.5 * math.sin(t_s)]
                episode.joint_state(t_s, JOINTS, q, [0.1] * 3, [0.0, 0.2, -0.1])
                episode.stability(t_s, {"com_x_m": 0.008 + 0.001 * i, "com_z_m": 0.237,
                                        "zmp_x_m": None, "body_gradient_rad": 0.01 * i})
                episode.frame_transforms(t_s, [
                    ("world", "base_link", (0.0, 0.0, 0.2 + 0.001 * i), (0.0, 0.0, 0.0, 1.0)),
                    ("base_link", "r_thigh", (0.0, -0.039, -0.05), (0.0, 0.2474, 0.0, 0.9689)),
                ])
                episode.log("/phase", "locomo.Phase",
                            {"type": "object", "properties": {"phase": {"type": "string"}},
                             "required": ["phase"]}, t_s, {"phase": "rise"})

    return build


def _read(path: Path) -> list[tuple]:
    with open(path, "rb") as handle:
        return [(schema, channel, message)
                for schema, channel, message in make_reader(handle).iter_messages()]


def test_mcap_episode_reads_back_with_schemas(lake: Lake) -> None:
    ds = lake.materialize("evaluate", 1, {"n": 5}, {}, _episode_build(5)).dataset
    [path] = ds.episodes()
    assert path == ds.path / "episodes" / "ep0000.mcap"
    records = _read(path)
    by_topic: dict[str, list] = {}
    for schema, channel, message in records:
        assert schema.encoding == "jsonschema" and channel.message_encoding == "json"
        decoded = json.loads(message.data)
        jsonschema.validate(decoded, json.loads(schema.data))
        by_topic.setdefault(channel.topic, []).append((schema.name, message.log_time, decoded))
    assert {topic: len(items) for topic, items in by_topic.items()} == {
        "/joint_states": 5, "/stability": 5, "/tf": 5, "/phase": 5}
    assert by_topic["/tf"][0][0] == "foxglove.FrameTransforms"
    name, log_time, joints = by_topic["/joint_states"][3]
    assert name == "locomo.JointState" and log_time == round(3 * DT_S * 1e9)
    assert joints["name"] == JOINTS and joints["position"][1] == pytest.approx(math.sin(0.06))
    assert joints["timestamp"] == {"sec": 0, "nsec": 60_000_000}
    tf = by_topic["/tf"][2][2]["transforms"][1]
    assert set(tf) == {"timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"}
    assert tf["rotation"] == {"x": 0.0, "y": 0.2474, "z": 0.0, "w": 0.9689}
    assert by_topic["/stability"][4][2]["zmp_x_m"] is None


def test_mcap_files_are_deterministic(lake: Lake) -> None:
    first = lake.materialize("evaluate", 1, {"n": 20}, {}, _episode_build(20))
    again = lake.materialize("evaluate", 1, {"n": 20}, {}, _episode_build(20), reuse=False)
    assert again.verified_determinism is True
    assert first.dataset.card["files"]["episodes/ep0000.mcap"]["size"] > 0


def test_bad_messages_are_refused_with_the_topic(lake: Lake) -> None:
    def build(writer: DatasetWriter) -> None:
        with writer.mcap_episode("ep0001") as episode:
            with pytest.raises(LakeError, match="3 values for 2 joints"):
                episode.joint_state(0.0, ["a", "b"], [0.0, 0.1, 0.2])
            with pytest.raises(LakeError, match="timestamp"):
                episode.stability(-1.0, {"com_x_m": 0.0})
            with pytest.raises(LakeError, match="/custom does not match its schema"):
                episode.log("/custom", "x.Y", {"type": "object", "required": ["v"]}, 0.0, {})
            with pytest.raises(LakeError, match="not JSON"):
                episode.stability(0.0, {"com_x_m": math.nan})
            with pytest.raises(LakeError, match="quaternion"):
                episode.frame_transforms(0.0, [("world", "base", (0, 0, 0), (0, 0, 1))])
            episode.stability(0.0, {"com_x_m": 0.0})
        with pytest.raises(LakeError, match="already closed"):
            episode.stability(0.1, {"com_x_m": 0.0})

    ds = lake.materialize("evaluate", 1, {"bad": True}, {}, build).dataset
    assert len(_read(ds.episodes()[0])) == 1


def test_in_memory_episode_from_a_worker_is_stored_like_a_file(lake: Lake) -> None:
    recorded = McapEpisodeWriter()  # what an episode function in a worker process does
    with recorded:
        recorded.joint_state(0.5, JOINTS, [0.0, 0.1, 0.2])
    unfinished = McapEpisodeWriter()
    unfinished.stability(0.0, {"com_x_m": 0.0})

    def build(writer: DatasetWriter) -> None:
        writer.add_mcap_episode("ep0007", recorded.data())
        with pytest.raises(LakeError, match="not a complete MCAP file"):
            writer.add_mcap_episode("ep0008", b"\x89MCAP0\r\n partial")

    ds = lake.materialize("evaluate", 1, {"memory": True}, {}, build).dataset
    [(schema, channel, message)] = _read(ds.path / "episodes" / "ep0007.mcap")
    assert channel.topic == "/joint_states" and message.log_time == 500_000_000
    assert json.loads(message.data)["position"] == [0.0, 0.1, 0.2]
    with pytest.raises(LakeError, match="closed in-memory"):
        unfinished.data()
