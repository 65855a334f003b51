"""Judge a tuned page held out: its whole mode run (the configured cycles and the way back to
standing), nominally and in every world of the perturbation suite's evaluation set, exactly as
the locomote stage runs them (locomo.motions.runs.simulate_run).

    python -m locomo.tuning.heldout conf/tuning/forward_crawl.yaml [--page FILE] [--workers N]
        [--json]

`--page` is a page as `python -m locomo.tuning.pages --out` writes it (`name: {steps: ...}`);
without it the library's page is judged. Prints one row per world: steady displacement
(cycles 2..N), airborne ticks, peak floor force, hand touchdowns, how hands and feet alternate,
whether the mode held and the robot stood, and whether it is a crawl by issue 15's contract.
"""

from __future__ import annotations

import argparse
import copy
import json
from dataclasses import replace
from pathlib import Path
from typing import Any

import yaml
from omegaconf import OmegaConf

from locomo.motions.runner import Trace
from locomo.motions.runs import RunTask, robust_tasks, simulate_run
from locomo.parallel import parallel_map
from locomo.sim.perturb import PerturbationSuite
from locomo.sim.world import World
from locomo.tuning.pages import NOMINAL, composed, load_tuning, run_of, run_refs

ROW_KEYS = ("steady_bl_per_cycle", "airborne_tick_fraction", "peak_contact_force_bw",
            "hand_touchdowns_per_hand_per_cycle", "hand_and_foot_down_fraction",
            "limbs_stepping_cycle_fraction", "foot_slip_fraction", "lateral_m", "fell",
            "ended_standing", "time_to_stand_s", "held_and_stood", "is_crawl")


def with_page(pages: dict[str, Any], page_file: str | Path) -> dict[str, Any]:
    """The page-library mapping with the page(s) of `page_file` in place of the library's."""
    raw = yaml.safe_load(Path(page_file).read_text())
    if not isinstance(raw, dict) or not raw:
        raise ValueError(f"{page_file}: expected a mapping of page name to page")
    out = copy.deepcopy(pages)
    for name, page in raw.items():
        if name not in out["pages"]:
            raise ValueError(f"{page_file}: page '{name}' is not in the library")
        out["pages"][name] = page
    return out


def heldout_tasks(tuning_path: str | Path, page_file: str | Path | None) -> list[RunTask]:
    """The mode's run nominally and in each evaluation world (never tuned on)."""
    tuning = load_tuning(tuning_path)
    cfg = composed(tuple(tuning.overrides))
    motion = OmegaConf.to_object(cfg.motion)
    if page_file is not None:
        motion = replace(motion, pages=with_page(motion.pages, page_file))
    run_of(tuning, motion)  # the run exists
    group, _, name = run_refs(tuning)[0].partition(".")
    kind = {"modes": "mode", "basics": "basic"}[group]
    robot, env = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env)
    suite: PerturbationSuite = OmegaConf.to_object(cfg.perturbations)
    # The evaluation worlds Table I's robust columns use (motion.robust_perturbations).
    robust = robust_tasks(robot, env, motion, cfg.seed, suite.evaluation)
    return [RunTask(kind, name, robot, env, motion, cfg.seed),
            *(task for task in robust if (task.kind, task.name) == (kind, name))]


def judge(task: RunTask) -> dict[str, Any]:
    """One run's figures (worker process)."""
    with World(task.robot, task.env, seed=task.seed) as world:
        summary = simulate_run(task, world, Trace(task.robot.joint_names))
    return {"world": task.perturbation or NOMINAL,
            **{key: summary[key] for key in ROW_KEYS if key in summary}}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m locomo.tuning.heldout",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("config", help="tuning config, e.g. conf/tuning/forward_crawl.yaml")
    parser.add_argument("--page", help="the tuned page (python -m locomo.tuning.pages --out)")
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--json", action="store_true", help="one JSON object per world")
    args = parser.parse_args(argv)
    rows = parallel_map(judge, heldout_tasks(args.config, args.page), args.workers,
                        desc="held out", progress=False)
    if args.json:
        print(json.dumps(rows, indent=1))
        return
    print("| world | steady BL/cycle | airborne % | peak BW | hand touchdowns/hand/cycle "
          "| hand+foot down % | limbs stepping | held and stood | crawl |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['world']} | {r['steady_bl_per_cycle']:.3f} "
              f"| {100 * r['airborne_tick_fraction']:.1f} | {r['peak_contact_force_bw']:.1f} "
              f"| {r['hand_touchdowns_per_hand_per_cycle']:.2f} "
              f"| {100 * r['hand_and_foot_down_fraction']:.1f} "
              f"| {r['limbs_stepping_cycle_fraction']:.2f} "
              f"| {'yes' if r['held_and_stood'] else 'no'} | {'yes' if r['is_crawl'] else 'no'} |")


if __name__ == "__main__":
    main()
