"""Motion manager FSM: interpolation at exact ticks, repeat/next/exit, stop, ZMP actions."""

from __future__ import annotations

from collections.abc import Mapping

import pytest
from motions_helpers import two_joint_library

from locomo.motions.pages import MotionManager, Page, PageLibrary, Step

TICK = 0.01
START = {"a": 0.0, "b": 0.0, "c": 7.0}
INSIDE = {
    "zmp_x_m": 0.0,
    "zmp_y_m": 0.0,
    "support_polygon": [(-0.1, -0.1), (0.1, -0.1), (0.1, 0.1), (-0.1, 0.1)],
}
OUTSIDE = {**INSIDE, "zmp_x_m": 0.5}


def _play(
    manager: MotionManager, stability: list[Mapping | None] | None = None, limit: int = 1000
) -> list[dict[str, float]]:
    out = []
    for index in range(limit):
        zmp = None if stability is None else stability[min(index, len(stability) - 1)]
        q = manager.tick(START, zmp)
        if q is None:
            return out
        out.append(q)
    raise AssertionError("motion did not finish")


def _kinds(manager: MotionManager) -> list[str]:
    return [kind for _, kind, _ in manager.events]


def test_linear_interpolation_values_at_exact_ticks() -> None:
    manager = MotionManager(two_joint_library(main={"next": None}), TICK)
    manager.start("main")
    out = _play(manager)
    a = [q["a"] for q in out]
    b = [q["b"] for q in out]
    # Step 0: a 0 -> 1 in 5 ticks, then a 2-tick pause; step 1: a 1 -> -0.5, b 0 -> 2 in 3 ticks.
    assert a == pytest.approx([0.2, 0.4, 0.6, 0.8, 1.0, 1.0, 1.0, 0.5, 0.0, -0.5])
    assert b == pytest.approx([0.0] * 7 + [2 / 3, 4 / 3, 2.0])
    assert all(q["c"] == 7.0 for q in out)  # joints no page moves keep their start value
    assert manager.finished and manager.tick(START) is None
    assert _kinds(manager) == ["page_start", "page_end", "finished"]
    assert manager.t_s == pytest.approx(10 * TICK)


def test_first_keyframe_starts_from_the_current_positions() -> None:
    manager = MotionManager(two_joint_library(main={"next": None}), TICK)
    manager.start("main")
    first = manager.tick({"a": 2.0, "b": -1.0})
    assert first == pytest.approx({"a": 2.0 + (1.0 - 2.0) / 5, "b": -1.0})


def test_repeat_then_next_page_continues_from_the_last_targets() -> None:
    manager = MotionManager(two_joint_library(main={"repeat": 3}), TICK)
    manager.start("main")
    repeats_seen = []
    out = []
    while (q := manager.tick(START)) is not None:
        out.append(q)
        repeats_seen.append(manager.repeat_left)
    assert len(out) == 3 * 10 + 2  # three passes of main, then 'other' (2 ticks)
    # The second pass starts from the end of the first (a=-0.5), not from START.
    assert out[10]["a"] == pytest.approx(-0.5 + (1.0 + 0.5) / 5)
    assert out[-1] == pytest.approx({"a": -0.5, "b": 0.0, "c": 7.0})
    assert out[-2]["b"] == pytest.approx(1.0)  # other: b 2 -> 0 in two ticks
    assert _kinds(manager) == [
        "page_start", "repeat", "repeat", "page_end", "next", "page_start", "page_end", "finished"
    ]  # fmt: skip
    assert 3 in repeats_seen and 1 in repeats_seen


def test_state_is_exposed_while_playing() -> None:
    manager = MotionManager(two_joint_library(), TICK)
    manager.start("main")
    assert (manager.page, manager.step_index, manager.repeat_left) == ("main", 0, 1)
    for _ in range(7):
        manager.tick(START)
    assert (manager.page, manager.step_index) == ("main", 1)
    for _ in range(3):
        manager.tick(START)
    assert manager.page == "other"


def test_speed_scales_the_durations() -> None:
    manager = MotionManager(two_joint_library(main={"speed": 2.0, "next": None}), TICK)
    manager.start("main")
    out = _play(manager)
    # move 0.05 s -> 0.025 s = 2.5 -> 3 ticks (halves round up), pause 1 tick, move 1.5 -> 2 ticks.
    assert len(out) == 3 + 1 + 2
    assert out[2]["a"] == pytest.approx(1.0)


def test_request_stop_finishes_the_pass_then_goes_to_the_exit_page() -> None:
    manager = MotionManager(two_joint_library(main={"repeat": 5}), TICK)
    manager.start("main")
    for _ in range(3):
        manager.tick(START)
    manager.request_stop()
    out = _play(manager)
    assert len(out) == (10 - 3) + 4  # rest of the pass, then 'safe'
    assert out[-1] == pytest.approx({"a": 0.0, "b": 0.0, "c": 7.0})
    assert "exit" in _kinds(manager) and "repeat" not in _kinds(manager)


def test_zmp_log_records_each_violation_episode_and_keeps_playing() -> None:
    library = two_joint_library(main={"next": None})
    reference = MotionManager(library, TICK)
    reference.start("main")
    expected = _play(reference)
    manager = MotionManager(library, TICK, zmp_action="log", zmp_margin_m=0.0)
    manager.start("main")
    stability = [INSIDE, OUTSIDE, OUTSIDE, INSIDE, OUTSIDE, INSIDE]
    assert _play(manager, stability) == expected
    violations = [e for e in manager.events if e[1] == "zmp_violation"]
    assert [round(t / TICK) for t, _, _ in violations] == [2, 5]
    assert manager.zmp_violation_ticks == 3
    assert "zmp=(0.5, 0.0)" in violations[0][2]


def test_zmp_stop_ends_playing_on_the_violating_tick() -> None:
    manager = MotionManager(two_joint_library(), TICK, zmp_action="stop")
    manager.start("main")
    out = _play(manager, [INSIDE, INSIDE, INSIDE, OUTSIDE])
    assert len(out) == 3
    assert manager.finished
    assert _kinds(manager)[-2:] == ["zmp_violation", "stop"]


def test_zmp_exit_jumps_to_the_exit_page_from_the_last_targets() -> None:
    manager = MotionManager(two_joint_library(), TICK, zmp_action="exit")
    manager.start("main")
    out = _play(manager, [INSIDE, INSIDE, OUTSIDE])  # stays outside during the exit page
    assert len(out) == 2 + 4  # two ticks of main, then the 4-tick safe page
    last_main = out[1]["a"]
    assert last_main == pytest.approx(0.4)
    assert out[2]["a"] == pytest.approx(last_main * 0.75)  # safe: a -> 0 over 4 ticks
    assert out[-1]["a"] == pytest.approx(0.0)
    kinds = _kinds(manager)
    assert kinds.count("exit") == 1 and kinds.count("zmp_violation") == 1
    assert kinds[-2:] == ["page_end", "finished"]


def test_zmp_exit_without_an_exit_page_stops() -> None:
    manager = MotionManager(two_joint_library(main={"exit": None}), TICK, zmp_action="exit")
    manager.start("main")
    assert _play(manager, [OUTSIDE]) == []
    assert _kinds(manager)[-1] == "stop"


def test_zmp_margin_and_custom_check() -> None:
    near_edge = {**INSIDE, "zmp_x_m": 0.095}
    strict = MotionManager(two_joint_library(), TICK, zmp_action="stop", zmp_margin_m=0.01)
    strict.start("main")
    assert strict.tick(START, near_edge) is None  # 5 mm inside < 10 mm margin
    loose = MotionManager(two_joint_library(), TICK, zmp_action="stop", zmp_margin_m=0.0)
    loose.start("main")
    assert loose.tick(START, near_edge) is not None
    calls = []

    def never_inside(stability: Mapping) -> bool:
        calls.append(stability["tilt"])
        return False

    custom = MotionManager(two_joint_library(), TICK, zmp_action="stop", zmp_inside=never_inside)
    custom.start("main")
    assert custom.tick(START, {"tilt": 0.3}) is None and calls == [0.3]


def test_no_stability_means_no_check() -> None:
    manager = MotionManager(two_joint_library(main={"next": None}), TICK, zmp_action="stop")
    manager.start("main")
    assert len(_play(manager, None)) == 10


def test_errors() -> None:
    with pytest.raises(ValueError, match="zmp_action"):
        MotionManager(two_joint_library(), TICK, zmp_action="panic")
    manager = MotionManager(two_joint_library(), TICK)
    with pytest.raises(KeyError, match="no page 'missing'"):
        manager.start("missing")
    manager.start("main")
    with pytest.raises(ValueError, match="joint 'a' is not in current_q"):
        manager.tick({"b": 0.0})
    with pytest.raises(ValueError, match="missing key 'support_polygon'"):
        manager.start("main")
        manager.tick(START, {"zmp_x_m": 0.0, "zmp_y_m": 0.0})


def test_a_page_that_loops_on_itself_runs_until_stop_is_requested() -> None:
    loop = Page(name="loop", steps=(Step({"a": 1.0}, 0.02), Step({"a": 0.0}, 0.02)), next="loop")
    manager = MotionManager(PageLibrary({"loop": loop}, ("a", "b")), TICK)
    manager.start("loop")
    for _ in range(400):
        assert manager.tick(START) is not None
    manager.request_stop()
    assert len(_play(manager)) <= 4
