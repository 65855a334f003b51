"""`python -m locomo.export lerobot`: the LeRobot v3.0 layout, checked field by field against
LeRobot's (lerobot.datasets.utils / dataset metadata writer, 0.4), read back with Hugging Face
`datasets`, on tiny real runs of both papers. The check with LeRobot itself is opt-in
(test_lerobot_reads_the_export)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import datasets
import numpy as np
import polars as pl
import pyarrow.parquet as pq
import pytest

from locomo.config import compose_config
from locomo.export.__main__ import main as export_main
from locomo.export.lerobot import CHUNKS_SIZE, _tick_rate, data_files, export_lerobot, feature_stats
from locomo.lake import Dataset, Lake, LakeError
from locomo.pipeline import run_pipeline
from locomo.robots.spec import RobotSpec

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "viz"))
from small_runs import PAPER2_WALK_AND_HOP  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
PAPER1 = ["+experiment=standup", "motion.n_motions=2", "pipeline=[generate,slice]", "workers=1"]
PAPER1_FULL = ["+experiment=standup", "motion.n_motions=2", "learner.guideposts.min_support=1",
               "search.node_budget=20", "search.ablation=[all]", "workers=1"]
PAPER2 = list(PAPER2_WALK_AND_HOP)
# LeRobot v3.0's meta/info.json keys (lerobot.datasets.utils.create_empty_dataset_info) and
# meta/episodes columns (LeRobotDatasetMetadata.save_episode + the writer's data indices).
INFO_KEYS = {"codebase_version", "robot_type", "total_episodes", "total_frames", "total_tasks",
             "chunks_size", "data_files_size_in_mb", "video_files_size_in_mb", "fps", "splits",
             "data_path", "video_path", "features"}
EPISODE_COLUMNS = {"episode_index", "tasks", "length", "data/chunk_index", "data/file_index",
                   "dataset_from_index", "dataset_to_index", "meta/episodes/chunk_index",
                   "meta/episodes/file_index"}
DEFAULT_FEATURES = {"timestamp": "float32", "frame_index": "int64", "episode_index": "int64",
                    "index": "int64", "task_index": "int64"}
STATS = {"min", "max", "mean", "std", "count", "q01", "q10", "q50", "q90", "q99"}


@pytest.fixture(scope="module")
def lake(tmp_path_factory: pytest.TempPathFactory, shared_pipeline) -> Lake:
    # The session's builds (tests/conftest.py: test_lake_features runs paper 2 alike).
    root = tmp_path_factory.mktemp("export") / "lake"
    for overrides in (PAPER1, PAPER2):
        shared_pipeline(overrides, root)
    return Lake(root)


@pytest.fixture(scope="module")
def exported(lake: Lake, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("lerobot")
    folders = {}
    for stage in ("generate", "locomote"):
        (dataset,) = lake.find(stage)
        export_lerobot(dataset, out / stage)
        folders[stage] = out / stage
    # 0.2 MB data files: the two 750-tick episodes (about 0.23 MB each) fill one file each
    export_lerobot(lake.find("generate")[0], out / "split", data_file_mb=0.2)
    folders["split"] = out / "split"
    return folders


def _data(folder: Path) -> pl.DataFrame:
    return pl.read_parquet(folder / "data/chunk-000/file-000.parquet")


@pytest.mark.parametrize("stage", ["generate", "locomote"])
def test_layout_and_info_follow_lerobot_v3(lake: Lake, exported: dict[str, Path],
                                           stage: str) -> None:
    folder = exported[stage]
    (dataset,) = lake.find(stage)
    info = json.loads((folder / "meta/info.json").read_text())
    assert set(info) == INFO_KEYS
    assert info["codebase_version"] == "v3.0"
    assert info["fps"] == {"generate": 250, "locomote": 125}[stage]  # 4 ms and 8 ms ticks
    ticks = dataset.table("ticks")
    assert info["total_frames"] == ticks.height
    assert info["total_episodes"] == ticks["episode_index"].n_unique()
    assert info["splits"] == {"train": f"0:{info['total_episodes']}"}
    assert info["robot_type"] == dataset.card["key_config"]["robot"]
    for path in (info["data_path"].format(chunk_index=0, file_index=0), "meta/stats.json",
                 "meta/tasks.parquet", "meta/episodes/chunk-000/file-000.parquet"):
        assert (folder / path).is_file(), path
    features = info["features"]
    for name, dtype in DEFAULT_FEATURES.items():
        assert features[name] == {"dtype": dtype, "shape": [1], "names": None}
    joints = RobotSpec.from_dict(dataset.config["robot"]).joint_names
    assert features["observation.state"] == {"dtype": "float32", "shape": [len(joints)],
                                             "names": joints}
    assert features["action"]["names"] == joints
    stability = features["observation.stability"]["names"]
    assert {"com_x_m", "zmp_x_m", "body_pitch_rad"} <= set(stability)
    assert ("support_margin_m" in stability) == (stage == "locomote")
    assert list(_data(folder).columns) == list(features)


@pytest.mark.parametrize("stage", ["generate", "locomote"])
def test_frames_are_the_lake_ticks(lake: Lake, exported: dict[str, Path], stage: str) -> None:
    (dataset,) = lake.find(stage)
    ticks = dataset.table("ticks").sort("episode_index", "frame_index")
    data = _data(exported[stage])
    joints = RobotSpec.from_dict(dataset.config["robot"]).joint_names
    state = np.stack(data["observation.state"].to_numpy())
    action = np.stack(data["action"].to_numpy())
    np.testing.assert_array_equal(
        state, ticks.select(f"q_{j}_rad" for j in joints).to_numpy().astype(np.float32))
    np.testing.assert_array_equal(
        action, ticks.select(f"q_cmd_{j}_rad" for j in joints).to_numpy().astype(np.float32))
    assert data["index"].to_list() == list(range(ticks.height))
    assert data["frame_index"].to_list() == ticks["frame_index"].to_list()
    first = data.group_by("episode_index").agg(pl.col("timestamp").first())
    assert (first["timestamp"] == 0).all()  # LeRobot's timestamps start at 0 per episode
    np.testing.assert_allclose(data["timestamp"].to_numpy(),
                               data["frame_index"].to_numpy() / 250
                               if stage == "generate" else data["frame_index"].to_numpy() / 125,
                               atol=1e-4)


def test_tasks_are_human_strings_per_episode(exported: dict[str, Path]) -> None:
    def tasks(stage: str) -> list[list[str]]:
        return pl.read_parquet(exported[stage] / "meta/episodes/chunk-000/file-000.parquet")[
            "tasks"].to_list()

    assert tasks("generate") == [["stand up from a 120 mm chair"]] * 2
    assert tasks("locomote") == [["walk forward"], ["in place hop"]]
    table = pq.read_table(exported["locomote"] / "meta/tasks.parquet").to_pandas()
    assert table.index.name == "task"  # LeRobot looks a task up by this index
    assert dict(zip(table.index, table["task_index"], strict=True)) == {"walk forward": 0,
                                                                        "in place hop": 1}
    data = _data(exported["locomote"])
    assert (data["task_index"] == data["episode_index"]).all()


@pytest.mark.parametrize("stage", ["generate", "locomote"])
def test_episodes_and_stats_follow_lerobot_v3(exported: dict[str, Path], stage: str) -> None:
    folder = exported[stage]
    info = json.loads((folder / "meta/info.json").read_text())
    episodes = pl.read_parquet(folder / "meta/episodes/chunk-000/file-000.parquet")
    stats_columns = {f"stats/{f}/{s}" for f in info["features"] for s in STATS}
    assert set(episodes.columns) == EPISODE_COLUMNS | stats_columns
    assert episodes["episode_index"].to_list() == list(range(info["total_episodes"]))
    assert episodes["dataset_from_index"][0] == 0
    assert episodes["dataset_to_index"][-1] == info["total_frames"]
    assert (episodes["dataset_to_index"] - episodes["dataset_from_index"]
            == episodes["length"]).all()
    assert episodes["dataset_from_index"][1:].to_list() == episodes["dataset_to_index"][
        :-1].to_list()
    stats = json.loads((folder / "meta/stats.json").read_text())
    assert set(stats) == set(info["features"])
    data = _data(folder)
    for name, feature in info["features"].items():
        assert set(stats[name]) == STATS, name
        assert all(len(stats[name][s]) == feature["shape"][0] for s in STATS - {"count"})
        assert stats[name]["count"] == [info["total_frames"]]
    state = np.stack(data["observation.state"].to_numpy()).astype(np.float64)
    np.testing.assert_allclose(stats["observation.state"]["mean"], state.mean(axis=0))
    np.testing.assert_allclose(stats["observation.state"]["q50"], np.median(state, axis=0))
    ep0 = episodes.row(0, named=True)
    assert ep0["stats/action/count"] == [ep0["length"]]


def test_data_files_fill_up_to_the_size_and_chunks_hold_chunks_size_files() -> None:
    mb = 2**20
    assert data_files([10, 10, 10], mb / 10, 2.5) == [(0, 0), (0, 0), (0, 1)]
    assert data_files([50, 1], mb / 10, 2.5) == [(0, 0), (0, 1)]  # an episode is never split
    files = data_files([10] * (CHUNKS_SIZE + 1), mb / 10, 1.5)
    assert files[CHUNKS_SIZE - 1] == (0, CHUNKS_SIZE - 1) and files[-1] == (1, 0)


def test_a_split_export_reads_as_one(exported: dict[str, Path], tmp_path: Path) -> None:
    folder = exported["split"]
    episodes = pl.read_parquet(folder / "meta/episodes/chunk-000/file-000.parquet")
    assert episodes["data/file_index"].to_list() == [0, 1]
    parts = [pl.read_parquet(folder / f"data/chunk-000/file-00{i}.parquet") for i in (0, 1)]
    assert [p["episode_index"].unique().to_list() for p in parts] == [[0], [1]]
    whole = pl.concat(parts)
    assert whole.equals(_data(exported["generate"]))
    # A fresh cache: datasets' default cache can serve an older export at the same path.
    read = datasets.load_dataset(str(folder), split="train", cache_dir=str(tmp_path / "hf"))
    assert read.num_rows == whole.height


def test_feature_stats_leave_undefined_values_out() -> None:
    values = np.array([[1.0, np.nan], [3.0, 2.0], [5.0, 4.0]])
    stats = feature_stats(values)
    assert stats["mean"] == [3.0, 3.0] and stats["min"] == [1.0, 2.0]
    assert stats["count"] == [3] and stats["q50"] == [3.0, 3.0]
    assert stats["std"][0] == pytest.approx(np.std([1.0, 3.0, 5.0]))


def test_hugging_face_datasets_read_the_export(exported: dict[str, Path], tmp_path: Path) -> None:
    folder = exported["locomote"]
    frames = datasets.load_dataset(str(folder), split="train",  # the README's configs
                                   cache_dir=str(tmp_path / "hf"))
    info = json.loads((folder / "meta/info.json").read_text())
    assert frames.num_rows == info["total_frames"]
    assert list(frames.features) == list(info["features"])
    assert len(frames[0]["observation.state"]) == 20
    episodes = datasets.Dataset.from_parquet(
        str(folder / "meta/episodes/chunk-000/file-000.parquet"))
    assert episodes["tasks"] == [["walk forward"], ["in place hop"]]


def test_provenance_names_each_value_with_its_unit(lake: Lake, exported: dict[str, Path]) -> None:
    (dataset,) = lake.find("generate")
    meta = json.loads((exported["generate"] / "meta/locomo.json").read_text())
    assert meta["source"]["dataset_id"] == dataset.id
    stability = meta["features"]["observation.stability"]
    assert stability["units"][stability["columns"].index("body_pitch_rad")] == "rad"
    assert [e["first_timestamp_s"] for e in meta["episodes"]] == [0.004, 0.004]


def test_a_dataset_without_per_tick_episodes_is_refused_in_one_line(
        lake: Lake, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (slices,) = lake.find("slice")
    with pytest.raises(LakeError, match=f"dataset {slices.id} \\(slice\\) has no per-tick"):
        export_lerobot(slices, tmp_path / "out")
    code = export_main(["--root", str(lake.root), "lerobot", slices.id,
                        "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2 and err.count("\n") == 1 and slices.id in err
    assert list(tmp_path.iterdir()) == []  # nothing written, not even a partial folder


def test_a_dataset_from_before_the_episode_convention_is_refused(lake: Lake,
                                                                 tmp_path: Path) -> None:
    (dataset,) = lake.find("generate")
    old = Dataset(dataset.path, card={**dataset.card, "features": {}, "schema_version": 5})
    with pytest.raises(LakeError, match=f"dataset {dataset.id} \\(generate, schema 5\\) "
                                        "predates the episode convention"):
        export_lerobot(old, tmp_path / "out")


def test_a_non_empty_out_folder_is_refused_and_kept(lake: Lake, tmp_path: Path) -> None:
    (dataset,) = lake.find("generate")
    (tmp_path / "keep.txt").write_text("mine")
    with pytest.raises(LakeError, match="exists and is not an empty folder"):
        export_lerobot(dataset, tmp_path)
    assert [p.name for p in tmp_path.iterdir()] == ["keep.txt"]
    with pytest.raises(LakeError, match="data_file_mb must be positive, got 0"):
        export_lerobot(dataset, tmp_path / "new", data_file_mb=0)


def test_irregular_ticks_are_refused(lake: Lake) -> None:
    (dataset,) = lake.find("generate")
    ticks = dataset.table("ticks").sort("episode_index", "frame_index")
    assert _tick_rate(dataset, ticks) == 250
    late = ticks.with_columns(pl.when(pl.col("frame_index") == 10).then(pl.col("timestamp") + 0.001)
                              .otherwise(pl.col("timestamp")).alias("timestamp"))
    with pytest.raises(LakeError, match="episode 0 is not a regular 250 Hz sequence"):
        _tick_rate(dataset, late)
    gap = ticks.filter(pl.col("frame_index") != 5)
    with pytest.raises(LakeError, match="episode 0 is not a regular"):
        _tick_rate(dataset, gap)


def test_cli_writes_the_export(lake: Lake, tmp_path: Path) -> None:
    (dataset,) = lake.find("locomote")
    out = tmp_path / "lerobot"
    result = subprocess.run([sys.executable, "-m", "locomo.export", "--root", str(lake.root),
                             "lerobot", dataset.id[:8], "--out", str(out)], cwd=REPO,
                            capture_output=True, text=True, check=True)
    assert result.stdout.startswith(f"wrote LeRobot v3.0 dataset {out}: 2 episode(s), ")
    assert (out / "meta/info.json").is_file()


@pytest.mark.slow
def test_evaluate_episode_exports(tmp_path: Path) -> None:
    root = tmp_path / "lake"
    run_pipeline(compose_config([*PAPER1_FULL, f"lake.root={root}"]), Lake(root))
    (evaluated,) = Lake(root).find("evaluate")
    summary = export_lerobot(evaluated, tmp_path / "lerobot")
    assert (summary.episodes, summary.fps) == (1, 250)
    assert summary.tasks == ("stand up from a 120 mm chair",)


LEROBOT_CHECK = """
import sys
from lerobot.datasets.lerobot_dataset import LeRobotDataset
for root in sys.argv[1:]:
    ds = LeRobotDataset("locomo/export-check", root=root)
    item = ds[len(ds) - 1]
    assert len(ds) == ds.meta.total_frames and item["observation.state"].shape == (20,)
    assert isinstance(item["task"], str) and ds.meta.stats["action"]["q99"].shape == (20,)
    window = LeRobotDataset("locomo/export-check", root=root,
                            delta_timestamps={"action": [0.0, 1 / ds.fps, 2 / ds.fps]})
    assert tuple(window[0]["action"].shape) == (3, 20)
print("ok")
"""


def _lerobot_python() -> str | None:
    """A Python that has lerobot: $LOCOMO_LEROBOT_PYTHON (e.g. a separate venv, since lerobot
    pulls in torch), or this one if lerobot is importable here."""
    if os.environ.get("LOCOMO_LEROBOT_PYTHON"):
        return os.environ["LOCOMO_LEROBOT_PYTHON"]
    try:
        import lerobot  # noqa: F401
    except ImportError:
        return None
    return sys.executable


def test_lerobot_reads_the_export(exported: dict[str, Path]) -> None:
    python = _lerobot_python()
    if python is None:
        pytest.skip("lerobot not importable; set LOCOMO_LEROBOT_PYTHON to a Python that has it")
    result = subprocess.run([python, "-c", LEROBOT_CHECK, *map(str, exported.values())],
                            capture_output=True, text=True, env={**os.environ,
                                                                 "HF_HUB_OFFLINE": "1"})
    assert result.returncode == 0 and result.stdout.strip() == "ok", result.stderr[-2000:]
