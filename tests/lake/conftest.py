"""Shared fixtures for the lake tests: a fresh lake and builders of small real datasets."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import polars as pl
import pytest

from locomo.lake import DatasetWriter, Lake


@pytest.fixture
def lake(tmp_path: Path) -> Lake:
    return Lake(tmp_path / "lake")


def _episodes_table(slope_deg: float, n: int = 3) -> pl.DataFrame:
    return pl.DataFrame(
        {
            "episode": list(range(n)),
            "slope_deg": [slope_deg] * n,
            "stood_up": [i % 2 == 0 for i in range(n)],
            "duration_s": [1.0 + 0.25 * i for i in range(n)],
        }
    )


def _table_builder(df: pl.DataFrame, calls: list[int] | None = None) -> Callable:
    def build(writer: DatasetWriter) -> None:
        if calls is not None:
            calls.append(1)
        writer.write_table("episodes", df)

    return build


@pytest.fixture
def episodes_table() -> Callable[..., pl.DataFrame]:
    """episodes_table(slope_deg, n=3): a small per-episode table."""
    return _episodes_table


@pytest.fixture
def table_builder() -> Callable[..., Callable]:
    """table_builder(df, calls=None): a build writing `episodes`; appends to calls per run."""
    return _table_builder
