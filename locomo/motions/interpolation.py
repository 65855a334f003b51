"""Piecewise-linear keyframe interpolation of joint vectors (shared by both papers).

A keyframe is (t_s, q) with q a joint vector; between keyframes the joints move on straight lines
in joint space, before the first keyframe they hold it and after the last one they hold that.
This is the interpolation of paper 2's Algorithm 1 (q = (1 - alpha) K_i + alpha K_{i+1}) and of
paper 1's keyframed stand-up motions.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray


def lerp(q_from: ArrayLike, q_to: ArrayLike, alpha: float | ArrayLike) -> NDArray[np.float64]:
    """(1 - alpha) * q_from + alpha * q_to, written so alpha = 1 gives q_to exactly."""
    q_from = np.asarray(q_from, dtype=float)
    q_to = np.asarray(q_to, dtype=float)
    return q_from + np.asarray(alpha, dtype=float) * (q_to - q_from)


def keyframe_trajectory(
    keyframes: Sequence[tuple[float, ArrayLike]], times_s: ArrayLike
) -> NDArray[np.float64]:
    """Joint vectors at `times_s` (shape (T,) -> (T, J)) by linear interpolation of keyframes.

    `keyframes` are (t_s, q) with non-decreasing t_s and equal-length q. Two keyframes at the same
    time make a jump: the later one wins from that time on.
    """
    if len(keyframes) == 0:
        raise ValueError("keyframe_trajectory: keyframes is empty")
    key_times = np.array([float(t) for t, _ in keyframes])
    if np.any(np.diff(key_times) < 0.0):
        raise ValueError(f"keyframe_trajectory: keyframe times must be non-decreasing: {key_times}")
    key_q = np.array([np.asarray(q, dtype=float) for _, q in keyframes])
    if key_q.ndim != 2:
        raise ValueError("keyframe_trajectory: every keyframe needs a joint vector of equal length")
    times = np.atleast_1d(np.asarray(times_s, dtype=float))
    # Index of the segment start: the last keyframe with time <= t (side="right" makes a
    # duplicate-time pair jump to the later keyframe).
    start = np.clip(np.searchsorted(key_times, times, side="right") - 1, 0, len(key_times) - 1)
    end = np.minimum(start + 1, len(key_times) - 1)
    span = key_times[end] - key_times[start]
    with np.errstate(divide="ignore", invalid="ignore"):
        alpha = np.where(span > 0.0, (times - key_times[start]) / span, 0.0)
    alpha = np.clip(alpha, 0.0, 1.0)
    return lerp(key_q[start], key_q[end], alpha[:, None])
