"""The search stage's CPU cost in two checkouts of locomo, side by side: one paper-1
environment's searches (all guideposts, the ablation subsets, the library-unguided baseline,
then the blind one with its budget), run one after another in one process as a pool worker runs
them, with a digest of every result (success, nodes, depth, keyframes bit for bit, tracked,
skipped, budget end), so a speed-up is seen to change no result.

    python benchmarks/search_ab.py OLD_CHECKOUT NEW_CHECKOUT ENVIRONMENT [--rounds 3]
        [--lake DIR]    # the lake holding paper 1's generate/learn datasets (default: NEW's)

Each round runs OLD and NEW (OLD first in odd rounds, NEW first in even ones), each in a fresh
process importing its own `locomo` (checked: benchmarks/ab.py), and reports the process CPU
seconds (user + sys: the searches' segments and acceptance replays and the rest) of the
searches alone (the datasets are read before the clock starts), and NEW/OLD. On a loaded
machine other processes slow both sides alike but add noise: compare several rounds (median,
mean and range printed), with the load average beside each. Not part of `python -m
benchmarks`: it measures code changes, not the code.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import sys
from pathlib import Path
from typing import Any


def searches_cost(environment: str, lake_root: str) -> dict[str, Any]:
    """In this process (its `locomo`): the environment's searches as the stage runs them, the
    blind one last; process CPU seconds and a digest of the results."""
    from dataclasses import replace

    import numpy as np

    from locomo.config import compose_config
    from locomo.lake import Lake
    from locomo.pipeline import config_for_environment, environments
    from locomo.stages import search as stage

    cfg = compose_config(["+experiment=paper1", f"lake.root={lake_root}"])
    scoped = config_for_environment(cfg, environments(cfg)[environment])
    lake = Lake(lake_root)
    inputs = {name: _only(lake, name) for name in ("generate", "learn")}
    tasks = stage.tasks_for(scoped, inputs)
    started = os.times()
    results = {task.label: stage.run_search(task) for task in tasks}
    order = stage.fallback_order(tasks[0].settings)
    pick = stage.chosen(results, order)
    budget = stage.blind_budget(tasks[0].settings,
                                stage.guided_nodes(results, order, pick), results[pick].success)
    results[stage.BLIND] = stage.run_search(replace(
        tasks[0], label=stage.BLIND, settings=replace(tasks[0].settings, node_budget=budget),
        hints=None))
    ended = os.times()
    digest = hashlib.sha256()
    for label, r in results.items():
        digest.update(repr((label, r.success, r.nodes_expanded, r.depth, r.tracked, r.skipped,
                            r.budget_exhausted)).encode())
        for t, q in r.keyframes:
            digest.update(np.float64(t).tobytes() + np.asarray(q, dtype=np.float64).tobytes())
    return {"cpu_s": (ended.user - started.user) + (ended.system - started.system),
            "nodes": {k: r.nodes_expanded for k, r in results.items()},
            "remembered": {k: r.cost.get("segments_remembered", 0) for k, r in results.items()},
            "digest": digest.hexdigest()[:16]}


def _only(lake: Any, stage_name: str) -> Any:
    """The lake's one dataset of the stage (paper 1's training datasets, pre-built)."""
    found = lake.find(stage_name)
    if len(found) != 1:
        raise SystemExit(f"--lake: {lake.root} holds {len(found)} {stage_name} datasets, "
                         "expected paper 1's one")
    return found[0]


def main(argv: list[str] | None = None) -> int:
    from benchmarks.ab import rounds, run_in_checkout, summary  # (not in an old checkout)

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old", type=Path)
    parser.add_argument("new", type=Path)
    parser.add_argument("environment")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--lake", default=None)
    args = parser.parse_args(argv)
    lake_root = args.lake or str(args.new.resolve() / "data" / "lake")
    here = Path(__file__)
    ratios, same = rounds(
        args.old, args.new, args.rounds,
        lambda checkout: run_in_checkout(checkout, here, "searches_cost", args.environment,
                                         lake_root),
        lambda side: side["cpu_s"],
        lambda old, new: (f"old {old['cpu_s']:.1f} CPU s, new {new['cpu_s']:.1f} CPU s, nodes "
                          f"{new['nodes']}, segments the memo answered (new) "
                          f"{new['remembered']}"))
    print(f"{args.environment}: {summary(ratios)}; results "
          f"{'identical' if same else 'DIFFER'}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
