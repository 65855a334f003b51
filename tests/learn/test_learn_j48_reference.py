"""C4.5 against Weka's J48, character for character.

The shared reference (`shared/reference/c45/`, beside the repository) holds iris and
weather.numeric; `data/j48/` holds synthetic data sets with J48's output for options that
exercise subtree raising, empty branches, many-valued nominals, -0 thresholds and near-equal
values.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from locomo.learn.arff import read_arff
from locomo.learn.c45 import C45Classifier, export_text, j48_text

REPO = Path(__file__).resolve().parents[2]
# The workplace's shared reference beside the repository when present (it may gain data sets),
# else the copy kept in the repository so a fresh clone tests the same files.
SHARED_REFERENCE = next(
    p for p in (REPO.parent / "shared" / "reference" / "c45",
                 Path(__file__).resolve().parent / "data" / "reference") if p.is_dir())
FIXTURES = Path(__file__).resolve().parent / "data" / "j48"


def _options(j48_options: str) -> dict[str, object]:
    """C45Classifier settings for J48 command-line options (-C, -M, -U)."""
    words, settings = j48_options.split(), {}
    for flag, key, kind in (("-C", "confidence_factor", float), ("-M", "min_objects", int)):
        if flag in words:
            settings[key] = kind(words[words.index(flag) + 1])
    if "-U" in words:
        settings["unpruned"] = True
    return settings


def _shared_cases() -> list[tuple[str, str, bool]]:
    if not SHARED_REFERENCE.is_dir():
        pytest.fail(f"J48 reference folder {SHARED_REFERENCE} is missing")
    cases = []
    for expected in sorted(SHARED_REFERENCE.glob("*.j48*.txt")):
        stem, kind = expected.name.split(".j48")
        cases.append((f"{stem}.arff", expected.name, kind == "-unpruned.txt"))
    return cases


@pytest.mark.parametrize("arff_name,expected_name,unpruned", _shared_cases())
def test_shared_reference_text(arff_name: str, expected_name: str, unpruned: bool) -> None:
    data = read_arff(SHARED_REFERENCE / arff_name)
    model = C45Classifier(unpruned=unpruned).fit(data.attributes, data.target)
    assert j48_text(model) == (SHARED_REFERENCE / expected_name).read_text()


def test_shared_reference_holds_the_three_required_outputs() -> None:
    names = {expected for _, expected, _ in _shared_cases()}
    assert {"iris.j48.txt", "iris.j48-unpruned.txt", "weather.numeric.j48.txt"} <= names


@pytest.mark.parametrize(
    "case", json.loads((FIXTURES / "cases.json").read_text()), ids=lambda c: c["expected"]
)
def test_synthetic_cases_match_j48(case: dict[str, str]) -> None:
    data = read_arff(FIXTURES / case["arff"])
    model = C45Classifier(**_options(case["j48_options"])).fit(data.attributes, data.target)
    assert j48_text(model) == (FIXTURES / case["expected"]).read_text(), case["covers"]


def test_export_text_is_the_block_after_the_header() -> None:
    data = read_arff(SHARED_REFERENCE / "weather.numeric.arff")
    model = C45Classifier().fit(data.attributes, data.target)
    text = export_text(model)
    assert text.startswith("outlook = sunny\n|   humidity <= 75: yes (2.0)\n")
    assert text.endswith("Number of Leaves  : \t5\n\nSize of the tree : \t8\n")
    renamed = export_text(model, feature_names=["sky", "temp", "hum", "wind"])
    assert renamed.startswith("sky = sunny\n|   hum <= 75: yes (2.0)\n")
    with pytest.raises(ValueError, match="2 feature_names given for 4 attributes"):
        export_text(model, feature_names=["a", "b"])


def test_training_predictions_follow_the_printed_leaves() -> None:
    data = read_arff(SHARED_REFERENCE / "iris.arff")
    model = C45Classifier().fit(data.attributes, data.target)
    predicted = model.predict(data.attributes)
    # J48's iris tree misclassifies 3 of 150 training cases (the three "/1.0" leaves).
    assert int((predicted != data.target.to_numpy()).sum()) == 3
