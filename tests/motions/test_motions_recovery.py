"""Robotis' fall flag (MotionManager::Process: the 30-reading mean of the CM-730's forward
accelerometer word against 390 / 580) and the demo's get-up loop (StatusCheck::Check) as the
play CLI's opt-in --recover."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from locomo.motions.play import STOCK_MOTION_FILE as STOCK
from locomo.motions.play import get_up_loop, main, parser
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
from locomo.robots.darwin_op import sphere_hands_overrides
from locomo.robots.spec import load_robot_spec
from locomo.sim.config import load_env_config
from locomo.sim.world import World

G = STANDARD_GRAVITY_MPS2


def test_the_reading_is_512_at_0_g_and_128_units_per_g_clipped_to_10_bits() -> None:
    assert [fb_accel_reading(a) for a in (0.0, -G, G, -5 * G, 5 * G)] == [512, 384, 640, 0, 1023]


def test_the_limits_are_robotis_390_and_580() -> None:
    assert [fall_state(r) for r in (389, 390, 580, 581)] == [FORWARD, STANDUP, STANDUP, BACKWARD]


@pytest.mark.parametrize(("pitch_deg", "state"), [
    (70.0, STANDUP), (75.0, FORWARD),  # face down: FORWARD from ~72 deg (reading < 390)
    (-30.0, STANDUP), (-35.0, BACKWARD),  # face up: BACKWARD from ~32 deg (reading > 580)
])
def test_the_flag_needs_the_trunk_pitched_as_far_as_the_docs_say(pitch_deg: float,
                                                                 state: int) -> None:
    """A trunk pitched forward (+) or back (-) at rest: its forward axis reads -g sin(pitch)."""
    flag = FallFlag()
    acc_forward_mps2 = -G * math.sin(math.radians(pitch_deg))
    assert [flag.update(acc_forward_mps2) for _ in range(ACCEL_WINDOW_SIZE)][-1] == state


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
    (["--recover", "--max-attempts", "0"],
     "error: overrides: motion.recovery.max_attempts=0 is out of range"),
    (["--recover", "--max-attempts", "2.5"], "error: --max-attempts: '2.5' must be an integer"),
    (["--recover", "--max-attempts", "lots"],
     "error: --max-attempts: 'lots' must be an integer"),
    (["--recover", "motion.recovery.gap_s=-0.1"],
     "error: overrides: motion.recovery.gap_s=-0.1 is out of range"),
    (["--recover", "motion.recovery.forward_page=fly"],
     "error: motion.recovery.forward_page: no page 'fly' in "),
    (["--recover", "--max-attempts", "2", "motion.recovery.forward_page=get_up_prone",
      "motion.recovery.backward_page=sink"],
     "error: motion.recovery.backward_page: no page 'sink' in "),
    (["motion.recovery.max_attempts=3"],
     "error: motion.recovery.max_attempts=3: motion.recovery is used only with --recover"),
    (["+motion.recovery.gap_s=0.1"],
     "error: +motion.recovery.gap_s=0.1: motion.recovery is used only with --recover"),
    (["--max-attempts", "3"], "error: --max-attempts: used only with --recover"),
])
def test_bad_recovery_input_exits_2_in_one_line_naming_the_key(
        argv: list[str], message: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["darwin_op", "--page", "walk_ready", *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and err.startswith(message)


def test_recover_takes_no_value_so_the_library_after_it_stays_the_library() -> None:
    args = parser().parse_intermixed_args(["--page", "f up", "--recover", "darwin_op"])
    assert (args.library, args.recover, args.max_attempts) == ("darwin_op", True, None)


def test_a_standing_robot_makes_no_attempt(capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["darwin_op", "--page", "walk_ready", "--hold-s", "0.2", "--json", "--recover",
            "motion.recovery.forward_page=get_up_prone",
            "motion.recovery.backward_page=get_up_supine"]
    assert main(argv) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["attempts"] == [] and result["ended_standing"] is True


def test_without_recover_a_fallen_robot_stays_down(capsys: pytest.CaptureFixture[str]) -> None:
    """Off by default: a page that leaves the robot lying face down is not followed by a
    get-up; the same run with --recover is (`init` as the forward get-up, to keep it short),
    and `played` lists the page twice."""
    argv = ["darwin_op", "--page", "init", "--from", "prone", "--hold-s", "0.2", "--json"]
    assert main(argv) == 1
    alone = json.loads(capsys.readouterr().out)
    assert alone["attempts"] == [] and alone["played"] == ["init"]
    assert main([*argv, "--recover", "--max-attempts", "1",
                 "motion.recovery.forward_page=init", "motion.recovery.backward_page=init"]) == 1
    looped = json.loads(capsys.readouterr().out)
    assert [(a["page"], a["flag_before"], a["flag_after"]) for a in looped["attempts"]] == \
        [("init", "FORWARD", "FORWARD")]
    assert looped["played"] == ["init", "init"]
    assert looped["duration_s"] > alone["duration_s"]


@pytest.mark.slow
def test_stock_f_up_with_robotis_recovery_stands_at_90pct_torque(
        capsys: pytest.CaptureFixture[str]) -> None:
    """A real fall the loop recovers: on the sphere hands (before issue 15 item 3) `f up` tips
    over face down at 90 % torque (test_stock_motion_file's negative control), and, as on the
    real robot, the demo's StatusCheck plays it again on the fall flag. (On the forearm-end
    hands it stands in one shot there: run runs/2026-12-18/handstand_paper2.)"""
    code = main([str(STOCK), "--page", "f up", "--from", "prone", "--perturbation",
                 "torque_90pct", *sphere_hands_overrides(), "--recover", "--json"])
    result = json.loads(capsys.readouterr().out)
    assert code == 0 and result["ended_standing"] is True
    # The first rise stood and tipped over face down: ended standing, but not without a fall
    # (the report's robust rule counts this world as a miss; docs/motions.md).
    assert result["fell"] is True and result["played"] == ["f up", "f up"]
    first = result["attempts"][0]
    assert (first["page"], first["flag_before"]) == ("f up", "FORWARD")
    assert result["attempts"][-1]["flag_after"] == "STANDUP"
    assert result["time_to_stand_s"] > first["start_s"]


class _FakePlayer:
    """A GetUpPlayer: each chain takes 3 s and sets the flag to the next of `after`; a hold
    takes its time and, given `after_gap`, sets the flag to the next of those."""

    def __init__(self, state: int, after: list[int], blown_up: bool = False,
                 after_gap: list[int] | None = None) -> None:
        self.flag = FallFlag()
        self.flag.state = state
        self.after, self.after_gap, self.played = after, after_gap, []
        self.t_s, self.blown_up, self.trunk_up_z = 1.0, blown_up, 0.0
        self.holds: list[float] = []

    def chain(self, page: str) -> None:
        self.played.append(page)
        self.flag.state = self.after.pop(0)
        self.t_s += 3.0

    def hold(self, duration_s: float) -> None:
        self.holds.append(duration_s)
        self.t_s += duration_s
        if self.after_gap is not None:
            self.flag.state = self.after_gap.pop(0)


@pytest.mark.parametrize(("state", "after", "blown_up", "pages"), [
    (FORWARD, [FORWARD, FORWARD, FORWARD], False, ["f up", "f up"]),  # bounded by max_attempts
    (BACKWARD, [FORWARD, STANDUP], False, ["b up", "f up"]),  # each chosen by the flag
    (STANDUP, [], False, []),
    (FORWARD, [STANDUP], True, []),  # a blown-up world gets no get-up
])
def test_the_loop_plays_the_get_up_the_flag_names_until_standup_or_the_bound(
        state: int, after: list[int], blown_up: bool, pages: list[str]) -> None:
    ticker = _FakePlayer(state, after, blown_up)
    attempts = get_up_loop(ticker, RecoveryConfig(max_attempts=2))
    assert ticker.played == pages == [a["page"] for a in attempts]
    assert [a["start_s"] for a in attempts] == [1.0 + 3.0 * n for n in range(len(pages))]
    if state == BACKWARD:
        assert [(a["flag_before"], a["flag_after"]) for a in attempts] == \
            [("BACKWARD", "FORWARD"), ("FORWARD", "STANDUP")]


def test_the_gap_is_held_before_each_get_up_and_the_flag_read_after_it() -> None:
    ticker = _FakePlayer(FORWARD, [FORWARD, STANDUP], after_gap=[FORWARD, BACKWARD])
    attempts = get_up_loop(ticker, RecoveryConfig(gap_s=0.5))
    assert ticker.holds == [0.5, 0.5] and ticker.played == ["f up", "b up"]
    assert [(a["flag_before"], a["start_s"]) for a in attempts] == \
        [("FORWARD", 1.5), ("BACKWARD", 5.0)]
    # A robot the flag reads standing once the gap is over gets no get-up.
    settled = _FakePlayer(FORWARD, [], after_gap=[STANDUP])
    assert get_up_loop(settled, RecoveryConfig(gap_s=0.1)) == [] and settled.holds == [0.1]


def test_motion_recovery_is_read_by_locomote_and_left_out_at_its_default() -> None:
    """The stock runs with `recover` play the get-up loop, so changing motion.recovery changes
    the locomote id; at its default it is left out of the reads (reads.ADDED_AT_DEFAULT), and
    the ids are those of tests/sim/test_servo_torque_model.py."""
    from locomo.config import compose_config
    from locomo.lake.ids import dataset_id
    from locomo.stages import get_stage

    stage = get_stage("locomote")
    ids = {changes: dataset_id(stage.name, stage.schema_version, stage.reads(compose_config(
        ["+experiment=paper2", "workers=2", *changes])), {})
        for changes in ((), ("motion.recovery.max_attempts=5",), ("motion.recovery.gap_s=0.5",))}
    assert ids[()] == ids[("motion.recovery.max_attempts=5",)] == "a2942ddafef6716fd251"
    assert ids[("motion.recovery.gap_s=0.5",)] != ids[()]


def test_a_non_finite_reading_is_a_failed_read_that_leaves_the_flag() -> None:
    flag = FallFlag()
    assert flag.update(float("nan")) == STANDUP  # nothing read yet
    flag.update(-G)
    assert [flag.update(v) for v in (float("nan"), float("inf"))] == [FORWARD, FORWARD]
