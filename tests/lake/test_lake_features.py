"""Self-describing datasets and the episode convention, on tiny real runs of both papers.

Every stage's tables are declared (card `features`, Parquet field and file metadata, README),
per-tick tables follow episode_index/frame_index/timestamp, and a dataset copied alone to
another folder reads with polars, pyarrow, DuckDB and Hugging Face `datasets`.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import polars as pl
import pyarrow.parquet as pq
import pytest
import yaml

from locomo.lake import Lake
from locomo.lake.features import dtype_name
from locomo.robots.spec import RobotSpec

PAPER1 = ["+experiment=standup", "motion.n_motions=2", "learner.guideposts.min_support=1",
          "search.node_budget=20", "search.ablation=[all]", "workers=1"]
PAPER2 = ["+experiment=paper2", "workers=1", "motion.walk_runs.forward.duration_s=0.4",
          "motion.walk_runs.forward.stop_s=0.2", "~motion.walk_runs.turn",
          "~motion.walk_runs.strafe", "motion.modes.in_place_hop.cycles=1",
          "~motion.modes.forward_crawl", "~motion.modes.backward_crawl", "~motion.modes.handstand",
          "~motion.modes.forward_hop", "~motion.basics.get_up_prone",
          "~motion.basics.get_up_supine", "~motion.basics.sit_stand", "motion.snapshots.frames=2",
          "~motion.walk_runs.phase_kick", "motion.robust_perturbations=[]",
          "motion.stock_runs=false"]
STAGES = {"generate", "slice", "learn", "search", "evaluate", "locomote"}


@pytest.fixture(scope="module")
def lake(tmp_path_factory: pytest.TempPathFactory, shared_pipeline) -> Lake:
    # The session's builds (tests/conftest.py: the export and docs tests run paper 2 alike).
    root = tmp_path_factory.mktemp("features") / "lake"
    for overrides in (PAPER1, PAPER2, [*PAPER1, "motion.n_motions=3", "pipeline=[generate]"]):
        shared_pipeline(overrides, root)
    return Lake(root)


def test_every_table_of_every_stage_is_declared(lake: Lake) -> None:
    datasets = lake.find()
    assert {ds.stage for ds in datasets} == STAGES
    for ds in datasets:
        assert set(ds.features()) == set(ds.tables()), ds.stage
        for table in ds.tables():
            features = ds.features(table)
            stored = ds.schema(table)
            columns = {k: v for k, v in features.items() if "columns" not in v}
            assert set(columns) == set(stored.names()), (ds.stage, table)
            for name, dtype in stored.items():
                assert features[name]["dtype"] == dtype_name(dtype), (ds.stage, table, name)
                assert features[name]["description"], (ds.stage, table, name)
            fields = pq.read_schema(ds.path / f"{table}.parquet")
            for field in fields:
                assert field.metadata[b"description"].decode() == features[field.name][
                    "description"]
            assert ds.table_description(table)
        assert "configs:" in (ds.path / "README.md").read_text()
    assert lake.verify() == []


def test_per_tick_tables_follow_the_episode_convention(lake: Lake) -> None:
    for ds in lake.find():
        if "ticks" not in ds.tables():
            continue
        ticks = ds.table("ticks")
        assert ticks.columns[:3] == ["episode_index", "frame_index", "timestamp"], ds.stage
        per_episode = ticks.group_by("episode_index").agg(
            pl.col("frame_index"), pl.col("timestamp"))
        for frames, times in zip(per_episode["frame_index"], per_episode["timestamp"],
                                 strict=True):
            assert frames.to_list() == list(range(len(frames)))
            assert (np.diff(times.to_numpy()) > 0).all()
        names = RobotSpec.from_dict(ds.config["robot"]).joint_names
        q_rad = ds.features("ticks")["q_rad"]
        assert q_rad["names"] == names and q_rad["shape"] == [len(names)]
        assert q_rad["columns"] == [f"q_{j}_rad" for j in names]
        joint_columns = [c for c in ticks.columns if c.startswith("q_") and
                         not c.startswith("q_cmd_")]
        assert joint_columns == q_rad["columns"]  # stored in the declared (robot) order
        if ds.stage == "locomote":  # each run is one episode, keyed by kind and run
            keys = ticks.select("episode_index", "kind", "run").unique()
            assert keys.height == ticks["episode_index"].n_unique() == 2
            snapshots = ds.table("snapshots").join(keys, on=["kind", "run"])
            assert snapshots.height == ds.table("snapshots").height
        else:  # paper 1's tick time stays as an integer key beside the timestamp
            assert np.allclose(ticks["timestamp"] * 1000, ticks["t_ms"])
            assert ticks.filter(pl.col("frame_index") == 0)["t_ms"].unique().to_list() == [4]


def test_rows_of_several_datasets_are_told_apart_by_the_scan_helper(lake: Lake) -> None:
    ticks = lake.scan("generate", "ticks").collect()
    assert ticks["dataset_id"].n_unique() == 2
    assert ticks.select("dataset_id", "episode_index", "frame_index").is_unique().all()
    motions = lake.scan("generate", "motions").collect()
    assert sorted(motions.group_by("dataset_id").len()["len"].to_list()) == [2, 3]


def test_a_dataset_copied_alone_reads_with_units_in_other_tools(
        lake: Lake, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    source = next(ds for ds in lake.find("evaluate"))
    folder = tmp_path / "elsewhere" / "standup"
    shutil.copytree(source.path, folder)
    ticks_file = str(folder / "ticks.parquet")
    # polars: the file's key-value metadata holds the table's features
    kv = pl.read_parquet_metadata(ticks_file)
    features = json.loads(kv["locomo.features"])
    assert features["com_x_m"]["unit"] == "m" and kv["locomo.dataset_id"] == source.id
    assert pl.read_parquet(ticks_file).height == source.card["rows"]["ticks"]
    # pyarrow: every field carries its unit and description
    field = pq.read_schema(ticks_file).field("body_pitch_rad")
    assert field.metadata[b"unit"] == b"rad" and b"gravity" in field.metadata[b"description"]
    # DuckDB: the same key-value metadata, queryable
    import duckdb

    [(value,)] = duckdb.sql(f"SELECT value FROM parquet_kv_metadata('{ticks_file}') "
                            "WHERE key = 'locomo.features'").fetchall()
    assert json.loads(value)["timestamp"]["unit"] == "s"
    [(n,)] = duckdb.sql(f"SELECT count(*) FROM '{ticks_file}' WHERE frame_index = 0").fetchall()
    assert n == 1
    # Hugging Face datasets: one config per table, from the README's YAML
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    monkeypatch.setenv("HF_DATASETS_OFFLINE", "1")
    import datasets

    readme = (folder / "README.md").read_text()
    front = yaml.safe_load(readme.split("---")[1])
    assert {c["config_name"] for c in front["configs"]} == set(source.tables())
    cache = str(tmp_path / "hf_cache")
    robust = datasets.load_dataset(str(folder), name="robust", split="train", cache_dir=cache)
    assert robust.num_rows == source.card["rows"]["robust"]
    hf_ticks = datasets.load_dataset(str(folder), name="ticks", split="train", cache_dir=cache)
    assert hf_ticks.column_names[:3] == ["episode_index", "frame_index", "timestamp"]
    # `datasets` keeps no per-column metadata: the README it reads lists units and meanings
    assert "| `max_foot_slip_mm` | float64 | mm | largest slip of the feet frame |" in readme
