"""Per cell of a generalisation map (assembled as map_assemble.py does, the last sweep holding a
cell winning): the robust success rate, the search the motion came from, the guided,
library-unguided and blind nodes (x: that search failed) and blind/guided where both stood up.
Quoted in docs/paper1.md ("Hold flexed, rise late"); the order_map_* sweeps' blind column was
searched with the late-rise pass (commit dee872a), which is not issue 14's blind.

    python docs/scripts/map_nodes.py SWEEP_DIR [SWEEP_DIR ...]
    python docs/scripts/map_nodes.py runs/2026-12-18/order_map_down runs/2026-12-18/order_map_rest
"""

from __future__ import annotations

import sys
from pathlib import Path

from map_assemble import assembled

USAGE = "usage: map_nodes.py SWEEP_DIR [SWEEP_DIR ...]"


def nodes(row: dict, search: str) -> str:
    """The library-unguided (`unguided_`) or blind (`blind_`) search's nodes, x before them
    where it failed (the guided column is the cell's own `success` and nodes)."""
    count = row[f"{search}nodes_expanded"]
    return f"{count}" if row[f"{search}success"] else f"x{count}"


def main(sweep_dirs: list[Path]) -> None:
    cells = assembled(sweep_dirs)
    print("| cell | robust | search | guided | library-unguided | blind | blind/guided |")
    print("|---|---|---|---|---|---|---|")
    ratios = []
    for (height, slope), row in sorted(cells.items()):
        stood = bool(row["success"])
        robust = f"{row['robust_success_rate']:.3f}" if stood else "none"
        guided = row["guided_nodes_expanded"] if stood else f"x{row['guided_nodes_expanded']}"
        ratio = "-"
        if stood and row["blind_success"]:
            ratios.append(row["blind_nodes_expanded"] / row["guided_nodes_expanded"])
            ratio = f"{ratios[-1]:.2f}"
        print(f"| {height:g} mm {slope:+g} | {robust} | {row['search_run'] if stood else '-'} "
              f"| {guided} | {nodes(row, 'unguided_')} | {nodes(row, 'blind_')} | {ratio} |")
    print(f"blind/guided >= 10 in {sum(r >= 10 for r in ratios)} of the {len(ratios)} cells "
          "where both stood up")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(USAGE)
    main([Path(p) for p in sys.argv[1:]])
