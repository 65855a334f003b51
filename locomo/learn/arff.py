"""Reading Weka ARFF files (via scipy) into polars, keeping nominal values in declared order.

Nominal attributes become Enum columns, so C4.5 sees their values in the order the file
declares them, as J48 does; `?` becomes null.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import polars as pl
from scipy.io import arff


@dataclass(frozen=True)
class ArffData:
    """An ARFF file's relation name, its attributes (all but the class) and its class column."""

    relation: str
    attributes: pl.DataFrame
    target: pl.Series


def _column(
    name: str, kind: str, values: np.ndarray, declared: tuple[str, ...] | None
) -> pl.Series:
    if kind == "nominal":
        texts = [value.decode() if isinstance(value, bytes) else str(value) for value in values]
        return pl.Series(name, [None if text == "?" else text for text in texts],
                         dtype=pl.Enum(list(declared or ())))
    if kind == "numeric":
        return pl.Series(name, values.astype(float), nan_to_null=True)
    raise ValueError(f"ARFF attribute '{name}' has type {kind}; only numeric and nominal are read")


def read_arff(path: str | Path, class_attribute: str | None = None) -> ArffData:
    """Read an ARFF file; the class is the last attribute unless `class_attribute` names one."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"ARFF file {path} does not exist")
    try:
        records, meta = arff.loadarff(path)
    except (ValueError, NotImplementedError, arff.ParseArffError) as error:
        raise ValueError(f"cannot read ARFF file {path}: {error}") from None
    names = list(meta.names())
    target = class_attribute if class_attribute is not None else names[-1]
    if target not in names:
        raise ValueError(f"ARFF file {path} has no attribute '{target}' (has {names})")
    columns = []
    for name in names:
        kind, declared = meta[name]
        columns.append(_column(name, kind, records[name], declared))
    frame = pl.DataFrame(columns)
    return ArffData(meta.name, frame.drop(target), frame.get_column(target))
