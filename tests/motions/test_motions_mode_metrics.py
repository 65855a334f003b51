"""Paper 2's measurements on hand-made per-tick columns (no physics)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from locomo.motions.locomotion import FallConfig, PageRunConfig
from locomo.motions.mode_metrics import (
    blown_up,
    cycle_displacements_m,
    facing_components,
    feet_summary,
    flight_per_cycle_s,
    longest_true_s,
    mode_summary,
    relock_summary,
    stood,
    time_to_stand_s,
    walk_summary,
)

DT = 0.008
PARTS = ("l_foot", "r_foot", "l_hand", "r_hand", "pelvis", "other")


def columns(n: int, heading_rad: float = 0.0, speed_mps: float = 0.0) -> dict[str, np.ndarray]:
    """A robot moving straight along `heading_rad`, upright, feet on the floor."""
    t = np.arange(1, n + 1) * DT
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    cols = {
        "t_s": t, "com_world_x_m": speed_mps * t * c, "com_world_y_m": speed_mps * t * s,
        "com_world_z_m": np.full(n, 0.2), "com_z_m": np.full(n, 0.2),
        "feet_yaw_rad": np.full(n, heading_rad), "trunk_yaw_rad": np.full(n, heading_rad),
        "trunk_up_z": np.ones(n), "trunk_front_z": np.zeros(n), "trunk_left_z": np.zeros(n),
        "cycle": np.full(n, -1), "zmp_inside": np.ones(n, dtype=bool),
        "segment": np.array(["walk"] * n),
    }
    for joint in ("l_knee", "r_knee"):
        cols[f"q_{joint}_rad"] = np.zeros(n)
    for part in PARTS:
        cols[f"floor_{part}"] = np.zeros(n, dtype=bool)
    cols["floor_l_foot"] = np.ones(n, dtype=bool)
    # Standing on the left foot, flat (4 contact points), the CoP 10 mm inside the support.
    cols |= {"force_floor_n": np.full(n, 30.0), "force_l_foot_n": np.full(n, 30.0),
             "force_r_foot_n": np.zeros(n), "l_foot_tilt_deg": np.zeros(n),
             "r_foot_tilt_deg": np.zeros(n), "l_foot_points": np.full(n, 4.0),
             "r_foot_points": np.zeros(n), "cop_margin_m": np.full(n, 0.01),
             "cpg_phase_error_rad": np.zeros(n), "cpg_coupling_rad_s": np.zeros(n),
             "walk_speed_scale": np.ones(n)}
    return cols


def test_displacement_is_along_the_initial_facing() -> None:
    cols = columns(101, heading_rad=math.radians(30), speed_mps=0.5)
    forward, left = facing_components(cols)
    assert forward[-1] == pytest.approx(0.5 * 100 * DT)
    assert np.allclose(left, 0.0, atol=1e-12)


def test_cycle_displacement_counts_each_pass_from_the_tick_before_it() -> None:
    cols = columns(40, speed_mps=1.0)
    cols["cycle"][10:20] = 0
    cols["cycle"][20:30] = 1
    forward, _ = facing_components(cols)
    assert cycle_displacements_m(cols, forward) == pytest.approx([10 * DT, 10 * DT])


def test_longest_run_and_flight_per_cycle() -> None:
    assert longest_true_s(np.array([1, 1, 0, 1, 1, 1, 0], dtype=bool), 0.5) == 1.5
    cols = columns(30)
    cols["cycle"][:15], cols["cycle"][15:] = 0, 1
    cols["floor_l_foot"][3:6] = False  # 3 ticks airborne in cycle 0, none in cycle 1
    assert flight_per_cycle_s(cols, DT) == pytest.approx([3 * DT, 0.0])


def test_backward_mode_reports_distance_travelled_backwards_as_positive() -> None:
    cols = columns(60, speed_mps=-0.5)
    cols["cycle"][:30], cols["cycle"][30:] = 0, 1
    cols["trunk_front_z"][:] = -1.0  # chest down: crawling
    run = PageRunConfig(pages=["x"], cycle_page="x", posture="crawl", direction=-1.0)
    summary = mode_summary(cols, run, FallConfig(), DT, 0.5, 0.2, 0.016)
    assert summary["cycles"] == 2
    assert summary["displacement_m_per_cycle"] == pytest.approx(0.5 * 30 * DT, rel=0.05)
    assert summary["displacement_bl_per_cycle"] == pytest.approx(
        summary["displacement_m_per_cycle"] / 0.5)
    assert not summary["fell"]


def test_losing_the_posture_or_rolling_over_is_a_fall() -> None:
    run = PageRunConfig(pages=["x"], cycle_page="x", posture="crawl")
    cols = columns(100)
    cols["cycle"][:] = 0
    cols["trunk_front_z"][:] = -1.0
    cols["trunk_front_z"][20:80] = 0.0  # chest horizontal for 0.48 s > lost_posture_s
    assert mode_summary(cols, run, FallConfig(), DT, 0.5, 0.2, 0.016)["fell"]
    cols["trunk_front_z"][:] = -1.0
    cols["trunk_front_z"][:5] = 0.0  # standing first, as every mode starts
    cols["cycle"][:5] = -1
    cols["trunk_left_z"][50] = 0.95  # on its side for one tick
    summary = mode_summary(cols, run, FallConfig(), DT, 0.5, 0.2, 0.016)
    assert summary["flipped"] and summary["fell"]


def test_going_down_after_the_cycles_is_the_way_back_not_a_fall_of_the_mode() -> None:
    run = PageRunConfig(pages=["x"], cycle_page="x", posture="crawl")
    cols = columns(100)
    cols["cycle"][:] = -1
    cols["cycle"][10:60] = 0  # ticks 60.. are the way back to standing
    cols["trunk_front_z"][:] = -1.0
    cols["trunk_front_z"][:10] = 0.0  # standing before the cycles, as every mode starts
    cols["trunk_left_z"][80] = 0.95  # rolls onto its side on the way back
    summary = mode_summary(cols, run, FallConfig(), DT, 0.5, 0.2, 0.016)
    assert not summary["fell"] and summary["down_on_way_back"]
    cols["trunk_left_z"][40] = 0.95  # ... and during a cycle
    assert mode_summary(cols, run, FallConfig(), DT, 0.5, 0.2, 0.016)["fell"]


def test_a_physics_blow_up_is_caught() -> None:
    cols = columns(50)
    assert not blown_up(cols)
    cols["com_world_x_m"][30:] += 0.3  # 0.3 m in one tick: 3.75 m/s over 0.08 s
    assert blown_up(cols)


def test_walk_summary_speeds_turn_rate_and_zmp_share() -> None:
    cols = columns(251, speed_mps=0.1)
    cols["trunk_yaw_rad"] = np.linspace(0.0, math.radians(40), 251)
    cols["zmp_inside"][:50] = False
    summary = walk_summary(cols, 250 * DT, FallConfig())
    assert summary["forward_speed_mps"] == pytest.approx(0.1, rel=1e-6)
    assert summary["turn_rate_deg_s"] == pytest.approx(40 / (250 * DT))
    assert summary["zmp_in_support_fraction"] == pytest.approx(201 / 251)
    assert not summary["fell"]


def test_time_to_stand_counts_from_the_end_of_the_cycles_to_the_final_upright_stretch() -> None:
    fall = FallConfig()
    cols = columns(100)
    cols["cycle"][:40] = 0
    cols["trunk_up_z"][:70] = 0.0  # crawling, then down and back up: upright from tick 70
    assert time_to_stand_s(cols, fall, 0.2) == pytest.approx(31 * DT)  # t[70] - t[39]
    cols["com_z_m"][95:] = 0.1  # sinks below 75 % of the standing COM height at the end
    assert time_to_stand_s(cols, fall, 0.2) is None
    get_up = columns(50)
    get_up["trunk_up_z"][:20] = 0.0  # lying, no cycles: counted from the start
    assert time_to_stand_s(get_up, fall, 0.2) == pytest.approx(21 * DT)  # t[20] - 0
    summary = mode_summary(get_up, PageRunConfig(pages=["x"]), fall, DT, 0.5, 0.2, 0.016)
    assert summary["ended_standing"] and summary["time_to_stand_s"] == pytest.approx(21 * DT)


def test_feet_summary_tilt_corners_double_support_and_cop_margin() -> None:
    cols = columns(100)
    cols["force_r_foot_n"][:40] = 10.0  # right foot loaded on 40 ticks: double support ...
    cols["force_r_foot_n"][40:50] = 2.0  # ... a graze below 10 % of the load is no stance
    cols["force_floor_n"] = cols["force_l_foot_n"] + cols["force_r_foot_n"]
    cols["r_foot_tilt_deg"][:40] = 6.0
    cols["r_foot_points"][:40] = 1.0  # on a corner
    cols["cop_margin_m"][:20] = 0.0  # CoP on the edge
    cols["cop_margin_m"][20:30] = np.nan  # no contact: not counted
    summary = feet_summary(cols, np.ones(100, dtype=bool))
    assert summary["double_support_fraction"] == pytest.approx(0.4)
    # 140 stance foot-ticks: 100 left at 0 deg, 40 right at 6 deg.
    assert summary["stance_foot_tilt_deg_median"] == 0.0
    assert summary["stance_single_point_fraction"] == pytest.approx(40 / 140)
    assert summary["stance_flat_fraction"] == pytest.approx(100 / 140)
    assert summary["cop_on_boundary_fraction"] == pytest.approx(20 / 90)
    assert summary["cop_margin_mm_median"] == pytest.approx(10.0)


def test_relock_time_is_from_the_kick_to_the_last_unlocked_tick() -> None:
    cols = columns(200)
    cols["segment"][:10] = "hold"  # the walk starts at tick 10
    kick = 10 + 50
    error_deg = np.zeros(200)
    error_deg[kick:kick + 30] = np.linspace(60.0, 1.5, 30)  # above 1 deg for 30 ticks
    error_deg[kick + 30:] = 0.5
    cols["cpg_phase_error_rad"] = np.radians(error_deg)
    cols["cpg_coupling_rad_s"][kick:kick + 30] = 5.0
    summary = relock_summary(cols, 50 * DT, DT)
    assert summary["phase_kick_error_deg"] == pytest.approx(60.0)
    assert summary["relock_s"] == pytest.approx(30 * DT)
    assert summary["cpg_coupling_max_rad_s"] == 0.0  # before the kick
    assert summary["phase_kick_coupling_peak_rad_s"] == 5.0
    cols["cpg_phase_error_rad"][-1] = 0.1  # unlocked at the end: never re-locked
    assert relock_summary(cols, 50 * DT, DT)["relock_s"] is None


@pytest.mark.parametrize(("ended_standing", "fell", "expected"), [
    (True, False, True),
    (True, True, False),  # stood, fell and got up again (a get-up loop's second attempt)
    (False, False, False),
    (False, True, False),
])
def test_stood_means_ended_standing_without_a_fall(ended_standing, fell, expected) -> None:
    assert stood({"ended_standing": ended_standing, "fell": fell}) is expected


def _pitched(cols: dict[str, np.ndarray], back_deg: np.ndarray) -> dict[str, np.ndarray]:
    """The columns with the trunk pitched `back_deg` (per tick) backwards from upright."""
    pitch = np.radians(back_deg)
    return cols | {"trunk_up_z": np.cos(pitch), "trunk_front_z": np.sin(pitch)}


def test_rising_from_the_back_through_45_to_50_deg_is_not_a_fall() -> None:
    """Stock `b up`'s rise (docs/motions.md): the trunk passes 45-50 deg leaning back, within the
    stand posture's 50 deg cone, while it only rises; the robot never went down."""
    back_deg = np.r_[np.linspace(90.0, 47.0, 60), np.full(20, 47.0), np.linspace(47.0, 5.0, 40),
                     np.full(30, 5.0)]
    cols = _pitched(columns(len(back_deg)), back_deg)
    summary = mode_summary(cols, PageRunConfig(pages=["b up"], start_posture="supine"),
                           FallConfig(), DT, 0.5, 0.2, 0.016)
    assert not summary["flipped"] and not summary["fell"] and summary["ended_standing"]


@pytest.mark.parametrize("least_back_deg", [44.0, 40.0])
def test_a_rise_that_stands_below_45_deg_back_then_lies_on_its_back_fell(
        least_back_deg: float) -> None:
    """The rule's boundary: the trunk enters the stand cone at 48 deg leaning back (down, not
    yet judged), rises to `least_back_deg` back (within the cone, not down: stood), then
    collapses onto its back: a fall. Judging only from ~32 deg back (Robotis' STANDUP band)
    would call it none."""
    back_deg = np.r_[np.linspace(90.0, 48.0, 40), np.linspace(48.0, least_back_deg, 20),
                     np.linspace(least_back_deg, 90.0, 20), np.full(30, 90.0)]
    cols = _pitched(columns(len(back_deg)), back_deg)
    summary = mode_summary(cols, PageRunConfig(pages=["b up"], start_posture="supine"),
                           FallConfig(), DT, 0.5, 0.2, 0.016)
    assert summary["flipped"] and summary["fell"] and not summary["ended_standing"]


def test_standing_then_tipping_onto_the_back_is_a_fall() -> None:
    """Regression control (passes on the older rule too): a run that starts standing is
    judged from its first tick."""
    back_deg = np.r_[np.zeros(40), np.linspace(0.0, 90.0, 30), np.full(30, 90.0)]
    cols = _pitched(columns(len(back_deg)), back_deg)
    summary = mode_summary(cols, PageRunConfig(pages=["x"]), FallConfig(), DT, 0.5, 0.2, 0.016)
    assert summary["flipped"] and summary["fell"]


def test_a_get_up_that_squats_upright_then_lies_face_down_fell() -> None:
    """Regression control (passes on the older rule too). As stock `f up` at 90 % torque: the
    trunk comes within the stand cone leaning forward in the squat (forward axis below
    horizontal), then the robot tips over and lies face down."""
    forward_deg = np.r_[np.linspace(90.0, 40.0, 50), np.linspace(40.0, 90.0, 30), np.full(40, 90.0)]
    cols = _pitched(columns(len(forward_deg)), -forward_deg)
    cols["com_world_z_m"] = np.r_[np.linspace(0.06, 0.14, 50), np.linspace(0.14, 0.06, 30),
                                  np.full(40, 0.06)]
    cols["com_z_m"] = cols["com_world_z_m"]
    summary = mode_summary(cols, PageRunConfig(pages=["f up"], start_posture="prone"),
                           FallConfig(), DT, 0.5, 0.2, 0.016)
    assert summary["flipped"] and summary["fell"] and not summary["ended_standing"]
