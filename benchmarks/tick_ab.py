"""Per-tick cost of two checkouts of locomo, side by side: the CPU time per control tick outside
`stepSimulation` of the library's first training motions, played as generate plays them, and
`stepSimulation`'s share of it (what benchmarks/generate.py reports as the in-process share),
with a digest of every recorded value, so a speed-up is seen to change no bit.

    python benchmarks/tick_ab.py OLD_CHECKOUT NEW_CHECKOUT [--rounds 6] [--motions 12]
    python benchmarks/tick_ab.py OLD NEW --stage 477 [--rounds 2]   # the generate stage
    python benchmarks/tick_ab.py --costs      # this checkout's per-call costs of one tick
    python benchmarks/tick_ab.py --gc [--motions 12]   # the cyclic GC's cost, paused or not

Each round runs OLD then NEW, each in a fresh process importing its own `locomo`; thread CPU
time, so other processes on a loaded machine slow both sides alike (they still add noise:
compare medians of several rounds, and the load average printed beside each). `--stage N`
instead builds paper 1's generate stage of N motions cold (`python -m locomo` in each
checkout, default workers) and compares its wall time, steps per busy core, in-loop stepping
rate and stepSimulation share of the workers' CPU (metrics.json's stages.generate), and a
digest of every value of its three tables (motions, ticks, target): both sides must store the
same. Not part of `python -m benchmarks`: it measures code changes, not the code.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import time
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any


def episode_cost(n_motions: int) -> dict[str, Any]:
    """In this process (its `locomo`): the first n training motions, timed after a warm-up
    episode; CPU s in total and in stepSimulation, ticks, and a digest of the recordings and
    outcomes."""
    import numpy as np
    import pybullet

    from benchmarks.training import training_tasks
    from locomo import episodes as ep
    from locomo.parallel import worker_pool

    tasks = training_tasks(n_motions)
    step, stepping_s = pybullet.stepSimulation, [0.0]

    def timed_step(*args: Any, **kwargs: Any) -> Any:
        started = time.thread_time()
        out = step(*args, **kwargs)
        stepping_s[0] += time.thread_time() - started
        return out

    with worker_pool(1):
        ep.run_standup(tasks[0])  # the world built and settled before timing
        pybullet.stepSimulation = timed_step
        try:
            started = time.thread_time()
            results = [ep.run_standup(task) for task in tasks]
            total_s = time.thread_time() - started
        finally:
            pybullet.stepSimulation = step
    digest = hashlib.sha256()
    for result in results:
        rec = result.recording
        arrays = [rec.t_s, rec.q_cmd, rec.q, *(rec.values[k] for k in sorted(rec.values))]
        for array in arrays:
            digest.update(str(array.dtype).encode() + np.ascontiguousarray(array).tobytes())
        digest.update(repr((result.outcome, result.stop)).encode())
    ticks = sum(len(r.recording.t_s) for r in results)
    return {"cpu_s": total_s, "step_s": stepping_s[0], "ticks": ticks,
            "digest": digest.hexdigest()[:16], "load": round(os.getloadavg()[0], 1)}


def gc_cost(n_motions: int, paused: bool) -> dict[str, Any]:
    """In this process (this checkout's `locomo`): the first n training motions, timed after a
    warm-up episode, with play_deferred's pause of the cyclic garbage collector (`paused`) or
    without it (episodes.paused_gc replaced by a no-op for the timing): thread CPU s in all and
    in the collector's runs (gc.callbacks; this thread's clock, the only one running
    episodes), and the collections per generation."""
    import contextlib
    import gc

    from benchmarks.training import training_tasks
    from locomo import episodes as ep
    from locomo.parallel import worker_pool

    tasks = training_tasks(n_motions)
    collections, gc_s, since = [0, 0, 0], [0.0], [0.0]

    def timed(phase: str, info: dict[str, int]) -> None:
        if phase == "start":
            since[0] = time.thread_time()
        else:
            gc_s[0] += time.thread_time() - since[0]
            collections[info["generation"]] += 1

    pause = ep.paused_gc
    with worker_pool(1):
        ep.run_standup(tasks[0])  # the world built and settled before timing
        if not paused:
            ep.paused_gc = contextlib.nullcontext
        gc.callbacks.append(timed)
        try:
            started = time.thread_time()
            for task in tasks:
                ep.run_standup(task)
            total_s = time.thread_time() - started
        finally:
            gc.callbacks.remove(timed)
            ep.paused_gc = pause
    return {"cpu_s": total_s, "gc_s": gc_s[0], "collections": collections,
            "load": round(os.getloadavg()[0], 1)}


def call_costs(repeats: int = 3000) -> dict[str, float]:
    """Thread CPU us per call of each piece of a generation control tick, in this process:
    HOAP-1 100 ticks into the library's first motion (seated, hands and feet on chair and
    floor), each piece repeated on that state (the meter's finite differences restored)."""
    import pybullet as p

    from benchmarks.training import training_tasks
    from locomo import episodes as ep
    from locomo.motions.standup import fallen
    from locomo.parallel import worker_pool
    from locomo.sim.measure import touching
    from locomo.sim.stability import instability

    task = training_tasks(1)[0]
    with worker_pool(1):
        ep.run_standup(task)
        world = ep.world_for(task.robot, task.env, task.seed)
        world.reset("seated")
        for _ in range(100):
            world.step()
        meter, body, cid, values = world.meter, world.body, world.client_id, world.last
        history, targets = meter.history.copy(), world.servos.targets.copy()

        def measure() -> None:
            meter.history = history.copy()
            meter.measure(values.t_s)

        reading = meter.read()
        # One state's reading: what is timed is the cost, not values
        chunk_ticks = ep.DEFERRED_CHUNK_TICKS
        chunk = [reading] * chunk_ticks

        def one_reading() -> None:
            meter.history = history.copy()
            meter.values(reading, values.t_s)

        def chunk_values() -> None:
            meter.history = history.copy()
            meter.values_of(chunk, [values.t_s] * chunk_ticks)

        # Each piece with the readings one call of it turns into values: its cost is per
        # reading (1: per call)
        pieces: dict[str, tuple[Callable[[], object], int]] = {
            "servo command (ServoBank.command)": (lambda: world.servos.command(targets), 1),
            "getLinkStates alone (all links, forward kinematics; no field kept)": (
                lambda: p.getLinkStates(body, meter._link_ids, computeForwardKinematics=1,
                                        physicsClientId=cid), 1),
            "getBasePositionAndOrientation": (lambda: p.getBasePositionAndOrientation(
                body, physicsClientId=cid), 1),
            "getBaseVelocity": (lambda: p.getBaseVelocity(body, physicsClientId=cid), 1),
            "getContactPoints": (lambda: p.getContactPoints(bodyA=body, physicsClientId=cid), 1),
            "contact values (touching + Meter._contacts, its query included)": (
                lambda: meter._contacts(touching(
                    p.getContactPoints(bodyA=body, physicsClientId=cid))), 1),
            "one reading (Meter.read: its queries and the fields it keeps)": (meter.read, 1),
            "stability values (Meter.measure, every query above but the servos)": (measure, 1),
            "values of one reading (Meter.values, the per-tick path; no query)": (one_reading, 1),
            f"values of a {chunk_ticks}-tick chunk, per reading (Meter.values_of, deferred "
            "ticks; no query)": (chunk_values, chunk_ticks),
            "getJointStates": (world._joint_states, 1),
            "measured joint angles (World.joint_positions)": (world.joint_positions, 1),
            "trunk pose record (World.trunk_pose)": (world.trunk_pose, 1),
            "instability check": (lambda: instability(values, values, world.control_dt_s), 1),
            "fall test (standup.fallen)": (lambda: fallen(values, task.success), 1),
            "two thread-CPU clock reads (the floor's timing)": (lambda: (time.thread_time(),
                                                                        time.thread_time()), 1),
            "stepSimulation (one physics step)": (lambda: p.stepSimulation(physicsClientId=cid),
                                                  1),
        }
        costs = {}
        for name, (piece, per_call) in pieces.items():
            n = repeats // 10 if name.startswith("stepSimulation") else repeats
            n = max(1, n // per_call)
            started = time.thread_time()
            for _ in range(n):
                piece()
            costs[name] = (time.thread_time() - started) / n / per_call * 1e6
        costs["contacts in this state"] = len(p.getContactPoints(bodyA=body,
                                                                 physicsClientId=cid))
    return costs


def measure(checkout: Path, n_motions: int) -> dict[str, Any]:
    """episode_cost (of this file: an older checkout may not have it) in a fresh process that
    imports `checkout`'s locomo and benchmarks.training."""
    code = ("import importlib.util, json, sys; sys.path.insert(0, sys.argv[1]); "
            "spec = importlib.util.spec_from_file_location('tick_ab', sys.argv[3]); "
            "module = importlib.util.module_from_spec(spec); spec.loader.exec_module(module); "
            "print(json.dumps(module.episode_cost(int(sys.argv[2]))))")
    done = subprocess.run([sys.executable, "-c", code, str(checkout), str(n_motions), __file__],
                          cwd=checkout, capture_output=True, text=True, check=True)
    return json.loads(done.stdout.splitlines()[-1])


def stage_cost(checkout: Path, n_motions: int) -> dict[str, Any]:
    """Paper 1's generate stage of n_motions, cold, built by `checkout`'s code in a fresh lake:
    its metrics.json timing and a digest of its tables."""
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        lake, run_dir = Path(tmp) / "lake", Path(tmp) / "run"
        subprocess.run([sys.executable, "-m", "locomo", "+experiment=paper1",
                        "pipeline=[generate]", "report=none", "viz.rerun=false",
                        f"motion.n_motions={n_motions}", f"lake.root={lake}",
                        f"hydra.run.dir={run_dir}"],
                       cwd=checkout, check=True, stdout=subprocess.DEVNULL)
        stage = json.loads((run_dir / "metrics.json").read_text())["stages"]["generate"]
        load = round(os.getloadavg()[0], 1)
        digest = tables_digest(lake / "generate" / stage["dataset_id"])
    physics = stage["physics"]
    return {"wall_s": stage["wall_s"], "steps": physics["steps"],
            "per_core": physics["steps"] / (stage["wall_s"] * physics["workers"]),
            "in_loop": physics["steps"] / physics["step_cpu_s"],
            "cpu_share": physics["step_cpu_s"] / physics["jobs_cpu_s"],
            "dataset_id": stage["dataset_id"], "digest": digest, "load": load}


# A generate dataset's tables, in the order tables_digest reads them.
TABLES = ("motions", "ticks", "target")


def tables_digest(folder: Path) -> str:
    """frames_digest of a generate dataset's tables (its folder in a lake): e.g.
    `python -c "from benchmarks.tick_ab import tables_digest as d; print(d(Path(...)))"` on
    a dataset built before, beside --stage's."""
    import polars as pl

    return frames_digest({table: pl.read_parquet(folder / f"{table}.parquet")
                          for table in TABLES})


def frames_digest(frames: Mapping[str, Any]) -> str:
    """A digest of every value of some tables ({table name: polars DataFrame}, in that
    order): every column's table, name and dtype, numbers by their bytes (every bit counts),
    the same in every process. The one digest of stored values (--stage's, and the golden
    tests' in tests/stages/test_generate_golden_ticks.py)."""
    digest = hashlib.sha256()
    for table, frame in frames.items():
        for name in frame.columns:
            column = frame[name]
            digest.update(f"{table}.{name}:{column.dtype}".encode())
            # others by their text (a numpy array of strings, or of booleans with nulls,
            # holds pointers)
            digest.update(column.to_numpy().tobytes() if column.dtype.is_numeric()
                          else repr(column.to_list()).encode())
    return digest.hexdigest()[:16]


def stage_main(old: Path, new: Path, n_motions: int, rounds: int) -> int:
    """--stage: the generate stage by OLD and NEW, interleaved; medians and every round."""
    runs: dict[Path, list[dict[str, Any]]] = {old: [], new: []}
    for _ in range(rounds):
        for checkout in runs:
            runs[checkout].append(stage_cost(checkout.resolve(), n_motions))
    for checkout, rows in runs.items():
        print(f"{checkout}: {stage_summary(rows)}")
    old_rows, new_rows = runs[old], runs[new]
    per_round = ", ".join(f"{n['per_core'] / o['per_core']:.3f}"
                          for o, n in zip(old_rows, new_rows, strict=True))
    ratio = median([r["per_core"] for r in new_rows]) / median([r["per_core"] for r in old_rows])
    print(f"new / old steps per busy core: {ratio:.3f} (medians); per round: {per_round}")
    same = {(r["dataset_id"], r["digest"]) for rows in runs.values() for r in rows}
    print("tables identical" if len(same) == 1 else "TABLES DIFFER")
    return 0 if len(same) == 1 else 1


def stage_summary(rows: list[dict[str, Any]]) -> str:
    """One side's stage_cost rounds: medians, then every round."""
    def listed(key: str, form: str) -> str:
        return ", ".join(format(r[key], form) for r in rows)

    def med(key: str) -> float:
        return median([r[key] for r in rows])

    return (f"stage wall {med('wall_s'):.1f} s ({listed('wall_s', '.1f')}), "
            f"{med('per_core'):,.0f} steps/s per busy core ({listed('per_core', ',.0f')}), "
            f"in-loop stepping {med('in_loop'):,.0f} steps/s, stepSimulation share of the "
            f"workers' CPU {med('cpu_share'):.3f} ({listed('cpu_share', '.3f')}); "
            f"{rows[0]['steps']:,} steps; dataset {sorted({r['dataset_id'] for r in rows})}, "
            f"tables {sorted({r['digest'] for r in rows})}; load average {listed('load', '')}")


def median(values: list[float]) -> float:
    ordered = sorted(values)
    mid = len(ordered) // 2
    return ordered[mid] if len(ordered) % 2 else (ordered[mid - 1] + ordered[mid]) / 2


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old", type=Path, nargs="?")
    parser.add_argument("new", type=Path, nargs="?")
    parser.add_argument("--rounds", type=int, default=6)
    parser.add_argument("--motions", type=int, default=12)
    parser.add_argument("--costs", action="store_true", help="per-call costs of one tick")
    parser.add_argument("--gc", action="store_true",
                        help="the cyclic GC's cost over --motions, with play_deferred's pause "
                             "and without it (this checkout)")
    parser.add_argument("--stage", type=int, metavar="N_MOTIONS",
                        help="compare the generate stage of N_MOTIONS motions instead")
    args = parser.parse_args(argv)
    if args.costs:
        # This checkout's code (not at module level: measure() execs this file in a process
        # that must import another checkout's locomo)
        sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
        for name, cost in call_costs().items():
            print(f"{cost:8.2f}  {name}" if "contacts in" not in name else f"{cost:8.0f}  {name}")
        print(f"load average {os.getloadavg()[0]:.1f}")
        return 0
    if args.gc:
        sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # as --costs
        for paused in (True, False):
            got = gc_cost(args.motions, paused)
            print(f"gc {'paused' if paused else 'on'} in the deferred ticks: collector "
                  f"{got['gc_s']:.3f} s of {got['cpu_s']:.2f} s thread CPU, collections per "
                  f"generation {'/'.join(map(str, got['collections']))}; {args.motions} "
                  f"motions; load average {got['load']}")
        return 0
    if args.old is None or args.new is None:
        parser.error("OLD_CHECKOUT and NEW_CHECKOUT are needed (or --costs, --gc)")
    if args.stage is not None:
        return stage_main(args.old, args.new, args.stage, args.rounds)
    runs: dict[Path, list[dict[str, Any]]] = {args.old: [], args.new: []}
    for _ in range(args.rounds):
        for checkout in (args.old, args.new):
            runs[checkout].append(measure(checkout.resolve(), args.motions))
    for checkout, rows in runs.items():
        over = [(r["cpu_s"] - r["step_s"]) / r["ticks"] * 1e6 for r in rows]
        share = [r["step_s"] / r["cpu_s"] for r in rows]
        print(f"{checkout}: outside stepSimulation {median(over):.1f} us/tick (median; best "
              f"{min(over):.1f}), stepSimulation share {median(share):.3f} (best "
              f"{max(share):.3f}); {rows[0]['ticks']} ticks; digests "
              f"{sorted({r['digest'] for r in rows})}; load average "
              f"{', '.join(str(r['load']) for r in rows)}")
    same = {r["digest"] for rows in runs.values() for r in rows}
    print("recordings identical" if len(same) == 1 else "RECORDINGS DIFFER")
    return 0 if len(same) == 1 else 1


if __name__ == "__main__":
    sys.exit(main())
