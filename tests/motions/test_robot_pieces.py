"""A run whose robot lacks a piece its experiment needs stops before the first stage, with one
line naming the robot and the piece (the motion checks of locomote and generate, Stage.checks)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from locomo.config import ConfigError, compose_config, validate
from locomo.motions.cpg import CpgWalker
from locomo.stages import get_stage

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize(("overrides", "message"), [
    (["+experiment=walk", "robot=hoap1"],
     r"^robot hoap1 has no walking defaults \(motion.walk_runs needs them: "
     r"conf/motion/robot_walk/hoap1.yaml\)$"),
    (["+experiment=paper2", "robot=op3"],
     r"^robot op3 has no page library \(motion.modes needs one: conf/motion/pages/op3.yaml\)$"),
    (["+experiment=walk", "robot=op3", "~robot.joint_roles.l_knee"],
     r"^robot op3 has no joint role l_knee \(the CPG walk needs it; declare it in joint_roles\)$"),
    (["+experiment=standup", "robot=op3", "~robot.joint_roles.r_hip_pitch"],
     r"^robot op3 has no joint role r_hip_pitch \(the stand-up library needs it; "),
    (["+experiment=standup", "motion.knee_deg=[]"],
     r"^robot hoap1 has no stand-up defaults \(motion.knee_deg is empty: "
     r"conf/motion/robot_standup/hoap1.yaml\)$"),
    (["+experiment=standup", "robot=op3", "motion.hip_pitch_deg=[-150,-95]"],
     r"^motion.hip_pitch_deg: \[-150.0, -95.0\] passes robot op3's [lr]_hip_pitch limits "),
    (["+experiment=walk", "robot=op3", "+motion.walk.pose_deg.r_hip_pitch=3"],
     r"^cpg_walk: pose_deg: 'r_hip_pitch' is a leg joint or not a joint of robot op3"),
])
def test_missing_piece_is_one_line_naming_robot_and_piece(overrides: list[str],
                                                          message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        validate(compose_config(overrides))


@pytest.mark.parametrize("robot", ["darwin_op", "op3"])
def test_the_walk_check_builds_no_walker(robot: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """The start check validates the walking defaults against the robot (roles, leg shape,
    pose) without constructing a CpgWalker, whose oscillators no check needs."""
    def no_walker(*_: object) -> None:
        raise AssertionError("the config check built a CpgWalker")

    monkeypatch.setattr(CpgWalker, "__init__", no_walker)
    validate(compose_config(["+experiment=walk", f"robot={robot}"]))


@pytest.mark.parametrize("robot", ["darwin_op", "op3"])
def test_walk_experiment_composes_for_any_robot_with_walking_defaults(robot: str) -> None:
    cfg = compose_config(["+experiment=walk", f"robot={robot}"])
    validate(cfg)
    assert list(cfg.motion.walk_runs) == ["forward", "turn", "strafe"]
    assert not cfg.motion.modes and not cfg.motion.basics
    assert bool(cfg.motion.pages) == (robot == "darwin_op")  # op3 walks without a page library


def test_the_command_line_stops_before_any_stage(tmp_path: Path) -> None:
    done = subprocess.run(
        [sys.executable, "-m", "locomo", "+experiment=walk", "robot=hoap1",
         f"lake.root={tmp_path / 'lake'}", f"hydra.run.dir={tmp_path / 'run'}"],
        cwd=REPO, capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode != 0
    assert done.stderr.strip().splitlines()[-1] == (
        "locomo: error: robot hoap1 has no walking defaults (motion.walk_runs needs them: "
        "conf/motion/robot_walk/hoap1.yaml)")
    assert not list((tmp_path / "lake").rglob("*.parquet"))  # no stage ran


@pytest.mark.parametrize("robot", ["hoap1", "op3"])
def test_the_training_chair_is_the_robots_own(robot: str) -> None:
    # The robot's stand-up defaults carry its training chair; train_env takes it from there.
    cfg = compose_config(["+experiment=standup", f"robot={robot}"])
    assert cfg.train_env.chair_height_mm == cfg.motion.training_chair_height_mm == 120.0
    lower = compose_config(["+experiment=standup", f"robot={robot}",
                            "motion.training_chair_height_mm=100"])
    assert lower.train_env.chair_height_mm == 100.0
    reads = get_stage("generate").reads(lower)
    assert reads["train_env"]["chair_height_mm"] == 100.0


def test_a_registered_robot_without_standup_defaults_stops_at_start(tmp_path: Path) -> None:
    """The three robots all have conf/motion/robot_standup/<robot>.yaml, so a fourth is made: a
    copy of OP3's spec named toy (in its own config dir) registered through `plugins`, with no
    stand-up defaults. `+experiment=standup` on it ends with the one missing-piece line."""
    conf = tmp_path / "conf" / "robot"
    conf.mkdir(parents=True)
    op3 = (REPO / "conf" / "robot" / "op3.yaml").read_text()
    assert "\nname: op3\n" in op3
    (conf / "toy.yaml").write_text(op3.replace("\nname: op3\n", "\nname: toy\n"))
    done = subprocess.run(
        [sys.executable, "-m", "locomo", "--config-dir", str(tmp_path / "conf"),
         "+experiment=standup", "robot=toy", "+plugins.robot.toy=locomo.robots.op3:ROBOT",
         f"lake.root={tmp_path / 'lake'}", f"hydra.run.dir={tmp_path / 'run'}"],
        cwd=REPO, capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 2, done.stderr[-2000:]
    assert "Traceback" not in done.stderr
    assert done.stderr.strip().splitlines() == [
        "locomo: error: robot toy has no stand-up defaults (motion.hip_pitch_deg is empty: "
        "conf/motion/robot_standup/toy.yaml)"]
    assert not list((tmp_path / "lake").rglob("*.parquet"))  # no stage ran
