"""search: guidepost-tracking depth-first search for a stand-up motion in one environment.

Runs the search with all guideposts (mistracking recovery on), with each guidepost subset of the
ablation, the library-unguided baseline (no guideposts; library moves and training envelope) and
the blind baseline (no guideposts, no library, no envelope: paper 1's search in joint space), all
with the same success test, limits, pruning and robust acceptance; with search.optimiser_replays
> 0, where every guided search fails, the optimiser fallback (locomo.search.optimiser) over the
same keyframes and acceptance. Uses the learned guideposts as they are: no re-learning per
environment.
Outputs: `searches` table (one row per run), `keyframes` table (every successful run's keyframes,
by `label`), `motion` table (keyframes of the chosen motion), `search.json` (the chosen run's
summary, the guided node count and the blind budget).
"""

from __future__ import annotations

import math
import re
import time
from collections.abc import Mapping
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
import polars as pl
from omegaconf import DictConfig, OmegaConf

from locomo.config import ConfigError
from locomo.episodes import (
    StandupTask,
    seated_posture,
    standing_trunk_z,
    world_for,
)
from locomo.lake import Dataset, DatasetWriter
from locomo.lake.features import EPISODE_INDEX, Column, TableSchema
from locomo.learn import Guidepost, guideposts_from_records
from locomo.learn.attributes import column_for
from locomo.motions.interpolation import keyframe_trajectory
from locomo.motions.standup import StandupLibraryConfig, leg_pitch_indices, with_held
from locomo.parallel import parallel_map
from locomo.robots.spec import RobotSpec
from locomo.search.acceptance import NominalMargins, RobustAcceptance
from locomo.search.config import DfsConfig
from locomo.search.dfs import (
    LIFT_OFF_M,
    LibraryMoves,
    SearchResult,
    late_rise_nodes,
    level_times_ms,
    search,
)
from locomo.search.keyframes import keyframes_frame, keyframes_schema
from locomo.search.optimiser import KeyframeSpace, cem
from locomo.search.simulator import FootPlantedCom, KinematicSegments, WorldSegments
from locomo.search.stage_config import search_reads
from locomo.sim.config import EnvConfig
from locomo.sim.perturb import Perturbation
from locomo.stages.base import WORLD_KEYS, Stage, StageContext
from locomo.standup_library import final_posture, library_keyframe_times_ms, library_keyframes

UNGUIDED = "unguided"  # the library-unguided baseline (metric keys keep this name)
BLIND = "blind"
OPTIMISER = "optimiser"  # the optimiser fallback (search.optimiser_replays)


def acceptance_set(cfg: DictConfig) -> tuple[Perturbation, ...]:
    """The perturbation suite's acceptance worlds, in config order."""
    return tuple(OmegaConf.to_object(cfg.perturbations).acceptance.values())


@dataclass(frozen=True)
class SearchTask:
    label: str  # "all", a subset such as "GP_1+GP_2", or "unguided"
    robot: RobotSpec
    env: EnvConfig
    library: StandupLibraryConfig
    settings: DfsConfig
    seed: int
    guideposts: tuple[dict, ...]  # records
    target: dict  # GP_F record: the COM of the standing target
    hints: LibraryMoves | None = None  # see played_in
    acceptance: tuple[Perturbation, ...] = ()  # the suite's acceptance set (see acceptance.py)


def subset(guideposts: list[Guidepost], label: str) -> list[Guidepost]:
    if label in (UNGUIDED, BLIND):
        return []
    if label == "all":
        return guideposts
    names = label.split("+")
    return [g for g in guideposts if g.name in names]


def unlearned(guideposts: list[Guidepost], label: str) -> list[str]:
    """Guideposts an ablation subset names that learning did not produce (a slice whose tree
    had no success leaf) or marked unusable: such a subset is not searched."""
    if label in ("all", UNGUIDED, BLIND):
        return []
    known = {g.name for g in guideposts}
    return [name for name in label.split("+") if name not in known]


def run_search(task: SearchTask) -> SearchResult:
    """One search run of the task, with what it cost in this thread (SearchResult.cost: CPU
    seconds of the run, its segments and replays; see SearchCost)."""
    started = time.thread_time()
    # A guidepost learning marked unusable (narrower than the servos can track) is no subgoal.
    learned = [g for g in guideposts_from_records(list(task.guideposts)) if g.usable]
    missing = unlearned(learned, task.label)
    if missing:
        return SearchResult(False, 0, 0, 0.0, skipped=missing)
    robot, env, library, dfs = task.robot, task.env, task.library, task.settings
    world = world_for(robot, env, task.seed)
    problem = search_problem(task)
    physics = sim = WorldSegments(world, robot, env.slope_deg, library.success,
                                  problem.acceptance, task.label)
    if dfs.check == "kinematic":
        sim = KinematicSegments(physics, LIFT_OFF_M)
    start, target = problem.start_q, problem.target_q
    servo = search_servo_limits(robot, dfs)
    guideposts = subset(learned, task.label)
    attrs = {a: column_for(a) for a in ("COM_x", "COM_z")}
    target_com = np.array([c["value"] for c in task.target["conditions"]])
    if task.label == BLIND:  # no training knowledge: the standing COM of this environment
        target_com = sim.predict_com(target[None, :])[0, :2]
    result = search(sim, dfs, start, target, problem.joints, problem.lower_rad,
                    problem.upper_rad, library.duration_ms, guideposts, attrs, target_com,
                    task.hints, servo)
    cost = {"cpu_s": round(time.thread_time() - started, 3), **physics.cost.as_dict()}
    return replace(result, acceptance_s=sim.acceptance.spent_s, cost=cost)


def run_optimiser(task: SearchTask) -> SearchResult:
    """The optimiser fallback (locomo.search.optimiser): a cross-entropy search over the leg
    keyframes at the level times of a search with library moves, from the task's seated start
    to its standing target, judged by the task's robust acceptance, within
    search.optimiser_replays replays (each a node), seeded by the run's seed."""
    started, started_cpu = time.perf_counter(), time.thread_time()
    problem = search_problem(task)
    space = optimiser_space(problem, library_levels_ms(task.settings, task.library))
    found = cem(space, problem.acceptance, task.settings.optimiser_replays, task.seed)
    keyframes = space.keyframes(found.best_x) if found.accepted else []
    cost = {"cpu_s": round(time.thread_time() - started_cpu, 3), "replays": found.replays,
            "replay_cpu_s": round(problem.acceptance.spent_cpu_s, 3)}
    return SearchResult(found.accepted, found.replays, len(keyframes) - 1 if keyframes else 0,
                        time.perf_counter() - started,
                        [(t, q) for t, q in keyframes],
                        budget_exhausted=not found.accepted,
                        acceptance_s=problem.acceptance.spent_s, cost=cost)


def optimiser_space(problem: SearchProblem, levels_ms: list[int]) -> KeyframeSpace:
    """The problem's motions as the optimiser searches them: free leg pitch keyframes at every
    level time but the last, the standing target at the last (also the probe's,
    docs/scripts/map_feasibility.py, and the optimiser's tests)."""
    return KeyframeSpace(problem.start_q, problem.target_q, problem.joints, problem.lower_rad,
                         problem.upper_rad, np.array(levels_ms[:-1]) / 1000,
                         levels_ms[-1] / 1000)


@dataclass(frozen=True)
class SearchProblem:
    """The stand-up problem a search task poses: from the seated start (arms held as the
    library holds them) to the standing target, the leg pitch joints free within their limits,
    a found motion judged by the task's acceptance."""

    start_q: np.ndarray  # full joint vector, rad
    target_q: np.ndarray
    joints: np.ndarray  # (3, 2) indices: hip, knee, ankle pitch x left, right
    lower_rad: np.ndarray  # (3,) the left joints' limits (both legs alike)
    upper_rad: np.ndarray
    acceptance: RobustAcceptance


def search_problem(task: SearchTask) -> SearchProblem:
    """The task's start, target, free joints and their limits, and acceptance (run_search's;
    also docs/scripts/map_feasibility.py's, so that its probe poses the same problem)."""
    robot, env, library = task.robot, task.env, task.library
    acceptance = _acceptance(task)
    names = robot.joint_names
    joints = leg_pitch_indices(robot)
    limits = [robot.joint(names[j[0]]) for j in joints]
    return SearchProblem(with_held(seated_posture(robot, env, task.seed), names, library.hold_deg),
                         final_posture(robot, env, library), joints,
                         np.radians([j.lower_deg for j in limits]),
                         np.radians([j.upper_deg for j in limits]), acceptance)


def _acceptance(task: SearchTask) -> RobustAcceptance:
    robot, env, library, dfs = task.robot, task.env, task.library, task.settings
    nominal = StandupTask(robot, env, task.seed, (), 0.0, library.success,
                          standing_trunk_z(robot, env, task.seed))
    if not dfs.robust_acceptance:
        return RobustAcceptance(nominal, library.settle_ms / 1000)
    return RobustAcceptance(nominal, library.settle_ms / 1000, task.acceptance,
                            NominalMargins(dfs.accept_max_foot_slip_mm,
                                           dfs.accept_both_feet_off_ticks))


@dataclass(frozen=True)
class TrainingOutcomes:
    """What the training motions did: at each of `times_ms`, the COM_x/COM_z each reached
    (`com`: (n_motions, n_times, 2), m), and its label; `episodes` are the motions' indices
    in the training library."""

    times_ms: tuple[int, ...]
    episodes: tuple[int, ...]
    com: np.ndarray
    success: np.ndarray


def training_outcomes(ticks: pl.DataFrame, motions: pl.DataFrame,
                      times_ms: list[int]) -> TrainingOutcomes:
    """The COM each training motion reached at each time (`ticks`) and its label (`motions`).
    Motions ended early by an unstable simulation lack ticks and are left out."""
    at = ticks.filter(pl.col("t_ms").is_in(times_ms))
    complete = at.group_by(EPISODE_INDEX).len().filter(
        pl.col("len") == len(times_ms))[EPISODE_INDEX].to_list()
    at = at.filter(pl.col(EPISODE_INDEX).is_in(complete)).sort(EPISODE_INDEX)
    com = np.stack([at.filter(pl.col("t_ms") == t).select(["com_x_m", "com_z_m"]).to_numpy()
                    for t in times_ms], axis=1) if complete else np.zeros((0, len(times_ms), 2))
    episodes = tuple(sorted(complete))
    success = motions.filter(pl.col(EPISODE_INDEX).is_in(episodes)).sort(EPISODE_INDEX)["success"]
    return TrainingOutcomes(tuple(times_ms), episodes, com, success.to_numpy())


def played_in(trained: TrainingOutcomes, robot: RobotSpec, train_env: EnvConfig,
              env: EnvConfig, library: StandupLibraryConfig, seed: int,
              retarget: str = DfsConfig.retarget,
              retarget_slope: str = DfsConfig.retarget_slope) -> LibraryMoves:
    """The training motions as the search's moves in `env`, retargeted: each motion's middle
    posture, reached from this environment's seated posture and left for its standing posture
    (a lower seat starts more flexed, a slope ends with the ankles turned). Where `retarget`
    reads it relative to the seated posture (seated_relative, below), the middle posture is the
    motion's change of the legs from the training seat's seated posture applied to this seat's
    (standup_library.seated_relative_middles); otherwise it keeps the trained angles. On a
    slope `retarget_slope` may turn its hips or ankles by the slope, so that the trunk or the
    whole body keeps its trained orientation to gravity (standup_library.slope_upright_middles).
    The COM each is expected to reach is the training COM moved by the planted-feet kinematic
    difference between the posture here and in training at that time: exact where both motions
    sit, a guess once they rise (a lower seat holds the pelvis longer than the guess says)."""
    times_s = np.array(trained.times_ms) / 1000

    def postures(where: EnvConfig, relative_to: EnvConfig | None = None,
                 slope_rule: str = "trained") -> np.ndarray:
        motions = library_keyframes(robot, where, library, seed, relative_to, slope_rule)[1]
        # (n_motions, n_times, n_joints)
        return np.stack([keyframe_trajectory(motions[i], times_s) for i in trained.episodes])

    relative = train_env if seated_relative(retarget, env, train_env) else None
    here = postures(env, relative, retarget_slope)
    as_trained = postures(train_env)
    shift = _planted_com(robot, env, here) - _planted_com(robot, train_env, as_trained)
    left = leg_pitch_indices(robot)[:, 0].tolist()
    return LibraryMoves(trained.times_ms, here[..., left], trained.com + shift,
                        trained.episodes, trained.success, library_keyframe_times_ms(library))


def seated_relative(retarget: str, env: EnvConfig, train_env: EnvConfig) -> bool:
    """Whether the library's middle postures are read relative to the seated posture here
    (search.retarget). lower_seat_relative does so on a seat lower than the training one: there
    the legs sit more flexed, and the trained angles would extend the knees and raise the trunk
    while the seat still carries the pelvis, pushing the feet forward; on a higher seat the
    trained angles flex the legs beyond sitting, drawing the feet back, as people do."""
    if retarget == "lower_seat_relative":
        return env.chair_height_mm < train_env.chair_height_mm
    return retarget == "seated_relative"


def _planted_com(robot: RobotSpec, env: EnvConfig, q: np.ndarray) -> np.ndarray:
    flat = q.reshape(-1, q.shape[-1])
    return FootPlantedCom(robot, env.slope_deg)(flat)[:, :2].reshape(*q.shape[:-1], 2)


def labels(dfs: DfsConfig) -> list[str]:
    """The runs searched side by side: the guided ones in fallback order, then the
    library-unguided baseline (the blind one runs after them: its budget depends on them)."""
    runs = fallback_order(dfs)
    return runs + [UNGUIDED] if dfs.run_unguided else runs


def fallback_order(dfs: DfsConfig) -> list[str]:
    """The guided searches in the order the environment's motion is taken from: all guideposts,
    then the ablation subsets naming the most guideposts first (config order among equals)."""
    subsets = [k for k in dict.fromkeys(dfs.ablation) if k != "all"]
    return ["all", *sorted(subsets, key=lambda k: -len(k.split("+")))]


def chosen(results: dict[str, SearchResult], order: list[str]) -> str:
    """The environment's motion: the first successful guided search in fallback order."""
    return next((k for k in order if results[k].success), "all")


def guided_nodes(results: dict[str, SearchResult], order: list[str], pick: str) -> int:
    """What the guided search cost: the nodes of every search tried up to and including the
    one the motion came from (all of them when none succeeded)."""
    tried = order[:order.index(pick) + 1] if results[pick].success else order
    return sum(results[k].nodes_expanded for k in tried)


def blind_budget(dfs: DfsConfig, guided: int, guided_success: bool) -> int:
    """max(node_budget, blind_budget_factor x the guided nodes) where guided succeeded, so a
    blind search failing within it shows guided is that much cheaper; node_budget where guided
    failed (no ratio to test: both get the same budget as the library-unguided search)."""
    if not guided_success:
        return dfs.node_budget
    return max(dfs.node_budget, math.ceil(dfs.blind_budget_factor * guided))


def blind_settings(dfs: DfsConfig, node_budget: int) -> DfsConfig:
    """The blind baseline's search settings: issue 14's blind (the same DFS, its grid children
    by the planted-feet kinematic distance to the standing COM) at its own budget. The late-rise
    pass orders children otherwise (hold-first) and keeps standing reachable at the servo
    limits, so it is not blind's: search.late_rise_share is for the guided and library-unguided
    searches only."""
    return replace(dfs, node_budget=node_budget, late_rise_share=0.0)


SEARCHES = TableSchema("searches", "one row per search run of this environment", (
    Column("label", pl.String, None, "the run: all, an ablation subset such as GP_1+GP_2, "
                                     "unguided (library, no guideposts) or blind"),
    Column("success", pl.Boolean, None, "the run found a motion that passed acceptance"),
    Column("nodes_expanded", pl.Int64, None, "simulated segments and whole-motion replays "
                                             "(nominal and perturbed)"),
    Column("depth", pl.Int64, None, "keyframes of the motion found (0: none)"),
    Column("tracked", pl.String, None, "+-joined guideposts the motion tracked"),
    Column("skipped", pl.String, None, "+-joined guideposts missing (subset not searched)"),
    Column("budget_exhausted", pl.Boolean, None, "the run stopped at its node budget (false "
                                                 "on a failure: the space was exhausted)"),
    Column("node_budget", pl.Int64, None, "the run's node budget"),
))


def tasks_for(cfg: DictConfig, inputs: Mapping[str, Dataset]) -> list[SearchTask]:
    """The environment's searches run side by side, in labels(dfs) order, from its scoped
    config and the stage's inputs (generate, learn): library moves only with
    search.library_moves. The blind search runs after them (build)."""
    robot, env = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env)
    library, dfs = OmegaConf.to_object(cfg.motion), OmegaConf.to_object(cfg.search)
    records = tuple(inputs["learn"].json("guideposts"))
    hints = _hints(cfg, inputs, robot, env, library, dfs, records) if dfs.library_moves \
        else None
    target = inputs["learn"].json("target")
    accept = acceptance_set(cfg)
    return [SearchTask(label, robot, env, library, dfs, cfg.seed, records, target, hints,
                       accept) for label in labels(dfs)]


def search_servo_limits(robot: RobotSpec, dfs: DfsConfig) -> np.ndarray | None:
    """The leg servo limits the search needs (leg_servo_speed_rad_s), or None where it needs
    none: search.reachable_speed=servo keeps standing reachable at them, and so does
    search.late_rise_share > 0 in its late-rise pass."""
    reason = servo_limits_needed_by(dfs.reachable_speed, dfs.late_rise_share)
    return leg_servo_speed_rad_s(robot, reason) if reason else None


def servo_limits_needed_by(reachable_speed: str | None, late_rise_share: float | None) -> str:
    """The setting that makes the search need the servo limits ("" where none does)."""
    if reachable_speed == "servo":
        return "search.reachable_speed=servo"
    if (late_rise_share or 0) > 0:
        return f"search.late_rise_share={late_rise_share:g}"
    return ""


def leg_servo_speed_rad_s(robot: RobotSpec,
                          needed_by: str = "search.reachable_speed=servo") -> np.ndarray:
    """The servo velocity limit of each leg pitch joint (hip, knee, ankle; rad/s), the slower
    leg's where the two differ: the speeds search.reachable_speed=servo (and the late-rise pass)
    keep standing reachable at. A limit that is not a finite positive number is refused, naming
    its key and `needed_by`, the setting that needs it."""
    indices = leg_pitch_indices(robot)
    speeds = np.array([[robot.joints[i].servo.max_velocity_rad_s for i in pair]
                       for pair in indices], dtype=float)
    bad = ~(np.isfinite(speeds) & (speeds > 0))
    if bad.any():
        i = int(indices[bad][0])
        raise ConfigError(f"robot.joints[{i}].servo.max_velocity_rad_s ({robot.joint_names[i]}):"
                          f" {needed_by} needs a finite limit > 0, got "
                          f"{robot.joints[i].servo.max_velocity_rad_s!r}")
    return speeds.min(axis=1)


def build(ctx: StageContext, out: DatasetWriter) -> None:
    cfg = ctx.cfg
    tasks = tasks_for(cfg, ctx.inputs)
    robot, dfs = tasks[0].robot, tasks[0].settings
    runs = [task.label for task in tasks]
    results = dict(zip(runs, parallel_map(run_search, tasks, ctx.workers,
                                          desc=f"search {ctx.environment}",
                                          chunk_size=search_chunk_size(ctx, len(tasks))),
                       strict=True))
    order = fallback_order(dfs)
    pick = chosen(results, order)
    # The guided searches' outcome and cost, fixed before the optimiser can take the pick: an
    # optimiser motion is no guided success (the report tells them apart by search run).
    guided = guided_nodes(results, order, pick)
    guided_success = results[pick].success
    budgets = {k: dfs.node_budget for k in runs}
    if dfs.optimiser_replays and not guided_success:
        budgets[OPTIMISER] = dfs.optimiser_replays
        results[OPTIMISER] = parallel_map(run_optimiser, [replace(tasks[0], label=OPTIMISER)],
                                          ctx.workers, desc=f"optimiser {ctx.environment}")[0]
        if results[OPTIMISER].success:
            pick = OPTIMISER
    if dfs.run_blind:
        budgets[BLIND] = blind_budget(dfs, guided, guided_success)
        blind = blind_settings(dfs, budgets[BLIND])
        # To the run's workers (with the other environments' searches), or here if none.
        results[BLIND] = parallel_map(run_search, [replace(
            tasks[0], label=BLIND, settings=blind, hints=None)],
            ctx.workers, desc=f"blind search {ctx.environment}")[0]
    out.write_table("searches", pl.DataFrame([_row(k, r) | {"node_budget": budgets[k]}
                                              for k, r in results.items()]), SEARCHES)
    out.write_json("timing", {  # measured: wall times, costs (left out of the determinism check)
        "search_s": {k: round(r.search_s, 3) for k, r in results.items()},
        "acceptance_s": {k: round(r.acceptance_s, 3) for k, r in results.items()},
        "cost": {k: r.cost for k, r in results.items()},
        # Which pass found each motion; only with a late-rise pass, so default datasets keep
        # their timing.json as it was.
        **({"late_pass": {k: r.late_pass for k, r in results.items()}}
           if dfs.late_rise_share > 0 else {})})
    out.write_table("keyframes", pl.concat([keyframes_frame(robot.joint_names, r.keyframes, k)
                                            for k, r in results.items()]),
                    keyframes_schema(robot.joint_names))
    best = results[pick]
    out.write_table("motion", keyframes_frame(robot.joint_names, best.keyframes).drop("label"),
                    keyframes_schema(robot.joint_names, labelled=False))
    out.write_json("search", {"environment": ctx.environment, "run": pick, **_row(pick, best),
                              "guided_nodes": guided, "fallback_order": order})


def search_chunk_size(ctx: StageContext, n_tasks: int) -> int:
    """Searches per worker task: an environment's searches share most of their segments
    (WorldSegments' memo, per process: search_memos), so they go to as few workers as leave
    none idle: one when the run's environments (searched side by side) outnumber the workers."""
    environments = len(ctx.cfg.get("environments") or {}) or 1
    return math.ceil(n_tasks / max(1, ctx.workers // environments))


def library_levels_ms(dfs: DfsConfig, library: StandupLibraryConfig) -> list[int]:
    """The level times of a search with library moves (locomo.search.dfs.level_times_ms): every
    step_ms and, with search.library_levels, the library motions' own keyframe times."""
    return level_times_ms(dfs, library.duration_ms, library_keyframe_times_ms(library))


def _hints(cfg: DictConfig, inputs: Mapping[str, Dataset], robot: RobotSpec, env: EnvConfig,
           library: StandupLibraryConfig, dfs: DfsConfig, guideposts: tuple[dict, ...]
           ) -> LibraryMoves:
    """Library moves played in the searched environment (see played_in) at every level time,
    every guidepost's time and the motion's end (the times the search orders candidates by)."""
    times = sorted({*library_levels_ms(dfs, library), library.duration_ms,
                    *(int(g["t_ms"]) for g in guideposts)})
    generated = inputs["generate"]
    ticks = generated.lazy("ticks").filter(pl.col("t_ms").is_in(times)).collect()
    trained = training_outcomes(ticks, generated.table("motions"), times)
    if not trained.episodes:  # check_levels_on_ticks keeps every level on the ticks
        raise ValueError(f"search: no training motion has ticks at all of {times} ms")
    train_env = OmegaConf.to_object(cfg.train_env)
    return played_in(trained, robot, train_env, env, library, cfg.seed, dfs.retarget,
                     dfs.retarget_slope)


def _row(label: str, r: SearchResult) -> dict[str, Any]:
    return {"label": label, "success": r.success, "nodes_expanded": r.nodes_expanded,
            "depth": r.depth,
            "tracked": "+".join(r.tracked), "skipped": "+".join(r.skipped),
            "budget_exhausted": r.budget_exhausted}


def check_ablation(cfg: DictConfig) -> None:
    """Ablation labels are `all` or `+`-joined guidepost names GP_<k> (a subset naming a
    guidepost that learning did not produce is reported as not searched)."""
    for label in OmegaConf.select(cfg, "search.ablation", default=None) or []:
        names = [] if label == "all" else str(label).split("+")
        bad = [n for n in names if not re.fullmatch(r"GP_[1-9][0-9]*", n)]
        if bad:
            raise ConfigError(f"search.ablation: {label!r} names {bad}; allowed: 'all' or "
                              "'+'-joined guidepost names such as GP_1+GP_3")


def check_reachable_speed(cfg: DictConfig) -> None:
    """With search.reachable_speed=servo or search.late_rise_share > 0 every leg pitch servo
    has a usable speed limit (leg_servo_speed_rad_s), checked before any stage runs."""
    reason = servo_limits_needed_by(OmegaConf.select(cfg, "search.reachable_speed", default=None),
                                    OmegaConf.select(cfg, "search.late_rise_share", default=0))
    if reason:
        leg_servo_speed_rad_s(OmegaConf.to_object(cfg.robot), reason)


def check_late_rise_share(cfg: DictConfig) -> None:
    """A late-rise share too small to buy the second pass one node of search.node_budget would
    change the dataset ids and search as if it were 0: refused."""
    share = OmegaConf.select(cfg, "search.late_rise_share", default=0) or 0
    budget = OmegaConf.select(cfg, "search.node_budget", default=None)
    if share > 0 and budget is not None and not late_rise_nodes(
            DfsConfig(node_budget=budget, late_rise_share=share)):
        raise ConfigError(f"search.late_rise_share={share:g} buys no node of "
                          f"search.node_budget={budget}: use 0 or at least {1 / budget:g}")


def check_optimiser_replays(cfg: DictConfig) -> None:
    """An optimiser budget too small for one whole acceptance (the nominal replay and every
    acceptance world's) can accept nothing yet changes the dataset ids: refused."""
    replays = OmegaConf.select(cfg, "search.optimiser_replays", default=0) or 0
    robust = OmegaConf.select(cfg, "search.robust_acceptance", default=True)
    worlds = len(OmegaConf.select(cfg, "perturbations.acceptance", default=None) or {}) \
        if robust else 0
    if 0 < replays < 1 + worlds:
        raise ConfigError(f"search.optimiser_replays={replays} must be 0 or at least 1 + the "
                          f"acceptance set's size ({1 + worlds}): one whole acceptance")


def check_levels_on_ticks(cfg: DictConfig) -> None:
    """Every level time of a search with library moves is a control tick: the library's moves
    are looked up in the recorded ticks there (_hints), and a level between two ticks would
    leave the search without its library. Names the key the level comes from."""
    if not OmegaConf.select(cfg, "search.library_moves", default=False):
        return
    tick_ms = 1000 * float(cfg.robot.control_dt_s)
    dfs, library = OmegaConf.to_object(cfg.search), OmegaConf.to_object(cfg.motion)
    steps = level_times_ms(replace(dfs, library_levels=False), library.duration_ms)
    for t_ms in library_levels_ms(dfs, library):
        if abs(t_ms / tick_ms - round(t_ms / tick_ms)) > 1e-6:
            key, value = (("search.step_ms", dfs.step_ms) if t_ms in steps
                          else ("motion.duration_ms", library.duration_ms)
                          if t_ms == library.duration_ms
                          else ("motion.middle_at_ms", library.middle_at_ms))
            raise ConfigError(f"{key}={value} is not on the control ticks; allowed: a "
                              f"multiple of robot.control_dt_s ({tick_ms:g} ms)")


# 7: declared tables; reads generate's episode_index.
# 8: reads robot.joint_roles (issue 18).
# 9: library moves retargeted relative to the seated posture on lower seats (search.retarget).
# 10: a level at the library's own keyframe times (search.library_levels); grid steps scale
#     with a level's duration.
# 11: on a sloped floor the library's middle postures have their ankles turned by the slope
#     (search.retarget_slope: upright).
# 12: a segment or nominal acceptance replay that blows up moves the search to a fresh world
#     (results can differ from 11 only where a blow-up happened); timing.json's `cost` gains
#     worlds_left and states_rebuilt.
# (12, unchanged: search.reachable_speed, added at move_set, is left out of the reads there,
#  locomo.reads.ADDED_AT_DEFAULT; servo gives datasets of their own ids.)
# (12, unchanged: search.late_rise_share, added at 0, is left out of the reads there, likewise;
#  any other share gives datasets of their own ids, and timing.json a `late_pass` per run.)
# (12, unchanged: search.optimiser_replays, added at 0, likewise; above 0 an environment whose
#  guided searches all fail gets an `optimiser` row, keyframes and, if it found one, motion.)
STAGE = Stage(name="search", schema_version=12, inputs=("generate", "learn"),
              reads=search_reads, build=build, per_environment=True,
              checks=(check_ablation, check_levels_on_ticks, check_reachable_speed,
                      check_late_rise_share, check_optimiser_replays),
              catalogue_keys=(*WORLD_KEYS, "search.node_budget"))
