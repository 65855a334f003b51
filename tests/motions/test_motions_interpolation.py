"""Piecewise-linear keyframe interpolation."""

from __future__ import annotations

import numpy as np
import pytest

from locomo.motions.interpolation import keyframe_trajectory, lerp


def test_lerp_end_points_are_exact() -> None:
    a, b = np.array([0.1, -0.3]), np.array([0.7, 0.2])
    assert np.array_equal(lerp(a, b, 0.0), a)
    assert np.array_equal(lerp(a, b, 1.0), b)
    assert np.allclose(lerp(a, b, 0.25), 0.75 * a + 0.25 * b)


def test_values_between_and_outside_keyframes() -> None:
    keyframes = [(0.0, [0.0, 10.0]), (1.0, [2.0, 10.0]), (3.0, [2.0, -10.0])]
    times = np.array([-1.0, 0.0, 0.5, 1.0, 2.0, 3.0, 4.0])
    q = keyframe_trajectory(keyframes, times)
    expected = np.array(
        [[0, 10], [0, 10], [1, 10], [2, 10], [2, 0], [2, -10], [2, -10]], dtype=float
    )
    assert q.shape == (7, 2)
    assert np.allclose(q, expected)


def test_vectorised_matches_per_joint_numpy_interp() -> None:
    rng = np.random.default_rng(3)
    key_times = np.cumsum(rng.uniform(0.1, 0.5, size=6))
    key_q = rng.normal(size=(6, 4))
    times = rng.uniform(key_times[0] - 0.2, key_times[-1] + 0.2, size=500)
    q = keyframe_trajectory(list(zip(key_times, key_q, strict=True)), times)
    for joint in range(4):
        assert np.allclose(q[:, joint], np.interp(times, key_times, key_q[:, joint]))


def test_duplicate_time_makes_a_jump_to_the_later_keyframe() -> None:
    q = keyframe_trajectory([(0.0, [0.0]), (1.0, [1.0]), (1.0, [5.0]), (2.0, [5.0])], [0.999, 1.0])
    assert q[0, 0] == pytest.approx(0.999)
    assert q[1, 0] == 5.0


def test_bad_keyframes_raise() -> None:
    with pytest.raises(ValueError, match="non-decreasing"):
        keyframe_trajectory([(1.0, [0.0]), (0.5, [1.0])], [0.7])
    with pytest.raises(ValueError, match="empty"):
        keyframe_trajectory([], [0.0])
