"""The summary's human side: summary.md and summary.html (the table and the plots), in the
report style. One swept key (or none): success and nodes expanded against it. Chair height and
slope both swept: heatmaps over chair height x slope of the robust and the nominal success and
of the blind/guided node ratio."""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import polars as pl
from matplotlib.axes import Axes
from matplotlib.colors import LogNorm
from matplotlib.patches import Rectangle
from omegaconf import OmegaConf

from locomo.config import CONF_DIR
from locomo.report.document import Document, Figure, Heading, Table, Text, to_html, to_markdown
from locomo.report.style import COLORS, label, new_figure, save
from locomo.sweep.manifest import FAILED, OK
from locomo.sweep.rows import swept_column, swept_columns, varying_overrides

UNITS = {"slope_deg": ("floor slope", "deg"), "chair_height_mm": ("chair height", "mm"),
         "job": ("job", None)}
TABLE_COLUMNS = ("job", "swept", "chair_height_mm", "slope_deg", "environment", "success",
                 "robust_success_rate", "guided_nodes_expanded", "unguided_nodes_expanded",
                 "unguided_success", "blind_nodes_expanded", "blind_success", "search_s",
                 "status", "error")
MAP_KEYS = ["slope_deg", "chair_height_mm"]  # a map's x axis, then its y axis
# The environments the search constants were chosen on, outlined in the maps (every other cell
# is held out).
PAPER_ENVIRONMENTS = CONF_DIR / "experiment" / "paper1.yaml"
Cell = tuple[float, str]  # a map cell's colour value (NaN: none) and its text
JOB_FAILED: Cell = (math.nan, "job\nfailed")
Plots = list[tuple[str, Path]]  # (caption, PNG file)


def is_map(frame: pl.DataFrame) -> bool:
    """Both chair height and slope vary across the jobs: the summary shows maps."""
    return set(swept_columns(frame)) == set(MAP_KEYS)


def plot_success(frame: pl.DataFrame, folder: Path) -> Path:
    x_key = swept_column(frame)
    fig, ax = new_figure()
    ok, failed = _ok_by(frame, x_key), frame.filter(pl.col("status") == FAILED)
    ax.plot(ok[x_key], _values(ok["success"]), "o-", label="nominal (stood up: 1)")
    ax.plot(ok[x_key], _values(ok["robust_success_rate"]), "s--",
            label="robust (share of the evaluation perturbations)")
    if failed.height:
        ax.plot(failed[x_key], [0] * failed.height, "x", color=COLORS[1], label="job failed")
    ax.set_ylim(-0.1, 1.1)
    label(ax, *UNITS[x_key], "stand-up success", None, "Stand-up success of the found motion")
    ax.legend()
    return save(fig, folder, "sweep_success")


def plot_nodes(frame: pl.DataFrame, folder: Path) -> Path:
    x_key = swept_column(frame)
    ok = _ok_by(frame, x_key)
    fig, ax = new_figure()
    ax.plot(ok[x_key], _positive(ok["guided_nodes_expanded"]), "o-", label="guided")
    ax.plot(ok[x_key], _positive(ok["unguided_nodes_expanded"]), "s--",
            label="library-unguided (same budget)")
    ax.plot(ok[x_key], _positive(ok["blind_nodes_expanded"]), "^:", label="blind")
    blind_failed = ok.filter(~pl.col("blind_success") & (pl.col("blind_nodes_expanded") > 0))
    ax.plot(blind_failed[x_key], _values(blind_failed["blind_nodes_expanded"]), "v",
            color=COLORS[7], fillstyle="none", markersize=9,
            label="blind failed within its budget")
    ax.set_yscale("log")  # blind searches may take 10x the guided nodes and more
    label(ax, *UNITS[x_key], "nodes expanded", None, "Search effort")
    ax.legend()
    return save(fig, folder, "sweep_nodes")


def _values(column: pl.Series) -> np.ndarray:
    """A column as floats for a plot, null (a key older metrics lack) as a gap."""
    return column.cast(pl.Float64).fill_null(math.nan).to_numpy()


def _positive(counts: pl.Series) -> np.ndarray:
    """Node counts for a log axis: 0 (a search that did not run) and null as gaps."""
    values = _values(counts)
    return np.where(values > 0, values, math.nan)


def _ok_by(frame: pl.DataFrame, x_key: str) -> pl.DataFrame:
    """The jobs that finished, in the order of the swept value (lines join neighbours)."""
    return frame.filter(pl.col("status") == OK).sort(x_key)


def line_plots(frame: pl.DataFrame, folder: Path) -> Plots:
    return [("Stand-up success per job: nominal and robust (x: job failed)",
             plot_success(frame, folder)),
            ("Nodes expanded by the guided search, the library-unguided and the blind baseline "
             "(open markers: blind failed within its budget, a lower bound)",
             plot_nodes(frame, folder))]


def robust_cell(row: dict[str, Any]) -> Cell:
    """The robust success rate; 0 % with "no motion" where the search found none (the rate is
    then null: nothing was replayed)."""
    rate = row["robust_success_rate"]
    if rate is None:
        return (0.0, "no\nmotion") if row["success"] is False else (math.nan, "–")
    return rate, f"{rate:.0%}"


def nominal_cell(row: dict[str, Any]) -> Cell:
    success = row["success"]
    return (math.nan, "–") if success is None else (float(success), "yes" if success else "no")


def node_ratio_cell(row: dict[str, Any]) -> Cell:
    """blind / guided nodes where the guided search succeeded; `≥` where the blind search failed
    within its budget (it would have needed more nodes than it used); no ratio where the blind
    search exhausted its capped space (tries and children per node): inconclusive."""
    guided, blind = row["guided_nodes_expanded"], row["blind_nodes_expanded"]
    if row["success"] is False:
        return math.nan, "guided\nfailed"
    if row.get("blind_space_exhausted"):  # capped DFS: inconclusive, no lower bound
        return math.nan, f"blind: none\nwithin limits\n({blind} nodes)"
    if not guided or not blind:  # no count (older metrics), or the blind search did not run
        return math.nan, "–"
    ratio = blind / guided
    return ratio, f"{'' if row['blind_success'] else '≥'}{ratio:.3g}×"


def grid(frame: pl.DataFrame, cell: Callable[[dict[str, Any]], Cell]
         ) -> tuple[list[float], list[float], np.ndarray, list[list[str]]]:
    """Slopes (columns), chair heights (rows), each cell's value and text; a failed job's cell
    says so, a pair no job ran stays empty."""
    placed = frame.drop_nulls(MAP_KEYS)
    slopes, chairs = (sorted(set(placed[key])) for key in MAP_KEYS)
    values = np.full((len(chairs), len(slopes)), np.nan)
    texts = [[""] * len(slopes) for _ in chairs]
    for row in placed.iter_rows(named=True):
        i, j = chairs.index(row["chair_height_mm"]), slopes.index(row["slope_deg"])
        values[i, j], texts[i][j] = cell(row) if row["status"] == OK else JOB_FAILED
    return slopes, chairs, values, texts


def plot_map(frame: pl.DataFrame, folder: Path, name: str, cell: Callable[[dict], Cell],
             colour_label: str, title: str, **image: Any) -> Path:
    slopes, chairs, values, texts = grid(frame, cell)
    fig, ax = new_figure(width_in=6.4, height_in=4.8)
    shown = ax.imshow(np.ma.masked_invalid(values), origin="lower", aspect="auto", **image)
    fig.colorbar(shown, ax=ax, label=colour_label)
    for i, row in enumerate(texts):
        for j, text in enumerate(row):
            ax.text(j, i, text, ha="center", va="center", fontsize=7,
                    bbox={"boxstyle": "round,pad=0.15", "fc": "white", "alpha": 0.7, "lw": 0})
    _outline_paper_environments(ax, slopes, chairs)
    ax.set_xticks(range(len(slopes)), [f"{s:+g}" if s else "0" for s in slopes])
    ax.set_yticks(range(len(chairs)), [f"{c:g}" for c in chairs])
    ax.grid(False)
    label(ax, *UNITS["slope_deg"], *UNITS["chair_height_mm"], title)
    return save(fig, folder, name)


def _outline_paper_environments(ax: Axes, slopes: list[float], chairs: list[float]) -> None:
    for env in OmegaConf.load(PAPER_ENVIRONMENTS).environments.values():
        if env.slope_deg in slopes and env.chair_height_mm in chairs:
            corner = (slopes.index(env.slope_deg) - 0.5, chairs.index(env.chair_height_mm) - 0.5)
            ax.add_patch(Rectangle(corner, 1, 1, fill=False, lw=2, ec="black"))


def map_plots(frame: pl.DataFrame, folder: Path) -> Plots:
    _, _, ratios, _ = grid(frame, node_ratio_cell)
    ratio_norm = LogNorm() if np.isfinite(ratios).any() else None  # LogNorm needs a value
    return [
        ("Robust success: the share of the evaluation perturbations the found motion survives",
         plot_map(frame, folder, "sweep_robust_map", robust_cell, "robust success rate",
                  "Robust stand-up success", cmap="viridis", vmin=0, vmax=1)),
        ("Blind / guided nodes expanded where the guided search succeeded (≥: the blind search "
         "failed within its budget, a lower bound); the goal is at least 10",
         plot_map(frame, folder, "sweep_node_ratio_map", node_ratio_cell,
                  "blind / guided nodes", "Search effort saved by the guideposts",
                  cmap="cividis", norm=ratio_norm)),
        ("Nominal success: the found motion stands up in the unperturbed environment",
         plot_map(frame, folder, "sweep_success_map", nominal_cell, "stood up (1) or not (0)",
                  "Nominal stand-up success", cmap="RdYlGn", vmin=0, vmax=1)),
    ]


def document(frame: pl.DataFrame, plots: Plots, dataset_id: str, experiment: str) -> Document:
    failed = frame.filter(pl.col("status") == FAILED).height
    doc = Document(f"Sweep summary: {experiment}")
    doc.add(Text(f"{frame.height} jobs, {frame.height - failed} ok, {failed} failed. "
                 f"Lake dataset: sweep/{dataset_id}."))
    shown = frame.with_columns(pl.Series("swept", varying_overrides(frame)))
    doc.add(Table("One row per job", list(TABLE_COLUMNS),
                  [list(row) for row in shown.select(TABLE_COLUMNS).iter_rows()]))
    if is_map(frame):
        doc.add(Heading("Chair height x floor slope"), Text(
            "Outlined: the paper's environments, on which the search constants were chosen; "
            "every other cell is held out."))
    else:
        doc.add(Heading("Against the swept value"))
    doc.add(*(Figure(caption, path) for caption, path in plots))
    return doc


def write_documents(frame: pl.DataFrame, sweep_dir: Path, dataset_id: str,
                    experiment: str) -> None:
    plots = map_plots(frame, sweep_dir) if is_map(frame) else line_plots(frame, sweep_dir)
    doc = document(frame, plots, dataset_id, experiment)
    (sweep_dir / "summary.md").write_text(to_markdown(doc, sweep_dir))
    (sweep_dir / "summary.html").write_text(to_html(doc))
