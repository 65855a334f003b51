"""locomote: paper 2's runs on the DARwIn-OP: CPG walks, the Table I modes, the basic pages and
the real robot's stock pages.

One task per run (walk_runs, modes, basics, stock of `motion`), run in parallel; each worker
builds its own world. A stock run plays sequences of the stock DARwIn-OP motion file
(locomo.motions.play.STOCK_MOTION_FILE; the stage reads its sha256) as the play CLI does,
with Robotis' get-up loop where it `recover`s; its summary also lists the pages the chains
went through (`played`) and the loop's `attempts`. Every mode, basic and stock run also runs
once in each world of the perturbation suite's
evaluation set (`motion.robust_perturbations` picks some; Table I robust): those runs are
measured like the nominal ones, and only their summaries are kept (no ticks, frames or MCAP),
so `python -m locomo.replay ID --run NAME --perturbation P` re-runs and checks them.
Output: `ticks` (every control tick of every nominal run: stability values, trunk pose, feet,
commanded and measured joints), `snapshots` (PNG frames per run), `summaries.json` (the
measurements of locomo.motions.mode_metrics per run; `robust`: {kind: {name: {perturbation:
summary}}}) and one MCAP episode per nominal run.
"""

from __future__ import annotations

import io
from dataclasses import dataclass, field
from functools import partial
from typing import Any

import numpy as np
import polars as pl
from omegaconf import DictConfig, OmegaConf

from locomo.config import check_locomotion_motion
from locomo.foxglove import episode_metadata, record_episode
from locomo.lake import DatasetWriter, McapEpisodeWriter
from locomo.lake.features import (
    EPISODE_INDEX,
    FRAME_INDEX,
    TIMESTAMP,
    Column,
    TableSchema,
    episode_columns,
    joint_columns,
    joint_vector,
)
from locomo.motions.locomotion import LocomotionConfig
from locomo.motions.play import STOCK_SHA256_KEY, stock_file_sha256
from locomo.motions.runner import Trace
from locomo.motions.runs import KINDS, ROBUST_KINDS, RunTask, robust_tasks, simulate_run, tasks_for
from locomo.parallel import parallel_map
from locomo.reads import config_part
from locomo.robots.kinematics import Kinematics
from locomo.robots.spec import RobotSpec
from locomo.sim.config import EnvConfig
from locomo.sim.scene import SceneBox, scene_boxes
from locomo.sim.stability import PARTS, STABILITY_COLUMNS, TRUNK_POSE_COLUMNS
from locomo.sim.world import Camera, World
from locomo.stages.base import WORLD_KEYS, Stage, StageContext

RENDER_EVERY_S = 0.1  # frames are rendered this often; the strip picks from them
HOP_RENDER_EVERY_S = 0.024  # hops: often enough to catch every flight (~0.1 s)
HOP_CAMERA_HEIGHT_M = 0.06  # hops: the legs from close by and a little above, so the gap
HOP_CAMERA_DISTANCE_M = 0.45  # under the feet (1-2 cm) is a few pixels high


def reads(cfg: DictConfig) -> dict[str, Any]:
    part = config_part(cfg, "robot", "env", "motion", "seed")
    played = (cfg.motion.get("stock") or {}) if cfg.motion.get("stock_runs", True) else {}
    recovers = any(run.get("recover", False) for run in played.values())
    # What plays nothing changes no tick: without stock runs the stock list and its switch,
    # without a run that recovers Robotis' get-up loop, are left out of the id.
    unread = {*(() if played else ("stock", "stock_runs")), *(() if recovers else ("recovery",))}
    part["motion"] = {k: v for k, v in part["motion"].items() if k not in unread}
    stock = {STOCK_SHA256_KEY: stock_file_sha256()} if played else {}
    return {**part,
            "evaluation": OmegaConf.to_container(cfg.perturbations.evaluation, resolve=True),
            **stock}


@dataclass
class RunResult:
    kind: str
    name: str
    perturbation: str | None
    columns: dict[str, np.ndarray]
    summary: dict[str, Any]
    snapshots: list[tuple[float, bytes]] = field(default_factory=list)
    mcap: bytes = b""


def run_task(metadata: dict[str, str], task: RunTask) -> RunResult:
    """One run in a fresh world (worker process): trace, measurements, frames, and its MCAP
    episode with `metadata` (locomo.foxglove); a perturbed run keeps its measurements only."""
    if task.perturbation is not None:
        trace = Trace(task.robot.joint_names)
        with World(task.robot, task.env, seed=task.seed) as world:
            summary = simulate_run(task, world, trace)
        return RunResult(task.kind, task.name, task.perturbation, {}, summary)
    hop = task.kind == "mode" and task.motion.modes[task.name].posture == "hop"
    frames: list[tuple[float, np.ndarray, float]] = []
    every_s = HOP_RENDER_EVERY_S if hop else RENDER_EVERY_S
    trace = Trace(task.robot.joint_names,
                  on_tick=_frame_grabber(frames, task.motion, every_s, close_up=hop))
    with World(task.robot, task.env, seed=task.seed) as world:
        summary = simulate_run(task, world, trace)
        boxes = scene_boxes(task.env, world.chair_front_edge_x_m)
        kinematics = world.kinematics
    columns = {k: np.asarray(v) for k, v in trace.columns.items()}
    snapshots = _pick_frames(frames, columns, task.motion.snapshots.frames, hop)
    return RunResult(task.kind, task.name, None, columns, summary, snapshots,
                     _mcap(columns, kinematics, boxes, metadata))


def _frame_grabber(frames: list, motion: LocomotionConfig, every_s: float, close_up: bool):
    """on_tick callback: render every `every_s` into `frames` (following the COM; close_up:
    the legs from nearby)."""
    shot = motion.snapshots
    every = None

    def grab(world: World, t_s: float) -> None:
        nonlocal every
        every = every or max(1, round(every_s / world.control_dt_s))
        if round(t_s / world.control_dt_s) % every == 0:
            values = world.last
            camera = Camera(distance_m=shot.distance_m, yaw_deg=shot.yaw_deg,
                            pitch_deg=shot.pitch_deg)
            if close_up:
                camera = Camera((values.com_world_x_m, values.com_world_y_m,
                                 HOP_CAMERA_HEIGHT_M), HOP_CAMERA_DISTANCE_M, shot.yaw_deg, -5.0)
            image = world.render(shot.width_px, shot.height_px, camera)
            airborne = not any(getattr(values, f"floor_{part}") for part in PARTS)
            frames.append((t_s, image, values.feet_z_m if airborne else -1.0))

    return grab


def _pick_frames(frames: list[tuple[float, np.ndarray, float]], columns: dict[str, np.ndarray],
                 count: int, hop: bool) -> list[tuple[float, bytes]]:
    """`count` frames evenly over the run; for hops, the first frame, one frame per cycle
    (airborne, with the soles highest above the floor) and the last frame, so the strip shows
    the flights. Frames hold (time, image, sole height when airborne else -1)."""
    if not frames:
        return []
    index = np.linspace(0, len(frames) - 1, count).round().astype(int).tolist()
    if hop:
        index = _hop_frames(frames, columns, count)
    return [(frames[i][0], _png(frames[i][1])) for i in sorted(set(index))]


def _hop_frames(frames: list, columns: dict[str, np.ndarray], count: int) -> list[int]:
    times = np.array([f[0] for f in frames])
    cycle_at = columns["cycle"][np.searchsorted(columns["t_s"], times - 1e-9).clip(
        0, len(columns["t_s"]) - 1)]
    chosen = [0]
    for k in sorted({int(c) for c in cycle_at if c >= 0})[: max(1, count - 2)]:
        inside = np.flatnonzero(cycle_at == k)
        chosen.append(int(inside[np.argmax([frames[i][2] for i in inside])]))
    return [*chosen, len(frames) - 1]


def _png(image: np.ndarray) -> bytes:
    import matplotlib.image

    buffer = io.BytesIO()
    matplotlib.image.imsave(buffer, image, format="png")
    return buffer.getvalue()


STABILITY_TOPIC_VALUES = ("com_x_m", "com_y_m", "com_z_m", "zmp_x_m", "zmp_y_m",
                          "body_pitch_rad", "body_roll_rad", "support_margin_m")


def _mcap(columns: dict[str, np.ndarray], kinematics: Kinematics, boxes: list[SceneBox],
          metadata: dict[str, str]) -> bytes:
    """Joint states, commands, stability values, every link's frame and the scene."""
    robot = kinematics.spec
    q, q_cmd = (np.stack([columns[f"{prefix}_{j}_rad"] for j in robot.joint_names], axis=1)
                for prefix in ("q", "q_cmd"))
    stability = {k: np.where(np.isfinite(columns[k]), columns[k], np.nan)  # NaN: undefined
                 for k in STABILITY_TOPIC_VALUES}
    with McapEpisodeWriter() as episode:
        record_episode(
            episode, kinematics, boxes, columns["t_s"], q,
            np.stack([columns[k] for k in ("trunk_x_m", "trunk_y_m", "trunk_world_z_m")], -1),
            np.stack([columns[k] for k in ("trunk_qx", "trunk_qy", "trunk_qz", "trunk_qw")], -1),
            stability, metadata, q_cmd_rad=q_cmd)
    return episode.data()


def ticks_schema(joint_names: list[str]) -> TableSchema:
    """The per-tick table of every run: the episode convention, the run's keys (kind, run),
    what played, stability values, trunk pose and support, measured and commanded joints."""
    return TableSchema("ticks", "one row per control tick of every run", (
        *episode_columns("the run's index in the stage's run order (walks, modes, basics, "
                         "stock)"),
        Column("kind", pl.String, None, "the run's kind: walk, mode, basic or stock"),
        Column("run", pl.String, None, "the run's name within its kind (motion config key)"),
        Column("segment", pl.String, None, "what played: a page name, walk, stop or hold"),
        Column("step", pl.Int64, None, "the page's step index (0 in walks)"),
        Column("cycle", pl.Int64, None, "pass index of the run's cycle page (-1 elsewhere)"),
        *STABILITY_COLUMNS,
        *TRUNK_POSE_COLUMNS,
        Column("trunk_front_z", pl.Float64, None, "world z component of the trunk's x axis"),
        Column("trunk_left_z", pl.Float64, None, "world z component of the trunk's y axis"),
        Column("trunk_up_z", pl.Float64, None, "world z component of the trunk's z axis "
                                               "(1: upright, -1: upside down)"),
        Column("trunk_yaw_rad", pl.Float64, "rad", "trunk heading about the world z axis"),
        Column("zmp_inside", pl.Boolean, None, "the ZMP lies in the support polygon"),
        Column("support_margin_m", pl.Float64, "m", "signed ZMP distance inside the support "
                                                    "polygon (NaN without floor contact)"),
        *(Column(f"{side}_foot_tilt_deg", pl.Float64, "deg", f"{name} foot's sole tilt from level")
          for side, name in (("l", "left"), ("r", "right"))),
        *(Column(f"{side}_foot_points", pl.Float64, None, f"{name} foot's floor contact points "
                                                          "(4: flat box sole, 2: edge, 1: corner)")
          for side, name in (("l", "left"), ("r", "right"))),
        *(Column(f"{side}_foot_{axis}_m", pl.Float64, "m", f"{name} foot link origin, world {axis}")
          for side, name in (("l", "left"), ("r", "right")) for axis in "xy"),
        Column("cop_x_m", pl.Float64, "m", "centre of pressure of the floor contacts, world x "
                                           "(NaN without contact)"),
        Column("cop_y_m", pl.Float64, "m", "centre of pressure of the floor contacts, world y"),
        Column("cop_margin_m", pl.Float64, "m", "signed CoP distance inside the support polygon"),
        Column("cpg_phase_error_rad", pl.Float64, "rad", "largest oscillator phase error from "
                                                        "the locked pattern (NaN outside walks)"),
        Column("cpg_coupling_rad_s", pl.Float64, "rad/s", "largest Eq. 1 coupling term "
                                                         "(NaN outside walks)"),
        Column("walk_speed_scale", pl.Float64, None, "Eq. 5 slow-down's scale on the walk "
                                                     "command, 1: none (NaN outside walks)"),
        *joint_columns(joint_names, "q_{}_rad", "rad", "measured joint angle"),
        *joint_columns(joint_names, "q_cmd_{}_rad", "rad", "commanded joint angle"),
    ), vectors=(
        joint_vector("q_rad", joint_names, "q_{}_rad", "rad", "measured joint angles"),
        joint_vector("q_cmd_rad", joint_names, "q_cmd_{}_rad", "rad", "commanded joint angles"),
    ))


SNAPSHOTS = TableSchema("snapshots", "rendered frames of every run (the report's strips)", (
    Column(EPISODE_INDEX, pl.Int32, None, "the run (ticks.episode_index)"),
    Column("kind", pl.String, None, "the run's kind: walk, mode, basic or stock"),
    Column("run", pl.String, None, "the run's name within its kind"),
    Column(TIMESTAMP, pl.Float64, "s", "time since the run's start"),
    Column("png", pl.Binary, None, "PNG image, pybullet TinyRenderer"),
))


def ticks_frame(episode_index: int, result: RunResult) -> pl.DataFrame:
    """One run's rows of the ticks table (ticks_schema)."""
    n = len(result.columns["t_s"])
    frame = {EPISODE_INDEX: np.full(n, episode_index, dtype=np.int32),
             FRAME_INDEX: np.arange(n, dtype=np.int32), "kind": [result.kind] * n,
             "run": [result.name] * n}
    frame |= {TIMESTAMP if k == "t_s" else k: v for k, v in result.columns.items()}
    frame["support_margin_m"] = np.where(np.isfinite(frame["support_margin_m"]),
                                         frame["support_margin_m"], np.nan)
    return pl.DataFrame(frame)


def build(ctx: StageContext, out: DatasetWriter) -> None:
    robot: RobotSpec = OmegaConf.to_object(ctx.cfg.robot)
    env: EnvConfig = OmegaConf.to_object(ctx.cfg.env)
    motion: LocomotionConfig = OmegaConf.to_object(ctx.cfg.motion)
    evaluation = OmegaConf.to_object(ctx.cfg.perturbations).evaluation
    tasks = tasks_for(robot, env, motion, ctx.cfg.seed)
    tasks += robust_tasks(robot, env, motion, ctx.cfg.seed, evaluation)
    run = partial(run_task, episode_metadata(out, robot, env))
    everything = parallel_map(run, tasks, ctx.workers, desc="locomote: runs")
    results = [r for r in everything if r.perturbation is None]
    robust = [r for r in everything if r.perturbation is not None]
    out.write_table("ticks", pl.concat([ticks_frame(i, r) for i, r in enumerate(results)],
                                       how="vertical"), ticks_schema(robot.joint_names))
    out.write_table("snapshots", pl.DataFrame({
        EPISODE_INDEX: [i for i, r in enumerate(results) for _ in r.snapshots],
        "kind": [r.kind for r in results for _ in r.snapshots],
        "run": [r.name for r in results for _ in r.snapshots],
        TIMESTAMP: [t for r in results for t, _ in r.snapshots],
        "png": [png for r in results for _, png in r.snapshots],
    }, schema={c.name: c.dtype for c in SNAPSHOTS.columns}), SNAPSHOTS)
    summaries: dict[str, Any] = {kind: {r.name: r.summary for r in results if r.kind == kind}
                                 for kind in KINDS}
    summaries["robust"] = {kind: {name: {r.perturbation: r.summary for r in robust
                                         if (r.kind, r.name) == (kind, name)}
                                  for name in summaries[kind]} for kind in ROBUST_KINDS}
    out.write_json("summaries", summaries)
    for r in results:
        out.add_mcap_episode(f"{r.kind}_{r.name}", r.mcap)


# 5: declared tables; the episode convention (episode_index, frame_index, timestamp for t_s)
# with kind/run as the run's keys; ticks store measured then commanded joints; the walk's feet
# (tilt, contact points, CoP and its margin) and CPG state (phase error, coupling, speed
# scale); protobuf MCAP (official Foxglove schemas, per-link /tf, /scene, metadata).
# 6: ticks store each foot's world x, y (foot slip); every mode and basic also runs in the
# evaluation worlds (summaries.json `robust`; the evaluation set is read); mode summaries carry
# the steady state and the physical quality figures (issue 15).
# 7: reads robot.joint_roles (issue 18).
# 8: a fall is judged from the first tick the robot is within the stand cone and not down by
# the same down rule (mode_metrics.stood_for_fall_rule), not from the first tick within the
# cone: `fell` (and so held_and_stood and the robust basics) changes for runs that rise
# through 45-50 deg leaning back; the stock
# DARwIn-OP pages run as `stock` runs, nominal and robust (reads motion.stock, motion.recovery
# and the stock file's sha256; issue 15).
# 9: pages marked `balance: hands` play with the active balance on the hands
# (locomo.motions.hand_balance; reads motion.hand_balance): the handstand is pressed up onto
# the hands and held there (issue 15 item 3).
STAGE = Stage(name="locomote", schema_version=9, inputs=(), reads=reads, build=build,
              catalogue_keys=WORLD_KEYS,
              checks=(check_locomotion_motion,))
