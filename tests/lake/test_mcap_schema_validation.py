"""Real MCAP episodes against the official Foxglove schemas: every foxglove.* message decodes
with the class the `foxglove-schemas-protobuf` package ships (and the file's schema is that
class's descriptor set), every message is timestamped at its log time, the transform tree
reaches every link from `world`, and the scene has the floor, the chair and the robot.

Two producers: the locomote stage of a small paper-2 run (every episode file of the dataset),
and `locomo.episodes.write_episode` (what evaluate and generate write) on a short pybullet
stand-up playback on a sloped floor. test_lake_mcap.py covers the writer on hand-made arrays.
"""

from __future__ import annotations

import importlib
import io
import math
import sys
from collections import Counter
from pathlib import Path

import numpy as np
import pytest
from google.protobuf import unknown_fields
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory
from mcap_protobuf.schema import build_file_descriptor_set

from locomo.episodes import write_episode
from locomo.lake import Lake, McapEpisodeWriter
from locomo.motions.playback import play
from locomo.robots.kinematics import quaternion_to_matrix, rot_y
from locomo.robots.spec import RobotSpec, load_robot_spec
from locomo.sim.config import EnvConfig
from locomo.sim.world import World

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "viz"))
from small_runs import PAPER2_SHORT, lake_root, small_run  # noqa: E402

METADATA = {"dataset_id": "test", "stage": "evaluate", "robot": "hoap1", "env": "slope",
            "config_hash": "0" * 16}
SLOPE_DEG = 6.0


def official_class(schema_name: str) -> type:
    """foxglove.X -> foxglove_schemas_protobuf.X_pb2.X, the package's own class."""
    name = schema_name.removeprefix("foxglove.")
    return getattr(importlib.import_module(f"foxglove_schemas_protobuf.{name}_pb2"), name)


def tf_count(n_ticks: int, every: int) -> int:
    """/tf messages of an episode: every `every`-th tick from the first, and the last."""
    return math.ceil(n_ticks / every) + ((n_ticks - 1) % every != 0)


def _stamp_ns(stamp) -> int:
    return stamp.seconds * 1_000_000_000 + stamp.nanos


def validate_episode(data: bytes) -> tuple[Counter, dict[str, list]]:
    """Decode every message; count topics; the decoded messages by topic."""
    topics: Counter = Counter()
    decoded_by_topic: dict[str, list] = {}
    reader = make_reader(io.BytesIO(data), decoder_factories=[DecoderFactory()])
    for schema, channel, message, decoded in reader.iter_decoded_messages():
        assert schema.encoding == "protobuf" and channel.message_encoding == "protobuf"
        if schema.name.startswith("foxglove."):
            cls = official_class(schema.name)
            assert schema.data == build_file_descriptor_set(cls).SerializeToString()
            decoded = cls.FromString(message.data)
        else:
            assert schema.name == "locomo.Stability"
        assert len(unknown_fields.UnknownFieldSet(decoded)) == 0
        if channel.topic == "/tf":
            stamps = [t.timestamp for t in decoded.transforms]
        elif channel.topic == "/scene":
            stamps = [e.timestamp for e in decoded.entities]
        else:
            stamps = [decoded.timestamp]
        assert stamps and all(_stamp_ns(s) == message.log_time for s in stamps)
        topics[channel.topic] += 1
        decoded_by_topic.setdefault(channel.topic, []).append(decoded)
    return topics, decoded_by_topic


def assert_tree_complete(robot: RobotSpec, transforms: list) -> None:
    """Every /tf message is one tree rooted at `world` that reaches every link."""
    for message in transforms:
        parent_of: dict[str, str] = {}
        for t in message.transforms:
            assert t.child_frame_id not in parent_of, f"{t.child_frame_id} has two parents"
            parent_of[t.child_frame_id] = t.parent_frame_id
        reached, frontier = {"world"}, ["world"]
        while frontier:
            frame = frontier.pop()
            children = [c for c, p in parent_of.items() if p == frame and c not in reached]
            reached.update(children)
            frontier += children
        assert {link.name for link in robot.links} <= reached
        assert reached == {"world", *parent_of}, "no frame hangs off the tree"


def assert_scene(robot: RobotSpec, scene: list, chair: bool, slope_deg: float) -> None:
    [update] = scene
    entities = {e.id: e for e in update.entities}
    floor = entities["floor"]
    assert floor.frame_id == "world" and len(floor.cubes) == 1
    q = floor.cubes[0].pose.orientation
    assert np.allclose(quaternion_to_matrix((q.x, q.y, q.z, q.w)),
                       rot_y(-math.radians(slope_deg)), atol=1e-9)
    assert ("chair" in entities) == chair
    if chair:
        assert entities["chair"].cubes[0].size.z == pytest.approx(0.12)  # chair_height_mm
    for link in robot.links:
        if link.geoms:
            entity = entities[f"robot/{link.name}"]
            assert entity.frame_id == link.name and entity.frame_locked
            shapes = len(entity.cubes) + len(entity.spheres) + len(entity.cylinders)
            assert shapes >= len(link.geoms)
    for foot in robot.feet:  # the sole box the URDF adds
        assert any(c.size.x == pytest.approx(foot.sole_size_m[0])
                   for c in entities[f"robot/{foot.link}"].cubes)


@pytest.fixture(scope="module")
def locomote(tmp_path_factory: pytest.TempPathFactory):
    small_run(tmp_path_factory, "paper2_short", PAPER2_SHORT)
    [dataset] = Lake(lake_root(tmp_path_factory)).find("locomote")
    return dataset


@pytest.fixture(scope="module")
def standup() -> tuple[RobotSpec, bytes, int]:
    robot = load_robot_spec("hoap1")
    env = EnvConfig(name="slope", slope_deg=SLOPE_DEG)
    with World(robot, env, seed=0) as world:
        world.reset("seated")
        seated = world.joint_positions()
        recording = play(world, [(0.0, seated), (0.2, seated + 0.05)], 0.2)
        with McapEpisodeWriter() as episode:
            write_episode(episode, world, recording, METADATA)
    return robot, episode.data(), len(recording.t_s)


def test_every_locomote_message_validates_with_the_official_schemas(locomote) -> None:
    robot = RobotSpec.from_dict(locomote.config["robot"])
    ticks = locomote.table("ticks")
    episodes = locomote.episodes()
    assert len(episodes) == 4
    for path in episodes:
        topics, decoded = validate_episode(path.read_bytes())
        kind, run = path.stem.split("_", 1)
        n = ticks.filter((ticks["kind"] == kind) & (ticks["run"] == run)).height
        assert topics == {"/joint_states": n, "/joint_commands": n, "/stability": n,
                          "/tf": tf_count(n, 3), "/scene": 1}  # DARwIn-OP 125 Hz: every 3rd
        assert_tree_complete(robot, decoded["/tf"])
        assert_scene(robot, decoded["/scene"], chair=False, slope_deg=0.0)
        [metadata] = make_reader(path.open("rb")).iter_metadata()
        assert metadata.metadata["dataset_id"] == locomote.id
        assert metadata.metadata["robot"] == "darwin_op"


def test_every_standup_message_validates_with_the_official_schemas(standup) -> None:
    robot, data, n = standup
    topics, decoded = validate_episode(data)
    assert topics == {"/joint_states": n, "/stability": n, "/tf": tf_count(n, 5),
                      "/scene": 1}  # HOAP-1 250 Hz: /tf every 5th tick


def test_the_transform_tree_reaches_every_link_from_world(standup) -> None:
    robot, data, _ = standup
    _, decoded = validate_episode(data)
    assert_tree_complete(robot, decoded["/tf"])
    first = decoded["/tf"][0].transforms[0]
    assert (first.parent_frame_id, first.child_frame_id) == ("world", robot.trunk_link)


def test_the_tree_check_fails_on_a_trunk_only_tf(standup) -> None:
    """What /tf held before (world -> trunk only) is caught."""
    robot, data, _ = standup
    _, decoded = validate_episode(data)
    message = decoded["/tf"][0]
    del message.transforms[1:]
    with pytest.raises(AssertionError):
        assert_tree_complete(robot, [message])


def test_the_scene_has_the_floor_the_chair_and_every_link(standup) -> None:
    robot, data, _ = standup
    _, decoded = validate_episode(data)
    assert_scene(robot, decoded["/scene"], chair=True, slope_deg=SLOPE_DEG)
