"""docs/scripts/stock_fup_diagnosis.py: the per-step torque saturation and the squat-rise entry
state that docs/motions.md quotes for the stock f up, on hand-built ticks."""

import json
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from locomo.motions.runner import FloorContact

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "docs" / "scripts"))
import stock_fup_diagnosis as diagnosis  # noqa: E402

JOINTS = ["r_elbow", "l_elbow", "r_knee", "head_pan"]


def _tick(elbow: float, knee: float, margin_m: float, feet_n: float = 10.0) -> diagnosis.Tick:
    return diagnosis.Tick(np.array([elbow, 0.2, knee, 1.0]), margin_m, feet_n)


def test_a_group_counts_a_tick_when_any_of_its_servos_is_at_the_limit() -> None:
    fractions = np.array([[1.0, 0.1, 0.0, 1.0], [0.2, 0.995, 0.0, 0.0], [0.5, 0.5, 0.98, 0.0],
                          [0.0, 0.0, 0.0, 0.0]])
    shares = diagnosis.group_saturation(fractions, JOINTS)
    assert shares["elbows"] == 50.0  # ticks 0 and 1; head_pan is in no group
    assert shares["knees"] == 0.0  # 0.98 is under the 0.99 threshold
    assert shares["shoulders"] == 0.0  # no such joint here


def test_the_rise_step_entry_and_its_com_margins_are_read() -> None:
    steps = np.array([2, 2, 3, 3, 3, -1])
    t_s = np.arange(6) * 0.008 + 0.008
    pitch = np.radians([60.0, 50.0, 45.0, 30.0, 35.0, 35.0])
    rate = np.array([-1.0, -1.0, -0.5, 0.0, 0.4, 0.0])
    ticks = [_tick(1.0, 0.0, -0.05), _tick(0.5, 0.0, -0.02), _tick(0.0, 1.0, 0.01),
             _tick(0.0, 0.0, 0.03), _tick(0.0, 0.0, -0.01), _tick(0.0, 0.0, -0.2)]
    s = diagnosis.summarise(steps, t_s, pitch, rate, ticks, JOINTS)
    # traced steps 2 and 3 (0-based) are the docs' steps 3 and 4
    assert s["saturated_pct"]["step 3"]["elbows"] == 50.0
    assert s["saturated_pct"]["step 4"]["knees"] == pytest.approx(33.3)
    assert set(s["saturated_pct"]) == {"step 3", "step 4"}  # the hold (-1) is no page step
    assert s["rise_entry_s"] == pytest.approx(0.024)
    assert s["rise_entry_pitch_deg"] == pytest.approx(45.0)
    assert s["rise_entry_pitch_rate_rad_s"] == -0.5
    assert s["rise_min_pitch_deg"] == pytest.approx(30.0)
    assert s["rise_max_com_margin_mm"] == pytest.approx(30.0)
    assert s["rise_end_com_margin_mm"] == pytest.approx(-10.0)  # not the hold's -200


def test_a_run_that_never_reaches_the_rise_step_is_an_error() -> None:
    with pytest.raises(ValueError, match="never reached step 4"):
        diagnosis.summarise(np.array([0, 1]), np.array([0.008, 0.016]), np.zeros(2),
                            np.zeros(2), [_tick(0, 0, 0), _tick(0, 0, 0)], JOINTS)


def test_the_stock_page_worlds_are_nominal_the_evaluation_set_and_the_fresh_worlds() -> None:
    import stock_pages_worlds as pages

    names = pages.world_names()
    assert names[0] == "nominal" and len(names) == 17
    assert "torque_90pct" in names and "fresh torque_85pct" in names
    fresh = pages.setup_of("fresh torque_85pct")
    assert fresh.robot.torque_scale == pytest.approx(0.85)
    assert pages.setup_of("torque_90pct").robot.torque_scale == pytest.approx(0.9)


def test_a_row_counts_each_world_set_and_names_the_failures() -> None:
    import stock_pages_worlds as pages

    results = [pages.Result("f_up", "nominal", True, False, 2.696, []),
               pages.Result("f_up", "torque_90pct", False, False, None, []),
               pages.Result("f_up", "mass_105pct", True, False, 2.7, []),
               pages.Result("f_up", "fresh torque_85pct", False, False, None, []),
               pages.Result("b_up", "nominal", False, False, None, [])]
    assert pages.row("f_up", results) == (
        "| f_up | yes (2.70 s) | 1/2 (not: torque_90pct) | 1/2 (not: torque_90pct) "
        "| 0/1 (not: torque_85pct) | 0/1 (not: torque_85pct) |")


def test_the_feet_flight_is_their_first_unloaded_tick_and_their_next_loaded_one() -> None:
    t_s = np.arange(6) * 0.01
    assert diagnosis.feet_flight_s(t_s, np.array([5.0, 0.0, 0.0, 3.0, 0.0, 2.0])) == \
        (0.01, 0.03)
    assert diagnosis.feet_flight_s(t_s, np.array([5.0, 5.0, 0.0, 0.0, 0.0, 0.0])) == \
        (0.02, None)
    assert diagnosis.feet_flight_s(t_s, np.full(6, 1.0)) == (None, None)


def test_the_rise_feet_load_and_a_contactless_margin_reach_json_as_numbers_or_null() -> None:
    steps = np.array([3, 3, 3, 3])
    ticks = [_tick(0, 0, -np.inf, 0.0), _tick(0, 0, -np.inf, 4.0), _tick(0, 0, -np.inf, 0.0),
             _tick(0, 0, -np.inf, 0.0)]
    s = diagnosis.summarise(steps, np.arange(4) * 0.01, np.zeros(4), np.zeros(4), ticks, JOINTS)
    assert s["rise_feet_loaded_pct"] == 25.0
    assert s["rise_max_com_margin_mm"] is None and s["rise_end_com_margin_mm"] is None
    assert json.loads(json.dumps(s, allow_nan=False))["rise_end_com_margin_mm"] is None


def test_each_step_ends_at_its_last_tick_with_the_targets_commanded_there() -> None:
    steps = np.array([0, 0, 1, 1, 1, -1])
    t_s = np.arange(1, 7) * 0.008
    columns = {f"q_cmd_{j}_rad": np.radians(np.arange(6) * 10.0 + k)
               for k, j in enumerate(diagnosis.TARGET_JOINTS)}
    ends, targets = diagnosis.step_targets(steps, t_s, columns)
    assert ends == {"step 1": pytest.approx(0.016), "step 2": pytest.approx(0.04)}
    assert targets["step 1"]["r_elbow"] == 10.0 and targets["step 2"]["l_elbow"] == 41.0


def test_the_reader_takes_margin_and_feet_force_from_the_traced_floor_contact() -> None:
    """Contact rows as pybullet's getContactPoints: [3] the robot's link, [9] normal force."""
    class FakeWorld:
        last = SimpleNamespace(com_world_x_m=0.0, com_world_y_m=0.0)
        foot_soles = {7: None, 8: None}
        servos = SimpleNamespace(max_torque=[2.0, 4.0])

        def joint_torques(self) -> np.ndarray:
            return np.array([-2.0, 1.0])

    def contact(link: int, force_n: float) -> tuple:
        return (0, 0, 0, link, -1, (0, 0, 0), (0, 0, 0), (0, 0, 1), 0.0, force_n)

    floor = FloorContact([contact(7, 3.0), contact(8, 2.5), contact(3, 9.0)],
                         [(-0.1, -0.1), (0.1, -0.1), (0.1, 0.1), (-0.1, 0.1)])
    ticks: list[diagnosis.Tick] = []
    diagnosis._reader(ticks)(FakeWorld(), 0.008, floor)
    (tick,) = ticks
    assert tick.feet_force_n == 5.5  # the hand's (link 3) 9 N is not the feet's
    assert tick.com_margin_m == pytest.approx(0.1)
    assert tick.torque_fraction.tolist() == [1.0, 0.25]


def test_an_attempts_row_lists_each_get_up_with_its_fall_flags() -> None:
    import stock_pages_worlds as pages

    attempts = [{"page": "f up", "start_s": 3.32, "flag_before": "FORWARD",
                 "flag_after": "STANDUP", "trunk_up_z_after": 0.97}]
    assert pages.attempts_row(pages.Result("f_up", "torque_90pct", True, True, 6.02,
                                           attempts)) == \
        "| f_up | torque_90pct | yes | yes | 6.02 s | 1 | FORWARD at 3.32 s -> 'f up' -> STANDUP |"
    assert pages.attempts_row(pages.Result("b_up", "nominal", False, False, None, [])) == \
        "| b_up | nominal | NO | no | - | 0 | none |"


def test_a_row_counts_a_world_that_fell_on_the_way_as_ended_standing_but_not_stood() -> None:
    """The report's robust rule (stood = ended standing and did not fall) beside the looser
    ended standing."""
    import stock_pages_worlds as pages

    results = [pages.Result("f_up", "nominal", True, False, 2.7, []),
               pages.Result("f_up", "torque_90pct", True, True, 6.02, []),
               pages.Result("f_up", "mass_105pct", True, False, 2.7, []),
               pages.Result("f_up", "fresh torque_85pct", False, False, None, []),
               pages.Result("f_up", "fresh mass_108pct", True, False, 2.7, [])]
    assert pages.row("f_up", results) == (
        "| f_up | yes (2.70 s) | 2/2 | 1/2 (not: torque_90pct) | 1/2 (not: torque_85pct) "
        "| 1/2 (not: torque_85pct) |")
