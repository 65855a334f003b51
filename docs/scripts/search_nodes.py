"""Per environment of a run (its metrics.json naming the search datasets, opened from the lake):
each search run's label, success and nodes, and the most nodes any successful guided or
library-unguided search took within `FIRST_PASS_NODES` (node_budget - int(S x node_budget), the
first pass of search.late_rise_share=S; S = 0.5 and node_budget 400 give 200). Quoted in
docs/paper1.md ("Hold flexed, rise late", bound (b)).

    python docs/scripts/search_nodes.py RUN_DIR LAKE_ROOT [FIRST_PASS_NODES]
    python docs/scripts/search_nodes.py runs/2026-12-18/order_paper1_h50 data/lake 200
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from locomo.lake import Lake

USAGE = "usage: search_nodes.py RUN_DIR LAKE_ROOT [FIRST_PASS_NODES]"


def main(run_dir: Path, lake_root: Path, first_pass_nodes: int) -> None:
    stages = json.loads((run_dir / "metrics.json").read_text())["stages"]
    lake = Lake(lake_root)
    most = []
    for key, stage in sorted(stages.items()):
        if not key.startswith("search["):
            continue
        rows = lake.open(stage["dataset_id"]).table("searches").to_dicts()
        print(key, " ".join(f"{r['label']}:{'' if r['success'] else 'x'}{r['nodes_expanded']}"
                            for r in rows))
        most += [(r["nodes_expanded"], key, r["label"]) for r in rows
                 if r["success"] and r["label"] != "blind"
                 and r["nodes_expanded"] <= first_pass_nodes]
    low, high = min(most), max(most)
    print(f"successes within {first_pass_nodes} nodes (guided, library-unguided): "
          f"{low[0]} ({low[1]} {low[2]}) to {high[0]} ({high[1]} {high[2]})")


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        raise SystemExit(USAGE)
    main(Path(sys.argv[1]), Path(sys.argv[2]), int(sys.argv[3]) if len(sys.argv) == 4 else 200)
