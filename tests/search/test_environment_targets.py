"""What the search aims for in an environment other than the training one: the standing posture
upright on this floor, the library retargeted to this seat, and the slip limit checked as the
motion goes (pybullet worlds of the real HOAP-1 model)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.episodes import seated_posture, standing_posture, world_for
from locomo.motions.playback import play
from locomo.motions.standup import leg_pitch_indices, middle_postures_deg, slipped
from locomo.search.config import DfsConfig
from locomo.stages.search import TrainingOutcomes, library_levels_ms, played_in, seated_relative
from locomo.standup_library import library_keyframes


@pytest.fixture(scope="module")
def parts():
    cfg = compose_config(["+experiment=standup", "motion.n_motions=3"])
    return (OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.train_env),
            OmegaConf.to_object(cfg.motion))


def env_like(train_env, **changes):
    env = type(train_env).from_dict({**train_env.to_dict(), **changes})
    env.validate()
    return env


@pytest.mark.parametrize("slope_deg", [-10.0, 10.0])
def test_the_standing_target_on_a_slope_is_upright(parts, slope_deg):
    robot, train_env, _ = parts
    sloped = env_like(train_env, slope_deg=slope_deg)
    flat_q, sloped_q = standing_posture(robot, train_env), standing_posture(robot, sloped)
    ankles = [robot.joint_names.index(f"{side}_ankle_pitch") for side in ("l", "r")]
    np.testing.assert_allclose(sloped_q[ankles] - flat_q[ankles], -math.radians(slope_deg))
    others = np.setdiff1d(np.arange(len(flat_q)), ankles)
    np.testing.assert_array_equal(sloped_q[others], flat_q[others])
    world = world_for(robot, sloped, 0)
    world.reset("standing")
    held = play(world, [(0.0, sloped_q)], 1.0)
    assert abs(math.degrees(held.values["body_pitch_rad"][-1])) < 2.0


def test_library_motions_are_retargeted_to_the_searched_seat(parts):
    robot, train_env, library = parts
    times_ms = (400, library.middle_at_ms, library.duration_ms)
    moves = TrainingOutcomes(times_ms, (0, 1, 2), np.zeros((3, 3, 2)),
                             np.array([True, False, True]))
    same = played_in(moves, robot, train_env, train_env, library, 0)
    np.testing.assert_allclose(same.com, 0.0, atol=1e-12)  # nothing to retarget
    lower = played_in(moves, robot, train_env, env_like(train_env, chair_height_mm=100.0),
                      library, 0, retarget="absolute")
    np.testing.assert_allclose(lower.legs[:, 1], np.radians(middle_postures_deg(library)),
                               atol=1e-9)  # through the same middle postures ...
    np.testing.assert_allclose(lower.com[:, 1], 0.0, atol=2e-3)  # ... so the same COM there
    assert np.all(lower.com[:, 0, 1] < -0.005)  # seated lower: expected lower at 400 ms
    assert not np.allclose(lower.legs[:, 0], same.legs[:, 0])
    assert lower.success.tolist() == [True, False, True] and lower.episodes == (0, 1, 2)


def test_library_middle_postures_move_with_the_seated_posture(parts):
    """seated_relative (the reading lower_seat_relative, the default, uses on seats lower than
    the training one): a middle posture is the motion's change of the legs
    from the seated posture, so on a lower seat, where the knees sit more flexed, it keeps them
    as flexed relative to sitting instead of extending them while the seat carries the pelvis."""
    robot, train_env, library = parts
    times_ms = (400, library.middle_at_ms, library.duration_ms)
    moves = TrainingOutcomes(times_ms, (0, 1, 2), np.zeros((3, 3, 2)),
                             np.array([True, False, True]))
    lower_env = env_like(train_env, chair_height_mm=100.0)
    same = played_in(moves, robot, train_env, train_env, library, 0)
    np.testing.assert_allclose(same.legs[:, 1], np.radians(middle_postures_deg(library)),
                               atol=1e-9)  # on the training seat nothing changes
    lower = played_in(moves, robot, train_env, lower_env, library, 0)
    legs = leg_pitch_indices(robot)[:, 0]
    offset = seated_posture(robot, lower_env, 0)[legs] - seated_posture(robot, train_env, 0)[legs]
    assert offset[1] > math.radians(5)  # the knees sit more flexed on the lower seat
    limits = [robot.joint(robot.joint_names[j]) for j in legs]
    expected = np.clip(np.radians(middle_postures_deg(library)) + offset,
                       np.radians([j.lower_deg for j in limits]),
                       np.radians([j.upper_deg for j in limits]))
    np.testing.assert_allclose(lower.legs[:, 1], expected, atol=1e-9)


def test_feet_that_moved_beyond_the_limit_have_slipped(parts):
    test = parts[2].success
    limit_m = test.max_foot_slip_mm / 1000
    feet = {"feet_x_m": np.array([0.10, 0.10 + 0.6 * limit_m]),
            "feet_y_m": np.array([0.0, 0.6 * limit_m])}
    assert not slipped(feet, test, (0.10, 0.0))  # 0.85 of the limit
    assert slipped(feet, test, (0.10 - 0.5 * limit_m, 0.0))  # measured from the start



def test_only_a_lower_seat_reads_the_library_relative_to_sitting(parts):
    """lower_seat_relative (the default): on a higher seat the legs sit less flexed and the
    trained angles already flex them beyond sitting, so the middle postures stay absolute."""
    robot, train_env, library = parts
    times_ms = (400, library.middle_at_ms, library.duration_ms)
    moves = TrainingOutcomes(times_ms, (0, 1, 2), np.zeros((3, 3, 2)),
                             np.array([True, False, True]))
    higher = env_like(train_env, chair_height_mm=140.0)
    trained = np.radians(middle_postures_deg(library))
    default = played_in(moves, robot, train_env, higher, library, 0)
    np.testing.assert_allclose(default.legs[:, 1], trained, atol=1e-9)
    relative = played_in(moves, robot, train_env, higher, library, 0, retarget="seated_relative")
    assert np.abs(relative.legs[:, 1, 1] - trained[:, 1]).min() > math.radians(3)


def test_the_library_middle_keyframe_time_is_a_search_level(parts):
    """search.library_levels: the levels are every step_ms and the library's own keyframe
    times, read from the motion config (middle_at_ms), not a constant."""
    _, _, library = parts
    assert library_levels_ms(DfsConfig(), library) == [400, 800, 1000, 1200, 1600, 2000]
    earlier = replace(library, middle_at_ms=900)
    assert library_levels_ms(DfsConfig(), earlier) == [400, 800, 900, 1200, 1600, 2000]
    assert library_levels_ms(DfsConfig(library_levels=False), library) == [400, 800, 1200,
                                                                          1600, 2000]


@pytest.mark.parametrize("changes", [{"slope_deg": 10.0}, {"chair_height_mm": 100.0}])
def test_a_library_child_at_the_middle_level_is_the_retargeted_middle_keyframe(parts, changes):
    robot, train_env, library = parts
    times_ms = tuple(library_levels_ms(DfsConfig(), library))
    moves = TrainingOutcomes(times_ms, (0, 1, 2), np.zeros((3, len(times_ms), 2)),
                             np.array([True, False, True]))
    env = env_like(train_env, **changes)
    played = played_in(moves, robot, train_env, env, library, 0)
    assert played.keyframe_times_ms == (library.middle_at_ms, library.duration_ms)
    relative = train_env if seated_relative(DfsConfig.retarget, env, train_env) else None
    keyframes = library_keyframes(robot, env, library, 0, relative, DfsConfig.retarget_slope)[1]
    legs = leg_pitch_indices(robot)[:, 0]
    middle = np.stack([dict((round(t * 1000), q) for t, q in k)[library.middle_at_ms][legs]
                       for k in keyframes])
    np.testing.assert_array_equal(played.legs_at(library.middle_at_ms), middle)


@pytest.mark.parametrize("slope_deg", [-10.0, 10.0])
@pytest.mark.parametrize(("rule", "joint"), [("upright_trunk", 0), ("upright_ankles", 2)])
def test_on_a_slope_the_middle_posture_turns_a_leg_joint_by_the_slope(parts, slope_deg, rule,
                                                                       joint):
    """search.retarget_slope: upright_trunk turns the middle posture's hips by the slope,
    upright_ankles its ankles (as the standing posture's), within the joint limits; the other
    joints keep their trained angles. `trained` (the default) keeps them all."""
    robot, train_env, library = parts
    times_ms = (400, library.middle_at_ms, library.duration_ms)
    moves = TrainingOutcomes(times_ms, (0, 1, 2), np.zeros((3, 3, 2)),
                             np.array([True, False, True]))
    sloped = env_like(train_env, slope_deg=slope_deg)
    trained = np.radians(middle_postures_deg(library))
    turned = played_in(moves, robot, train_env, sloped, library, 0, retarget_slope=rule)
    others = [k for k in range(3) if k != joint]
    np.testing.assert_allclose(turned.legs[:, 1, others], trained[:, others], atol=1e-9)
    limits = robot.joint(robot.joint_names[leg_pitch_indices(robot)[joint, 0]])
    expected = np.clip(trained[:, joint] - math.radians(slope_deg),
                       math.radians(limits.lower_deg), math.radians(limits.upper_deg))
    np.testing.assert_allclose(turned.legs[:, 1, joint], expected, atol=1e-9)
    assert np.abs(turned.legs[:, 1, joint] - trained[:, joint]).max() > math.radians(5)
    old = played_in(moves, robot, train_env, sloped, library, 0)
    np.testing.assert_allclose(old.legs[:, 1], trained, atol=1e-9)


def test_upright_ankles_keep_the_trained_com_over_a_rising_floor(parts):
    """With the feet planted on +10 deg the trained angles tilt the body back by the slope: the
    expected COM at the middle posture (training COM + the planted-feet kinematic shift) lies
    over 20 mm behind the trained one. With the ankles turned it is back within the sole's tilt
    about the ankle (40 mm x sin 10 deg, ~7 mm); with the hips turned it moves forward."""
    robot, train_env, library = parts
    times_ms = (400, library.middle_at_ms, library.duration_ms)
    moves = TrainingOutcomes(times_ms, (0, 1, 2), np.zeros((3, 3, 2)),
                             np.array([True, False, True]))
    rising = env_like(train_env, slope_deg=10.0)
    ankles = played_in(moves, robot, train_env, rising, library, 0,
                       retarget_slope="upright_ankles")
    trunk = played_in(moves, robot, train_env, rising, library, 0,
                      retarget_slope="upright_trunk")
    old = played_in(moves, robot, train_env, rising, library, 0)
    assert np.all(old.com[:, 1, 0] < -0.020)
    assert np.all(np.abs(ankles.com[:, 1, 0]) < 0.008)
    assert np.all(trunk.com[:, 1, 0] > old.com[:, 1, 0])


@pytest.mark.parametrize("rule", ["upright_trunk", "upright_ankles"])
def test_on_a_flat_floor_the_slope_rule_changes_nothing(parts, rule):
    robot, train_env, library = parts
    times_ms = (400, library.middle_at_ms, library.duration_ms)
    moves = TrainingOutcomes(times_ms, (0, 1, 2), np.zeros((3, 3, 2)),
                             np.array([True, False, True]))
    lower = env_like(train_env, chair_height_mm=100.0)
    turned = played_in(moves, robot, train_env, lower, library, 0, retarget_slope=rule)
    old = played_in(moves, robot, train_env, lower, library, 0, retarget_slope="trained")
    np.testing.assert_array_equal(turned.legs, old.legs)
    np.testing.assert_array_equal(turned.com, old.com)
