"""A seated HOAP-1 stays seated for 2 s with its servos holding, on chairs of 80-160 mm and
slopes of -15..15 deg (corners and centre by default; the full grid is slow-marked)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from locomo.robots import get_robot
from locomo.sim import StabilityValues, World, load_env_config

HOLD_S = 2.0
MAX_PITCH_DRIFT_DEG = 2.0
MAX_COM_DRIFT_M = 0.005
MAX_TRACKING_DEG = 1.0


def hold(chair_mm: float, slope_deg: float, knee_target_deg: float | None = None
         ) -> tuple[StabilityValues, list[StabilityValues], float]:
    """Seat HOAP-1 and hold the seated targets (or move the knees to `knee_target_deg`) for
    2 s: start values, the run, and the largest servo tracking error (rad) at the end."""
    env = replace(load_env_config("chair"), chair_height_mm=chair_mm, slope_deg=slope_deg)
    with World(get_robot("hoap1").spec, env) as world:
        start = world.reset("seated")
        targets = world.servos.targets.copy()
        if knee_target_deg is not None:
            for side in "lr":
                targets[world.kinematics.joint_names.index(f"{side}_knee")] = math.radians(
                    knee_target_deg)
        world.set_joint_targets(targets)
        run = [world.step() for _ in range(round(HOLD_S / world.control_dt_s))]
        return start, run, float(np.abs(world.joint_positions() - targets).max())


def stays_seated(start: StabilityValues, run: list[StabilityValues],
                 tracking_rad: float) -> list[str]:
    """Reasons the robot did not stay seated (empty if it did)."""
    problems = []
    if math.degrees(tracking_rad) > MAX_TRACKING_DEG:
        problems.append(f"servos off target by {math.degrees(tracking_rad):.1f} deg")
    if not all(v.pelvis_on_chair for v in run):
        problems.append("pelvis left the chair")
    if not all(v.floor_l_foot and v.floor_r_foot for v in run[-50:]):
        problems.append("a foot is off the floor")
    if any(v.floor_pelvis or v.floor_other for v in run):
        problems.append("body touched the floor")
    pitch = max(abs(v.body_pitch_rad - start.body_pitch_rad) for v in run)
    if math.degrees(pitch) > MAX_PITCH_DRIFT_DEG:
        problems.append(f"trunk pitch drifted {math.degrees(pitch):.1f} deg")
    com = max(math.dist((v.com_world_x_m, v.com_world_y_m, v.com_world_z_m),
                        (start.com_world_x_m, start.com_world_y_m, start.com_world_z_m))
              for v in run)
    if com > MAX_COM_DRIFT_M:
        problems.append(f"COM moved {com * 1000:.1f} mm")
    return problems


@pytest.mark.parametrize("slope_deg", [-15.0, 0.0, 15.0])
@pytest.mark.parametrize("chair_mm", [80.0, 120.0, 160.0])
def test_seated_hoap1_stays_seated(chair_mm: float, slope_deg: float) -> None:
    assert stays_seated(*hold(chair_mm, slope_deg)) == []


@pytest.mark.slow
@pytest.mark.parametrize("slope_deg", np.arange(-15.0, 15.1, 5.0).tolist())
@pytest.mark.parametrize("chair_mm", [80.0, 100.0, 120.0, 140.0, 160.0])
def test_seated_hoap1_stays_seated_full_grid(chair_mm: float, slope_deg: float) -> None:
    assert stays_seated(*hold(chair_mm, slope_deg)) == []


def test_the_check_catches_a_robot_that_moves() -> None:
    """The check above can fail: straightening the knees lifts the feet off the floor."""
    problems = stays_seated(*hold(120.0, 0.0, knee_target_deg=20.0))
    assert "a foot is off the floor" in problems
    assert any(p.startswith("COM moved") for p in problems)
