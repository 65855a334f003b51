"""The summary's human side: summary.md and summary.html (the table and the plots), in the
report style. One swept key (or none, or more than two): success and nodes expanded against the
last one. Two swept keys (e.g. chair height and slope): heatmaps over them (the first key's values
as rows, the second's as columns) of the robust and the nominal success and of the
blind/guided node ratio. Axes are named after the keys, units read from their names."""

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
from locomo.sweep.rows import FrameSweep, config_columns, frame_sweep, unit_of

RESULT_COLUMNS = ("environment", "success", "robust_success_rate", "search_run", "tracked",
                  "skipped", "guided_nodes_expanded", "unguided_nodes_expanded", "unguided_success",
                  "blind_nodes_expanded", "blind_success", "search_s", "status", "error")
# The environments the search constants were chosen on, outlined in the maps (every other cell
# is held out).
PAPER_ENVIRONMENTS = CONF_DIR / "experiment" / "paper1.yaml"
Cell = tuple[float, str]  # a map cell's colour value (NaN: none) and its text
JOB_FAILED: Cell = (math.nan, "job\nfailed")
Plots = list[tuple[str, Path]]  # (caption, PNG file)


Keys = tuple[str, str]  # a map's x and y columns


def is_map(sweep: FrameSweep) -> bool:
    """Two swept keys vary across the jobs: the summary shows maps."""
    return len(sweep.columns) == 2


def map_keys(sweep: FrameSweep) -> Keys:
    """A map's x axis (the second swept key, which Hydra varies fastest), then its y axis."""
    first, second = sweep.columns
    return second, first


def axis(column: str) -> tuple[str, str | None]:
    """A column as an axis name and unit: `chair_height_mm` -> ("chair height", "mm")."""
    unit = unit_of(column)
    name = column[:-len(unit) - 1] if unit else column
    return name.replace("_", " "), unit


def _tick(value: Any) -> str:
    return f"{value:g}" if isinstance(value, int | float) else str(value)


def plot_success(frame: pl.DataFrame, folder: Path, x_key: str) -> Path:
    fig, ax = new_figure()
    ok, failed = _ok_by(frame, x_key), frame.filter(pl.col("status") == FAILED)
    ax.plot(ok[x_key], _values(ok["success"]), "o-", label="nominal (stood up: 1)")
    ax.plot(ok[x_key], _values(ok["robust_success_rate"]), "s--",
            label="robust (share of the evaluation perturbations)")
    if failed.height:
        ax.plot(failed[x_key], [0] * failed.height, "x", color=COLORS[1], label="job failed")
    ax.set_ylim(-0.1, 1.1)
    label(ax, *axis(x_key), "stand-up success", None, "Stand-up success of the found motion")
    ax.legend()
    return save(fig, folder, "sweep_success")


def plot_nodes(frame: pl.DataFrame, folder: Path, x_key: str) -> Path:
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
    label(ax, *axis(x_key), "nodes expanded", None, "Search effort")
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


def line_plots(frame: pl.DataFrame, folder: Path, x_key: str) -> Plots:
    return [("Stand-up success per job: nominal and robust (x: job failed)",
             plot_success(frame, folder, x_key)),
            ("Nodes expanded by the guided search, the library-unguided and the blind baseline "
             "(open markers: blind failed within its budget, a lower bound)",
             plot_nodes(frame, folder, x_key))]


OPTIMISER = "optimiser"  # the search run of an optimiser-fallback motion (not guided)


def _by_optimiser(row: dict[str, Any]) -> bool:
    return row.get("search_run") == OPTIMISER


def _marked(row: dict[str, Any], text: str) -> str:
    """A cell's text, marked where its motion is the optimiser fallback's, not a guided one."""
    return f"{text}\n{OPTIMISER}" if _by_optimiser(row) else text


def robust_cell(row: dict[str, Any]) -> Cell:
    """The robust success rate; 0 % with "no motion" where the search found none (the rate is
    then null: nothing was replayed); marked where the motion is the optimiser's."""
    rate = row["robust_success_rate"]
    if rate is None:
        return (0.0, "no\nmotion") if row["success"] is False else (math.nan, "–")
    return rate, _marked(row, f"{rate:.0%}")


def nominal_cell(row: dict[str, Any]) -> Cell:
    success = row["success"]
    return (math.nan, "–") if success is None \
        else (float(success), _marked(row, "yes" if success else "no"))


def node_ratio_cell(row: dict[str, Any]) -> Cell:
    """blind / guided nodes where the guided search succeeded; `≥` where the blind search failed
    within its budget (it would have needed more nodes than it used); no ratio where the blind
    search exhausted its capped space (tries and children per node): inconclusive; none where
    the motion is the optimiser fallback's (every guided search failed)."""
    guided, blind = row["guided_nodes_expanded"], row["blind_nodes_expanded"]
    if _by_optimiser(row):
        return math.nan, f"guided failed:\n{OPTIMISER}"
    if row["success"] is False:
        return math.nan, "guided\nfailed"
    if row.get("blind_space_exhausted"):  # capped DFS: inconclusive, no lower bound
        return math.nan, f"blind: none\nwithin limits\n({blind} nodes)"
    if not guided or not blind:  # no count (older metrics), or the blind search did not run
        return math.nan, "–"
    ratio = blind / guided
    return ratio, f"{'' if row['blind_success'] else '≥'}{ratio:.3g}×"


def grid(frame: pl.DataFrame, cell: Callable[[dict[str, Any]], Cell], keys: Keys
         ) -> tuple[list[Any], list[Any], np.ndarray, list[list[str]]]:
    """The x values (columns), the y values (rows) of the map over `keys`, each cell's value
    and text; a failed job's cell says so, a pair no job ran stays empty."""
    x_key, y_key = keys
    placed = frame.drop_nulls([x_key, y_key])
    xs, ys = (sorted(set(placed[key])) for key in (x_key, y_key))
    values = np.full((len(ys), len(xs)), np.nan)
    texts = [[""] * len(xs) for _ in ys]
    for row in placed.iter_rows(named=True):
        i, j = ys.index(row[y_key]), xs.index(row[x_key])
        values[i, j], texts[i][j] = cell(row) if row["status"] == OK else JOB_FAILED
    return xs, ys, values, texts


def plot_map(frame: pl.DataFrame, folder: Path, keys: Keys, name: str,
             cell: Callable[[dict], Cell], colour_label: str, title: str, **image: Any) -> Path:
    xs, ys, values, texts = grid(frame, cell, keys)
    fig, ax = new_figure(width_in=6.4, height_in=4.8)
    shown = ax.imshow(np.ma.masked_invalid(values), origin="lower", aspect="auto", **image)
    fig.colorbar(shown, ax=ax, label=colour_label)
    for i, row in enumerate(texts):
        for j, text in enumerate(row):
            ax.text(j, i, text, ha="center", va="center", fontsize=7,
                    bbox={"boxstyle": "round,pad=0.15", "fc": "white", "alpha": 0.7, "lw": 0})
    x_key, y_key = keys
    _outline_paper_environments(ax, (x_key, xs), (y_key, ys))
    ax.set_xticks(range(len(xs)), [_tick(x) for x in xs])
    ax.set_yticks(range(len(ys)), [_tick(y) for y in ys])
    ax.grid(False)
    label(ax, *axis(x_key), *axis(y_key), title)
    return save(fig, folder, name)


def _outline_paper_environments(ax: Axes, x: tuple[str, list[Any]],
                                y: tuple[str, list[Any]]) -> None:
    """Outline the cells of the paper's environments that set both map keys."""
    (x_key, xs), (y_key, ys) = x, y
    for env in OmegaConf.load(PAPER_ENVIRONMENTS).environments.values():
        if env.get(x_key) in xs and env.get(y_key) in ys:
            corner = (xs.index(env.get(x_key)) - 0.5, ys.index(env.get(y_key)) - 0.5)
            ax.add_patch(Rectangle(corner, 1, 1, fill=False, lw=2, ec="black"))


def map_plots(frame: pl.DataFrame, folder: Path, keys: Keys) -> Plots:
    _, _, ratios, _ = grid(frame, node_ratio_cell, keys)
    ratio_norm = LogNorm() if np.isfinite(ratios).any() else None  # LogNorm needs a value
    return [
        ("Robust success: the share of the evaluation perturbations the found motion survives "
         "(optimiser: the motion is the optimiser fallback's, not a guided search's)",
         plot_map(frame, folder, keys, "sweep_robust_map", robust_cell, "robust success rate",
                  "Robust stand-up success", cmap="viridis", vmin=0, vmax=1)),
        ("Blind / guided nodes expanded where the guided search succeeded (≥: the blind search "
         "failed within its budget, a lower bound; none where the motion is the optimiser "
         "fallback's); the goal is at least 10",
         plot_map(frame, folder, keys, "sweep_node_ratio_map", node_ratio_cell,
                  "blind / guided nodes", "Search effort saved by the guideposts",
                  cmap="cividis", norm=ratio_norm)),
        ("Nominal success: the found motion stands up in the unperturbed environment "
         "(optimiser: the optimiser fallback's motion)",
         plot_map(frame, folder, keys, "sweep_success_map", nominal_cell, "stood up (1) or not (0)",
                  "Nominal stand-up success", cmap="RdYlGn", vmin=0, vmax=1)),
    ]


def document(frame: pl.DataFrame, sweep: FrameSweep, plots: Plots, dataset_id: str,
             experiment: str) -> Document:
    failed = frame.filter(pl.col("status") == FAILED).height
    doc = Document(f"Sweep summary: {experiment}")
    doc.add(Text(f"{frame.height} jobs, {frame.height - failed} ok, {failed} failed. "
                 f"Lake dataset: sweep/{dataset_id}."))
    shown = frame.with_columns(pl.Series("swept", sweep.overrides))
    columns = ["job", "swept", *config_columns(frame), *RESULT_COLUMNS]
    doc.add(Table("One row per job", columns,
                  [list(row) for row in shown.select(columns).iter_rows()]))
    if is_map(sweep):
        x_key, y_key = map_keys(sweep)
        doc.add(Heading(f"{axis(y_key)[0].capitalize()} x {axis(x_key)[0]}"), Text(
            "Outlined: the paper's environments, on which the search constants were chosen; "
            "every other cell is held out."))
    else:
        doc.add(Heading("Against the swept value"))
    doc.add(*(Figure(caption, path) for caption, path in plots))
    return doc


def write_documents(frame: pl.DataFrame, sweep_dir: Path, dataset_id: str,
                    experiment: str) -> None:
    sweep = frame_sweep(frame)
    plots = map_plots(frame, sweep_dir, map_keys(sweep)) if is_map(sweep) \
        else line_plots(frame, sweep_dir, sweep.x_column)
    doc = document(frame, sweep, plots, dataset_id, experiment)
    (sweep_dir / "summary.md").write_text(to_markdown(doc, sweep_dir))
    (sweep_dir / "summary.html").write_text(to_html(doc))
