"""Robotis Action::Process step profile: sections, ramps, finish types, clamp, tick counts."""

from __future__ import annotations

import numpy as np
import pytest
from motions_helpers import two_joint_library

from locomo.motions.pages import MotionManager
from locomo.motions.robotis_action import MAX_SPEED_RAD_PER_TICK, section_ticks, step_profile


def _q(value: float) -> np.ndarray:
    return np.array([value])


def _profile(target: float, next_target: float | None = None, move: int = 20, accel: int = 4,
             pause: int = 0):
    """One joint from rest at 0 to target (next_target: the following step's target)."""
    return step_profile(last_q=_q(0.0), start_q=_q(0.0), target_q=_q(target),
                        next_q=_q(target if next_target is None else next_target),
                        start_speed=_q(0.0), move_ticks=move, accel_ticks=accel,
                        pause_ticks=pause)


def test_a_step_is_its_sections_with_one_hold_tick_before_each() -> None:
    profile = _profile(0.2)
    q = profile.targets[:, 0]
    assert len(q) == 20 + 3  # setup, PRE 4, hold, MAIN 12, hold, POST 4
    assert q[0] == 0.0  # the setup tick commands nothing new
    assert q[5] == q[4] and q[18] == q[17]  # the holds between sections
    assert q[-1] == pytest.approx(0.2) and q[-2] == 0.2  # target one tick before the end
    speed = np.diff(q)
    assert speed[0] < speed[1] < speed[2] < speed[3]  # PRE ramps up
    assert speed[6:17] == pytest.approx([speed[6]] * 11)  # MAIN at constant speed
    assert profile.end_speed[0] == 0.0  # the motion ends here: zero finish


def test_a_pause_holds_one_more_tick_and_finishes_at_zero_speed() -> None:
    profile = _profile(0.2, next_target=0.5, pause=6)
    assert len(profile.targets) == 20 + 3 + 1 + 6
    assert np.all(profile.targets[-7:, 0] == pytest.approx(0.2))
    assert profile.end_speed[0] == 0.0


def test_a_joint_that_keeps_going_keeps_its_speed_into_the_next_step() -> None:
    """Non-zero finish: POST keeps the main speed, the next step's PRE starts from it."""
    first = _profile(0.2, next_target=0.4)
    speed = np.diff(first.targets[:, 0])
    assert first.end_speed[0] == pytest.approx(speed[7]) and first.end_speed[0] > 0.0
    assert speed[-3] == pytest.approx(first.end_speed[0])  # no ramp down in POST
    second = step_profile(first.targets[-1], _q(0.2), _q(0.4), _q(0.4), first.end_speed, 20, 4, 0)
    assert second.targets[1, 0] - second.targets[0, 0] == pytest.approx(first.end_speed[0],
                                                                       rel=0.2)
    assert second.targets[-1, 0] == pytest.approx(0.4)


def test_ramps_shrink_to_fit_and_one_or_two_tick_moves_command_nothing() -> None:
    assert section_ticks(125, 32) == (125, 32)
    assert section_ticks(64, 32) == (64, 31) and section_ticks(5, 32) == (5, 2)
    assert section_ticks(2, 32) == (0, 0) and section_ticks(1, 32) == (0, 0)
    short = _profile(0.2, move=2)
    assert len(short.targets) == 3 and np.all(short.targets == 0.0)


def test_the_ramp_speed_is_clamped_but_the_step_still_ends_on_its_target() -> None:
    profile = _profile(1.5, move=25, accel=12)
    speed = np.diff(profile.targets[:, 0])
    assert np.max(speed[:12]) <= MAX_SPEED_RAD_PER_TICK + 1e-12  # PRE capped at 1023 units
    assert profile.targets[-1, 0] == pytest.approx(1.5)
    assert MAX_SPEED_RAD_PER_TICK / 0.008 == pytest.approx(3.68, abs=0.01)  # rad/s at 8 ms


def test_joints_that_do_not_move_hold_their_start() -> None:
    profile = step_profile(np.array([0.3, -0.1]), np.array([0.3, -0.1]), np.array([0.3, 0.4]),
                           np.array([0.3, 0.4]), np.zeros(2), 30, 8, 3)
    assert np.all(profile.targets[:, 0] == 0.3)
    assert profile.targets[-1, 1] == pytest.approx(0.4)


def test_the_manager_plays_pages_with_accel_s_with_the_profile() -> None:
    library = two_joint_library(main={"accel_s": 0.004}, other={"accel_s": 0.004})
    manager = MotionManager(library, tick_s=0.001)
    manager.start("main")
    rows, q = [], {"a": 0.0, "b": 0.0}
    while (targets := manager.tick(q)) is not None:
        q = targets
        rows.append((targets["a"], targets["b"]))
    # main: 50 + 3 ticks, pause 20 + 1; 30 + 3; then other: 20 + 3 (ramps of 4 ticks)
    assert len(rows) == 53 + 21 + 33 + 23
    assert rows[0] == (0.0, 0.0)  # setup tick
    assert 0.0 < rows[1][0] < 0.5 * 1.0 / 50  # a ramp starts slower than the linear 1/50
    assert rows[73] == pytest.approx((1.0, 0.0))  # end of the pause
    assert rows[-1] == pytest.approx((-0.5, 0.0))
