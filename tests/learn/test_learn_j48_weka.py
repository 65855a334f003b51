"""C4.5 against the real J48 (Weka 3.6.14) on standard data sets, from stored output.

`data/j48/standard/` holds each ARFF file and the tree text J48 printed for it, pruned and
unpruned (see its README); several exercise J48's 1e-6 tolerance in placing thresholds.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from locomo.learn.arff import read_arff
from locomo.learn.c45 import C45Classifier, j48_text
from locomo.learn.c45_split import split_point

STANDARD = Path(__file__).resolve().parent / "data" / "j48" / "standard"
DATA_SETS = sorted(path.stem for path in STANDARD.glob("*.arff"))


@pytest.mark.parametrize("unpruned", [False, True], ids=["pruned", "unpruned"])
@pytest.mark.parametrize("name", DATA_SETS)
def test_tree_text_matches_j48(name: str, unpruned: bool) -> None:
    data = read_arff(STANDARD / f"{name}.arff")
    model = C45Classifier(unpruned=unpruned).fit(data.attributes, data.target)
    suffix = "-unpruned" if unpruned else ""
    assert j48_text(model) == (STANDARD / f"{name}.j48{suffix}.txt").read_text()


def test_every_data_set_has_both_outputs() -> None:
    assert len(DATA_SETS) >= 8
    for name in DATA_SETS:
        assert (STANDARD / f"{name}.j48.txt").is_file(), name
        assert (STANDARD / f"{name}.j48-unpruned.txt").is_file(), name


def test_pima_threshold_is_the_value_a_rounding_error_above_the_midpoint() -> None:
    data = read_arff(STANDARD / "diabetes.arff")
    text = j48_text(C45Classifier().fit(data.attributes, data.target))
    # (0.557 + 0.565) / 2 is 0.5609999999999999 in doubles, just below the case value 0.561.
    assert "pedi <= 0.561: tested_negative (84.0/34.0)\n" in text


def _split_point(values: list[float], cut: float) -> float:
    column = np.array(values)
    return split_point(column, np.unique(column), cut)


def test_split_point_takes_a_value_within_1e_6_above_the_cut() -> None:
    cut = (0.557 + 0.565) / 2
    assert cut < 0.561
    assert _split_point([0.565, 0.561, 0.557, 0.2], cut) == 0.561


def test_split_point_scans_values_in_case_order() -> None:
    # A value replaces the kept one only if more than 1e-6 above it, as in J48's scan.
    assert _split_point([2.0, 1.0000005, 1.0], 1.5) == 1.0000005
    assert _split_point([1.0, 1.0000005, 2.0], 1.5) == 1.0
    assert _split_point([1.0, 1.0000008, 1.0000016], 1.5) == 1.0000016
    assert _split_point([1.0000008, 1.0, 1.0000016], 1.5) == 1.0000008


def test_split_point_keeps_the_sign_of_the_first_zero() -> None:
    assert np.signbit(_split_point([-0.0, 0.0, 1.0], 0.5))
    assert not np.signbit(_split_point([0.0, -0.0, 1.0], 0.5))
