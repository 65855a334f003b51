"""C4.5 pieces: J48's arithmetic and number formats, the estimator interface, bad input."""

from __future__ import annotations

import numpy as np
import polars as pl
import pytest
from scipy.stats import beta
from sklearn.base import clone

from locomo.learn.c45 import C45Classifier, export_text
from locomo.learn.c45_split import min_split
from locomo.learn.c45_stats import SMALL, added_errors, first_clear_maximum
from locomo.learn.j48_text import count_text, threshold_text


@pytest.mark.parametrize(
    "value,text",
    [
        (75.0, "75"),
        (0.6, "0.6"),
        (-0.035, "-0.035"),
        (0.1 + 0.2, "0.3"),
        (1.0000005, "1.000001"),  # binary value just above the half: rounds up
        (1.0000045, "1.000004"),  # binary value just below the half: rounds down
        (123456789.123456789, "123456789.123457"),
        (1e20, "100000000000000000000"),
        (-0.0, "-0"),
        (-1e-7, "-0"),
        (1e-7, "0"),
    ],
)
def test_thresholds_print_as_weka_does(value: float, text: str) -> None:
    assert threshold_text(value) == text


@pytest.mark.parametrize(
    "value,text",
    [(50.0, "50.0"), (2.3333, "2.33"), (0.004, "0.0"), (1e7, "1.0E7"), (12345678.0, "1.2345678E7")],
)
def test_counts_print_as_java_doubles(value: float, text: str) -> None:
    assert count_text(value) == text


@pytest.mark.parametrize(
    "n,errors,upper_rate",
    # Quinlan (1993), section 4.2: U25%(0,6)=0.206, U25%(0,9)=0.143, U25%(0,1)=0.750.
    [(6, 0, 0.206), (9, 0, 0.143), (1, 0, 0.750)],
)
def test_pessimistic_bound_matches_quinlans_table(n: int, errors: int, upper_rate: float) -> None:
    upper = (errors + added_errors(n, errors, 0.25)) / n
    assert upper == pytest.approx(upper_rate, abs=5e-4)


@pytest.mark.parametrize("n,errors", [(40, 5), (200, 30), (1000, 120)])
def test_pessimistic_bound_approximates_the_exact_binomial_bound(n: int, errors: int) -> None:
    # J48 uses the normal approximation with continuity correction for e >= 1.
    exact = beta.ppf(0.75, errors + 1, n - errors)
    upper = (errors + added_errors(n, errors, 0.25)) / n
    assert upper == pytest.approx(exact, abs=0.004)


def test_pessimistic_bound_grows_with_errors_and_interpolates_below_one() -> None:
    bounds = [errors + added_errors(20, errors, 0.25) for errors in (0, 0.5, 1, 2, 5)]
    assert bounds == sorted(bounds)
    assert added_errors(10, 9.6, 0.25) == pytest.approx(0.4)  # high end: at most N - e


def _scan(values: np.ndarray, start: float) -> int:
    best, index = start, -1
    for i, value in enumerate(values):
        if value - best > SMALL:
            best, index = value, i
    return index


@pytest.mark.parametrize("seed", range(20))
def test_vectorised_best_equals_javas_tolerant_scan(seed: int) -> None:
    rng = np.random.default_rng(seed)
    # Gains on a 1e-7 grid make near-ties (within J48's 1e-6) common.
    values = np.round(rng.uniform(0, 5e-6, rng.integers(1, 60)), 7) + rng.choice([0, 0.3])
    assert first_clear_maximum(values, 0.0) == _scan(values, 0.0)


def test_min_split_is_ten_percent_per_class_within_bounds() -> None:
    assert min_split(477, 2, 2) == pytest.approx(23.85)
    assert min_split(30, 3, 2) == 2.0
    assert min_split(100_000, 2, 2) == 25.0


def _noisy_data(n: int = 300, seed: int = 3) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    X = rng.normal(size=(n, 3))
    clean = X[:, 0] + 0.3 * X[:, 1] > 0
    flipped = clean ^ (rng.random(n) < 0.15)
    return X, np.where(flipped, "success", "failure")


def test_estimator_interface() -> None:
    X, y = _noisy_data()
    model = C45Classifier(confidence_factor=0.1, min_objects=4)
    assert model.get_params() == {"confidence_factor": 0.1, "min_objects": 4, "unpruned": False}
    assert clone(model).set_params(unpruned=True).unpruned is True
    model.fit(X, y)
    assert list(model.classes_) == ["failure", "success"] and model.n_features_in_ == 3
    proba = model.predict_proba(X)
    assert proba.shape == (300, 2) and np.allclose(proba.sum(axis=1), 1.0)
    assert list(model.predict(X)) == list(model.classes_[proba.argmax(axis=1)])
    assert model.score(X, y) > 0.8


def test_pruning_shrinks_a_noisy_tree() -> None:
    X, y = _noisy_data(seed=1)
    pruned = C45Classifier().fit(X, y).learned_tree_
    unpruned = C45Classifier(unpruned=True).fit(X, y).learned_tree_
    assert pruned.size < unpruned.size


def test_labels_of_any_type_come_back() -> None:
    X, y = _noisy_data()
    numeric = np.where(y == "success", 1, 0)
    model = C45Classifier().fit(X, numeric)
    assert model.classes_.tolist() == [0, 1]
    assert set(model.predict(X).tolist()) <= {0, 1}


def test_frames_keep_column_names_and_nominal_order() -> None:
    frame = pl.DataFrame({
        "COM_x": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8],
        "mode": pl.Series(["b", "b", "a", "a", "b", "b", "a", "a"],
                          dtype=pl.Enum(["b", "a"])),
    })
    y = ["yes", "yes", "no", "no", "yes", "yes", "no", "no"]
    model = C45Classifier().fit(frame, y)
    assert list(model.feature_names_in_) == ["COM_x", "mode"]
    assert export_text(model).splitlines()[:2] == ["mode = b: yes (4.0)", "mode = a: no (4.0)"]
    assert list(model.predict(frame)) == y
    strings = frame.with_columns(pl.col("mode").cast(pl.String))
    # Plain strings have no declared order: their values are sorted.
    assert export_text(C45Classifier().fit(strings, y)).startswith("mode = a: no (4.0)")


def test_feature_names_name_array_columns() -> None:
    X, y = _noisy_data()
    model = C45Classifier().fit(X, y, feature_names=["COM_x", "COM_z", "noise"])
    assert export_text(model).startswith("COM_x <=")


@pytest.mark.parametrize(
    "X,y,message",
    [
        (np.zeros((0, 2)), [], "empty"),
        ([[1.0, np.nan], [2.0, 3.0]], ["a", "b"], "attribute 'x1' has 1 NaN"),
        ([[1.0, 2.0], [2.0, 3.0]], ["a", "a"], "one class only"),
        ([[1.0, 2.0], [2.0, 3.0]], ["a"], "1 labels for 2 cases"),
        ([[1.0, 2.0], [2.0, 3.0]], ["a", None], "missing class labels"),
        ([1.0, 2.0], ["a", "b"], "2-D"),
        ([["u", "v"], ["w", "x"]], ["a", "b"], "numeric array is needed"),
    ],
)
def test_bad_training_data_is_named(X: object, y: object, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        C45Classifier().fit(X, y)


def test_attribute_lists_must_match_the_data() -> None:
    X, y = _noisy_data()
    with pytest.raises(ValueError, match="2 attribute names given for 3 columns"):
        C45Classifier().fit(X, y, feature_names=["a", "b"])
    frame = pl.DataFrame({"COM_x": X[:, 0], "COM_z": X[:, 1]})
    with pytest.raises(ValueError, match=r"attributes \['COM_y'\] are not columns"):
        C45Classifier().fit(frame, y, feature_names=["COM_x", "COM_y"])
    with pytest.raises(ValueError, match="attribute names repeat"):
        C45Classifier().fit(X, y, feature_names=["a", "a", "b"])
    model = C45Classifier().fit(frame, y)
    with pytest.raises(ValueError, match=r"X lacks the attributes \['COM_z'\]"):
        model.predict(frame.drop("COM_z"))
    with pytest.raises(ValueError, match="X has 3 columns; the model has 2"):
        model.predict(X)


def test_bad_settings_and_unfitted_use_are_named() -> None:
    X, y = _noisy_data()
    # The same one-line messages as a config's learner.* keys (C45LearnerConfig.RANGES).
    with pytest.raises(ValueError, match=r"confidence_factor=0.7 is out of range; allowed: > 0"):
        C45Classifier(confidence_factor=0.7).fit(X, y)
    with pytest.raises(ValueError, match="min_objects=0 is out of range; allowed: >= 1"):
        C45Classifier(min_objects=0).fit(X, y)
    with pytest.raises(ValueError, match="min_objects=2.5 is not an integer"):
        C45Classifier(min_objects=2.5).fit(X, y)
    with pytest.raises(ValueError, match="not fitted"):
        C45Classifier().predict(X)


def test_unknown_nominal_value_at_prediction_is_named() -> None:
    frame = pl.DataFrame({"mode": ["a", "a", "b", "b"]})
    model = C45Classifier(min_objects=1).fit(frame, ["x", "x", "y", "y"])
    with pytest.raises(ValueError, match=r"attribute 'mode' has values \['c'\]"):
        model.predict(pl.DataFrame({"mode": ["c"]}))
