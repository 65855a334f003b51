"""A speed-up changes no stored value: training motions' rows of `motions` and `ticks`, as the
generate stage builds them, are bit for bit those of the code before the deferred tick values
(commit a065f29): motion 0's are those of paper 1's generation dataset
`generate/3e70f6747aeb811ecb15` (built before the physics floor's timing in
World.step_physics), and a small sample's (a success and a fall at 2.912 s, whose ticks after
2.0 s a065f29 played one by one and play_deferred now steps in chunks of
episodes.STOP_CHUNK_TICKS, its held target sent once) are those a065f29 gives, with early stop
and without it (every tick deferred: the held-out replays' path and motion.early_stop=false's).
Digests: benchmarks.tick_ab.frames_digest."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np
import polars as pl
import pytest

from benchmarks.tick_ab import frames_digest
from benchmarks.training import training_tasks
from locomo.stages.generate import generate_motion

# pybullet's trajectories differ in their last bits between machines (glibc picks libm's code by
# CPU feature: GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA changes every digest below), so each
# digest is pinned per machine it was computed on, by the pre-deferral code a065f29
# (docs/scripts/golden_ticks_old_code.py prints a new machine's three). A speed-up that changes
# a stored value gives a digest that is none of them.
SESSION_11_MACHINE = "the sessions 10-12 machine (CPU not recorded)"
EPYC_FMA = "AMD EPYC, fma+avx2, glibc 2.36 (2026-12-18; a065f29's code gives the same)"
# frames_digest({"ticks": ...}) of motion 0's 500 rows (94 columns) in
# generate/3e70f6747aeb811ecb15 (read from data/lake, filtered on episode_index 0)
PAPER1_MOTION0_TICKS = {"c6d0aca983738ed9": SESSION_11_MACHINE, "ee10a8f5a603e9e0": EPYC_FMA}
# The sample: of the library's first 24 motions, 1 (a success: 3.0 s, the deferral ends at
# 2.0 s) and 23 (a fall at 2.912 s, after the deferral).
SAMPLE = (1, 23)
# frames_digest of sample_tables(SAMPLE, early_stop) as commit a065f29 builds them (before the
# deferred tick values: every tick played by play; computed in a checkout of a065f29 with
# this file's sample_tables).
SAMPLE_DIGESTS = {True: {"1755f25308d98e2d": SESSION_11_MACHINE, "c4f911b69d6d9e9f": EPYC_FMA},
                  False: {"ac8090e450b6f202": SESSION_11_MACHINE, "67dc1e956d63a82a": EPYC_FMA}}


def sample_tables(indices: tuple[int, ...], early_stop: bool, tasks_of: Callable = training_tasks,
                  generate: Callable = generate_motion) -> dict[str, pl.DataFrame]:
    """The generate stage's `motions` columns of its episodes' runs (label, stop, stop_t_ms)
    and their `ticks` rows, for these of the library's training motions (by this checkout's
    code, or another's: docs/scripts/golden_ticks_old_code.py)."""
    tasks = tasks_of(max(indices) + 1)
    names = tasks[0].robot.joint_names
    done = [generate(names, None, (i, replace(tasks[i], early_stop=early_stop)))
            for i in indices]
    return {"motions": pl.DataFrame({
        "episode_index": pl.Series(indices, dtype=pl.Int32),
        "success": [m.outcome.success for m in done],
        "reason": [m.outcome.reason for m in done],
        "stop": [m.stop for m in done],
        "stop_t_ms": pl.Series([m.stop_t_ms for m in done], dtype=pl.Int32),
    }), "ticks": pl.concat([m.ticks for m in done])}


def motion_0_ticks() -> pl.DataFrame:
    task = training_tasks(1)[0]
    return generate_motion(task.robot.joint_names, None, (0, task)).ticks


def test_motion_0_ticks_rows_are_paper1_generations_bit_for_bit() -> None:
    ticks = motion_0_ticks()
    assert ticks.height == 500
    assert frames_digest({"ticks": ticks}) in PAPER1_MOTION0_TICKS


@pytest.mark.parametrize("early_stop", [True, False])
def test_a_sample_s_tables_are_the_pre_deferral_code_s_bit_for_bit(early_stop: bool) -> None:
    tables = sample_tables(SAMPLE, early_stop)
    motions = tables["motions"]
    assert motions["reason"].to_list() == ["success", "fell_forward"]
    assert motions["stop"].to_list() == (["end", "fallen"] if early_stop else ["end", "end"])
    assert frames_digest(tables) in SAMPLE_DIGESTS[early_stop]


def test_the_digest_sees_a_last_bit_change() -> None:
    ticks = motion_0_ticks()
    com_x_m = ticks["com_x_m"].to_numpy().copy()
    com_x_m.view(np.int64)[0] ^= 1  # the first tick's COM x, one ulp off
    nudged = ticks.with_columns(pl.Series("com_x_m", com_x_m))
    assert frames_digest({"ticks": ticks}) in PAPER1_MOTION0_TICKS
    assert frames_digest({"ticks": nudged}) not in PAPER1_MOTION0_TICKS
