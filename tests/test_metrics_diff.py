"""docs/scripts/metrics_diff.py: costs (wall and CPU times, reuse, build counters) may differ
between two runs; any other leaf that differs, or is only in one run, is a result change."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "docs" / "scripts"))

import metrics_diff  # noqa: E402

RUN = {
    "environments": {"chair_100": {"success": True, "search_s": 8.2, "nodes_expanded": 15,
                                   "margins": {"max_foot_slip_mm": 3.25}}},
    "modes": {"forward_crawl": {"time_to_stand_s": 5.9}},
    "stages": {"generate": {"wall_s": 80.0, "reused": False,
                            "physics": {"steps": 567186, "jobs_cpu_s": 175.2}}},
}


def _write(tmp_path: Path, name: str, metrics: dict) -> Path:
    run = tmp_path / name
    run.mkdir()
    (run / "metrics.json").write_text(json.dumps(metrics))
    return run


def _variant(**changes: object) -> dict:
    metrics = json.loads(json.dumps(RUN))
    for path, value in changes.items():
        *parents, leaf = path.split("__")
        node = metrics
        for key in parents:
            node = node[key]
        node[leaf] = value
    return metrics


def test_costs_may_differ(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    b = _variant(environments__chair_100__search_s=9.9, stages__generate__wall_s=0.1,
                 stages__generate__reused=True)
    b["stages"]["generate"].pop("physics")
    assert metrics_diff.main([str(_write(tmp_path, "a", RUN)), str(_write(tmp_path, "b", b))]) == 0
    assert "5 differ in costs; 0 differ otherwise; of the 4 results in both, 4 equal" \
        in capsys.readouterr().out


@pytest.mark.parametrize("change", [
    {"environments__chair_100__nodes_expanded": 16},
    {"modes__forward_crawl__time_to_stand_s": 6.0},  # a duration that is a result, not a cost
])
def test_a_result_that_differs_is_listed(tmp_path: Path, change: dict,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    b = _write(tmp_path, "b", _variant(**change))
    assert metrics_diff.main([str(_write(tmp_path, "a", RUN)), str(b / "metrics.json")]) == 1
    assert "1 differ otherwise" in capsys.readouterr().out


def test_a_leaf_in_one_run_only_is_a_difference(tmp_path: Path) -> None:
    b = _variant()
    b["environments"]["chair_100"]["margins"]["both_feet_off_ticks"] = 0
    assert metrics_diff.main([str(_write(tmp_path, "a", RUN)), str(_write(tmp_path, "b", b))]) == 1


def test_a_missing_run_is_one_line(tmp_path: Path) -> None:
    with pytest.raises(SystemExit, match="cannot read .*nowhere"):
        metrics_diff.main([str(tmp_path / "nowhere"), str(_write(tmp_path, "a", RUN))])


@pytest.mark.parametrize("empty", [{}, []])
def test_an_empty_container_is_a_leaf(tmp_path: Path, empty: dict | list) -> None:
    """`margins: {}` in one run and no `margins` in the other differ."""
    a, b = _variant(environments__chair_100__margins=empty), _variant()
    b["environments"]["chair_100"].pop("margins")
    assert metrics_diff.main([str(_write(tmp_path, "a", a)), str(_write(tmp_path, "b", b))]) == 1
    assert dict(metrics_diff.flatten(a))["environments.chair_100.margins"] == empty
