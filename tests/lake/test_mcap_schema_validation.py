"""Every message of real MCAP episodes validates against its JSON schema (and /tf against
Foxglove's published foxglove.FrameTransforms schema), so Foxglove can open the files.

Two producers: the locomote stage of a small paper-2 run (every episode file of the dataset),
and `locomo.episodes.write_episode` (what evaluate and generate write) on a short pybullet
stand-up playback. test_lake_mcap.py covers the writer on hand-made messages.
"""

from __future__ import annotations

import io
import json
import sys
from collections import Counter
from pathlib import Path

import jsonschema
import numpy as np
import pytest
from mcap.reader import make_reader

from locomo.episodes import write_episode
from locomo.lake import Lake, McapEpisodeWriter
from locomo.motions.playback import play
from locomo.robots.spec import load_robot_spec
from locomo.sim.config import EnvConfig
from locomo.sim.world import World

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "viz"))
from small_runs import PAPER2_SHORT, lake_root, small_run  # noqa: E402

# foxglove.FrameTransforms as published in foxglove-sdk (schemas/jsonschema/FrameTransforms.json),
# descriptions left out: an independent check that our /tf messages are what Foxglove reads.
_FOXGLOVE_TIME = {"type": "object", "properties": {
    "sec": {"type": "integer", "minimum": 0},
    "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}}}
FOXGLOVE_FRAME_TRANSFORMS = {
    "title": "foxglove.FrameTransforms", "type": "object", "required": ["transforms"],
    "properties": {"transforms": {"type": "array", "items": {
        "title": "foxglove.FrameTransform", "type": "object",
        "required": ["timestamp", "parent_frame_id", "child_frame_id", "translation",
                     "rotation"],
        "properties": {
            "timestamp": _FOXGLOVE_TIME,
            "parent_frame_id": {"type": "string"},
            "child_frame_id": {"type": "string"},
            "translation": {"type": "object", "required": ["x", "y", "z"],
                            "properties": {a: {"type": "number"} for a in "xyz"}},
            "rotation": {"type": "object", "required": ["x", "y", "z", "w"],
                         "properties": {a: {"type": "number"} for a in "xyzw"}}}}}}}


def validate_episode(data: bytes) -> Counter:
    """Validate every message (schema, encoding, log time = message timestamp); count topics."""
    validators: dict[int, jsonschema.protocols.Validator] = {}
    foxglove = jsonschema.Draft202012Validator(FOXGLOVE_FRAME_TRANSFORMS)
    topics: Counter = Counter()
    for schema, channel, message in make_reader(io.BytesIO(data)).iter_messages():
        assert schema.encoding == "jsonschema" and channel.message_encoding == "json"
        if schema.id not in validators:
            document = json.loads(schema.data)
            cls = jsonschema.validators.validator_for(document)
            cls.check_schema(document)
            validators[schema.id] = cls(document)
        decoded = json.loads(message.data)
        validators[schema.id].validate(decoded)
        if channel.topic == "/tf":
            assert schema.name == "foxglove.FrameTransforms"
            foxglove.validate(decoded)
            stamps = [t["timestamp"] for t in decoded["transforms"]]
            rotation = decoded["transforms"][0]["rotation"]
            assert np.isclose(np.linalg.norm([rotation[a] for a in "xyzw"]), 1.0)
        else:
            stamps = [decoded["timestamp"]] if "timestamp" in decoded else []
        for stamp in stamps:
            assert stamp["sec"] * 1_000_000_000 + stamp["nsec"] == message.log_time
        topics[channel.topic] += 1
    return topics


@pytest.fixture(scope="module")
def locomote(tmp_path_factory: pytest.TempPathFactory):
    base = tmp_path_factory.getbasetemp()
    small_run(base, "paper2_short", PAPER2_SHORT)
    [dataset] = Lake(lake_root(base)).find("locomote")
    return dataset


def test_every_locomote_message_validates(locomote) -> None:
    ticks = locomote.table("ticks")
    episodes = locomote.episodes()
    assert len(episodes) == 4
    for path in episodes:
        topics = validate_episode(path.read_bytes())
        kind, run = path.stem.split("_", 1)
        n = ticks.filter((ticks["kind"] == kind) & (ticks["run"] == run)).height
        assert topics == {"/joint_states": n, "/joint_commands": n, "/stability": n, "/tf": n}


def test_every_standup_episode_message_validates() -> None:
    robot, env = load_robot_spec("hoap1"), EnvConfig()
    with World(robot, env, seed=0) as world:
        world.reset("seated")
        seated = world.joint_positions()
        recording = play(world, [(0.0, seated), (0.2, seated + 0.05)], 0.2)
    with McapEpisodeWriter() as episode:
        write_episode(episode, recording, robot.joint_names)
    n = len(recording.t_s)
    assert validate_episode(episode.data()) == {"/joint_states": n, "/stability": n, "/tf": n}


def test_a_message_breaking_the_foxglove_schema_is_caught() -> None:
    """The checker can fail: the older nested `transform` field is not what Foxglove reads."""
    old_style = {"transforms": [{"timestamp": {"sec": 0, "nsec": 0}, "parent_frame_id": "world",
                                 "child_frame_id": "trunk",
                                 "transform": {"translation": {"x": 0, "y": 0, "z": 0}}}]}
    with pytest.raises(jsonschema.ValidationError, match="translation"):
        jsonschema.Draft202012Validator(FOXGLOVE_FRAME_TRANSFORMS).validate(old_style)
