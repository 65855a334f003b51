"""Turn the learners' inputs (numpy arrays, polars or pandas frames, label vectors) into numbers.

Every check on user data happens here, where the data enters, so a bad input fails with one
line naming the column, the value or the count that is wrong.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import polars as pl
from scipy.sparse import issparse


@dataclass(frozen=True)
class Feature:
    """One attribute: numeric (`categories is None`) or nominal with its values in order."""

    name: str
    categories: tuple[str, ...] | None = None

    @property
    def is_nominal(self) -> bool:
        return self.categories is not None


@dataclass(frozen=True)
class EncodedFeatures:
    """A float matrix (nominal columns hold category codes 0..m-1) and what each column is."""

    matrix: np.ndarray
    features: tuple[Feature, ...]


def _is_pandas_frame(data: Any) -> bool:
    return type(data).__module__.startswith("pandas") and hasattr(data, "columns")


def _is_pandas_series(data: Any) -> bool:
    return type(data).__module__.startswith("pandas") and hasattr(data, "dtype")


def _check_names(names: Sequence[str]) -> list[str]:
    names = [str(name) for name in names]
    repeated = sorted({name for name in names if names.count(name) > 1})
    if repeated:
        raise ValueError(f"attribute names repeat: {repeated}")
    return names


def _select_columns(columns: Sequence[str], feature_names: Sequence[str] | None) -> list[str]:
    if feature_names is None:
        return _check_names(columns)
    wanted = _check_names(feature_names)
    missing = [name for name in wanted if name not in set(columns)]
    if missing:
        raise ValueError(f"attributes {missing} are not columns of X (columns: {list(columns)})")
    return wanted


def _column_values(data: Any, name: str) -> tuple[np.ndarray, tuple[str, ...] | None]:
    """A frame column as float values, or as (object values, categories) for a nominal one."""
    if isinstance(data, pl.DataFrame):
        return _polars_column(data.get_column(name))
    return _pandas_column(data[name])


def _polars_column(series: pl.Series) -> tuple[np.ndarray, tuple[str, ...] | None]:
    dtype = series.dtype
    if dtype.is_numeric() or dtype == pl.Boolean:
        return series.cast(pl.Float64).fill_null(np.nan).to_numpy(), None
    if isinstance(dtype, pl.Enum):
        categories = tuple(str(value) for value in dtype.categories.to_list())
        return series.cast(pl.String).to_numpy().astype(object), categories
    if dtype in (pl.String, pl.Categorical):
        values = series.cast(pl.String).to_numpy().astype(object)
        return values, _sorted_categories(values)
    raise ValueError(f"column '{series.name}' has type {dtype}; use numbers or strings")


def _pandas_column(series: Any) -> tuple[np.ndarray, tuple[str, ...] | None]:
    dtype = series.dtype
    if str(dtype) == "category":
        categories = tuple(str(value) for value in series.cat.categories)
        values = np.array([None if value != value else str(value) for value in series], object)
        return values, categories
    if getattr(dtype, "kind", "O") in "biuf":
        return np.asarray(series, dtype=float), None
    values = np.array([None if _is_missing(value) else str(value) for value in series], object)
    return values, _sorted_categories(values)


def _is_missing(value: Any) -> bool:
    return value is None or (isinstance(value, float) and value != value)


def _sorted_categories(values: np.ndarray) -> tuple[str, ...]:
    return tuple(sorted({str(value) for value in values if value is not None}))


def _check_finite(name: str, values: np.ndarray) -> None:
    bad = int(np.count_nonzero(~np.isfinite(values)))
    if bad:
        raise ValueError(f"attribute '{name}' has {bad} NaN/missing or infinite values")


def _codes(name: str, values: np.ndarray, categories: tuple[str, ...]) -> np.ndarray:
    """Category codes of nominal values; a missing or unknown value is an error."""
    index = {category: code for code, category in enumerate(categories)}
    missing = sum(value is None for value in values)
    if missing:
        raise ValueError(f"attribute '{name}' has {missing} missing values")
    unknown = sorted({str(value) for value in values if str(value) not in index})
    if unknown:
        raise ValueError(f"attribute '{name}' has values {unknown} not among {list(categories)}")
    return np.array([index[str(value)] for value in values], dtype=float)


def _encode_frame(data: Any, feature_names: Sequence[str] | None) -> EncodedFeatures:
    names = _select_columns(list(data.columns), feature_names)
    columns, features = [], []
    for name in names:
        values, categories = _column_values(data, name)
        if categories is None:
            _check_finite(name, values)
            columns.append(values)
        else:
            columns.append(_codes(name, values, categories))
        features.append(Feature(name, categories))
    matrix = np.column_stack(columns) if columns else np.empty((len(data), 0))
    return EncodedFeatures(np.ascontiguousarray(matrix, dtype=float), tuple(features))


def _numeric_matrix(data: Any) -> np.ndarray:
    if issparse(data):
        raise ValueError("sparse X is not supported; pass a dense array or a DataFrame")
    matrix = np.asarray(data)
    if matrix.ndim != 2:
        raise ValueError(f"X must be 2-D (cases x attributes), got shape {matrix.shape}")
    if matrix.dtype.kind not in "biuf":
        raise ValueError(
            f"X has dtype {matrix.dtype}; a numeric array is needed (pass nominal attributes "
            "as string or Enum columns of a polars/pandas DataFrame)"
        )
    return np.ascontiguousarray(matrix, dtype=float)


def _encode_array(data: Any, feature_names: Sequence[str] | None) -> EncodedFeatures:
    matrix = _numeric_matrix(data)
    n_columns = matrix.shape[1]
    if feature_names is None:
        names = [f"x{i}" for i in range(n_columns)]
    else:
        names = _check_names(feature_names)
        if len(names) != n_columns:
            raise ValueError(f"{len(names)} attribute names given for {n_columns} columns of X")
    for column, name in enumerate(names):
        _check_finite(name, matrix[:, column])
    return EncodedFeatures(matrix, tuple(Feature(name) for name in names))


def is_frame(data: Any) -> bool:
    """True for a polars or pandas DataFrame (whose column names name the attributes)."""
    return isinstance(data, pl.DataFrame) or _is_pandas_frame(data)


def encode_features(data: Any, feature_names: Sequence[str] | None = None) -> EncodedFeatures:
    """Encode training attributes: numeric columns as floats, string/Enum columns as nominal."""
    encoded = _encode_frame(data, feature_names) if is_frame(data) else _encode_array(
        data, feature_names
    )
    if encoded.matrix.shape[0] == 0:
        raise ValueError("the training set is empty (0 cases)")
    if encoded.matrix.shape[1] == 0:
        raise ValueError("the training set has no attributes")
    return encoded


def encode_like(data: Any, features: Sequence[Feature]) -> np.ndarray:
    """Encode cases to predict in the layout `features` were fitted with."""
    names = [feature.name for feature in features]
    if is_frame(data):
        missing = [name for name in names if name not in set(data.columns)]
        if missing:
            raise ValueError(f"X lacks the attributes {missing} the model was fitted on")
        columns = []
        for feature in features:
            values, categories = _column_values(data, feature.name)
            columns.append(_encode_column(feature, values, categories))
        return np.column_stack(columns) if columns else np.empty((len(data), 0))
    matrix = _numeric_matrix(data)
    if matrix.shape[1] != len(features):
        raise ValueError(f"X has {matrix.shape[1]} columns; the model has {len(features)}: {names}")
    nominal = [feature.name for feature in features if feature.is_nominal]
    if nominal:
        raise ValueError(f"attributes {nominal} are nominal; pass X as a DataFrame")
    for column, name in enumerate(names):
        _check_finite(name, matrix[:, column])
    return matrix


def _encode_column(
    feature: Feature, values: np.ndarray, categories: tuple[str, ...] | None
) -> np.ndarray:
    if feature.categories is None:
        if categories is not None:
            raise ValueError(f"attribute '{feature.name}' was numeric when fitted, now it is not")
        _check_finite(feature.name, values)
        return values
    if categories is None:
        raise ValueError(f"attribute '{feature.name}' was nominal when fitted; got numbers")
    return _codes(feature.name, values, feature.categories)


def label_vector(y: Any, n_rows: int) -> tuple[np.ndarray, np.ndarray]:
    """Class labels as codes 0..k-1 and the classes in order (declared order for Enum/categorical
    labels, sorted otherwise, as scikit-learn does)."""
    labels, declared = _labels_and_declared(y)
    if labels.ndim != 1:
        raise ValueError(f"y must be 1-D, got shape {labels.shape}")
    if len(labels) != n_rows:
        raise ValueError(f"y has {len(labels)} labels for {n_rows} cases")
    missing = sum(_is_missing(label) for label in labels)
    if missing:
        raise ValueError(f"y has {missing} missing class labels")
    if declared is None:
        classes, codes = _sorted_labels(labels)
    else:
        classes = np.array(declared, dtype=object)
        codes = _label_codes(labels, classes)
    present = np.unique(codes)
    if len(present) < 2:
        raise ValueError(f"y holds one class only ({classes[present[0]]!r}); two are needed")
    return codes, classes


def _labels_and_declared(y: Any) -> tuple[np.ndarray, tuple[str, ...] | None]:
    if isinstance(y, pl.Series):
        if isinstance(y.dtype, pl.Enum):
            declared = tuple(str(value) for value in y.dtype.categories.to_list())
            return y.cast(pl.String).to_numpy().astype(object), declared
        if y.dtype in (pl.String, pl.Categorical):
            return y.cast(pl.String).to_numpy().astype(object), None
        return y.to_numpy(), None
    if _is_pandas_series(y) and str(y.dtype) == "category":
        declared = tuple(str(value) for value in y.cat.categories)
        return np.array([None if v != v else str(v) for v in y], dtype=object), declared
    return np.asarray(y), None


def _sorted_labels(labels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Sorted distinct labels and each label's index among them."""
    try:
        classes, codes = np.unique(labels, return_inverse=True)
        return classes, codes.reshape(-1).astype(np.intp)
    except TypeError as error:
        raise ValueError(f"class labels of mixed types cannot be ordered: {error}") from None


def _label_codes(labels: np.ndarray, classes: np.ndarray) -> np.ndarray:
    index = {_key(label): code for code, label in enumerate(classes)}
    unknown = sorted({str(label) for label in labels if _key(label) not in index})
    if unknown:
        raise ValueError(f"y has labels {unknown} not among the classes {list(classes)}")
    return np.array([index[_key(label)] for label in labels], dtype=np.intp)


def _key(label: Any) -> Any:
    return label.item() if isinstance(label, np.generic) else label


def columns_by_name(
    data: Any, feature_names: Sequence[str] | None, needed: Sequence[str]
) -> Mapping[str, np.ndarray]:
    """The `needed` attributes of `data` by name: frames by column name, 2-D arrays by the
    position of each name in `feature_names`."""
    if is_frame(data):
        missing = [name for name in needed if name not in set(data.columns)]
        if missing:
            raise ValueError(f"X lacks the attributes {missing}")
        return {name: _column_values(data, name)[0] for name in needed}
    matrix = _numeric_matrix(data)
    if feature_names is None:
        raise ValueError("feature_names are needed to read attributes from a plain array")
    names = _check_names(feature_names)
    if len(names) != matrix.shape[1]:
        raise ValueError(f"{len(names)} attribute names given for {matrix.shape[1]} columns of X")
    missing = [name for name in needed if name not in names]
    if missing:
        raise ValueError(f"attributes {missing} are not among feature_names {names}")
    return {name: matrix[:, names.index(name)] for name in needed}
