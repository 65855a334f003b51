"""Smoke test of benchmarks/lake.py on a tiny workload, so the benchmark keeps working."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="module")
def bench(load_benchmark):
    return load_benchmark("lake")


def test_standin_episode_is_real_physics(bench) -> None:
    first, again, other = (bench.standin_episode(seed) for seed in (0, 0, 5))
    assert first == again and first != other
    n_samples = round((bench.RISE_S + bench.HOLD_S) * bench.SIM_RATE_HZ / bench.SAMPLE_EVERY)
    assert len(first["t_s"]) == n_samples
    knee = first["q_r_knee_rad"]
    assert abs(knee[-1]) < abs(knee[0]), "the PD control straightens the crouched knee"


@pytest.mark.parametrize("mcap", ["none", "workers", "main"])
def test_lake_share_is_a_fraction(bench, mcap: str) -> None:
    share = bench.lake_share(bench.standin_episode, [0, 1], 1, mcap)
    assert 0.0 < share["share"] < 1.0 and share["lake_s"] < share["wall_s"]


def test_scan_benchmark_counts_the_steep_rows(bench) -> None:
    seconds, rows = bench.scan_seconds(n_datasets=4, repeats=1)
    assert seconds > 0 and rows == 50  # slopes 0, 2.5, 5, 7.5 deg: only 7.5 is above 5


def _frame_episode(seed: int):
    """The shape the generate stage's tick frames have: t_ms, commanded and measured angles."""
    import polars as pl

    n = 50
    return pl.DataFrame({
        "t_ms": [10 * i for i in range(n)],
        "com_x_m": [0.001 * (i + seed) for i in range(n)],
        "q_cmd_r_knee_rad": [0.5] * n,
        "q_r_knee_rad": [0.49] * n,
        "reason": ["ok"] * n,
    })


def test_episode_frames_with_t_ms_are_accepted(bench) -> None:
    share = bench.lake_share(_frame_episode, [0, 1, 2], 1, "main")
    assert 0.0 < share["share"] < 1.0
