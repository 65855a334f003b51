"""A speed-up changes no stored value: training motion 0's rows of `ticks`, as the generate
stage builds them, are bit for bit those of paper 1's generation dataset
`generate/3e70f6747aeb811ecb15` (built before the physics floor's timing in World.step_physics;
the digest below is of that dataset's episode-0 rows)."""

from __future__ import annotations

import hashlib

import numpy as np
import polars as pl

from benchmarks.training import training_tasks
from locomo.stages.generate import generate_motion

# SHA-256 of motion 0's 500 rows (94 columns) in generate/3e70f6747aeb811ecb15, by frame_digest
PAPER1_MOTION0_TICKS = "ca17e52cab2e5dafa250d7ca48f15c5e5715b924bfb08bfa1f431c15e7225498"


def frame_digest(frame: pl.DataFrame) -> str:
    """Every column's name, dtype and value bytes, in column order."""
    digest = hashlib.sha256()
    for name in frame.columns:
        column = frame[name]
        digest.update(f"{name}:{column.dtype}".encode())
        digest.update(column.to_numpy().tobytes())
    return digest.hexdigest()


def test_motion_0_ticks_rows_are_paper1_generations_bit_for_bit() -> None:
    task = training_tasks(1)[0]
    ticks = generate_motion(task.robot.joint_names, None, (0, task)).ticks
    assert ticks.height == 500
    assert frame_digest(ticks) == PAPER1_MOTION0_TICKS


def test_the_digest_sees_a_last_bit_change() -> None:
    task = training_tasks(1)[0]
    ticks = generate_motion(task.robot.joint_names, None, (0, task)).ticks
    com_x_m = ticks["com_x_m"].to_numpy().copy()
    com_x_m.view(np.int64)[0] ^= 1  # the first tick's COM x, one ulp off
    nudged = ticks.with_columns(pl.Series("com_x_m", com_x_m))
    assert frame_digest(nudged) != PAPER1_MOTION0_TICKS
