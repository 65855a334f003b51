"""Simulation overhead of locomo: physics steps per second through `World` (servo commands and
stability values every control tick) beside raw `pybullet.stepSimulation()` on the same URDF,
floor, posture and time step, for each robot.

    python benchmarks/sim_overhead.py [--quick]

Target: locomo >= 0.8 of raw stepping. Both loops run in alternating short rounds in one
process and each side's best round is compared (as `timeit` takes the best repeat): rounds
slowed down by other processes on the machine drop out for both alike.
"""

from __future__ import annotations

import math
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import pybullet as p

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run as a script too
from benchmarks import table  # noqa: E402

TARGET_RATIO = 0.8
SWAY_DEG = 10.0  # the arms swing this much so every tick sends new servo targets
SWAY_PERIOD_S = 1.0


def rates(robot: str, ticks_per_round: int, rounds: int) -> tuple[float, float, int]:
    """Best-round physics steps/s through locomo and raw, and the substeps per control tick."""
    from locomo.robots import get_robot
    from locomo.sim import World, load_env_config

    spec = get_robot(robot).spec
    env = load_env_config("flat")
    with World(spec, env) as world, World(spec, env) as raw:
        world.reset("standing")
        raw.reset("standing")
        stand = world.joint_positions()
        arms = [i for i, n in enumerate(spec.joint_names) if "shoulder_pitch" in n]
        locomo_rates, raw_rates = [], []
        for _ in range(rounds):
            locomo_rates.append(_locomo_round(world, stand, arms, ticks_per_round))
            raw_rates.append(_raw_round(raw.client_id, ticks_per_round * raw.substeps))
        return max(locomo_rates), max(raw_rates), world.substeps


def _locomo_round(world: Any, stand: np.ndarray, arms: list[int], ticks: int) -> float:
    start = time.perf_counter()
    for _ in range(ticks):
        q = stand.copy()
        q[arms] += math.radians(SWAY_DEG) * math.sin(2 * math.pi * world.t_s / SWAY_PERIOD_S)
        world.set_joint_targets(q)
        world.step()
    return ticks * world.substeps / (time.perf_counter() - start)


def _raw_round(client: int, steps: int) -> float:
    start = time.perf_counter()
    for _ in range(steps):
        p.stepSimulation(physicsClientId=client)
    return steps / (time.perf_counter() - start)


def run(quick: bool = False) -> list[dict[str, Any]]:
    """The figures as {figure, value, target, met, note}."""
    ticks, rounds = (100, 5) if quick else (100, 21)
    figures = []
    for robot in ("hoap1", "darwin_op"):
        locomo, raw, substeps = rates(robot, ticks, rounds)
        ratio = locomo / raw
        figures.append({
            "figure": f"locomo / raw pybullet physics steps per second: {robot}",
            "value": ratio, "target": f">= {TARGET_RATIO}", "met": ratio >= TARGET_RATIO,
            "note": f"{locomo:,.0f} vs {raw:,.0f} steps/s; {substeps} physics steps per control "
                    f"tick; standing, arms swinging; best of {rounds} rounds x {ticks} ticks",
        })
    return figures


def main(argv: list[str] | None = None) -> int:
    return table.main(run, __doc__, argv, "fewer rounds (a few seconds)")


if __name__ == "__main__":
    sys.exit(main())
