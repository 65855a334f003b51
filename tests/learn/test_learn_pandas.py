"""pandas frames work like polars ones (run when pandas is installed; it is optional)."""

from __future__ import annotations

from pathlib import Path

import pytest

from locomo.learn.arff import read_arff
from locomo.learn.c45 import C45Classifier, j48_text

pd = pytest.importorskip("pandas")
REFERENCE = Path(__file__).resolve().parents[3] / "shared" / "reference" / "c45"


def test_pandas_categoricals_keep_their_order() -> None:
    data = read_arff(REFERENCE / "weather.numeric.arff")
    frame, target = data.attributes.to_pandas(), data.target.to_pandas()
    model = C45Classifier().fit(frame, target)
    assert j48_text(model) == (REFERENCE / "weather.numeric.j48.txt").read_text()
    assert list(model.predict(frame)) == list(C45Classifier().fit(data.attributes, data.target)
                                              .predict(data.attributes))
