"""Paper 2's runs as tasks: one walk, mode, basic or stock run of a locomotion config in one
world, played and measured. The locomote stage runs them in parallel; locomo.replay and
locomo.tuning re-run single ones, so all three measure a run the same way.
"""

from __future__ import annotations

import functools
import pickle
from collections import OrderedDict
from dataclasses import dataclass, replace
from typing import Any

from locomo.motions.cpg import CpgWalker, CpgWalkParams, WalkerBody
from locomo.motions.locomotion import LocomotionConfig, PageRunConfig, page_library, walk_params
from locomo.motions.mode_metrics import mode_summary, walk_summary
from locomo.motions.pages import PageLibrary
from locomo.motions.play import play, stock_library
from locomo.motions.runner import Trace, run_pages, run_walk
from locomo.parallel import resources
from locomo.robots.roles import hop_knees
from locomo.robots.spec import RobotSpec
from locomo.sim.config import EnvConfig
from locomo.sim.perturb import Perturbation, perturbed
from locomo.sim.world import World

KINDS = ("walk", "mode", "basic", "stock")


@dataclass(frozen=True)
class RunTask:
    kind: str
    name: str
    robot: RobotSpec
    env: EnvConfig
    motion: LocomotionConfig
    seed: int
    perturbation: str | None = None  # the evaluation world it runs in (None: nominal)


def tasks_for(robot: RobotSpec, env: EnvConfig, motion: LocomotionConfig,
              seed: int) -> list[RunTask]:
    """Every run of `motion` (walk_runs, modes, basics, stock, in that order) in this world."""
    names = {"walk": motion.walk_runs, "mode": motion.modes, "basic": motion.basics,
             "stock": motion.played_stock()}
    return [RunTask(kind, name, robot, env, motion, seed)
            for kind in KINDS for name in names[kind]]


class RobotRuns:
    """What every run of one robot and motion config reads and no run changes: the page
    library, the stock motion file's pages, the walking defaults and the walker's body (joint
    roles, leg geometry). Each is
    built on first use; `robot_runs` keeps one per robot and config in a process, so a worker
    builds them once, not once per run."""

    def __init__(self, robot: RobotSpec, motion: LocomotionConfig) -> None:
        self.robot, self.motion = robot, motion

    @functools.cached_property
    def library(self) -> PageLibrary | None:
        return page_library(self.motion, self.robot.joint_names)

    @functools.cached_property
    def stock_library(self) -> PageLibrary:
        """The stock motion file imported for the robot (play.stock_library)."""
        return stock_library(self.robot)

    @functools.cached_property
    def walk_params(self) -> CpgWalkParams:
        return walk_params(self.motion)

    @functools.cached_property
    def walker_body(self) -> WalkerBody:
        return WalkerBody.from_spec(self.robot)

    def walker(self) -> CpgWalker:
        """A new walker (its state is one run's) over the shared parameters and body."""
        return CpgWalker(self.walk_params, self.walker_body)


# The robot and config pairs one process keeps: a run's nominal one and one per evaluation
# perturbation (each scales the robot), with room to spare.
MAX_ROBOT_RUNS = 32


def robot_runs(robot: RobotSpec, motion: LocomotionConfig) -> RobotRuns:
    """This process's RobotRuns for (robot, motion), made on first use."""
    shared = resources().get("robot_runs", OrderedDict)
    # As locomo.episodes.world_for: pickles are the content (equal ones, equal keys); the
    # motion's pages and walking defaults are all RobotRuns reads of it.
    key = (pickle.dumps(robot), pickle.dumps((motion.pages, motion.walk)))
    if key in shared:
        shared.move_to_end(key)
        return shared[key]
    shared[key] = RobotRuns(robot, motion)
    while len(shared) > MAX_ROBOT_RUNS:
        shared.popitem(last=False)
    return shared[key]


def simulate_run(task: RunTask, world: World, trace: Trace) -> dict[str, Any]:
    """Play the run into `trace` and measure it."""
    motion = task.motion
    standing_com_z_m = world.reset("standing").com_z_m
    pieces = robot_runs(task.robot, motion)
    if task.kind == "walk":
        walk = motion.walk_runs[task.name]
        run_walk(world, pieces.library, pieces.walker(), walk, trace)
        return walk_summary(trace.columns, walk.duration_s, motion.fall, walk.phase_kick_s)
    if task.kind == "stock":
        stock = motion.stock[task.name]
        run = stock.page_run()
        played = play(world, pieces.stock_library, run.pages, run.start_posture, run.hold_s,
                      recovery=motion.recovery if stock.recover else None, trace=trace)
        extra = {"played": played.chain, "attempts": played.attempts}
    else:
        run = _page_run(motion, task)
        run_pages(world, pieces.library, run, trace, motion.hand_balance)
        extra = {}
    return mode_summary(trace.columns, run, motion.fall, world.control_dt_s,
                        motion.body_length_m, standing_com_z_m, motion.min_flight_s,
                        weight_n(task.robot, task.env),
                        knees=hop_knees(task.robot)) | extra


def weight_n(robot: RobotSpec, env: EnvConfig) -> float:
    """The model's weight as built (link masses times mass_scale) in the env's gravity."""
    return sum(link.mass_kg for link in robot.links) * robot.mass_scale \
        * env.physics.gravity_mps2


def _page_run(motion: LocomotionConfig, task: RunTask) -> PageRunConfig:
    return motion.modes[task.name] if task.kind == "mode" else motion.basics[task.name]


# what runs in every evaluation world (walks: nominal only)
ROBUST_KINDS = ("mode", "basic", "stock")


def robust_tasks(robot: RobotSpec, env: EnvConfig, motion: LocomotionConfig, seed: int,
                 evaluation: dict[str, Perturbation]) -> list[RunTask]:
    """Every mode, basic and stock run in each evaluation world (those `motion.robust_perturbations`
    names, default all), built as locomo.replay builds a perturbed world."""
    names = list(evaluation) if motion.robust_perturbations is None \
        else motion.robust_perturbations
    unknown = [n for n in names if n not in evaluation]
    if unknown:
        raise ValueError(f"motion.robust_perturbations: {unknown[0]!r} is not in the evaluation "
                         f"set ({', '.join(evaluation)})")
    tasks = []
    for name in names:
        p_robot, p_env, p_seed = perturbed(robot, env, seed, evaluation[name])
        tasks += [replace(task, perturbation=name)
                  for task in tasks_for(p_robot, p_env, motion, p_seed)
                  if task.kind in ROBUST_KINDS]
    return tasks
