"""Generation against the raw-physics floor, without a whole paper-1 run: the generate stage
alone, cold, and the same training motions in one process, each against the floor (the
motions' own `stepSimulation` calls timed alone, as benchmarks/paper1.py defines it).

    python benchmarks/generate.py [--quick]

- In one process: the library's first motions played as generate plays them; the share of
  their thread CPU time spent in `stepSimulation`. CPU time, not wall time: other processes
  slow both alike, so the share holds on a loaded machine; it bounds the stage's figure from
  above (what the workers, the pool and the lake add comes on top).
- The stage: `+experiment=paper1 pipeline=[generate]` in a fresh lake, with the default
  workers; its steps/s per busy core (ticks x physics steps per tick over its wall time x the
  workers) over the floor measured in this process right after it (paper1.physics_floor).
  Wall time: on a loaded machine this figure is low for want of free cores, not of the code.
Rounds repeat 3 times (once with --quick) and each figure is the median, with the load
average beside it. Quick: 48 motions; full: the library's 477. Target on 2 idle cores (issue
17): the stage >= 0.8 of the floor.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run as a script too
from benchmarks import table  # noqa: E402

FLOOR_SHARE = 0.8
IN_PROCESS_MOTIONS = 12  # as paper1.FLOOR_EPISODES


def in_process_share(n_motions: int) -> float:
    """Thread CPU time in stepSimulation over the episodes' thread CPU time, one process (the
    episodes as tick_ab times them)."""
    from benchmarks.tick_ab import episode_cost

    cost = episode_cost(n_motions)
    return cost["step_s"] / cost["cpu_s"]


def stage_share(n_motions: int) -> tuple[float, float, float]:
    """The generate stage alone, cold: (per busy core / floor, stage wall s, floor steps/s)."""
    from benchmarks.paper1 import FLOOR_EPISODES, generation_rate, physics_floor, run_once

    with tempfile.TemporaryDirectory() as tmp:
        lake = Path(tmp) / "lake"
        _, metrics = run_once(lake, Path(tmp) / "run", [
            "pipeline=[generate]", "report=none", "viz.rerun=false",
            f"motion.n_motions={n_motions}"])
        per_core, _, _ = generation_rate(lake, metrics)
    floor = physics_floor(FLOOR_EPISODES)
    return per_core / floor, metrics["stages"]["generate"]["wall_s"], floor


def run(quick: bool) -> list[dict[str, Any]]:
    n_motions, rounds = (48, 1) if quick else (477, 3)
    in_process, stage, walls, floors, loads = [], [], [], [], []
    for _ in range(rounds):
        in_process.append(in_process_share(IN_PROCESS_MOTIONS))
        share, wall, floor = stage_share(n_motions)
        stage.append(share)
        walls.append(wall)
        floors.append(floor)
        loads.append(table.load_average())
    mode = " (quick)" if quick else ""
    load = f"load average {', '.join(map(str, loads))}"
    return [
        {"figure": f"generation in one process / raw-physics floor, CPU time{mode}",
         "value": round(table.median(in_process), 3), "target": "reported", "met": True,
         "note": f"{IN_PROCESS_MOTIONS} training motions; stepSimulation's share of their "
                 f"thread CPU time; median of {rounds}; {load}"},
        {"figure": f"generate stage ({n_motions} motions) / raw-physics floor per core{mode}",
         "value": round(table.median(stage), 3), "target": f">= {FLOOR_SHARE}",
         "met": table.median(stage) >= FLOOR_SHARE,
         "note": f"stage wall {table.median(walls):.1f} s, floor "
                 f"{table.median(floors):,.0f} steps/s; cold, default workers; median of "
                 f"{rounds}; {load}"},
    ]


def main(argv: list[str] | None = None) -> int:
    return table.main(run, __doc__, argv, "48 motions, once")


if __name__ == "__main__":
    sys.exit(main())
