"""The locomote stage on a short config: every run kind once, tables, summaries and MCAP."""

from __future__ import annotations

from pathlib import Path

import polars as pl
import pytest
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory

from locomo.config import ConfigError, compose_config, validate
from locomo.foxglove import tf_ticks
from locomo.lake import Lake
from locomo.motions.play import stock_file_sha256
from locomo.motions.runs import tasks_for
from locomo.pipeline import run_pipeline
from locomo.stages.locomote import STAGE

SHORT = [
    "+experiment=paper2",
    "workers=2",
    "motion.walk_runs.forward.duration_s=0.8",
    "motion.walk_runs.forward.stop_s=0.4",
    "~motion.walk_runs.turn",
    "~motion.walk_runs.strafe",
    "~motion.walk_runs.phase_kick",
    "motion.modes.in_place_hop.cycles=1",
    "~motion.modes.forward_crawl",
    "~motion.modes.backward_crawl",
    "~motion.modes.handstand",
    "~motion.modes.forward_hop",
    "~motion.basics.get_up_prone",
    "~motion.basics.get_up_supine",
    "~motion.basics.sit_stand",
    # one stock run, the shortest, with Robotis' get-up loop (the stock kind end to end; standing,
    # so the loop plays no get-up: its no-attempt path only)
    *(f"~motion.stock.{s}" for s in ("sit_down_stand_up", "f_up", "b_up", "f_up_recover",
                                      "b_up_recover")),
    "motion.stock.walkready.recover=true",
    "motion.snapshots.frames=3",
    "motion.robust_perturbations=[]",  # Table I robust: tests/test_replay.py runs one world
]


def short_config(tmp_path: Path, extra: list[str] = ()) -> object:
    return compose_config([*SHORT, f"lake.root={tmp_path / 'lake'}", *extra])


@pytest.fixture(scope="module")
def locomote(tmp_path_factory: pytest.TempPathFactory):
    tmp = tmp_path_factory.mktemp("locomote")
    cfg = short_config(tmp)
    lake = Lake(cfg.lake.root)
    return cfg, run_pipeline(cfg, lake).single("locomote")


def hop_cpg_nan(ticks: pl.DataFrame) -> bool:
    """Page runs have no CPG: its columns are NaN there."""
    return bool(ticks.filter(ticks["run"] == "in_place_hop")["cpg_phase_error_rad"].is_nan().all())


def test_stage_writes_ticks_snapshots_summaries_and_one_mcap_per_run(locomote) -> None:
    cfg, result = locomote
    data = result.dataset
    ticks = data.table("ticks")
    assert set(ticks["run"].unique()) == {"forward", "in_place_hop", "walkready"}
    for column in ("timestamp", "cycle", "segment", "zmp_inside", "trunk_up_z",
                   "q_cmd_r_knee_rad", "q_r_knee_rad", "com_world_x_m", "l_foot_tilt_deg",
                   "r_foot_points", "cop_x_m", "cop_margin_m", "cpg_phase_error_rad",
                   "walk_speed_scale"):
        assert column in ticks.columns
    walking = ticks.filter(ticks["segment"] == "walk")
    assert walking["walk_speed_scale"].is_nan().sum() == 0  # the CPG's state on walk ticks
    assert hop_cpg_nan(ticks)
    hop = ticks.filter(ticks["run"] == "in_place_hop")
    assert set(hop["cycle"].unique()) == {-1, 0}  # one cycle, and the pages around it
    assert set(hop["segment"].unique()) >= {"walk_ready", "in_place_hop", "hold"}
    summaries = data.json("summaries")
    assert set(summaries["walk"]) == {"forward"}
    for key in ("stance_foot_tilt_deg_median", "double_support_fraction",
                "cop_margin_mm_median", "slowed_fraction", "cpg_coupling_max_rad_s"):
        assert key in summaries["walk"]["forward"]
    assert summaries["mode"]["in_place_hop"]["cycles"] == 1
    assert "flight_s_per_cycle" in summaries["mode"]["in_place_hop"]
    # The stock run: the real robot's page, standing, so Robotis' loop plays no get-up.
    stock = summaries["stock"]["walkready"]
    assert stock["played"] == ["walkready"] and stock["attempts"] == []
    assert stock["ended_standing"] and not stock["fell"]
    assert set(ticks.filter(ticks["run"] == "walkready")["segment"].unique()) == {
        "walkready", "hold"}
    assert data.config["stock_motion_file_sha256"] == stock_file_sha256()
    snapshots = data.table("snapshots")
    assert snapshots.height == 3 + 3 + 3 and snapshots["png"][0][:4] == b"\x89PNG"
    names = sorted(p.stem for p in data.episodes())
    assert names == ["mode_in_place_hop", "stock_walkready", "walk_forward"]


def test_mcap_episode_holds_joint_states_commands_stability_frames_and_scene(locomote) -> None:
    _, result = locomote
    path = next(p for p in result.dataset.episodes() if p.stem == "walk_forward")
    counts: dict[str, int] = {}
    with path.open("rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for _, channel, _, decoded in reader.iter_decoded_messages():
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            if channel.topic == "/tf":
                frame = decoded.transforms[0]
                assert (frame.parent_frame_id, frame.child_frame_id) == ("world", "body")
                assert len(decoded.transforms) == 21  # the trunk and 20 joints
    ticks = result.dataset.table("ticks").filter(pl.col("run") == "forward")
    assert counts == {"/joint_states": ticks.height, "/joint_commands": ticks.height,
                      "/stability": ticks.height, "/tf": len(tf_ticks(ticks["timestamp"], 0.008)),
                      "/scene": 1}


def test_walk_is_measured_along_the_initial_facing(locomote) -> None:
    _, result = locomote
    walk = result.dataset.json("summaries")["walk"]["forward"]
    assert walk["forward_speed_mps"] > 0.0  # a short forward walk moves forward
    assert not walk["fell"]
    assert 0.0 <= walk["zmp_in_support_fraction"] <= 1.0


def test_same_config_reuses_the_dataset(locomote) -> None:
    cfg, result = locomote
    again = run_pipeline(cfg, Lake(cfg.lake.root)).single("locomote")
    assert again.reused and again.dataset.id == result.dataset.id


def test_every_mode_basic_and_stock_run_runs_in_each_evaluation_world() -> None:
    """Table I robust: robust_tasks builds each world as locomo.replay --perturbation does, and
    an unknown perturbation name is refused naming the key."""
    from omegaconf import OmegaConf

    from locomo.motions.runs import robust_tasks
    from locomo.sim.perturb import perturbed

    cfg = compose_config(["+experiment=paper2"])
    robot, env = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env)
    motion = OmegaConf.to_object(cfg.motion)
    evaluation = OmegaConf.to_object(cfg.perturbations).evaluation
    tasks = robust_tasks(robot, env, motion, 0, evaluation)
    assert len(tasks) == len(evaluation) * (len(motion.modes) + len(motion.basics)
                                            + len(motion.stock))
    assert {t.name for t in tasks if t.kind == "stock"} == set(motion.stock) and motion.stock
    half = next(t for t in tasks if t.perturbation == "time_step_50pct")
    assert half.env == perturbed(robot, env, 0, evaluation["time_step_50pct"])[1]
    assert half.env.physics.time_step_s == pytest.approx(0.0005)
    seeded = next(t for t in tasks if t.perturbation == "start_noise_seed101")
    assert seeded.seed == 101
    motion.robust_perturbations = ["friction_x2"]
    with pytest.raises(ValueError, match="motion.robust_perturbations: 'friction_x2'"):
        robust_tasks(robot, env, motion, 0, evaluation)


def test_one_override_leaves_the_stock_runs_out_and_their_reads_with_them() -> None:
    """motion.stock_runs=false: no stock task, and the id reads neither the stock list, the
    get-up loop nor the stock file (as if the stage had no stock runs)."""
    from omegaconf import OmegaConf

    loop = "motion.recovery.max_attempts=3"  # not its default: read where a run recovers
    cfg = compose_config(["+experiment=paper2", "motion.stock_runs=false", loop])
    motion = OmegaConf.to_object(cfg.motion)
    robot, env = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env)
    assert motion.stock and not [t for t in tasks_for(robot, env, motion, 0) if t.kind == "stock"]
    reads = STAGE.reads(cfg)
    assert "stock_motion_file_sha256" not in reads
    assert not {"stock", "stock_runs", "recovery"} & set(reads["motion"])
    on = STAGE.reads(compose_config(["+experiment=paper2", loop]))
    assert on["motion"]["stock"] and on["motion"]["recovery"]["max_attempts"] == 3
    assert on["stock_motion_file_sha256"]


def test_without_the_stock_file_the_error_names_it_and_the_override(
        monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    import locomo.motions.play as play

    missing = tmp_path / "motion_4096.bin"
    monkeypatch.setattr(play, "STOCK_MOTION_FILE", missing)
    with pytest.raises(ConfigError) as err:
        validate(compose_config(["+experiment=paper2"]))
    message = str(err.value)
    assert "\n" not in message and str(missing) in message
    assert "motion.stock_runs=false" in message
    validate(compose_config(["+experiment=paper2", "motion.stock_runs=false"]))


def test_a_corrupt_stock_page_names_the_reset_page_not_just_the_missing_page(
        monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    """Page 10 (`f up`) with a bad checksum is reset to blank on import, as Robotis loads it:
    the error says so."""
    import locomo.motions.play as play

    data = bytearray(play.STOCK_MOTION_FILE.read_bytes())
    data[10 * 512 + 100] ^= 0xFF
    corrupt = tmp_path / "motion_4096.bin"
    corrupt.write_bytes(bytes(data))
    monkeypatch.setattr(play, "STOCK_MOTION_FILE", corrupt)
    with pytest.raises(ConfigError) as err:
        validate(compose_config(["+experiment=paper2"]))
    message = str(err.value)
    assert "\n" not in message and "no page 'f up'" in message
    assert "pages reset to blank pages" in message and "10 (" in message
