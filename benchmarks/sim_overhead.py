"""Simulation overhead of locomo and the raw-physics floor.

    python benchmarks/sim_overhead.py [--quick]

1. Physics steps per second through `World` (servo commands and stability values every control
   tick) beside the floor: raw `pybullet.stepSimulation()` on the same states, i.e. a second
   world of the same URDF, floor, posture and time step that replays the same servo commands
   (one `setJointMotorControlArray` per tick, untimed) and times its `stepSimulation` calls
   alone (docs/benchmarks.md, "The physics floor"). Both worlds end in the same joint angles
   bit for bit, or the benchmark fails. Target: locomo >= 0.8 of raw stepping. The locomo
   side is the per-tick path (set_joint_targets, then World.step: what play runs, i.e. the
   searches' segments, the acceptance replays and evaluation's episode), not generation's:
   episodes.play_deferred steps every training motion in chunks (World.advance, each chunk's
   values after its stepping: DEFERRED_CHUNK_TICKS up to 2.0 s, STOP_CHUNK_TICKS after),
   which the generate benchmark's floor figures measure (benchmarks/tick_ab.py compares two
   checkouts on it).
2. The floor: raw steps/s of each robot seated on the training chair (where every stand-up
   starts) and standing, with every collision pair (what locomo simulates) and with only the
   pairs that can touch in its experiments (feet, hands, head, pelvis and thighs against the
   floor and the chair; self-collision is off in both, as in locomo). The ratio is what such a
   filter could save; locomo does not filter (see docs/benchmarks.md).

Loops run in alternating short rounds in one process, timed in thread CPU time (other
processes on the machine slow neither side's clock). Part 1 compares each side's median round
(locomo and its replay step the same states); part 2 reports each side's best round (the
floor: other processes only ever slow a round, never speed it up).
"""

from __future__ import annotations

import math
import os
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
ROBOTS = ("hoap1", "darwin_op")
# Where each posture is measured: seated on the training chair, standing on the flat floor.
POSTURE_ENVS = {"seated": "chair", "standing": "flat"}


def rates(robot: str, ticks_per_round: int, rounds: int) -> dict[str, float]:
    """Median-round physics steps/s (thread CPU time): `locomo` (through World), `raw` (the
    raw replay of its commands, stepSimulation alone) and `in_loop` (locomo's own
    stepSimulation calls, World.physics_cpu_s: the same states, stepped between locomo's
    Python); and `substeps` per control tick."""
    from locomo.robots import get_robot
    from locomo.sim import World, load_env_config

    spec = get_robot(robot).spec
    env = load_env_config("flat")
    with World(spec, env) as world, World(spec, env) as raw:
        world.reset("standing")
        stand = world.joint_positions()
        arms = [i for i, n in enumerate(spec.joint_names) if "shoulder_pitch" in n]
        out: dict[str, list[float]] = {"locomo": [], "raw": [], "in_loop": []}
        for _ in range(rounds):
            world.reset("standing")
            raw.reset("standing")
            steps, cpu_s = world.physics_steps, world.physics_cpu_s
            rate, commands = _locomo_round(world, stand, arms, ticks_per_round)
            out["locomo"].append(rate)
            out["in_loop"].append((world.physics_steps - steps) / (world.physics_cpu_s - cpu_s))
            out["raw"].append(len(commands) * raw.substeps / raw_replay(raw, commands))
            if not np.array_equal(world.joint_positions(), raw.joint_positions()):
                raise RuntimeError(f"{robot}: the raw replay left the locomo world's states")
        return {**{k: table.median(v) for k, v in out.items()}, "substeps": world.substeps}


def touching_links(spec: Any) -> set[str]:
    """Links that can touch the floor or the chair in locomo's experiments: feet, hands,
    head, pelvis (the trunk) and thighs."""
    parts = {f.link for f in spec.feet} | {h.link for h in spec.hands} | {spec.trunk_link}
    return parts | {link.name for link in spec.links
                    if link.name == "head" or link.name.endswith("thigh")}


def filter_to_touching(world: Any) -> int:
    """Switch off every robot-scene collision pair but touching_links'; the pairs switched off."""
    keep = touching_links(world.robot)
    scene = [b for b in (world.scene.floor_id, world.scene.chair_id) if b is not None]
    off = 0
    for name, link in world._link_ids.items():
        if name in keep:
            continue
        for body in scene:
            p.setCollisionFilterPair(world.body, body, link, -1, 0,
                                     physicsClientId=world.client_id)
            off += 1
    return off


def raw_floor(robot: str, posture: str, steps_per_round: int, rounds: int
              ) -> tuple[float, float, int]:
    """Best-round raw steps/s in the posture with all pairs and with touching pairs only
    (alternating rounds, each from the settled posture), and the pairs switched off."""
    from locomo.robots import get_robot
    from locomo.sim import World, load_env_config

    spec = get_robot(robot).spec
    env = load_env_config(POSTURE_ENVS[posture])
    with World(spec, env) as everything, World(spec, env) as touching:
        off = filter_to_touching(touching)
        all_rates, touching_rates = [], []
        for _ in range(rounds):
            for world, out in ((everything, all_rates), (touching, touching_rates)):
                world.reset(posture)
                out.append(_raw_round(world.client_id, steps_per_round))
        return max(all_rates), max(touching_rates), off


def _locomo_round(world: Any, stand: np.ndarray, arms: list[int], ticks: int
                  ) -> tuple[float, list[list[float]]]:
    """Steps/s of `ticks` control ticks through World's per-tick path (set_joint_targets and
    step, as play runs them; not play_deferred's), and the servo targets it sent."""
    commands = []
    start = time.thread_time()
    for _ in range(ticks):
        q = stand.copy()
        q[arms] += math.radians(SWAY_DEG) * math.sin(2 * math.pi * world.t_s / SWAY_PERIOD_S)
        world.set_joint_targets(q)
        world.step()
        commands.append(world.servos.targets)
    rate = ticks * world.substeps / (time.thread_time() - start)
    return rate, [c.tolist() for c in commands]


def raw_replay(world: Any, commands: list[list[float]]) -> float:
    """Thread CPU seconds of stepSimulation alone while `world` replays the servo targets (as
    ServoBank.command sends them: clipped, the spec's gains), one control tick each: between
    two ticks only the one untimed motor command runs, none of locomo's Python. The raw side
    of this benchmark and of the generation floor (benchmarks.generate.replay_floor)."""
    servos, client, spent_s = world.servos, world.client_id, 0.0
    for targets in commands:
        p.setJointMotorControlArray(
            world.body, servos._ids, p.POSITION_CONTROL, targetPositions=targets,
            forces=servos.max_torque, positionGains=servos._kp, velocityGains=servos._kd,
            physicsClientId=client)
        start = time.thread_time()
        for _ in range(world.substeps):
            p.stepSimulation(physicsClientId=client)
        spent_s += time.thread_time() - start
    return spent_s


def _raw_round(client: int, steps: int) -> float:
    start = time.thread_time()
    for _ in range(steps):
        p.stepSimulation(physicsClientId=client)
    return steps / (time.thread_time() - start)


def run(quick: bool = False) -> list[dict[str, Any]]:
    """The figures as {figure, value, target, met, note}."""
    ticks, rounds = (100, 5) if quick else (100, 21)
    figures = []
    for robot in ROBOTS:
        rate = rates(robot, ticks, rounds)
        locomo, raw = rate["locomo"], rate["raw"]
        ratio = locomo / raw
        figures.append({
            "figure": f"locomo / raw pybullet physics steps per second: {robot}",
            "value": ratio, "target": f">= {TARGET_RATIO}", "met": ratio >= TARGET_RATIO,
            "note": f"{locomo:,.0f} vs {raw:,.0f} steps/s (raw: the same commands replayed, "
                    f"stepSimulation alone; locomo's own stepSimulation "
                    f"{rate['in_loop']:,.0f}; the per-tick path, World.step, not generation's "
                    f"deferred ticks); {rate['substeps']} physics steps per control tick; "
                    f"standing, arms swinging; thread CPU time, median of {rounds} rounds x "
                    f"{ticks} ticks; load average {os.getloadavg()[0]:.1f}",
        })
    for robot in ROBOTS:
        for posture in POSTURE_ENVS:
            figures += floor_rows(robot, posture, 2 * ticks, rounds)
    return figures


def floor_rows(robot: str, posture: str, steps: int, rounds: int) -> list[dict[str, Any]]:
    everything, touching, off = raw_floor(robot, posture, steps, rounds)
    where = f"{robot} {posture} ({POSTURE_ENVS[posture]} env)"
    load = f"load average {os.getloadavg()[0]:.1f}"
    note = f"best of {rounds} rounds x {steps} steps, thread CPU time; {load}"
    return [
        {"figure": f"raw steps/s, all collision pairs: {where}", "value": round(everything),
         "target": "reported", "met": True, "note": note},
        {"figure": f"raw steps/s, touching pairs only: {where}", "value": round(touching),
         "target": "reported", "met": True,
         "note": f"{off} robot-scene pairs off; {touching / everything:.3f}x all pairs; "
                 f"best of {rounds} rounds x {steps} steps, alternating with all pairs; "
                 f"{load}"},
    ]


def main(argv: list[str] | None = None) -> int:
    return table.main(run, __doc__, argv, "fewer rounds (a few seconds)")


if __name__ == "__main__":
    sys.exit(main())
