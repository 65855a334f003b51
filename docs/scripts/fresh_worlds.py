"""Runs of a locomote dataset replayed in FRESH worlds: perturbations on the evaluation set's
axes at values that neither the acceptance nor the evaluation set uses (and seeds neither
uses), so nothing was ever tuned, chosen or judged on them. A page set picked after looking at
evaluation results (docs/paper2.md says where) has its only clean held-out test here. Replays
run as `python -m locomo.replay` does (the stage's simulation and measurements); prints one
markdown row per run and world, `--json FILE` writes every summary. Quoted in docs/paper2.md.

    python docs/scripts/fresh_worlds.py LOCOMOTE_ID [--run mode_forward_crawl ...]
        [--workers 2] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

from locomo.lake import Lake
from locomo.replay import ReplayContext, ReplayWorld, locomote_replays, suite_of, world_of
from locomo.sim.perturb import Perturbation, perturbed

# Each beyond or between the suite's values on its axis; checked disjoint at start.
FRESH = {
    "friction_70pct": Perturbation(friction_scale=0.7),
    "friction_130pct": Perturbation(friction_scale=1.3),
    "solver_iterations_300pct": Perturbation(solver_iterations_scale=3.0),
    "time_step_40pct": Perturbation(time_step_scale=0.4),
    "start_noise_07deg_seed201": Perturbation(init_noise_deg=0.7, seed=201),
    "start_noise_07deg_seed202": Perturbation(init_noise_deg=0.7, seed=202),
    "mass_108pct": Perturbation(mass_scale=1.08),
    "torque_85pct": Perturbation(torque_scale=0.85),
}
CRAWL_RUNS = ("mode_forward_crawl", "mode_backward_crawl")


def check_fresh(config: dict[str, Any]) -> None:
    """Every fresh value (and seed) is one the dataset's suite never uses."""
    suite = suite_of(config)
    used = {change for p in [*suite.acceptance.values(), *suite.evaluation.values()]
            for change in p.changes().items()}
    for name, p in FRESH.items():
        clash = set(p.changes().items()) & used
        if clash:
            raise SystemExit(f"fresh world {name} reuses {sorted(clash)} of the suite")


def replay_in(dataset_id: str, run: str, world_name: str) -> dict[str, Any]:
    dataset = Lake().open(dataset_id)
    nominal = world_of(dataset.config, [])
    world = ReplayWorld(*perturbed(nominal.robot, nominal.env, nominal.seed, FRESH[world_name]))
    context = ReplayContext(dataset.id, dataset.stage, world_name, (), world.describe())
    (r,) = locomote_replays(dataset, run, world, context)
    return {"run": run, "world": world_name, "success": r.success, "reason": r.reason,
            **(r.summary or {})}


def row(result: dict[str, Any]) -> str:
    bl = result.get("steady_bl_per_cycle")
    crawl = result.get("is_crawl")
    return (f"| {result['run']} | {result['world']} | {'yes' if result['success'] else 'NO'} | "
            f"{'' if bl is None else f'{bl:.3f}'} | "
            f"{100 * result.get('airborne_tick_fraction', float('nan')):.1f} | "
            f"{result.get('peak_contact_force_bw', float('nan')):.1f} | "
            f"{'' if crawl is None else ('yes' if crawl else 'NO')} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dataset_id")
    parser.add_argument("--run", action="append", help=f"default: {', '.join(CRAWL_RUNS)}")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    check_fresh(Lake().open(args.dataset_id).config)
    jobs = [(args.dataset_id, run, world) for run in (args.run or CRAWL_RUNS) for world in FRESH]
    print("| run | world | held and stood | steady BL/cycle | airborne % | peak BW | crawl |")
    print("|---|---|---|---|---|---|---|")
    with ProcessPoolExecutor(args.workers) as pool:
        results = list(pool.map(replay_in, *zip(*jobs, strict=True)))
    for result in results:
        print(row(result))
    if args.json:
        args.json.write_text(json.dumps(results, indent=1, default=str) + "\n")


if __name__ == "__main__":
    main()
