"""The training library as the search's move set: keyframes and the COM each motion reached."""

from __future__ import annotations

import numpy as np
import polars as pl
import pytest

from locomo.search.dfs import LibraryMoves
from locomo.stages.search import library_hints

TIMES_MS = [400, 800, 1200]


def ticks(n_motions: int = 3) -> pl.DataFrame:
    rng = np.random.default_rng(0)
    n = n_motions * (len(TIMES_MS) + 1)
    episode = np.repeat(np.arange(n_motions), len(TIMES_MS) + 1)
    t_ms = np.tile([*TIMES_MS, 1204], n_motions)  # a tick between the wanted times too
    return pl.DataFrame({
        "episode": episode, "t_ms": t_ms,
        **{f"q_cmd_l_{j}_rad": rng.uniform(-2, 2, n) for j in ("hip_pitch", "knee", "ankle_pitch")},
        "com_x_m": rng.uniform(-0.05, 0.02, n), "com_z_m": rng.uniform(0.16, 0.24, n),
    }).sample(fraction=1.0, shuffle=True, seed=1)  # row order must not matter


def labels(n_motions: int = 3) -> pl.DataFrame:
    return pl.DataFrame({"episode": np.arange(n_motions)[::-1],
                         "success": [True, False, True][:n_motions][::-1]})


def test_moves_hold_each_motions_keyframes_com_and_label_at_each_time():
    table = ticks()
    moves = library_hints(table, labels(), TIMES_MS)
    assert moves.episodes == (0, 1, 2) and moves.success.tolist() == [True, False, True]
    assert moves.times_ms == tuple(TIMES_MS)
    assert moves.legs.shape == (3, 3, 3) and moves.com.shape == (3, 3, 2)
    row = table.filter((pl.col("episode") == 2) & (pl.col("t_ms") == 800)).row(0, named=True)
    np.testing.assert_array_equal(moves.legs_at(800)[2], [row["q_cmd_l_hip_pitch_rad"],
                                                          row["q_cmd_l_knee_rad"],
                                                          row["q_cmd_l_ankle_pitch_rad"]])
    np.testing.assert_array_equal(moves.com_at(800)[2], [row["com_x_m"], row["com_z_m"]])


def test_motions_without_every_tick_are_left_out():
    table = ticks().filter(~((pl.col("episode") == 1) & (pl.col("t_ms") > 400)))  # unstable
    moves = library_hints(table, labels(), TIMES_MS)
    assert moves.legs.shape[0] == 2 and moves.episodes == (0, 2)
    assert moves.success.tolist() == [True, True]
    kept = ticks().filter(pl.col("episode") == 2, pl.col("t_ms") == 1200)["com_z_m"][0]
    assert moves.com_at(1200)[1, 1] == kept


def test_the_envelope_is_the_farthest_success_from_the_target_at_each_time():
    com = np.array([[[0.0, 0.2], [0.0, 0.23]], [[-0.1, 0.1], [0.0, 0.0]]])  # 2 motions, 2 times
    moves = LibraryMoves((400, 800), np.zeros((2, 2, 3)), com, (0, 1), np.array([True, False]))
    target = np.array([0.0, 0.24])
    assert moves.envelope(target) == pytest.approx({400: 0.04, 800: 0.01})
    failures_only = LibraryMoves((400, 800), np.zeros((2, 2, 3)), com, (0, 1),
                                 np.array([False, False]))
    assert failures_only.envelope(target) == {}
