"""The summary documents from synthetic frames: heatmaps over chair height x slope when both
vary (robust and nominal success, the blind/guided node ratio with lower bounds), line plots
with robust success and blind nodes when one key varies."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import polars as pl

from locomo.sweep.render import grid, node_ratio_cell, nominal_cell, robust_cell, write_documents
from locomo.sweep.rows import FRONT, RESULTS

SCHEMA = ({c.name: c.dtype for c in FRONT}
          | {"chair_height_mm": pl.Float64, "slope_deg": pl.Float64}
          | {c.name: c.dtype for c in RESULTS})

MAP_FIGURES = ("sweep_robust_map", "sweep_node_ratio_map", "sweep_success_map")
LINE_FIGURES = ("sweep_success", "sweep_nodes")
MAP_KEYS = ("slope_deg", "chair_height_mm")  # the map's x (varied fastest), then its y


def cell_row(num: int, chair_height_mm: float, slope_deg: float, **values: Any) -> dict:
    row: dict[str, Any] = dict.fromkeys(SCHEMA)
    row.update(job=num, overrides=f"env.chair_height_mm={chair_height_mm} "
               f"env.slope_deg={slope_deg}", chair_height_mm=chair_height_mm,
               slope_deg=slope_deg, status="ok", success=True, robust_success_rate=1.0,
               nodes_expanded=20, guided_nodes_expanded=20, unguided_nodes_expanded=400,
               unguided_success=True, blind_nodes_expanded=400, blind_success=True)
    return row | values


def two_by_two() -> pl.DataFrame:
    rows = [
        cell_row(0, 100, 0),  # blind succeeded in 400: exactly 20x
        cell_row(1, 100, 7.5, robust_success_rate=0.5, blind_success=False),  # >= 20x
        cell_row(2, 140, 0, success=False, robust_success_rate=0.0),  # guided failed
        cell_row(3, 140, 7.5, status="failed", error="RuntimeError: boom"),
    ]
    return pl.DataFrame(rows, schema=SCHEMA, orient="row")


def test_map_cells() -> None:
    slopes, chairs, ratios, texts = grid(two_by_two(), node_ratio_cell, MAP_KEYS)
    assert (slopes, chairs) == ([0, 7.5], [100, 140])
    assert texts == [["20×", "≥20×"], ["guided\nfailed", "job\nfailed"]]
    assert ratios[0].tolist() == [20, 20]
    _, _, rates, texts = grid(two_by_two(), robust_cell, MAP_KEYS)
    assert texts[0] == ["100%", "50%"] and rates[0].tolist() == [1.0, 0.5]


def test_two_swept_keys_give_heatmaps(tmp_path: Path) -> None:
    write_documents(two_by_two(), tmp_path, "d" * 20, "generalisation")
    markdown = (tmp_path / "summary.md").read_text()
    for name in MAP_FIGURES:
        assert f"figures/{name}.png" in markdown
        assert (tmp_path / "figures" / f"{name}.png").stat().st_size > 5000
    assert not any((tmp_path / "figures" / f"{name}.png").exists() for name in LINE_FIGURES)
    assert "every other cell is held out" in markdown
    header = next(line for line in markdown.splitlines() if line.startswith("| job |"))
    for column in ("robust_success_rate", "guided_nodes_expanded", "blind_nodes_expanded",
                   "blind_success", "unguided_success"):
        assert f" {column} " in header


def test_old_metrics_give_empty_cells(tmp_path: Path) -> None:
    """Jobs whose metrics lack the new keys: the maps show no value, they do not crash."""
    old = two_by_two().with_columns(
        pl.lit(None, SCHEMA[key]).alias(key) for key in (
            "robust_success_rate", "guided_nodes_expanded", "blind_nodes_expanded",
            "blind_success"))
    _, _, ratios, texts = grid(old, node_ratio_cell, MAP_KEYS)
    assert texts[0] == ["–", "–"]
    write_documents(old, tmp_path, "d" * 20, "generalisation")
    assert (tmp_path / "figures" / "sweep_node_ratio_map.png").is_file()


def test_one_swept_key_gives_line_plots(tmp_path: Path) -> None:
    one = two_by_two().filter(pl.col("chair_height_mm") == 100)
    write_documents(one, tmp_path, "d" * 20, "slope")
    markdown = (tmp_path / "summary.md").read_text()
    assert "blind failed within its budget" in markdown
    for name in LINE_FIGURES:
        assert (tmp_path / "figures" / f"{name}.png").stat().st_size > 5000
    assert not (tmp_path / "figures" / "sweep_robust_map.png").exists()


def test_a_blind_search_that_exhausted_its_space_gives_no_ratio() -> None:
    row = {"success": True, "guided_nodes_expanded": 12, "blind_nodes_expanded": 32,
           "blind_success": False, "blind_space_exhausted": True}
    ratio, text = node_ratio_cell(row)
    assert math.isnan(ratio) and text == "blind: none\nwithin limits\n(32 nodes)"
    assert node_ratio_cell(row | {"blind_space_exhausted": False}) == (32 / 12, "≥2.67×")


def test_an_optimiser_motion_gets_no_ratio_and_is_marked() -> None:
    """Where every guided search failed and the optimiser fallback's motion stood up, the map
    gives no blind/guided ratio and marks its success cells: no guided success."""
    row = {"success": True, "robust_success_rate": 0.875, "search_run": "optimiser",
           "guided_nodes_expanded": 400, "blind_nodes_expanded": 400, "blind_success": False}
    ratio, text = node_ratio_cell(row)
    assert math.isnan(ratio) and text == "guided failed:\noptimiser"
    assert robust_cell(row) == (0.875, "88%\noptimiser")
    assert nominal_cell(row) == (1.0, "yes\noptimiser")
    assert node_ratio_cell(row | {"search_run": "all"}) == (1.0, "≥1×")
