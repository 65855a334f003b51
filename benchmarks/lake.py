"""Benchmark the data lake: its share of a generation stage's wall time, `scan` over 100
datasets, and the speed-up of 2 workers over 1 on episode generation.

    python benchmarks/lake.py [--quick]

Episodes come from `locomo.stages.generate.benchmark_episodes(n) -> (episode_fn, tasks)` when
that exists; otherwise from a stand-in here: pybullet_data's planar biped rising from a crouch
under PD control (a real pybullet simulation of similar size). The output says which was used.
An episode function returns one row per sample, as a polars DataFrame or {column: list}: the
time as `t_s` (or `t_ms`), joint angles as `q_<joint>_rad` (velocities `qd_<joint>_rad_s`),
other numbers with their unit in the name (`com_x_m`, ...).
"""

from __future__ import annotations

import argparse
import functools
import importlib
import os
import statistics
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import polars as pl

from locomo.lake import DatasetWriter, Lake, McapEpisodeWriter
from locomo.parallel import parallel_map

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run as a script too
from benchmarks import table  # noqa: E402

EpisodeFn = Callable[[Any], "pl.DataFrame | dict[str, list[float]]"]

STANDIN_SOURCE = "stand-in: pybullet_data biped/biped2d_pybullet.urdf rising from a crouch"
SIM_RATE_HZ = 1000  # the servo-loop rate a humanoid stand-up is simulated at
SAMPLE_EVERY = 10  # 100 Hz samples
RISE_S, HOLD_S = 2.0, 1.0
LEG_JOINTS = ("torso_to_rightleg", "r_knee", "r_ankle", "torso_to_leftleg", "l_knee", "l_ankle")


def standin_episode(seed: int) -> dict[str, list[float]]:
    """Rise from a seeded crouch to standing; samples joint angles/velocities and COM."""
    import pybullet
    import pybullet_data

    client = pybullet.connect(pybullet.DIRECT)
    try:
        pybullet.setAdditionalSearchPath(pybullet_data.getDataPath(), physicsClientId=client)
        pybullet.setGravity(0, 0, -9.81, physicsClientId=client)
        pybullet.loadURDF("plane.urdf", physicsClientId=client)
        robot = pybullet.loadURDF("biped/biped2d_pybullet.urdf", [0, 0, 1.0],
                                  physicsClientId=client)
        return _rise(pybullet, client, robot, crouch=0.35 + 0.02 * (seed % 10))
    finally:
        pybullet.disconnect(client)


def _rise(pybullet: Any, client: int, robot: int, crouch: float) -> dict[str, list[float]]:
    names = {pybullet.getJointInfo(robot, j, physicsClientId=client)[1].decode(): j
             for j in range(pybullet.getNumJoints(robot, physicsClientId=client))}
    joints = [names[name] for name in LEG_JOINTS]
    crouched = [-crouch, 2 * crouch, -crouch] * 2
    for joint, angle in zip(joints, crouched, strict=True):
        pybullet.resetJointState(robot, joint, angle, physicsClientId=client)
    masses = [pybullet.getDynamicsInfo(robot, link, physicsClientId=client)[0]
              for link in range(pybullet.getNumJoints(robot, physicsClientId=client))]
    columns: dict[str, list[float]] = {"t_s": [], "com_y_m": [], "com_z_m": []}
    for name in LEG_JOINTS:
        columns[f"q_{name}_rad"], columns[f"qd_{name}_rad_s"] = [], []
    n_steps = round((RISE_S + HOLD_S) * SIM_RATE_HZ)
    for step in range(n_steps):
        t_s = step / SIM_RATE_HZ
        share = min(1.0, t_s / RISE_S)
        targets = [angle * (1.0 - share) for angle in crouched]
        pybullet.setJointMotorControlArray(robot, joints, pybullet.POSITION_CONTROL,
                                           targetPositions=targets, forces=[400.0] * 6,
                                           physicsClientId=client)
        pybullet.stepSimulation(physicsClientId=client)
        if step % SAMPLE_EVERY == 0:
            _sample(pybullet, client, robot, joints, masses, t_s, columns)
    return columns


def _sample(pybullet: Any, client: int, robot: int, joints: list[int], masses: list[float],
            t_s: float, columns: dict[str, list[float]]) -> None:
    columns["t_s"].append(t_s)
    for name, (q, qd, _, _) in zip(
        LEG_JOINTS, pybullet.getJointStates(robot, joints, physicsClientId=client), strict=True
    ):
        columns[f"q_{name}_rad"].append(q)
        columns[f"qd_{name}_rad_s"].append(qd)
    links = pybullet.getLinkStates(robot, list(range(len(masses))), physicsClientId=client)
    total = sum(masses)
    columns["com_y_m"].append(sum(m * s[0][1] for m, s in zip(masses, links, strict=True)) / total)
    columns["com_z_m"].append(sum(m * s[0][2] for m, s in zip(masses, links, strict=True)) / total)


def episode_source(n: int) -> tuple[EpisodeFn, list[Any], str]:
    """The project's generation episodes if available, else the stand-in."""
    try:
        generate = importlib.import_module("locomo.stages.generate")
    except ModuleNotFoundError as error:
        if error.name not in ("locomo.stages.generate", "locomo.stages"):
            raise
        generate = None
    if generate is not None and hasattr(generate, "benchmark_episodes"):
        fn, tasks = generate.benchmark_episodes(n)
        return fn, list(tasks), "locomo.stages.generate.benchmark_episodes"
    return standin_episode, list(range(n)), STANDIN_SOURCE


def _frame(result: pl.DataFrame | dict[str, list[float]]) -> pl.DataFrame:
    frame = result if isinstance(result, pl.DataFrame) else pl.DataFrame(result)
    if "t_s" not in frame.columns:
        frame = frame.with_columns((pl.col("t_ms") / 1000.0).alias("t_s"))
    return frame


def _record_mcap(frame: pl.DataFrame, episode: McapEpisodeWriter) -> None:
    """Per sample: joint states from the q_<joint>_rad / qd_<joint>_rad_s columns, every other
    numeric column as a stability value; what an evaluated episode's MCAP holds."""
    q_keys = [key for key in frame.columns if key.startswith("q_") and key.endswith("_rad")]
    joints = [key[2:-4] for key in q_keys]
    qd_keys = [f"qd_{joint}_rad_s" for joint in joints]
    has_qd = all(key in frame.columns for key in qd_keys)
    numeric = [key for key, dtype in frame.schema.items() if dtype.is_numeric()]
    other = [key for key in numeric if key not in {"t_s", "t_ms", *q_keys, *qd_keys}]
    columns = frame.to_dict(as_series=False)
    for row, t_s in enumerate(columns["t_s"]):
        episode.joint_state(t_s, joints, [columns[k][row] for k in q_keys],
                            [columns[k][row] for k in qd_keys] if has_qd else None)
        episode.stability(t_s, {key: columns[key][row] for key in other})


def episode_with_mcap(fn: EpisodeFn, task: Any) -> tuple[pl.DataFrame, bytes, float]:
    """Run an episode and record its MCAP in memory, inside the worker process."""
    frame = _frame(fn(task))
    with McapEpisodeWriter() as episode:
        _record_mcap(frame, episode)
    return frame, episode.data(), episode.busy_s


def _write_tables(writer: DatasetWriter, frames: list[pl.DataFrame]) -> None:
    samples = pl.concat([frame.with_columns(pl.lit(i, pl.Int32).alias("episode"))
                         for i, frame in enumerate(frames)], how="diagonal_relaxed")
    writer.write_table("samples", samples)
    writer.write_table("episodes", samples.group_by("episode", maintain_order=True).agg(
        pl.len().alias("n_samples"), pl.col("t_s").max().alias("duration_s")))


def _generation_build(fn: EpisodeFn, tasks: Sequence[Any], workers: int, mcap: str,
                      worker_lake_s: list[float]) -> Callable[[DatasetWriter], None]:
    """mcap: "none", "main" (writer.mcap_episode here) or "workers" (recorded in the workers)."""

    def build(writer: DatasetWriter) -> None:
        if mcap == "workers":
            outputs = parallel_map(functools.partial(episode_with_mcap, fn), tasks, workers,
                                   desc="episodes", unit="episode")
            _write_tables(writer, [frame for frame, _, _ in outputs])
            for i, (_, data, busy_s) in enumerate(outputs):
                writer.add_mcap_episode(f"ep{i:04d}", data)
                worker_lake_s.append(busy_s / workers)  # spread over the workers
            return
        frames = [_frame(result) for result in
                  parallel_map(fn, tasks, workers, desc="episodes", unit="episode")]
        _write_tables(writer, frames)
        if mcap == "main":
            for i, frame in enumerate(frames):
                with writer.mcap_episode(f"ep{i:04d}") as episode:
                    _record_mcap(frame, episode)

    return build


def lake_share(fn: EpisodeFn, tasks: Sequence[Any], workers: int, mcap: str) -> dict[str, float]:
    """Lake time over the stage's wall time; MCAP encoding in workers counts as lake time."""
    worker_lake_s: list[float] = []
    with tempfile.TemporaryDirectory() as root:
        result = Lake(root).materialize(
            "bench_generate", 1, {"n": len(tasks), "mcap": mcap}, {},
            _generation_build(fn, tasks, workers, mcap, worker_lake_s))
    lake_s = result.lake_s + sum(worker_lake_s)
    return {"share": lake_s / result.wall_s, "wall_s": result.wall_s, "lake_s": lake_s}


def scan_seconds(n_datasets: int = 100, repeats: int = 3) -> tuple[float, int]:
    """Median time of one `scan(...).filter(slope > 5°).collect()` over n_datasets datasets."""
    with tempfile.TemporaryDirectory() as root:
        for i in range(n_datasets):
            slope_deg = 10.0 * i / n_datasets
            table = pl.DataFrame({"episode": range(50), "duration_s": [1.0 + 0.01 * k
                                                                      for k in range(50)]})
            Lake(root).materialize(
                "bench_generate", 1, {"env": {"slope_deg": slope_deg, "chair_height_mm": 120}},
                {}, lambda writer, table=table: writer.write_table("episodes", table))
        times, rows = [], 0
        for _ in range(repeats):
            started = time.perf_counter()
            rows = Lake(root).scan("bench_generate", "episodes").filter(
                pl.col("slope_deg") > 5).collect().height
            times.append(time.perf_counter() - started)
    return statistics.median(times), rows


def speedup(fn: EpisodeFn, tasks: Sequence[Any]) -> tuple[float, float, float]:
    started = time.perf_counter()
    serial = parallel_map(fn, tasks, 1, desc="episodes (1 worker)", unit="episode")
    one_s = time.perf_counter() - started
    started = time.perf_counter()
    pooled = parallel_map(fn, tasks, 2, desc="episodes (2 workers)", unit="episode")
    two_s = time.perf_counter() - started
    if not all(_frame(a).equals(_frame(b)) for a, b in zip(serial, pooled, strict=True)):
        raise RuntimeError("workers=1 and workers=2 gave different episodes")
    return one_s / two_s, one_s, two_s


_SHARE_VARIANTS = {
    "none": "tables only (generation default, lake.mcap=false)",
    "workers": "tables + MCAP recorded in the workers",
    "main": "tables + MCAP written by the main process",
}


def run(quick: bool = False) -> list[dict[str, Any]]:
    """The figures as {figure, value, target, met, note}."""
    n_share, n_speed = (16, 16) if quick else (64, 64)
    fn, tasks, source = episode_source(max(n_share, n_speed))
    figures = []
    for mcap, label in _SHARE_VARIANTS.items():
        share = lake_share(fn, tasks[:n_share], 2, mcap)
        figures.append({
            "figure": f"lake share of generation wall time: {label}",
            "value": share["share"], "target": "<= 0.05", "met": share["share"] <= 0.05,
            "note": f"{n_share} episodes, 2 workers: lake {share['lake_s']:.3f} s of "
                    f"{share['wall_s']:.2f} s",
        })
    scan_s, rows = scan_seconds()
    figures.append({"figure": "scan + filter + collect over 100 datasets, s", "value": scan_s,
                    "target": "< 1", "met": scan_s < 1.0,
                    "note": f"{rows} rows with slope_deg > 5 (median of 3)"})
    ratio, one_s, two_s = speedup(fn, tasks[:n_speed])
    figures.append({"figure": "speed-up of workers=2 over workers=1", "value": ratio,
                    "target": ">= 1.7", "met": ratio >= 1.7,
                    "note": f"{n_speed} episodes: {one_s:.2f} s vs {two_s:.2f} s (incl. worker "
                            f"start-up), results identical"})
    for figure in figures:
        figure["source"] = source
    return figures


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer episodes (about 20 s)")
    args = parser.parse_args(argv)
    load_before = os.getloadavg()[0]
    figures = run(quick=args.quick)
    # Other processes on the machine lower the speed-up; the load average shows if they ran.
    print(f"cores: {len(os.sched_getaffinity(0))}; load average before/after: "
          f"{load_before:.2f}/{os.getloadavg()[0]:.2f}; episodes from: {figures[0]['source']}")
    table.print_table(figures)
    return 0


if __name__ == "__main__":
    sys.exit(main())
