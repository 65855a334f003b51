"""One look for every report figure: matplotlib without a display, a small consistent style,
axes labelled with units, and PNG files saved into the run's figures/ folder.

    fig, ax = new_figure()
    ax.plot(t, q)
    label(ax, "time", "s", "joint angle", "deg")
    path = save(fig, run_dir, "walk_speed")      # run_dir/figures/walk_speed.png
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # reports are written headless (CI, workers)
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.axes import Axes  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

FIGURES_DIR = "figures"
DPI = 110
# Colour-blind-safe cycle (Okabe-Ito), shared by both papers' figures.
COLORS = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442",
          "#000000")
RC = {
    "figure.figsize": (6.4, 3.6),
    "figure.dpi": DPI,
    "font.size": 9,
    "axes.titlesize": 10,
    "axes.labelsize": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.prop_cycle": matplotlib.cycler(color=COLORS),
    "legend.fontsize": 8,
    "legend.frameon": False,
    "lines.linewidth": 1.2,
    "savefig.bbox": "tight",
}


def new_figure(rows: int = 1, cols: int = 1, width_in: float | None = None,
               height_in: float | None = None, **kwargs: object) -> tuple[Figure, object]:
    """A figure in the report style; (figure, axes) as plt.subplots returns them."""
    with plt.rc_context(RC):
        width = width_in or RC["figure.figsize"][0]
        height = height_in or RC["figure.figsize"][1]
        fig, axes = plt.subplots(rows, cols, figsize=(width, height), **kwargs)
    return fig, axes


def label(ax: Axes, x_name: str, x_unit: str | None, y_name: str, y_unit: str | None,
          title: str | None = None) -> None:
    """Axis labels as 'name (unit)' (no unit: just the name), and an optional title."""
    ax.set_xlabel(_with_unit(x_name, x_unit))
    ax.set_ylabel(_with_unit(y_name, y_unit))
    if title:
        ax.set_title(title)


def _with_unit(name: str, unit: str | None) -> str:
    return f"{name} ({unit})" if unit else name


def save(fig: Figure, run_dir: Path, name: str) -> Path:
    """Write run_dir/figures/<name>.png, close the figure, return the path."""
    folder = Path(run_dir) / FIGURES_DIR
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.png"
    with plt.rc_context(RC):
        fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path
