"""Benchmark paper 1 end to end: cold and warm wall time of `+experiment=paper1`, and per
environment the nodes the guided search expanded beside the unguided baseline.

    python benchmarks/paper1.py [--quick]

Cold = a fresh lake (everything simulated); warm = the same command again (every dataset
reused). Targets on 2 cores: cold < 120 s, warm < 10 s; guided >= 10x fewer nodes than unguided
at equal or better success. `--quick` runs a 96-motion library with a 150-node budget.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run as a script too
from benchmarks import table  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
QUICK = ["motion.n_motions=96", "learner.guideposts.min_support=3", "search.node_budget=150"]


def run_once(lake: Path, run_dir: Path, extra: list[str]) -> tuple[float, dict[str, Any]]:
    command = [sys.executable, "-m", "locomo", "+experiment=paper1", f"lake.root={lake}",
               f"hydra.run.dir={run_dir}", *extra]
    started = time.perf_counter()
    subprocess.run(command, cwd=REPO, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - started
    return wall, json.loads((run_dir / "metrics.json").read_text())


def run(quick: bool) -> list[dict[str, Any]]:
    extra = QUICK if quick else []
    with tempfile.TemporaryDirectory() as tmp:
        lake = Path(tmp) / "lake"
        cold_s, metrics = run_once(lake, Path(tmp) / "cold", extra)
        warm_s, _ = run_once(lake, Path(tmp) / "warm", extra)
    mode = " (quick)" if quick else ""
    rows = [
        {"figure": f"paper1 cold wall time{mode}", "value": round(cold_s, 1), "target": "< 120 s",
         "met": cold_s < 120, "note": ""},
        {"figure": f"paper1 warm wall time{mode}", "value": round(warm_s, 1), "target": "< 10 s",
         "met": warm_s < 10, "note": "every dataset reused"},
    ]
    for name, env in metrics["environments"].items():
        guided, unguided = env["nodes_expanded"], env["unguided_nodes_expanded"]
        ratio = unguided / guided if guided else float("inf")
        as_good = env["success"] >= env["unguided_success"]
        rows.append({
            "figure": f"{name}: unguided / guided nodes{mode}", "value": round(ratio, 1),
            "target": ">= 10x at equal or better success", "met": ratio >= 10 and as_good,
            "note": f"guided {guided} ({'ok' if env['success'] else 'failed'}), unguided "
                    f"{unguided} ({'ok' if env['unguided_success'] else 'failed'})"})
    return rows


def main(argv: list[str] | None = None) -> int:
    return table.main(run, __doc__, argv, "a 96-motion library, 150-node budget")


if __name__ == "__main__":
    sys.exit(main())
