"""Generation against the raw-physics floor, without a whole paper-1 run: the generate stage
alone, cold, against the floor its own episodes measured.

    python benchmarks/generate.py [--quick]

The floor (docs/benchmarks.md, "The physics floor"): raw `stepSimulation` on exactly the states
the stage's episodes visit, with the same model and collision pairs: every physics step of the
stage's training motions, over the thread CPU time of those `stepSimulation` calls, as the
workers measured them while they ran (`World.physics_cpu_s`; metrics.json's
`stages.generate.physics`). paper1.py's generation figure is the same, for its cold run's stage.

- The stage / floor per core: its physics steps per busy core (steps over wall time x the
  workers) over the floor, i.e. the share of the cores' wall time spent in `stepSimulation`.
  Wall time: on a loaded machine this figure is low for want of free cores, not of the code.
- The workers' CPU share: `stepSimulation`'s share of the thread CPU time of the stage's jobs
  (episode, ticks rows, MCAP) in the workers. CPU time: other processes slow both alike, so it
  holds on a loaded machine; it bounds the stage's figure from above (what the pool, the main
  process and the lake add comes on top).
Rounds repeat 3 times (once with --quick) and each figure is the median, with the load
average beside it. Quick: 48 motions; full: the library's 477. The >= 0.8 target of issue 17 is
judged on paper1.py's figure (one figure per target); this one is the same measure, reported.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run as a script too
from benchmarks import table  # noqa: E402


def stage_floor(metrics: dict[str, Any]) -> dict[str, float]:
    """A run's generate stage against the floor its episodes measured (its metrics.json):
    share (steps per busy core over the floor), per_core and floor (steps/s), cpu_share
    (stepSimulation over the jobs' CPU time), steps, workers and wall_s."""
    stage = metrics["stages"]["generate"]
    physics = stage.get("physics")
    if not physics or not physics["step_cpu_s"]:
        raise ValueError("metrics.json: stages.generate has no physics timing (was the "
                         "generate dataset reused? the floor needs a cold stage)")
    steps, workers, wall_s = physics["steps"], physics["workers"], stage["wall_s"]
    floor = steps / physics["step_cpu_s"]
    per_core = steps / (wall_s * workers)
    return {"share": per_core / floor, "per_core": per_core, "floor": floor,
            "cpu_share": physics["step_cpu_s"] / physics["jobs_cpu_s"], "steps": steps,
            "workers": workers, "wall_s": wall_s}


def stage_run(n_motions: int) -> dict[str, float]:
    """The generate stage alone, cold, in a fresh lake: stage_floor of its run."""
    from benchmarks.paper1 import run_once

    with tempfile.TemporaryDirectory() as tmp:
        _, metrics = run_once(Path(tmp) / "lake", Path(tmp) / "run", [
            "pipeline=[generate]", "report=none", "viz.rerun=false",
            f"motion.n_motions={n_motions}"])
    return stage_floor(metrics)


def run(quick: bool) -> list[dict[str, Any]]:
    n_motions, rounds = (48, 1) if quick else (477, 3)
    done, loads = [], []
    for _ in range(rounds):
        done.append(stage_run(n_motions))
        loads.append(table.load_average())

    def med(key: str) -> float:
        return table.median([r[key] for r in done])

    mode = " (quick)" if quick else ""
    load = f"load average {', '.join(map(str, loads))}"
    return [
        {"figure": f"generate stage ({n_motions} motions) / raw-physics floor per core{mode}",
         "value": round(med("share"), 3), "target": "reported (>= 0.8 judged in paper1)",
         "met": True,
         "note": f"{med('per_core'):,.0f} steps/s per busy core ({done[0]['steps']:,} steps, "
                 f"stage wall {med('wall_s'):.1f} s x {done[0]['workers']} workers) vs floor "
                 f"{med('floor'):,.0f} steps/s (the stage's own stepSimulation CPU time); cold; "
                 f"median of {rounds}; {load}"},
        {"figure": f"generate stage: stepSimulation share of the workers' CPU time{mode}",
         "value": round(med("cpu_share"), 3), "target": "reported", "met": True,
         "note": f"thread CPU time of the {n_motions} motions' jobs in the workers (upper "
                 f"bound of the figure above; holds under load); median of {rounds}; {load}"},
    ]


def main(argv: list[str] | None = None) -> int:
    return table.main(run, __doc__, argv, "48 motions, once")


if __name__ == "__main__":
    sys.exit(main())
