"""How much of a crawl's floor-force peak the lake's ticks see. A tick stores the floor's
normal force at the last physics step of its control tick (8 steps at the 1 ms step); an
impact that lasts one physics step is seen on a tick only when it falls on that step. This
probe plays the crawl's whole run (locomo.motions.runs.simulate_run, as the stage) nominally
and in the worlds named, and also takes the floor force after every physics step
(locomo.tuning.substeps.StepPeakWorld, the tuning objective's force_every_step). Prints,
per world, the stored ticks' peak (what issue 15's contract judges), the peak over every
physics step of the cycles, and how many cycle ticks exceed 6 BW either way. Quoted in
docs/paper2.md.

    python docs/scripts/crawl_substep_peaks.py conf/tuning/forward_crawl.yaml [WORLD ...]

WORLD: names of the perturbation suite's evaluation set (the worlds heldout judges in).
"""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from locomo.motions.mode_metrics import CRAWL_MAX_FORCE_BW
from locomo.motions.runner import Trace
from locomo.motions.runs import RunTask, simulate_run, weight_n
from locomo.tuning.heldout import heldout_tasks
from locomo.tuning.substeps import StepPeakWorld


def peaks(task: RunTask) -> dict[str, Any]:
    """The stored and the every-step floor-force peaks of one run's cycles (BW)."""
    with StepPeakWorld(task.robot, task.env, seed=task.seed) as world:
        trace = Trace(task.robot.joint_names)
        summary = simulate_run(task, world, trace)
        every_step = np.asarray(world.step_peak_n)
    w = weight_n(task.robot, task.env)
    cycle = np.asarray(trace.columns["cycle"])
    ticks = cycle >= 0
    stored = np.asarray(trace.columns["force_floor_n"])[ticks] / w
    # the trace holds the run's ticks only; the world stepped the same ticks (reset steps none)
    every = every_step[-len(cycle):][ticks] / w
    return {"world": task.perturbation or "nominal",
            "stored_peak_bw": float(stored.max()),
            "every_step_peak_bw": float(every.max()),
            "stored_ticks_over": int((stored > CRAWL_MAX_FORCE_BW).sum()),
            "every_step_ticks_over": int((every > CRAWL_MAX_FORCE_BW).sum()),
            "cycle_ticks": int(ticks.sum()),
            "summary_peak_bw": summary["peak_contact_force_bw"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("config", help="a crawl's tuning config")
    parser.add_argument("worlds", nargs="*", help="evaluation worlds besides nominal")
    args = parser.parse_args()
    tasks = heldout_tasks(args.config, None)
    unknown = set(args.worlds) - {t.perturbation for t in tasks}
    if unknown:
        raise SystemExit(f"crawl_substep_peaks: unknown world {sorted(unknown)[0]!r}")
    chosen = [t for t in tasks if t.perturbation is None or t.perturbation in args.worlds]
    print("| world | stored peak (BW) | every-step peak (BW) | cycle ticks over 6 BW, stored "
          "/ every step |")
    print("|---|---|---|---|")
    for task in chosen:
        r = peaks(task)
        assert abs(r["stored_peak_bw"] - r["summary_peak_bw"]) < 1e-9  # the stage's figure
        print(f"| {r['world']} | {r['stored_peak_bw']:.1f} | {r['every_step_peak_bw']:.1f} "
              f"| {r['stored_ticks_over']} / {r['every_step_ticks_over']} of {r['cycle_ticks']} |")


if __name__ == "__main__":
    main()
