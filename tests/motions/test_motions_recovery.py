"""Robotis' fall flag (MotionManager::Process: the 30-reading mean of the CM-730's forward
accelerometer word against 390 / 580) and the demo's get-up loop (StatusCheck::Check) as the
play CLI's opt-in --recover."""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pytest

from locomo.motions.play import STOCK_MOTION_FILE as STOCK
from locomo.motions.play import main, recover
from locomo.motions.recovery import (
    ACCEL_WINDOW_SIZE,
    BACKWARD,
    FORWARD,
    STANDARD_GRAVITY_MPS2,
    STANDUP,
    FallFlag,
    RecoveryConfig,
    fall_state,
    fb_accel_reading,
)
from locomo.robots.spec import load_robot_spec
from locomo.sim.config import load_env_config
from locomo.sim.world import World

G = STANDARD_GRAVITY_MPS2


def test_the_reading_is_512_at_0_g_and_128_units_per_g_clipped_to_10_bits() -> None:
    assert [fb_accel_reading(a) for a in (0.0, -G, G, -5 * G, 5 * G)] == [512, 384, 640, 0, 1023]


def test_the_limits_are_robotis_390_and_580() -> None:
    assert [fall_state(r) for r in (389, 390, 580, 581)] == [FORWARD, STANDUP, STANDUP, BACKWARD]


def test_the_flag_follows_the_30_reading_mean_not_one_reading() -> None:
    flag = FallFlag()
    flag.update(0.0)  # the ring starts full of the first reading
    assert flag.update(-G) == STANDUP  # one face-down reading moves the mean by 4 units
    states = [flag.update(-G) for _ in range(ACCEL_WINDOW_SIZE)]
    # mean 512 - 128 n / 30 < 390 from the 29th face-down reading on (n = 29: 388)
    assert states.index(FORWARD) == 27 and states[-1] == FORWARD and flag.name == "FORWARD"


@pytest.mark.parametrize(("posture", "state"),
                         [("prone", FORWARD), ("supine", BACKWARD), ("standing", STANDUP)])
def test_the_model_lying_or_standing_sets_robotis_flag(posture: str, state: int) -> None:
    """From the trunk IMU's forward specific force, holding the posture for 0.4 s."""
    robot = load_robot_spec("darwin_op")
    flag = FallFlag()
    with World(robot, load_env_config("flat")) as world:
        world.reset(posture)
        hold = np.asarray(world.joint_positions())
        states = []
        for _ in range(50):
            world.set_joint_targets(hold)
            states.append(flag.update(world.step().acc_x_mps2))
    assert states[-ACCEL_WINDOW_SIZE:] == [state] * ACCEL_WINDOW_SIZE


@pytest.mark.parametrize(("argv", "message"), [
    (["--recover", "0"], "error: overrides: motion.recovery.max_attempts=0 is out of range"),
    (["--recover", "lots"], "error: overrides: "),
    (["--recover", "motion.recovery.forward_page=fly"],
     "error: motion.recovery.forward_page: no page 'fly' in "),
    (["--recover", "2", "motion.recovery.forward_page=get_up_prone",
      "motion.recovery.backward_page=sink"],
     "error: motion.recovery.backward_page: no page 'sink' in "),
])
def test_bad_recovery_input_exits_2_in_one_line_naming_the_key(
        argv: list[str], message: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["darwin_op", "--page", "walk_ready", *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and err.startswith(message)
    if "lots" in argv:
        assert "max_attempts" in err


def test_a_standing_robot_makes_no_attempt(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["darwin_op", "--page", "walk_ready", "--hold-s", "0.2", "--json", "--recover",
            "motion.recovery.forward_page=get_up_prone",
            "motion.recovery.backward_page=get_up_supine"]
    assert main(argv) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["attempts"] == [] and result["ended_standing"] is True


def test_without_recover_a_fallen_robot_stays_down(capsys: pytest.CaptureFixture[str]) -> None:
    """Off by default: a page that leaves the robot lying is not followed by a get-up."""
    assert main(["darwin_op", "--page", "init", "--from", "prone", "--hold-s", "0.2",
                 "--json"]) == 1
    assert json.loads(capsys.readouterr().out)["attempts"] == []


@pytest.mark.slow
def test_stock_f_up_with_robotis_recovery_stands_at_90pct_torque(
        capsys: pytest.CaptureFixture[str]) -> None:
    """The single-shot miss (test_stock_motion_file's strict xfail) stands when, as on the real
    robot, the demo's StatusCheck plays `f up` again on the fall flag."""
    code = main([str(STOCK), "--page", "f up", "--from", "prone", "--perturbation",
                 "torque_90pct", "--recover", "--json"])
    result = json.loads(capsys.readouterr().out)
    assert code == 0 and result["ended_standing"] is True
    first = result["attempts"][0]
    assert (first["page"], first["flag_before"]) == ("f up", "FORWARD")
    assert result["attempts"][-1]["flag_after"] == "STANDUP"
    assert result["time_to_stand_s"] > first["start_s"]


class _FakeTicker:
    """What recover() reads of play's ticker: the flag, the world's clock and blow-up, the
    trace; each chain sets the flag to the next of `after`."""

    def __init__(self, state: int, after: list[int], instability: str | None = None) -> None:
        self.flag = FallFlag()
        self.flag.state = state
        self.after, self.played = after, []
        self.world = SimpleNamespace(t_s=1.0, instability=instability)
        self.trace = SimpleNamespace(columns={"trunk_up_z": [0.0]})

    def chain(self, page: str) -> None:
        self.played.append(page)
        self.flag.state = self.after.pop(0)
        self.world.t_s += 3.0


@pytest.mark.parametrize(("state", "after", "instability", "pages"), [
    (FORWARD, [FORWARD, FORWARD, FORWARD], None, ["f up", "f up"]),  # bounded by max_attempts
    (BACKWARD, [FORWARD, STANDUP], None, ["b up", "f up"]),  # each chosen by the flag
    (STANDUP, [], None, []),
    (FORWARD, [STANDUP], "NaN in the state", []),  # a blown-up world gets no get-up
])
def test_the_loop_plays_the_get_up_the_flag_names_until_standup_or_the_bound(
        state: int, after: list[int], instability: str | None, pages: list[str]) -> None:
    ticker = _FakeTicker(state, after, instability)
    attempts = recover(ticker, RecoveryConfig(max_attempts=2))  # type: ignore[arg-type]
    assert ticker.played == pages == [a["page"] for a in attempts]
    assert [a["start_s"] for a in attempts] == [1.0 + 3.0 * n for n in range(len(pages))]
    if state == BACKWARD:
        assert [(a["flag_before"], a["flag_after"]) for a in attempts] == \
            [("BACKWARD", "FORWARD"), ("FORWARD", "STANDUP")]


def test_motion_recovery_at_its_default_leaves_the_locomote_reads_as_before() -> None:
    """motion.recovery was added after locomote datasets were made: at its default it is left
    out of the reads (their ids stay); any other value is in them."""
    from locomo.config import compose_config
    from locomo.reads import config_part

    cfg = compose_config(["+experiment=paper2"])
    assert "recovery" not in config_part(cfg, "motion")["motion"]
    changed = compose_config(["+experiment=paper2", "motion.recovery.max_attempts=3"])
    assert config_part(changed, "motion")["motion"]["recovery"]["max_attempts"] == 3


def test_a_non_finite_reading_is_a_failed_read_that_leaves_the_flag() -> None:
    flag = FallFlag()
    assert flag.update(float("nan")) == STANDUP  # nothing read yet
    flag.update(-G)
    assert [flag.update(v) for v in (float("nan"), float("inf"))] == [FORWARD, FORWARD]
