"""Check a forward-crawl held-out table of docs/paper2.md against a kept paper2 run: every
cell (airborne %, peak BW, hand touchdowns, hand and foot down %, foot slip %, lateral m, steady
BL/cycle, held and stood, crawl), nominal from the run's metrics.json, per world from its
locomote dataset's summaries.json `robust`, rounded as the table rounds.

    python docs/scripts/heldout_table_vs_run.py "was judged held out once" \\
        runs/2026-12-17/paper2_fwd2
    python docs/scripts/heldout_table_vs_run.py "overlap, commit f5fb60d)" \\
        runs/2026-12-17/paper2_fwd --after-arrow

Run from the checkout holding the run records and the lake (`--lake`, default data/lake).
The first argument is a phrase of docs/paper2.md: the first table after its first occurrence
is checked (the summary line names the table's line); with
`--after-arrow` the cells' right-hand side of "a → b" is checked. Prints each differing cell
and a summary line; exits 1 if any cell differs.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[2]
MODE = "forward_crawl"
# Table row label -> perturbation world name in summaries.json (nominal: metrics.json).
WORLDS = {"nominal": None, "friction ×0.75": "friction_75pct", "friction ×1.25": "friction_125pct",
          "solver iterations ×2": "solver_iterations_200pct", "step 0.5 ms": "time_step_50pct",
          "start noise 101": "start_noise_seed101", "start noise 102": "start_noise_seed102",
          "mass ×1.05": "mass_105pct", "torque ×0.9": "torque_90pct"}
# The table's numeric columns in order: metric key, scale, decimals.
COLUMNS = [("airborne_tick_fraction", 100.0, 1), ("peak_contact_force_bw", 1.0, 1),
           ("hand_touchdowns_per_hand_per_cycle", 1.0, 2),
           ("hand_and_foot_down_fraction", 100.0, 1), ("foot_slip_fraction", 100.0, 1),
           ("lateral_m", 1.0, 3), ("steady_bl_per_cycle", 1.0, 3)]
FLAGS = ["held_and_stood", "is_crawl"]


def table_after(doc: str, phrase: str) -> tuple[int, list[list[str]]]:
    """The first table after the first occurrence of `phrase`: its first data row's line
    number (1-based) and the cells of its data rows."""
    if phrase not in doc:
        raise SystemExit(f"phrase {phrase!r} is not in docs/paper2.md")
    offset = doc[:doc.index(phrase)].count("\n")
    lines = doc.splitlines()[offset:]
    first = next(i for i, line in enumerate(lines) if line.startswith("| nominal"))
    rows = []
    for line in lines[first:]:
        if not line.startswith("|"):
            break
        rows.append([cell.strip() for cell in line.strip().strip("|").split("|")])
    return offset + first + 1, rows


def run_values(run_dir: Path, lake: Path) -> dict[str | None, dict[str, Any]]:
    """World name (None: nominal) -> the forward crawl's summary in the run."""
    metrics = json.loads((run_dir / "metrics.json").read_text())
    dataset = metrics["stages"]["locomote"]["dataset_id"]
    summaries = json.loads((lake / "locomote" / dataset / "summaries.json").read_text())
    by_world: dict[str | None, dict[str, Any]] = dict(summaries["robust"]["mode"][MODE])
    by_world[None] = metrics["modes"][MODE]
    return by_world


def _side(cell: str, after_arrow: bool) -> str:
    parts = cell.split("→")
    return parts[-1 if after_arrow else 0].strip().strip("*")


def differences(rows: list[list[str]], values: dict[str | None, dict[str, Any]],
                after_arrow: bool) -> list[str]:
    out = []
    for cells in rows:
        world = cells[0]
        if world not in WORLDS:
            raise SystemExit(f"table row {world!r} is not a known world ({', '.join(WORLDS)})")
        if len(cells) != 1 + len(COLUMNS) + len(FLAGS):
            raise SystemExit(f"table row {world!r} has {len(cells)} cells, not "
                             f"{1 + len(COLUMNS) + len(FLAGS)}")
        got = values[WORLDS[world]]
        numbers = cells[1:1 + len(COLUMNS)]
        for (key, scale, decimals), cell in zip(COLUMNS, numbers, strict=True):
            shown = _side(cell, after_arrow).replace("−", "-")
            expected = f"{got[key] * scale:.{decimals}f}"
            if float(shown) != float(expected):
                out.append(f"{world} {key}: table {shown}, run {expected}")
        for key, cell in zip(FLAGS, cells[1 + len(COLUMNS):], strict=True):
            if (_side(cell, after_arrow) == "yes") != bool(got[key]):
                out.append(f"{world} {key}: table {_side(cell, after_arrow)}, run {got[key]}")
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("phrase")
    parser.add_argument("run_dir", type=Path)
    parser.add_argument("--after-arrow", action="store_true")
    parser.add_argument("--lake", type=Path, default=Path("data/lake"),
                        help="the lake holding the run's locomote dataset")
    args = parser.parse_args(argv)
    line, rows = table_after((ROOT / "docs" / "paper2.md").read_text(), args.phrase)
    diffs = differences(rows, run_values(args.run_dir, args.lake), args.after_arrow)
    summary = f"docs/paper2.md:{line}: {len(rows)} rows, {len(diffs)} cells differ"
    print("\n".join([*diffs, summary]))
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
