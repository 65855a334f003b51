"""Benchmark paper 1 end to end: cold and warm wall time of `+experiment=paper1`, the share of
the search and evaluation compute spent on robustness (robust-acceptance and held-out replays),
and per environment the guided search's nodes beside the blind and library-unguided baselines.

    python benchmarks/paper1.py [--quick]

Cold = a fresh lake (everything simulated); warm = the same command again (every dataset
reused). Targets on 2 cores (issue 14's interim ones): cold <= 300 s, warm <= 10 s; blind >= 10x
the guided nodes wherever guided succeeds. `--quick` runs a 96-motion library with a 150-node
budget.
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
        {"figure": f"paper1 cold wall time{mode}", "value": round(cold_s, 1),
         "target": "<= 300 s", "met": cold_s <= 300, "note": ""},
        {"figure": f"paper1 warm wall time{mode}", "value": round(warm_s, 1), "target": "<= 10 s",
         "met": warm_s <= 10, "note": "every dataset reused"},
        robustness_share(metrics, mode),
    ]
    rows += [node_row(name, env, mode) for name, env in metrics["environments"].items()]
    return rows


def robustness_share(metrics: dict[str, Any], mode: str) -> dict[str, Any]:
    """Replays for robust acceptance and held-out evaluation against all search compute
    (summed over the search runs, whichever worker ran them) plus the evaluation replays."""
    envs = metrics["environments"].values()
    robust = sum(e["acceptance_s"] + (e["robust_replay_s"] or 0.0) for e in envs)
    total = sum(e["search_total_s"] + (e["robust_replay_s"] or 0.0) for e in envs)
    return {"figure": f"paper1 share of search + evaluate compute on robustness{mode}",
            "value": round(robust / total, 3) if total else None, "target": "reported",
            "met": True, "note": f"{robust:.0f} s of {total:.0f} s"}


def node_row(name: str, env: dict[str, Any], mode: str) -> dict[str, Any]:
    guided, blind = env["guided_nodes_expanded"], env["blind_nodes_expanded"]
    exhausted = env.get("blind_space_exhausted", False)
    ratio = blind / guided if env["success"] and guided and not exhausted else None
    bound = ">=" if env["success"] and not env["blind_success"] and not exhausted else ""
    blind_outcome = "ok" if env["blind_success"] else \
        "none within its tries/children limits: inconclusive" if exhausted \
        else "failed within its budget"
    return {
        "figure": f"{name}: blind / guided nodes{mode}",
        "value": None if ratio is None else round(ratio, 1), "target": ">= 10x where guided ok",
        # A capped blind search that exhausted its space bounds nothing: not met, not failed.
        "met": env["success"] and ratio is not None and ratio >= 10,
        "note": f"{bound}guided {guided} ({'ok' if env['success'] else 'failed'}), blind {blind} "
                f"({blind_outcome}), library-unguided {env['unguided_nodes_expanded']} "
                f"({'ok' if env['unguided_success'] else 'failed'})"}


def main(argv: list[str] | None = None) -> int:
    return table.main(run, __doc__, argv, "a 96-motion library, 150-node budget")


if __name__ == "__main__":
    sys.exit(main())
