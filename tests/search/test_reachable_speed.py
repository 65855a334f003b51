"""search.reachable_speed: standing must stay reachable at the move set's top joint speeds
(move_set, the default) or at the robot's servo velocity limits (servo), which admit a posture
held flexed until late and a fast final rise (docs/paper1.md, "Is the miss the search or the
physics?")."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from omegaconf import OmegaConf
from test_dfs import ATTRS, LEGS, START, TARGET, ToySim, toy_com

from locomo.config import ConfigError, compose_config, validate
from locomo.lake.ids import dataset_id
from locomo.pipeline import config_for_environment, environments
from locomo.robots import get_robot
from locomo.search.config import DfsConfig
from locomo.search.dfs import move_set_top_speed, reachable_top_speed, search, standing_reachable
from locomo.stages import get_stage
from locomo.stages.search import check_reachable_speed, leg_servo_speed_rad_s

SERVO_RAD_S = np.full(3, 5.0)  # HOAP-1's leg servos (conf/robot/hoap1.yaml)
LIBRARY_RAD_S = np.radians([115.0, 120.0, 75.0])  # paper 1's move set: library and grid


def test_the_default_is_the_move_sets_speeds() -> None:
    settings = DfsConfig()
    assert settings.reachable_speed == "move_set"
    assert np.allclose(reachable_top_speed(settings, None, SERVO_RAD_S),
                       move_set_top_speed(settings, None))
    assert np.allclose(np.degrees(move_set_top_speed(settings, None)), 75.0)  # 2 x 15 deg/400 ms


def test_servo_uses_the_servo_limits_and_needs_them() -> None:
    servo = DfsConfig(reachable_speed="servo")
    assert np.array_equal(reachable_top_speed(servo, None, SERVO_RAD_S), SERVO_RAD_S)
    with pytest.raises(ValueError, match="search.reachable_speed=servo"):
        reachable_top_speed(servo, None, None)


def test_the_rule_admits_at_the_servo_limit_a_rise_the_move_set_cannot_make() -> None:
    # The probe's 1600 ms postures (docs/paper1.md): standing needs 264/260 deg/s at the hip and
    # knee over the last 400 ms (admitted, under 286 deg/s), another 297 deg/s at the knee (not).
    target = np.zeros(3)
    admitted = -np.radians([264.0, 260.0, 60.0]) * 0.4
    too_fast = -np.radians([250.0, 297.0, 60.0]) * 0.4
    legs = np.stack([admitted, too_fast])
    assert standing_reachable(target, legs, SERVO_RAD_S, 0.4).tolist() == [True, False]
    assert standing_reachable(target, legs, LIBRARY_RAD_S, 0.4).tolist() == [False, False]


def test_hoap1s_leg_servo_limits_are_5_rad_s() -> None:
    assert np.array_equal(leg_servo_speed_rad_s(get_robot("hoap1").spec), SERVO_RAD_S)


def test_the_slower_legs_servo_bounds_the_joint() -> None:
    robot = get_robot("hoap1").spec
    i = robot.joint_names.index("r_knee")
    joints = list(robot.joints)
    joints[i] = replace(joints[i], servo=replace(joints[i].servo, max_velocity_rad_s=4.0))
    assert leg_servo_speed_rad_s(replace(robot, joints=joints)).tolist() == [5.0, 4.0, 5.0]


def test_an_unlimited_servo_is_refused_naming_the_key() -> None:
    robot = get_robot("hoap1").spec
    i = robot.joint_names.index("l_ankle_pitch")
    joints = list(robot.joints)
    joints[i] = replace(joints[i], servo=replace(joints[i].servo, max_velocity_rad_s=math.inf))
    with pytest.raises(ConfigError, match=rf"robot\.joints\[{i}\]\.servo\.max_velocity_rad_s"):
        leg_servo_speed_rad_s(replace(robot, joints=joints))


def test_the_start_checks_accept_hoap1_and_refuse_an_unknown_rule(tmp_path: Path) -> None:
    paper1 = ["+experiment=paper1", f"lake.root={tmp_path}"]
    servo = compose_config([*paper1, "search.reachable_speed=servo"])
    check_reachable_speed(servo)
    validate(servo)
    with pytest.raises(ConfigError, match="search.reachable_speed"):
        validate(compose_config([*paper1, "search.reachable_speed=fastest"]))


class HoldingSim(ToySim):
    """A toy world that loses every segment ending before 2 s with the knee below 80 deg: the
    legs must stay flexed until the last level and stand in the final segment (the state
    carries the time)."""

    def root(self):
        return (0.0, START.copy()), self._values(START), START.copy()

    def segment(self, state, q_from, q_to, duration_s):
        t_s = state[0] + duration_s
        self.segments.append(q_to.copy())
        lost = t_s < 2.0 - 1e-9 and q_to[LEGS[1, 0]] < math.radians(80.0)
        return (t_s, q_to.copy()), self._values(q_to), lost, q_to.copy()


def holding_search(**settings):
    config = DfsConfig(library_moves=False, tries_per_node=125, max_children=1, **settings)
    lower, upper = np.radians([-120.0, 0.0, -60.0]), np.radians([0.0, 130.0, 30.0])
    return search(HoldingSim(), config, START, TARGET, LEGS, lower, upper, 2000, [], ATTRS,
                  target_com=toy_com(TARGET)[0, :2], servo_rad_s=SERVO_RAD_S)


def test_only_the_servo_rule_offers_a_posture_held_until_the_last_level() -> None:
    # The knee starts at 90 deg: held at >= 80 deg, standing is out of reach at the grid's
    # 75 deg/s from 1200 ms on, but within 286 deg/s at 1600 ms.
    assert not holding_search().success
    found = holding_search(reachable_speed="servo")
    assert found.success
    t_s, q = found.keyframes[-2]
    assert t_s == pytest.approx(1.6) and math.degrees(q[LEGS[1, 0]]) >= 80.0


# Run paper1_s11 (docs/paper1.md): its chair_100 search dataset and the datasets it read.
PAPER1_S11_CHAIR_100 = "6b587762e0d5caa50458"
PAPER1_S11_INPUTS = {"generate": "3e70f6747aeb811ecb15", "learn": "d42c968956019f3d651e"}


def chair_100_search_id(*overrides: str) -> str:
    cfg = compose_config(["+experiment=paper1", *overrides])
    scoped = config_for_environment(cfg, environments(cfg)["chair_100"])
    stage = get_stage("search")
    return dataset_id(stage.name, stage.schema_version, stage.reads(scoped), PAPER1_S11_INPUTS)


def test_the_default_keeps_the_search_ids_and_servo_has_its_own() -> None:
    assert chair_100_search_id() == PAPER1_S11_CHAIR_100
    assert chair_100_search_id("search.reachable_speed=move_set") == PAPER1_S11_CHAIR_100
    assert chair_100_search_id("search.reachable_speed=servo") != PAPER1_S11_CHAIR_100
    reads = get_stage("search").reads(compose_config(["+experiment=paper1"]))
    assert "reachable_speed" not in reads["search"]
    assert OmegaConf.select(compose_config(["+experiment=paper1"]),
                            "search.reachable_speed") == "move_set"
