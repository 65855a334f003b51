"""rerun replays of a small real paper-2 run, read back with rerun's own RRD reader: one file per
episode, the robot's transforms reproduce the simulated pose, COM/ZMP/contacts/support polygon
and time series are there, and `python -m locomo.viz` replays any lake episode (Parquet or
MCAP)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import polars as pl
import pytest
from rerun.chunk import RrdReader
from small_runs import PAPER1_TINY, PAPER2_SHORT, lake_root, small_run

from locomo.lake import Lake
from locomo.robots.kinematics import quaternion_to_matrix
from locomo.viz import REPLAYS_DIR, episode_names, load_episode
from locomo.viz.__main__ import main as viz_main
from locomo.viz.geometry import link_paths
from locomo.viz.recording import ROBOT_ROOT, TIMELINE

RERUN = Path(sys.executable).with_name("rerun")


@pytest.fixture(scope="module")
def paper2(tmp_path_factory: pytest.TempPathFactory):
    run_dir = small_run(tmp_path_factory, "paper2_short", PAPER2_SHORT)
    lake = Lake(lake_root(tmp_path_factory))
    [dataset] = lake.find("locomote")
    return run_dir, lake, dataset


def read_rrd(path: Path) -> tuple[dict[str, pl.DataFrame], dict[str, pl.DataFrame], RrdReader]:
    """Entity path -> rows logged on the timeline, and -> static rows (polars frames)."""
    reader = RrdReader(path)
    timed: dict[str, list[pl.DataFrame]] = {}
    static: dict[str, list[pl.DataFrame]] = {}
    for chunk in reader.store().stream():
        frame = pl.from_arrow(chunk.to_record_batch())
        (static if chunk.is_static else timed).setdefault(chunk.entity_path, []).append(frame)
    join = {k: pl.concat(v, how="diagonal") for k, v in timed.items()}
    return ({k: v.sort("sim_time") for k, v in join.items()},
            {k: pl.concat(v, how="diagonal") for k, v in static.items()}, reader)


def test_run_writes_one_replay_per_episode_that_rerun_verifies(paper2) -> None:
    run_dir, _, dataset = paper2
    files = sorted(p.name for p in (run_dir / REPLAYS_DIR).glob("*.rrd"))
    assert files == sorted(f"locomote_{name}.rrd" for name in episode_names(dataset))
    assert len(files) == 4
    check = subprocess.run([str(RERUN), "rrd", "verify", *(run_dir / REPLAYS_DIR).glob("*.rrd")],
                           capture_output=True, text=True, timeout=120)
    assert check.returncode == 0, check.stderr
    ids = set()
    for name in files:
        reader = RrdReader(run_dir / REPLAYS_DIR / name)
        [recording], blueprints = reader.recordings(), reader.blueprints()
        assert recording.application_id == "locomo" and len(blueprints) == 1
        ids.add(recording.recording_id)
    assert len(ids) == len(files)  # every replay has its own recording id


@pytest.fixture(scope="module")
def walk(paper2):
    run_dir, _, dataset = paper2
    timed, static, _ = read_rrd(run_dir / REPLAYS_DIR / "locomote_walk_forward.rrd")
    ticks = dataset.table("ticks").filter((pl.col("kind") == "walk") & (pl.col("run") == "forward"))
    return dataset, ticks, timed, static


def _transforms(frame: pl.DataFrame) -> np.ndarray:
    """(n, 4, 4) from a chunk's Transform3D translation and quaternion columns."""
    xyz = np.array(frame["Transform3D:translation"].to_list(), float).reshape(-1, 3)
    quat = np.array(frame["Transform3D:quaternion"].to_list(), float).reshape(-1, 4)
    out = np.tile(np.eye(4), (len(xyz), 1, 1))
    out[:, :3, :3] = [quaternion_to_matrix(tuple(q)) for q in quat]
    out[:, :3, 3] = xyz
    return out


def test_joint_transforms_reproduce_the_simulated_pose(walk) -> None:
    dataset, ticks, timed, static = walk
    robot = load_episode(dataset, "walk_forward").robot
    paths = link_paths(robot, ROBOT_ROOT)
    trunk = timed["/" + paths[robot.trunk_link]]
    assert trunk.height == ticks.height
    assert np.allclose(trunk["sim_time"].dt.total_nanoseconds().to_numpy() / 1e9,
                       ticks["timestamp"].to_numpy(), atol=1e-6)
    trunk_xyz = np.array(trunk["Transform3D:translation"].to_list()).reshape(-1, 3)
    assert np.allclose(trunk_xyz[:, 2], ticks["trunk_world_z_m"].to_numpy(), atol=1e-5)
    for foot in robot.feet:
        # Compose the logged joint transforms from the trunk down to the foot, as the viewer
        # does; wherever the simulator says the sole touches the flat floor, its lowest
        # corner must be at z = 0 (a wrong axis or order would put it centimetres off).
        chain = paths[foot.link].split("/")[2:]
        world = np.tile(np.eye(4), (ticks.height, 1, 1))
        for depth in range(1, len(chain) + 1):
            world = world @ _transforms(timed["/" + "/".join([ROBOT_ROOT, *chain[:depth]])])
        (cx, cy, cz), (sx, sy, sz) = foot.sole_xyz_m, foot.sole_size_m
        corners = np.array([[cx + dx * sx / 2, cy + dy * sy / 2, cz - sz / 2, 1.0]
                            for dx in (-1, 1) for dy in (-1, 1)])
        lowest = np.einsum("nij,kj->nki", world, corners)[:, :, 2].min(axis=1)
        on_floor = ticks[f"floor_{foot.part}"].to_numpy()
        assert on_floor.sum() > 100
        assert np.abs(lowest[on_floor]).max() < 0.003
        boxes = static["/" + paths[foot.link] + "/boxes"]
        assert boxes.height == 1


def test_com_zmp_contacts_support_polygon_and_plots(walk) -> None:
    dataset, ticks, timed, static = walk
    com = np.array(timed["/world/com"]["Points3D:positions"].to_list()).reshape(-1, 3)
    expected = ticks.select("com_world_x_m", "com_world_y_m", "com_world_z_m").to_numpy()
    assert np.allclose(com, expected, atol=1e-6)
    trails = timed["/world/com/trail"]["LineStrips3D:strips"].to_list()
    assert len(trails) == ticks.height
    assert np.allclose(trails[-1][0][-1], com[-1], atol=1e-6)
    assert 2 < len(trails[-1][0]) <= 130  # the last second at 8 ms ticks
    zmp = np.array(timed["/world/zmp"]["Points3D:positions"].to_list()).reshape(-1, 3)
    assert zmp.shape == com.shape and np.isfinite(zmp).all()
    polygons = timed["/world/support_polygon"]["LineStrips3D:strips"].to_list()
    feet_down = (ticks["floor_l_foot"] | ticks["floor_r_foot"]).to_numpy()
    drawn = np.array([len(row) == 1 for row in polygons])
    assert (drawn == feet_down).all()
    closed = [row[0] for row in polygons if row]
    assert all(np.allclose(strip[0], strip[-1]) and len(strip) >= 4 for strip in closed)
    labels = timed["/world/contacts"]["Points3D:labels"].to_list()
    assert {part for row in labels for part in row} <= {"l_foot", "r_foot", "l_hand", "r_hand"}
    assert sum(len(row) for row in labels) >= 4 * feet_down.sum()
    knee = timed["/plots/joint_angle_deg/r_knee"]["Scalars:scalars"].to_list()
    assert np.allclose(np.ravel(knee), np.degrees(ticks["q_r_knee_rad"].to_numpy()))
    for path in ("com_m/x", "com_m/z", "zmp_m/x", "body_gradient_deg/pitch", "contact/l_foot"):
        assert timed[f"/plots/{path}"].height == ticks.height
    assert static["/world/floor"].height == 1


def test_blueprint_lays_out_the_3d_view_and_the_plots(paper2) -> None:
    run_dir, _, _ = paper2
    reader = RrdReader(run_dir / REPLAYS_DIR / "locomote_walk_forward.rrd")
    views = {}
    for chunk in reader.store(store=reader.blueprints()[0]).stream():
        frame = pl.from_arrow(chunk.to_record_batch())
        if "ViewBlueprint:space_origin" in frame.columns:
            row = frame.row(0, named=True)
            views[row["ViewBlueprint:space_origin"][0]] = row["ViewBlueprint:class_identifier"][0]
    assert views == {"world": "3D", **{f"plots/{name}": "TimeSeries" for name in (
        "joint_angle_deg", "com_m", "zmp_m", "body_gradient_deg", "contact")}}


def test_cli_replays_parquet_and_mcap_alike(paper2, tmp_path: Path, capsys) -> None:
    _, lake, dataset = paper2
    root = str(lake.root)
    assert viz_main([dataset.id[:6], "--root", root, "--list"]) == 0
    listed = capsys.readouterr().out.split()
    assert listed[:2] == ["0", episode_names(dataset)[0]]
    outputs = {}
    for source in ("parquet", "mcap"):
        out = tmp_path / f"{source}.rrd"
        assert viz_main([dataset.id, "--root", root, "--episode", "mode_in_place_hop",
                         "--source", source, "--out", str(out)]) == 0
        outputs[source] = read_rrd(out)[0]
    for path in ("/plots/joint_angle_deg/l_hip_pitch", "/plots/com_m/x",
                 "/" + ROBOT_ROOT + "/body"):
        a, b = outputs["parquet"][path], outputs["mcap"][path]
        # The MCAP replay has the /tf times (every 3rd tick of the DARwIn-OP, and the last)
        assert a.height > b.height > a.height / 4
        a = a.filter(pl.col(TIMELINE).is_in(b[TIMELINE].implode()))
        assert a.height == b.height
        column = [c for c in a.columns if ":" in c and c != "rerun.controls.RowId"][0]
        assert np.allclose(np.array(a[column].to_list(), float),
                           np.array(b[column].to_list(), float), atol=1e-5)
    # MCAP episodes carry no contact flags: no contacts are drawn, nothing else is missing.
    assert "/world/contacts" in outputs["parquet"] and "/plots/contact/l_foot" not in \
        outputs["mcap"]


def test_cli_errors_are_one_line(paper2, capsys) -> None:
    _, lake, dataset = paper2
    assert viz_main([dataset.id, "--root", str(lake.root), "--episode", "99", "--out", "x"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "--episode 99" in err and "0..3" in err
    assert viz_main(["ffffffffff", "--root", str(lake.root)]) == 2
    assert "no dataset with id ffffffffff" in capsys.readouterr().err


@pytest.mark.slow
def test_paper1_run_writes_the_evaluate_replay(tmp_path_factory) -> None:
    run_dir = small_run(tmp_path_factory, "paper1_tiny", PAPER1_TINY)
    [replay] = (run_dir / REPLAYS_DIR).glob("*.rrd")
    assert replay.name == "evaluate_chair_120_standup.rrd"
    timed, _, _ = read_rrd(replay)
    assert timed["/world/robot/trunk"].height == timed["/plots/com_m/x"].height > 500
    assert "/plots/contact/pelvis" in timed and "/world/support_polygon" in timed


def test_viz_stages_must_be_stages() -> None:
    from locomo.config import ConfigError, compose_config, validate

    good = compose_config(["+experiment=paper2"])
    bad = compose_config(["+experiment=paper2", "viz.stages=[locomote,fly]"])
    assert good.viz.rerun is True and list(good.viz.stages) == ["evaluate", "locomote"]
    validate(good)
    with pytest.raises(ConfigError, match="viz.stages: unknown stage 'fly'"):
        validate(bad)


@pytest.mark.slow
def test_no_replays_with_viz_rerun_false(tmp_path_factory) -> None:
    run_dir = small_run(tmp_path_factory, "paper2_no_viz", (*PAPER2_SHORT, "viz.rerun=false"))
    assert (run_dir / "report.html").exists() and not (run_dir / REPLAYS_DIR).exists()
