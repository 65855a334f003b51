"""The summary's human side: summary.md and summary.html (the table and the plots), and the
plots of success and nodes expanded against the swept value, in the report style."""

from __future__ import annotations

from pathlib import Path

import polars as pl

from locomo.report.document import Document, Figure, Heading, Table, Text, to_html, to_markdown
from locomo.report.style import COLORS, label, new_figure, save
from locomo.sweep.manifest import FAILED, OK
from locomo.sweep.rows import swept_column, varying_overrides

UNITS = {"slope_deg": ("floor slope", "deg"), "chair_height_mm": ("chair height", "mm"),
         "job": ("job", None)}
TABLE_COLUMNS = ("job", "swept", "chair_height_mm", "slope_deg", "success", "nodes_expanded",
                 "unguided_nodes_expanded", "search_s", "status", "error")


def plot_success(frame: pl.DataFrame, folder: Path) -> Path:
    x_key = swept_column(frame)
    fig, ax = new_figure()
    ok, failed = _ok_by(frame, x_key), frame.filter(pl.col("status") == FAILED)
    ax.plot(ok[x_key], ok["success"].cast(pl.Int8), "o-", label="guided search + evaluation")
    if failed.height:
        ax.plot(failed[x_key], [0] * failed.height, "x", color=COLORS[1], label="job failed")
    ax.set_yticks([0, 1], ["did not stand", "stood up"])
    ax.set_ylim(-0.2, 1.2)
    label(ax, *UNITS[x_key], "evaluated motion", None, "Stand-up success")
    ax.legend()
    return save(fig, folder, "sweep_success")


def plot_nodes(frame: pl.DataFrame, folder: Path) -> Path:
    x_key = swept_column(frame)
    ok = _ok_by(frame, x_key)
    fig, ax = new_figure()
    ax.plot(ok[x_key], ok["nodes_expanded"], "o-", label="guided")
    ax.plot(ok[x_key], ok["unguided_nodes_expanded"], "s--", label="unguided (same budget)")
    label(ax, *UNITS[x_key], "nodes expanded", None, "Search effort")
    ax.legend()
    return save(fig, folder, "sweep_nodes")


def _ok_by(frame: pl.DataFrame, x_key: str) -> pl.DataFrame:
    """The jobs that finished, in the order of the swept value (lines join neighbours)."""
    return frame.filter(pl.col("status") == OK).sort(x_key)


def document(frame: pl.DataFrame, figures: list[Path], dataset_id: str,
             experiment: str) -> Document:
    failed = frame.filter(pl.col("status") == FAILED).height
    doc = Document(f"Sweep summary: {experiment}")
    doc.add(Text(f"{frame.height} jobs, {frame.height - failed} ok, {failed} failed. "
                 f"Lake dataset: sweep/{dataset_id}."))
    shown = frame.with_columns(pl.Series("swept", varying_overrides(frame)))
    doc.add(Table("One row per job", list(TABLE_COLUMNS),
                  [list(row) for row in shown.select(TABLE_COLUMNS).iter_rows()]))
    doc.add(Heading("Against the swept value"))
    captions = ("Stand-up success per job (x: job failed)",
                "Nodes expanded by the guided search and the unguided baseline")
    doc.add(*(Figure(caption, path) for caption, path in zip(captions, figures, strict=True)))
    return doc


def write_documents(frame: pl.DataFrame, sweep_dir: Path, dataset_id: str,
                    experiment: str) -> None:
    figures = [plot_success(frame, sweep_dir), plot_nodes(frame, sweep_dir)]
    doc = document(frame, figures, dataset_id, experiment)
    (sweep_dir / "summary.md").write_text(to_markdown(doc, sweep_dir))
    (sweep_dir / "summary.html").write_text(to_html(doc))
