"""Shared by stages that execute stand-up motions: worlds kept per process, one episode runner.

Workers of a process pool receive plain dataclasses; each process builds its pybullet world once
per (robot, env, seed), keeps it in its pool's resources (locomo.parallel.resources) for every
later stage of the run, and restores the settled start posture for every episode, so episodes
are independent of the order they run in and of the number of workers.
"""

from __future__ import annotations

import gc
import logging
import math
import pickle
import weakref
from collections import OrderedDict
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
import polars as pl
import pybullet

from locomo.foxglove import record_episode
from locomo.lake import McapEpisodeWriter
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
from locomo.lake.mcap_schemas import TF_MAX_HZ
from locomo.motions.interpolation import keyframe_trajectory
from locomo.motions.playback import (
    Recording,
    play,
    recording_of,
    tick_row,
    tick_times,
)
from locomo.motions.standup import (
    Outcome,
    StandupLibraryConfig,
    StandupSuccessConfig,
    classify,
    fallen,
    margins,
)
from locomo.parallel import resources
from locomo.robots import postures as named
from locomo.robots.kinematics import Kinematics
from locomo.robots.registry import postures_for
from locomo.robots.spec import RobotSpec
from locomo.sim.clearance import SoleClearance
from locomo.sim.config import EnvConfig
from locomo.sim.perturb import Perturbation, perturbed
from locomo.sim.scene import scene_boxes
from locomo.sim.stability import STABILITY_COLUMNS, TRUNK_POSE_COLUMNS, StabilityValues
from locomo.sim.world import Tick, World

# Worlds one process keeps (about 30 MB each): more than the worlds a task uses at once (a
# search's nominal and acceptance worlds, an evaluation's nominal and perturbed ones), fewer than
# a run's (5 environments x 15 worlds for paper 1). The least recently used one is closed.
MAX_WORLDS = 24
# The failure reason of an episode whose physics blew up (see locomo.sim.stability.instability).
SIM_UNSTABLE = "sim_unstable"

log = logging.getLogger(__name__)


def world_for(robot: RobotSpec, env: EnvConfig, seed: int) -> World:
    """This process's world for (robot, env, seed), built on first use."""
    worlds = resources().get("worlds", OrderedDict)
    key = _world_key(robot, env, seed)
    if key in worlds:
        worlds.move_to_end(key)
        return worlds[key]
    worlds[key] = World(robot, env, seed=seed)
    while len(worlds) > MAX_WORLDS:
        worlds.popitem(last=False)[1].close()
    return worlds[key]


def retire_world(world: World) -> None:
    """Stop handing out this world: if it is this process's world for its (robot, env, seed),
    the next world_for builds that anew; a world world_for did not hand out (a caller's own
    World) leaves the cached one, another world, in use. For a world whose physics blew up:
    pybullet keeps something of the non-finite state that restoring a snapshot does not undo
    (its next episode was not a fresh world's; tests/sim/test_deferred_ticks.py). Not closed
    here (a caller may still hold it: a search's world is also its nominal acceptance
    replays'): a cached world's pybullet client is freed once the last holder drops it, so
    retirements do not pile up clients; a caller's own World is the caller's to close."""
    worlds = resources().get("worlds", OrderedDict)
    key = _world_key(world.robot, world.env, world.seed)
    if worlds.get(key) is not world:
        return
    del worlds[key]
    if world.client_id >= 0:
        # Nothing else closes a retired world, so the finalizer is its only disconnect.
        weakref.finalize(world, pybullet.disconnect, physicsClientId=world.client_id)


def _world_key(robot: RobotSpec, env: EnvConfig, seed: int) -> tuple[bytes, str, int]:
    # The spec's pickle is its content, as its spec_hash is, at a tenth of the cost (this runs
    # once per episode): equal specs give equal keys (at worst an unequal pickle of an equal
    # spec builds a second world, never a wrong one).
    return pickle.dumps(robot), repr(env), seed


@dataclass(frozen=True)
class StandupTask:
    """One stand-up episode: keyframes (t_s, joint vector) played from `seated` for duration_s."""

    robot: RobotSpec
    env: EnvConfig
    seed: int
    keyframes: tuple[tuple[float, tuple[float, ...]], ...]  # see freeze()
    duration_s: float
    success: StandupSuccessConfig
    standing_trunk_z_m: float
    # From this time (s) on, a fallen episode's label is certain (a fall at any tick decides
    # it), even if its physics blows up later, on the floor; None: never certain before its end.
    stop_fallen_after_s: float | None = None
    # Early stop (motion.early_stop): a fallen episode ends at its first certain tick.
    early_stop: bool = True


# Why an episode's record ends (StandupResult.stop).
STOP_END, STOP_FALLEN = "end", "fallen"


def standup_episode(robot: RobotSpec, env: EnvConfig, seed: int,
                    keyframes: list[tuple[float, np.ndarray]],
                    library: StandupLibraryConfig) -> StandupTask:
    """The episode a found motion is judged by (evaluate, replay): its keyframes from seated,
    then the library's settle time, with the library's success test on this floor."""
    return StandupTask(robot, env, seed, freeze(keyframes),
                       keyframes[-1][0] + library.settle_ms / 1000, library.success,
                       standing_trunk_z(robot, env, seed))


@dataclass
class StandupResult:
    recording: Recording
    outcome: Outcome
    stop: str = STOP_END  # STOP_END, STOP_FALLEN (stopped early) or SIM_UNSTABLE
    # What the episode cost in physics (its world's settling on first use included): its
    # physics steps and their stepSimulation thread CPU time, the in-loop stepping rate
    # (docs/benchmarks.md). A timing, not a result: equal results may differ in it. The steps
    # are those simulated: a record that ends inside a chunk of play_deferred counts the
    # chunk's steps past it (a blow-up before the deferral's last tick: DEFERRED_CHUNK_TICKS;
    # from that tick on, a blow-up or an early stop: STOP_CHUNK_TICKS).
    physics_steps: int = field(default=0, compare=False)
    physics_cpu_s: float = field(default=0.0, compare=False)


def run_standup(task: StandupTask, stop_at_fall: bool = False,
                on_tick: Callable[[World, int], None] | None = None) -> StandupResult:
    """Play the task's motion from the seated posture and apply the stand-up success test. If
    the physics blows up, the episode ends there as a failure, `sim_unstable`, and its record
    keeps only the ticks before the one that blew up (none if the posture was already unstable
    when it was placed): nothing unphysical becomes data. `stop_at_fall` ends the episode at
    its first fallen tick, where its outcome (that fall) is certain; the task's
    `stop_fallen_after_s` makes a fallen episode's label certain from its first tick from that
    time on: the episode ends there (`early_stop`), and a blow-up after it is recorded as the
    stop (`sim_unstable`, ticks before it kept) but leaves the fall as the label, so the labels
    are the same with and without early stop. `on_tick(world, ticks)` sees the world after
    the reset (0 ticks) and after every tick played (it may render, not step, the world)."""
    world = world_for(task.robot, task.env, task.seed)
    steps_before, cpu_before_s = world.physics_steps, world.physics_cpu_s
    world.reset("seated")
    if on_tick is not None:
        on_tick(world, 0)
    unstable_from_start = world.instability is not None
    keyframes = [(t, np.array(q)) for t, q in task.keyframes]
    # Ticks are multiples of control_dt_s: half a tick of slack absorbs their rounding.
    stop_from_s = None if task.stop_fallen_after_s is None \
        else task.stop_fallen_after_s - world.control_dt_s / 2
    has_fallen = False
    ticks = 0
    certain_ticks: int | None = None  # ticks played when the label became certain

    def certain(values: StabilityValues) -> bool:
        nonlocal has_fallen, ticks, certain_ticks
        ticks += 1
        if on_tick is not None:
            on_tick(world, ticks)
        has_fallen = has_fallen or fallen(values, task.success)
        if certain_ticks is None and has_fallen and stop_from_s is not None \
                and values.t_s >= stop_from_s and world.instability is None:
            certain_ticks = ticks
        return world.instability is not None or (stop_at_fall and has_fallen) \
            or (task.early_stop and certain_ticks is not None)

    if on_tick is not None or unstable_from_start:
        # A look at every tick: each one's values as it is played.
        recording = play(world, keyframes, task.duration_s, stop_early=certain)
    else:
        # Until early stop can decide, only a blow-up stops an episode, and a blow-up found
        # after the stepping cuts the record at the same tick: the values wait. A fall decides
        # from the first tick on (stop_at_fall): chunks of STOP_CHUNK_TICKS from there, the
        # same record as tick by tick with the values' numpy paid per chunk (the saving:
        # benchmarks/search_ab.py, docs/benchmarks.md "Session 13").
        defer_until_s = (STOP_FROM_FIRST_TICK if stop_at_fall
                         else stop_from_s if task.early_stop else None)
        recording = play_deferred(world, keyframes, task.duration_s, certain, defer_until_s)
    cost = world.physics_steps - steps_before, world.physics_cpu_s - cpu_before_s
    if world.instability is not None:
        log.warning("episode ended as %s: %s", SIM_UNSTABLE, world.instability)
        # Its next episode would not be a fresh world's (unless the posture itself was unstable
        # before any tick: every restore is that state again).
        if not unstable_from_start:
            retire_world(world)
        # play stops right after the tick that set world.instability: it is the last one.
        kept = 0 if unstable_from_start else len(recording.t_s) - 1
        outcome = Outcome(False, SIM_UNSTABLE) if certain_ticks is None else classify(
            first_ticks(recording, certain_ticks).values, task.success, task.standing_trunk_z_m)
        return StandupResult(first_ticks(recording, kept), outcome, SIM_UNSTABLE, *cost)
    stop = STOP_FALLEN if len(recording.t_s) < len(tick_times(task.duration_s,
                                                              world.control_dt_s)) else STOP_END
    return StandupResult(recording, classify(recording.values, task.success,
                                             task.standing_trunk_z_m), stop, *cost)


def play_deferred(world: World, keyframes: list[tuple[float, np.ndarray]], duration_s: float,
                  stop_early: Callable[[StabilityValues], bool],
                  defer_until_s: float | None) -> Recording:
    """play(world, keyframes, duration_s, stop_early), the same recording bit for bit, its
    ticks stepped in chunks (World.advance), each chunk turned into values after its stepping
    and the stop test seeing every tick in order: up to the first tick at or after
    defer_until_s (all of them if None) DEFERRED_CHUNK_TICKS at a time, for a stop_early that
    only a blow-up (world.instability) can make true before defer_until_s, then STOP_CHUNK_TICKS
    at a time. The record ends where play's would; the world may have stepped to the end of
    that tick's chunk (a blow-up is rare, an early stop after defer_until_s costs at most
    STOP_CHUNK_TICKS - 1 ticks, and every episode starts from a restored state). A blow-up in
    those unread ticks retires the world (World.unread_instability) and changes no value."""
    times = tick_times(duration_s, world.control_dt_s)
    commands = keyframe_trajectory(keyframes, times)
    rows: list[tuple[float | bool, ...]] = []
    measured: list[np.ndarray] = []
    # The chunks' ticks are ~200 tuples each (pybullet's answers), all-atomic ones untracked
    # by CPython but the rest allocated fast enough to trigger collection after collection
    # that frees nothing (tick_ab.py --gc measures what they cost). Paused until they are
    # freed, the collector never runs on them.
    with paused_gc():
        _chunked_ticks(world, commands, stop_early, defer_until_s, rows, measured)
    if world.instability is None and (why := world.unread_instability()) is not None:
        log.warning("the physics blew up after the episode's last recorded tick: %s", why)
        retire_world(world)
    return recording_of(times, commands, rows, measured)


# Ticks play_deferred steps before it turns them into values: the readings kept at once (so
# memory does not grow with the episode's duration) and the most a blow-up steps past its
# tick. Any chunk gives the same record: only a blow-up can stop the deferred ticks before
# defer_until_s.
DEFERRED_CHUNK_TICKS = 128
# The same from defer_until_s on, where the stop test may end the episode at any tick (a fall):
# each chunk pays numpy's products once (Meter.values_of) and an early stop steps at most
# this many ticks minus one past the record's end. Chosen for generation (paper 1: 38 of 477
# motions fall after 2.0 s; docs/benchmarks.md, "Session 11") and reused unchanged for the
# search's segments and acceptance replays, which nearly all stop early: what it saves there
# is not resolved (docs/benchmarks.md, "Session 13").
STOP_CHUNK_TICKS = 8
# play_deferred's defer_until_s for a stop test that may decide at any tick (a fall, a lost
# segment): the first tick's time is at or after it, so that tick is one chunk of its own and
# STOP_CHUNK_TICKS chunks follow.
STOP_FROM_FIRST_TICK = 0.0


def _chunked_ticks(world: World, commands: np.ndarray,
                   stop_early: Callable[[StabilityValues], bool], defer_until_s: float | None,
                   rows: list[tuple[float | bool, ...]], measured: list[np.ndarray]) -> None:
    """play_deferred's ticks, recorded into rows and measured until stop_early says stop."""
    targets = world.servos.clipped(commands)
    listed, played = targets.tolist(), 0
    repeated = repeated_rows(targets).tolist()
    deferring = True  # before the tick at or after defer_until_s
    while played < len(targets):
        chunk = DEFERRED_CHUNK_TICKS if deferring else STOP_CHUNK_TICKS
        ticks: list[Tick] = []
        for q_cmd, as_list, repeat in zip(targets[played:played + chunk],
                                          listed[played:played + chunk],
                                          repeated[played:played + chunk], strict=True):
            # A target the tick before sent already is not sent again (the settle time holds
            # the last keyframe): pybullet's motors keep target, gains and force limit until
            # the next command
            if not repeat:
                world.command_clipped(q_cmd, as_list)
            ticks.append(world.advance())
            if deferring and defer_until_s is not None and ticks[-1][0] >= defer_until_s:
                deferring = False
                break
        played += len(ticks)
        # The chunk's joint angles in one array, as its values (World.ticks_values)
        joint_angles = np.array([tick[2] for tick in ticks])
        for values, q in zip(world.ticks_values(ticks), joint_angles, strict=True):
            rows.append(tick_row(world, values))
            measured.append(q)
            if stop_early(values):
                return


def repeated_rows(targets: np.ndarray) -> np.ndarray:
    """Whether each row of a trajectory is the row before it bit for bit (the first: False)."""
    bits = np.ascontiguousarray(targets).view(np.uint64)
    return np.concatenate(([False], (bits[1:] == bits[:-1]).all(axis=1)))


@contextmanager
def paused_gc() -> Iterator[None]:
    """The cyclic garbage collector off inside, and on again after if it was on before. It is
    the process's: with threads (one worker runs tasks in the main process beside the
    pipeline's), the thread that switched it off switches it on again, whatever the order.
    Two threads' pauses may overlap: the first to leave switches it on while the other is
    still inside, whose kept ticks are then collected as without the pause (slower, never
    wrong)."""
    collecting = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if collecting:
            gc.enable()


@dataclass(frozen=True)
class ReplayOutcome:
    """A stand-up episode's outcome and its success-test margins (see standup.margins)."""

    success: bool
    reason: str
    margins: dict[str, float | int]
    ticks_played: int = field(default=-1, compare=False)  # by replay_standup (-1: not replayed)

    def as_dict(self) -> dict[str, Any]:
        return {"success": self.success, "reason": self.reason, "margins": self.margins}


def replay_standup(task: StandupTask, stop_at_fall: bool = False) -> ReplayOutcome:
    """Run the task and keep only its outcome and margins (cheap to return from a worker);
    with `stop_at_fall` the margins of a fall are those up to its first fallen tick."""
    result = run_standup(task, stop_at_fall)
    return ReplayOutcome(result.outcome.success, result.outcome.reason,
                         standup_margins(task, result.recording), len(result.recording.t_s))


def standup_margins(task: StandupTask, recording: Recording) -> dict[str, float | int]:
    """standup.margins of a recorded episode of the task, its soles measured on its floor."""
    lowest_sole_m = SoleClearance(task.robot, task.env.slope_deg)(recording.q, recording.values)
    return margins(recording.values, task.standing_trunk_z_m, lowest_sole_m)


def perturbed_task(task: StandupTask, perturbation: Perturbation) -> StandupTask:
    """The same motion in the perturbed world, judged against that world's standing height."""
    robot, env, seed = perturbed(task.robot, task.env, task.seed, perturbation)
    return replace(task, robot=robot, env=env, seed=seed,
                   standing_trunk_z_m=standing_trunk_z(robot, env, seed))


def replay_perturbed(job: tuple[StandupTask, Perturbation]) -> ReplayOutcome:
    """replay_standup of the task in the perturbed world (for a worker: the perturbed world is
    built and settled there)."""
    task, perturbation = job
    return replay_standup(perturbed_task(task, perturbation))


def first_ticks(recording: Recording, n: int) -> Recording:
    """The recording's first n ticks."""
    return Recording(recording.t_s[:n], recording.q_cmd[:n], recording.q[:n],
                     {k: v[:n] for k, v in recording.values.items()})


def standing_trunk_z(robot: RobotSpec, env: EnvConfig, seed: int) -> float:
    """Trunk-origin height above the soles of the settled standing posture on this floor."""
    world = world_for(robot, env, seed)
    values = world.reset("standing")
    return float(world.base_pose()[2, 3] - values.feet_z_m)


def seated_posture(robot: RobotSpec, env: EnvConfig, seed: int) -> np.ndarray:
    """Joint angles of the settled seated posture in this environment (the motions' start)."""
    world = world_for(robot, env, seed)
    world.reset("seated")
    return world.joint_positions()


def standing_posture(robot: RobotSpec, env: EnvConfig) -> np.ndarray:
    """Joint angles of standing upright on this floor (the stand-up target): the robot's named
    standing posture with the ankles turned by the slope, so the soles lie flat and the trunk is
    vertical. Keeping the flat-floor angles on a slope would leave the body pitched by the slope
    (on +10 deg the COM ends 36 mm behind the ankle and the robot topples backward); paper 1
    Fig. 10 shows the body's gradient on both slopes ending as on the flat."""
    slope = math.radians(env.slope_deg)
    return named.standing(Kinematics(robot), postures_for(robot.name), slope).q


Keyframes = tuple[tuple[float, tuple[float, ...]], ...]


def freeze(keyframes: list[tuple[float, np.ndarray]]) -> Keyframes:
    """Keyframes as nested tuples: hashable, and cheap to send to worker processes."""
    return tuple((float(t), tuple(q.tolist())) for t, q in keyframes)


def ticks_schema(joint_names: list[str]) -> TableSchema:
    """The per-tick table of stand-up episodes (generate's training motions, evaluate's
    episode): the episode convention's columns, the tick time, stability values, trunk pose,
    then the measured and the commanded joint angles, each in the robot's joint order."""
    return TableSchema("ticks", "one row per control tick of every stand-up episode", (
        *episode_columns("stand-up episode: the training motion's index (generate), 0 "
                         "(evaluate)"),
        Column("t_ms", pl.Int32, "ms", "control-tick time since the motion's start (key for "
                                       "the slice instants; timestamp / 1000 rounded)"),
        *STABILITY_COLUMNS,
        *TRUNK_POSE_COLUMNS,
        Column("trunk_z_m", pl.Float64, "m",
               "trunk origin (HOAP-1: hip axis) above the lower sole along gravity"),
        *joint_columns(joint_names, "q_{}_rad", "rad", "measured joint angle"),
        *joint_columns(joint_names, "q_cmd_{}_rad", "rad", "commanded joint angle"),
    ), vectors=(
        joint_vector("q_rad", joint_names, "q_{}_rad", "rad", "measured joint angles"),
        joint_vector("q_cmd_rad", joint_names, "q_cmd_{}_rad", "rad", "commanded joint angles"),
    ))


def ticks_frame(episode_index: int, recording: Recording, joint_names: list[str]) -> pl.DataFrame:
    """One row per control tick (ticks_schema): episode, frame, time, stability values, trunk
    pose, measured and commanded joint angles."""
    n = len(recording.t_s)
    columns: dict[str, object] = {
        EPISODE_INDEX: np.full(n, episode_index, dtype=np.int32),
        FRAME_INDEX: np.arange(n, dtype=np.int32),
        TIMESTAMP: np.asarray(recording.t_s, dtype=np.float64),
        "t_ms": np.round(recording.t_s * 1000).astype(np.int32),
    }
    columns.update({k: v for k, v in recording.values.items() if k != "t_s"})
    for j, name in enumerate(joint_names):
        columns[f"q_{name}_rad"] = recording.q[:, j]
    for j, name in enumerate(joint_names):
        columns[f"q_cmd_{name}_rad"] = recording.q_cmd[:, j]
    return pl.DataFrame(columns)


STANDUP_MCAP_STABILITY = ("com_x_m", "com_z_m", "com_world_x_m", "com_world_y_m",
                          "com_world_z_m", "zmp_x_m", "zmp_y_m", "body_pitch_rad",
                          "body_roll_rad")


def write_episode(episode: McapEpisodeWriter, world: World, rec: Recording,
                  metadata: dict[str, str], tf_max_hz: float = TF_MAX_HZ) -> None:
    """A stand-up episode's Foxglove content (locomo.foxglove), played in `world`: joint
    states, stability values, every link's frame (at most tf_max_hz) and the scene with its
    chair."""
    v = rec.values
    record_episode(
        episode, world.kinematics, scene_boxes(world.env, world.chair_front_edge_x_m), rec.t_s,
        rec.q, np.stack([v["trunk_x_m"], v["trunk_y_m"], v["trunk_world_z_m"]], axis=-1),
        np.stack([v[k] for k in ("trunk_qx", "trunk_qy", "trunk_qz", "trunk_qw")], axis=-1),
        {k: v[k] for k in STANDUP_MCAP_STABILITY}, metadata, tf_max_hz=tf_max_hz)


def run_standup_recorded(metadata: dict[str, str],
                         task: StandupTask) -> tuple[StandupResult, bytes]:
    """run_standup and its MCAP episode, recorded where it ran (a worker process)."""
    result = run_standup(task)
    with McapEpisodeWriter() as episode:
        write_episode(episode, world_for(task.robot, task.env, task.seed), result.recording,
                      metadata)
    return result, episode.data()
