"""The ARFF reader: declared nominal order, numbers, missing values, bad files."""

from __future__ import annotations

from pathlib import Path

import polars as pl
import pytest

from locomo.learn.arff import read_arff

WEATHER = """@relation weather
@attribute outlook {sunny, overcast, rainy}
@attribute temperature numeric
@attribute windy {TRUE, FALSE}
@attribute play {yes, no}
@data
sunny,85,FALSE,no
overcast,?,TRUE,yes
rainy,70,?,yes
"""


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "data.arff"
    path.write_text(text)
    return path


def test_nominal_columns_keep_declared_order(tmp_path: Path) -> None:
    data = read_arff(_write(tmp_path, WEATHER))
    assert data.relation == "weather"
    assert data.attributes.columns == ["outlook", "temperature", "windy"]
    assert data.attributes.schema["outlook"] == pl.Enum(["sunny", "overcast", "rainy"])
    assert data.target.dtype == pl.Enum(["yes", "no"]) and data.target.name == "play"
    assert data.attributes["temperature"].to_list() == [85.0, None, 70.0]
    assert data.attributes["windy"].to_list() == ["FALSE", "TRUE", None]


def test_class_attribute_can_be_named(tmp_path: Path) -> None:
    data = read_arff(_write(tmp_path, WEATHER), class_attribute="outlook")
    assert data.target.name == "outlook" and "play" in data.attributes.columns


def test_bad_files_are_named(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="does not exist"):
        read_arff(tmp_path / "none.arff")
    with pytest.raises(ValueError, match="has no attribute 'label'"):
        read_arff(_write(tmp_path, WEATHER), class_attribute="label")
    with pytest.raises(ValueError, match="cannot read ARFF file"):
        read_arff(_write(tmp_path, "@relation r\n@attribute a string\n@data\nx\n"))


def test_missing_values_are_refused_when_fitting(tmp_path: Path) -> None:
    from locomo.learn.c45 import C45Classifier

    data = read_arff(_write(tmp_path, WEATHER))
    with pytest.raises(ValueError, match="attribute 'temperature' has 1 NaN/missing"):
        C45Classifier().fit(data.attributes, data.target)
    complete = data.attributes.with_columns(pl.col("temperature").fill_null(75.0))
    with pytest.raises(ValueError, match="attribute 'windy' has 1 missing values"):
        C45Classifier().fit(complete, data.target)
