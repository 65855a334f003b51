"""generate: execute the training motion library on the robot in `train_env` and label each motion.

Output tables: `motions` (one row per motion: middle posture, label, reason, where and why its
ticks stop), `ticks` (every control tick of every motion: stability values, commanded and
measured joint angles; a motion fallen by the end of its commanded motion stops there, see
StandupLibraryConfig.early_stop) and
`target` (GP_F: the COM of the standing posture every motion ends in, settled).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from functools import partial
from typing import Any

import numpy as np
import polars as pl
from omegaconf import DictConfig, OmegaConf

from locomo.config import ConfigError, check_standup_motion
from locomo.episodes import (
    StandupTask,
    run_standup,
    run_standup_recorded,
    standing_trunk_z,
    ticks_frame,
    ticks_schema,
    world_for,
)
from locomo.foxglove import episode_metadata
from locomo.lake import DatasetWriter
from locomo.lake.features import EPISODE_INDEX, Column, TableSchema
from locomo.motions.standup import Outcome, StandupLibraryConfig
from locomo.parallel import parallel_map, start_workers_early
from locomo.reads import config_part
from locomo.robots.spec import RobotSpec
from locomo.sim.config import EnvConfig
from locomo.stages.base import Stage, StageContext
from locomo.standup_library import final_posture, library_tasks


def reads(cfg: DictConfig) -> dict[str, Any]:
    return {**config_part(cfg, "robot", "train_env", "motion", "seed"), "mcap": cfg.lake.mcap}


def plain(cfg: DictConfig) -> tuple[RobotSpec, EnvConfig, StandupLibraryConfig]:
    return (
        OmegaConf.to_object(cfg.robot),
        OmegaConf.to_object(cfg.train_env),
        OmegaConf.to_object(cfg.motion),
    )


def standing_target(robot: RobotSpec, env: EnvConfig, seed: int,
                    library: StandupLibraryConfig) -> pl.DataFrame:
    """GP_F at the motion's end time: the COM of the final posture, commanded from the settled
    standing posture and held for the motions' settle time, as every motion ends. The robot's
    named standing posture hangs the arms; held forward they move the COM 9 mm ahead and 5 mm
    up, which is where the successful motions end. `trunk_z_m` is the success test's reference
    height (the named standing posture's), unchanged so that the labels are too."""
    world = world_for(robot, env, seed)
    values = world.reset("standing")
    world.set_joint_targets(final_posture(robot, env, library))
    for _ in range(round(library.settle_ms / 1000 / world.control_dt_s)):
        values = world.step()
    return pl.DataFrame({"t_ms": [library.duration_ms], "com_x_m": [values.com_x_m],
                         "com_z_m": [values.com_z_m], "trunk_z_m": [
                             standing_trunk_z(robot, env, seed)]})


MOTIONS = TableSchema("motions", "one row per training motion: its middle posture and label", (
    Column(EPISODE_INDEX, pl.Int32, None, "training motion index (0..n_motions-1), the "
                                          "episode_index of its ticks"),
    Column("hip_pitch_deg", pl.Float64, "deg", "middle posture: hip pitch of both legs"),
    Column("knee_deg", pl.Float64, "deg", "middle posture: knee of both legs"),
    Column("ankle_pitch_deg", pl.Float64, "deg", "middle posture: ankle pitch of both legs"),
    Column("success", pl.Boolean, None, "the stand-up success test passed"),
    Column("reason", pl.String, None, "success, fell_backward, fell_forward, stayed_seated, "
                                      "slipped, not_upright or sim_unstable"),
    Column("stop", pl.String, None, "why the motion's ticks end: end (the whole settle time), "
                                    "fallen (motion.early_stop) or sim_unstable"),
    Column("stop_t_ms", pl.Int32, "ms", "time of the motion's last stored tick (null: none)"),
))
TARGET = TableSchema("target", "GP_F: the settled posture every motion ends in (one row)", (
    Column("t_ms", pl.Int64, "ms", "the motions' end time (motion.duration_ms)"),
    Column("com_x_m", pl.Float64, "m", "COM forward of the ankle axis, feet frame"),
    Column("com_z_m", pl.Float64, "m", "COM above the lower sole, feet frame"),
    Column("trunk_z_m", pl.Float64, "m", "the success test's standing trunk height"),
))


def build(ctx: StageContext, out: DatasetWriter) -> None:
    main_started_s = time.process_time()
    start_workers_early()  # their start-up overlaps building the tasks (a world, settled here)
    robot, env, library = plain(ctx.cfg)
    middles, tasks = library_tasks(robot, env, library, ctx.cfg.seed)
    # Simulated here while the workers still start (the first map waits for them), not after
    # the map, while they idle.
    target = standing_target(robot, env, ctx.cfg.seed, library)
    # MCAP (optional for bulk training episodes: one file per motion) is recorded in the
    # workers next to the physics.
    metadata = episode_metadata(out, robot, env) if ctx.cfg.lake.mcap else None
    motions = parallel_map(partial(generate_motion, robot.joint_names, metadata),
                           list(enumerate(tasks)), ctx.workers,
                           desc="generate: training motions")
    out.write_table("motions", pl.DataFrame({
        EPISODE_INDEX: np.arange(len(tasks), dtype=np.int32),
        "hip_pitch_deg": middles[:, 0],
        "knee_deg": middles[:, 1],
        "ankle_pitch_deg": middles[:, 2],
        "success": [m.outcome.success for m in motions],
        "reason": [m.outcome.reason for m in motions],
        # Where and why each motion's ticks end: "end" (the whole settle time), "fallen"
        # (motion.early_stop) or "sim_unstable"; stop_t_ms is its last tick (null: none kept).
        "stop": [m.stop for m in motions],
        "stop_t_ms": pl.Series([m.stop_t_ms for m in motions], dtype=pl.Int32),
    }), MOTIONS)
    out.write_table("target", target, TARGET)
    out.write_table("ticks", pl.concat([m.ticks for m in motions]),
                    ticks_schema(robot.joint_names))
    if metadata is not None:
        for i, m in enumerate(motions):
            out.add_mcap_episode(f"motion_{i:04d}", m.mcap)
    ctx.stats["physics"] = {**physics_stats(motions, ctx.workers),
                            "main_cpu_s": round(time.process_time() - main_started_s, 6)}


@dataclass(frozen=True)
class GeneratedMotion:
    """What the main process keeps of one training motion: its label, where and why its ticks
    stop (stop_t_ms: its last tick, None if none was kept), its rows of `ticks` and its MCAP
    episode (None without lake.mcap)."""

    outcome: Outcome
    stop: str
    stop_t_ms: int | None
    ticks: pl.DataFrame
    mcap: bytes | None
    # Where it ran: its physics steps, their stepSimulation thread CPU time, and the thread
    # CPU time of the whole job (episode, its ticks rows and MCAP).
    physics_steps: int = 0
    physics_cpu_s: float = 0.0
    job_cpu_s: float = 0.0


def physics_stats(motions: list[GeneratedMotion], workers: int) -> dict[str, Any]:
    """The training motions' physics (docs/benchmarks.md, "The physics floor"): their physics
    steps, the thread CPU time of those stepSimulation calls (steps over it: the in-loop
    stepping rate, reported beside the raw-replay floor), the jobs' thread CPU time and the
    workers. (build adds main_cpu_s: the main process's CPU time in the build, its threads
    included.)"""
    return {"steps": sum(m.physics_steps for m in motions),
            "step_cpu_s": round(sum(m.physics_cpu_s for m in motions), 6),
            "jobs_cpu_s": round(sum(m.job_cpu_s for m in motions), 6),
            "workers": workers}


def generate_motion(joint_names: list[str], metadata: dict[str, str] | None,
                    job: tuple[int, StandupTask]) -> GeneratedMotion:
    """Run training motion `job` = (index, task) where it is sent (a worker) and build its
    rows of `ticks` there too: in the main process they came after the last motion, while
    the workers idled."""
    started_s = time.thread_time()
    index, task = job
    if metadata is None:
        result, mcap = run_standup(task), None
    else:
        result, mcap = run_standup_recorded(metadata, task)
    t_s = result.recording.t_s
    ticks = ticks_frame(index, result.recording, joint_names)
    return GeneratedMotion(result.outcome, result.stop,
                           round(t_s[-1] * 1000) if len(t_s) else None, ticks, mcap,
                           result.physics_steps, result.physics_cpu_s,
                           time.thread_time() - started_s)


def check_middle_instant(cfg: DictConfig) -> None:
    """The middle posture is reached inside the motion: 0 < motion.middle_at_ms < duration_ms."""
    middle = OmegaConf.select(cfg, "motion.middle_at_ms", default=None)
    duration = OmegaConf.select(cfg, "motion.duration_ms", default=None)
    if middle is not None and duration is not None and not 0 < middle < duration:
        raise ConfigError(f"motion.middle_at_ms={middle} is outside the motion; allowed: "
                          f"1..{duration - 1} ms (below motion.duration_ms)")


# 6: declared tables (card features, Parquet metadata, README.md); the episode convention
# (episode_index, frame_index, timestamp); ticks store measured then commanded joints;
# motions.stop / stop_t_ms, motion.early_stop; protobuf MCAP (official Foxglove schemas,
# per-link /tf, /scene, metadata) recorded in the workers.
# 7: reads robot.joint_roles (the robot config names its joints' roles; issue 18).
STAGE = Stage(name="generate", schema_version=7, inputs=(), reads=reads, build=build,
              catalogue_keys=(
                  "robot.name", "train_env.chair_height_mm if train_env.chair.present",
                  "train_env.slope_deg", "train_env.friction", "motion.n_motions", "seed"),
              checks=(check_standup_motion, check_middle_instant))
