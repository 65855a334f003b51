"""Replay a motion from the lake, from its start posture, in one continuous simulation, in the
world its dataset was made in or a changed one (overrides, a named perturbation).

- Paper 1 (`search`, `evaluate` datasets): one search run's keyframes (default: the reported
  motion; an evaluate dataset replays its input search dataset's motion) played from seated
  and judged by the stand-up success test, as the evaluate stage does.
- Paper 2 (`locomote` datasets): one run (walk, mode, basic page or stock run; default every
  run) with its controller re-run closed loop as locomote runs it (the CPG walker with its gyro
  feedback, the motion manager with its ZMP action, Robotis' get-up loop), measured by the same
  functions; a stock run needs the stock motion file the dataset was made with (its sha256).
  Success: the mode held (no fall) and the robot ended standing.

The robot, env and seed come from the dataset card's config. Nothing is written into the lake.
"""

from __future__ import annotations

import copy
import math
import os
import sys
from dataclasses import asdict, dataclass
from typing import Any


def _import_pybullet_quietly() -> None:
    """pybullet's C module writes its build time when imported (to stderr or stdout, depending
    on the build): import it once with both muted, so an error stays one line on stderr and
    --json output stays pure JSON."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = {fd: os.dup(fd) for fd in (1, 2)}
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        for fd in saved:
            os.dup2(devnull, fd)
        import pybullet  # noqa: F401
    finally:
        for fd, copy_fd in saved.items():
            os.dup2(copy_fd, fd)
            os.close(copy_fd)
        os.close(devnull)


_import_pybullet_quietly()

# After the quiet import: these import pybullet.
import numpy as np  # noqa: E402
from hydra.core.override_parser.overrides_parser import OverridesParser  # noqa: E402
from hydra.core.override_parser.types import OverrideType  # noqa: E402
from hydra.errors import HydraException  # noqa: E402
from omegaconf import OmegaConf  # noqa: E402

from locomo.config import compose_config  # noqa: E402
from locomo.episodes import ReplayOutcome, replay_standup, standup_episode  # noqa: E402
from locomo.lake import Dataset, Lake  # noqa: E402
from locomo.motions.locomotion import LocomotionConfig  # noqa: E402
from locomo.motions.mode_metrics import standing_upright  # noqa: E402
from locomo.motions.play import (  # noqa: E402
    STOCK_MOTION_FILE,
    STOCK_SHA256_KEY,
    stock_file_sha256,
)
from locomo.motions.runner import Trace  # noqa: E402
from locomo.motions.runs import RunTask, simulate_run, tasks_for  # noqa: E402
from locomo.motions.standup import StandupLibraryConfig  # noqa: E402
from locomo.robots.roles import legacy_roles  # noqa: E402
from locomo.robots.schema import SchemaError  # noqa: E402
from locomo.robots.spec import RobotSpec  # noqa: E402
from locomo.search.keyframes import keyframes_of  # noqa: E402
from locomo.sim.config import EnvConfig, control_substeps  # noqa: E402
from locomo.sim.perturb import (  # noqa: E402
    SETS,
    Perturbation,
    PerturbationError,
    PerturbationSuite,
    perturbed,
)
from locomo.sim.world import World  # noqa: E402

STANDUP_STAGES = ("search", "evaluate")
LOCOMOTE_STAGE = "locomote"
LAKE_ROOT_KEY = "lake.root"
WORLD_GROUPS = ("robot", "env")  # override keys: <group>.<key>, seed, lake.root
NO_MOTION = "no_motion_found"  # the evaluate stage's reason when the search found nothing


class ReplayError(ValueError):
    """Bad input (an unknown dataset, run, override or perturbation), in one line."""


@dataclass(frozen=True)
class ReplayWorld:
    """What a replay simulates in: the dataset's robot, env and seed, changed as asked."""

    robot: RobotSpec
    env: EnvConfig
    seed: int

    def describe(self) -> dict[str, float | int | str]:
        """The values overrides and perturbations change, as simulated (servo_model: the
        robot's, locomo.sim.servos)."""
        env, physics = self.env, self.env.physics
        return {"friction": env.friction, "chair_friction": env.chair.friction,
                "solver_iterations": physics.solver_iterations,
                "time_step_s": physics.time_step_s, "init_noise_deg": env.init_noise_deg,
                "seed": self.seed, "mass_scale": self.robot.mass_scale,
                "torque_scale": self.robot.torque_scale,
                "servo_model": self.robot.servo_model}


@dataclass(frozen=True)
class Replay:
    """One replayed run: its outcome, the success test's margins (unit in each key) and the
    world it ran in. `summary`: paper 2's measurements of the run, as locomote reports them."""

    dataset: str
    stage: str
    run: str
    success: bool
    reason: str
    margins: dict[str, Any]
    perturbation: str | None
    overrides: tuple[str, ...]
    world: dict[str, float | int | str]
    summary: dict[str, Any] | None = None

    def as_dict(self) -> dict[str, Any]:
        out = asdict(self)
        out["overrides"] = list(self.overrides)
        if self.summary is None:
            del out["summary"]
        return out


@dataclass(frozen=True)
class ReplayContext:
    """What every Replay of one call shares."""

    dataset: str
    stage: str
    perturbation: str | None
    overrides: tuple[str, ...]
    world: dict[str, float | int | str]

    def replay(self, run: str, outcome: ReplayOutcome,
               summary: dict[str, Any] | None = None) -> Replay:
        return Replay(self.dataset, self.stage, run, outcome.success, outcome.reason,
                      outcome.margins, self.perturbation, self.overrides, self.world, summary)


def replay(dataset_id: str, run: str | None = None, overrides: tuple[str, ...] = (),
           perturbation: str | None = None) -> list[Replay]:
    """Replay `run` of the dataset (see the module docstring) in its world with `overrides`
    (`key=value`, Hydra syntax; `lake.root=...` picks the lake) and the named perturbation.
    Every input is checked before anything is simulated (ReplayError, LakeError)."""
    parsed = parse_overrides(overrides)
    root = next((value for key, value, _ in parsed if key == LAKE_ROOT_KEY), None)
    world_overrides = [item for item in parsed if item[0] != LAKE_ROOT_KEY]
    lake = Lake(None if root is None else str(root))  # None: $LOCOMO_LAKE, else data/lake
    dataset = lake.open(dataset_id)
    if dataset.stage not in (*STANDUP_STAGES, LOCOMOTE_STAGE):
        raise ReplayError(f"dataset {dataset.id} is a {dataset.stage} dataset; replays take "
                          f"{', '.join(STANDUP_STAGES)} or {LOCOMOTE_STAGE} datasets")
    world = world_of(dataset.config, world_overrides)
    if perturbation is not None:
        world = perturbed_world(world, dataset.config, perturbation)
    check_control_tick(world)
    context = ReplayContext(dataset.id, dataset.stage, perturbation,
                            tuple(text for _, _, text in world_overrides), world.describe())
    if dataset.stage == LOCOMOTE_STAGE:
        return locomote_replays(dataset, run, world, context)
    search = lake.open(dataset.inputs["search"]) if dataset.stage == "evaluate" else dataset
    return [standup_replay(dataset, search, run, world, context)]


# -- the world: card config, overrides, perturbations ----------------------------------------

def parse_overrides(texts: tuple[str, ...]) -> list[tuple[str, Any, str]]:
    """(key, value, text) of each `key=value` override (Hydra's grammar and value types)."""
    parser = OverridesParser.create()
    parsed = []
    for text in texts:
        try:
            override = parser.parse_override(text)
        except HydraException as error:
            raise ReplayError(f"override {text!r}: {str(error).splitlines()[0]}") from None
        if override.type != OverrideType.CHANGE or override.is_sweep_override():
            raise ReplayError(f"override {text!r}: only key=value is allowed (no +, ~, "
                              "sweeps)")
        parsed.append((override.key_or_group, override.value(), text))
    return parsed


def world_of(config: dict[str, Any], overrides: list[tuple[str, Any, str]]) -> ReplayWorld:
    """The card's robot, env and seed with each override applied and checked in turn, so an
    error names the override that caused it."""
    tree = {"robot": copy.deepcopy(config["robot"]), "env": copy.deepcopy(config["env"]),
            "seed": config["seed"]}
    if "joint_roles" not in tree["robot"]:  # a dataset from before robots declared roles
        tree["robot"]["joint_roles"] = legacy_roles(j["name"] for j in tree["robot"]["joints"])
    world = _checked(tree, "")
    for key, value, text in overrides:
        _assign(tree, key, value, text)
        world = _checked(tree, text)
    return world


def _assign(tree: dict[str, Any], key: str, value: Any, text: str) -> None:
    if key == "seed":
        tree["seed"] = value
        return
    group, _, rest = key.partition(".")
    if group not in WORLD_GROUPS or not rest:
        raise ReplayError(f"override {text!r}: unknown key {key!r}; allowed: "
                          f"{', '.join(f'{g}.<key>' for g in WORLD_GROUPS)}, seed, "
                          f"{LAKE_ROOT_KEY}")
    *parents, leaf = rest.split(".")
    node = tree[group]
    for depth, part in enumerate(parents, start=1):
        if not isinstance(node.get(part), dict):
            raise ReplayError(f"override {text!r}: {group}.{'.'.join(parents[:depth])} is not "
                              "a config group (unknown key)")
        node = node[part]
    node[leaf] = value  # an unknown leaf is refused by the schema check that follows


def _checked(tree: dict[str, Any], text: str) -> ReplayWorld:
    where = f"override {text!r}: " if text else "dataset config: "
    seed = tree["seed"]
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ReplayError(f"{where}seed: expected an integer >= 0, got {seed!r}")
    parts = {}
    for group, schema in (("robot", RobotSpec), ("env", EnvConfig)):
        try:
            parts[group] = schema.from_dict(tree[group])
        except SchemaError as error:
            message = str(error)
            message = message if message.startswith(f"{group}.") else f"{group}.{message}"
            raise ReplayError(f"{where}{message}") from None
    return ReplayWorld(parts["robot"], parts["env"], seed)


def perturbed_world(world: ReplayWorld, config: dict[str, Any], name: str) -> ReplayWorld:
    """The world with the suite's perturbation `name` applied on top."""
    try:
        p = suite_of(config).named(name)
    except PerturbationError as error:
        raise ReplayError(str(error)) from None
    return ReplayWorld(*perturbed(world.robot, world.env, world.seed, p))


def suite_of(config: dict[str, Any]) -> PerturbationSuite:
    """The perturbation suite: each set the card recorded (a search card records the
    acceptance set, an evaluate card both), the default suite's for the others."""
    recorded = {which: config[which] for which in SETS if isinstance(config.get(which), dict)}
    suite = PerturbationSuite(name="recorded") if len(recorded) == len(SETS) \
        else OmegaConf.to_object(compose_config().perturbations)
    for which, perturbations in recorded.items():
        setattr(suite, which, {name: Perturbation(**values)
                               for name, values in perturbations.items()})
    return suite


def check_control_tick(world: ReplayWorld) -> None:
    """The physics step must divide the robot's control tick (the world cannot be built
    otherwise); checked before anything is simulated."""
    try:
        control_substeps(world.robot.control_dt_s, world.env.physics.time_step_s)
    except ValueError as error:
        raise ReplayError(f"env.physics.time_step_s (after overrides and perturbation): "
                          f"{error}") from None


def _structured(schema: type, data: dict[str, Any]) -> Any:
    """A card's config section as its schema dataclass (nested dataclasses, dicts of them)."""
    return OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(schema), data))


# -- paper 1: stand-up motions -----------------------------------------------------------------

def standup_replay(dataset: Dataset, search: Dataset, run: str | None, world: ReplayWorld,
                   context: ReplayContext) -> Replay:
    """The search run's keyframes from seated, with the evaluate stage's episode length and
    success test; a run that found no motion fails as `no_motion_found`, as evaluate says."""
    run = run or search.json("search")["run"]
    keyframes = search_keyframes(search, run, world.robot.joint_names)
    if not keyframes:
        return context.replay(run, ReplayOutcome(False, NO_MOTION, {}))
    library: StandupLibraryConfig = _structured(StandupLibraryConfig, dataset.config["motion"])
    task = standup_episode(world.robot, world.env, world.seed, keyframes, library)
    return context.replay(run, replay_standup(task))


def search_keyframes(search: Dataset, run: str,
                     joint_names: list[str]) -> list[tuple[float, np.ndarray]]:
    """Keyframes of search run `run` (empty if it found no motion). Search datasets before
    schema 5 stored the chosen run's motion only."""
    runs = search.table("searches")["label"].to_list()
    if run not in runs:
        raise ReplayError(f"--run {run!r}: search dataset {search.id} has runs {', '.join(runs)}")
    if "keyframes" not in search.tables():
        chosen = search.json("search")["run"]
        if run != chosen:
            raise ReplayError(f"--run {run!r}: search dataset {search.id} (schema "
                              f"{search.card['schema_version']}) keeps only the chosen run "
                              f"{chosen!r}")
        return keyframes_of(search.table("motion"), joint_names)
    table = search.table("keyframes")
    return keyframes_of(table.filter(table["label"] == run).drop("label"), joint_names)


# -- paper 2: locomotion runs -------------------------------------------------------------------

def locomote_replays(dataset: Dataset, run: str | None, world: ReplayWorld,
                     context: ReplayContext) -> list[Replay]:
    motion: LocomotionConfig = _structured(LocomotionConfig, dataset.config["motion"])
    tasks = pick_runs(tasks_for(world.robot, world.env, motion, world.seed), run, dataset.id)
    if any(task.kind == "stock" for task in tasks):
        check_stock_file(dataset)
    return [context.replay(f"{task.kind}_{task.name}", *locomotion_outcome(task))
            for task in tasks]


def check_stock_file(dataset: Dataset) -> None:
    """The stock motion file is the one the dataset's stock runs played (locomote's reads)."""
    recorded, found = dataset.config.get(STOCK_SHA256_KEY), stock_file_sha256()
    if recorded != found:
        what = "not found" if found is None else f"sha256 {found[:12]}"
        raise ReplayError(f"{STOCK_MOTION_FILE}: {what}, but dataset {dataset.id} played one "
                          f"of sha256 {str(recorded)[:12]}")


def pick_runs(tasks: list[RunTask], run: str | None, dataset_id: str) -> list[RunTask]:
    """Every run, or the one named `run` (its name, or `<kind>_<name>` as the MCAP files)."""
    if run is None:
        return tasks
    matches = [t for t in tasks if run in (t.name, f"{t.kind}_{t.name}")]
    known = ", ".join(f"{t.kind}_{t.name}" for t in tasks)
    if not matches:
        raise ReplayError(f"--run {run!r}: locomote dataset {dataset_id} has runs {known}")
    if len(matches) > 1:
        raise ReplayError(f"--run {run!r} is ambiguous in dataset {dataset_id}; name one of "
                          f"{', '.join(f'{t.kind}_{t.name}' for t in matches)}")
    return matches


def locomotion_outcome(task: RunTask) -> tuple[ReplayOutcome, dict[str, Any]]:
    """Re-run the run as locomote does (fresh world, same simulation and measurements) and
    judge it: held (no fall, physics valid) and ended standing."""
    trace = Trace(task.robot.joint_names)
    with World(task.robot, task.env, seed=task.seed) as world:
        summary = simulate_run(task, world, trace)
        standing_com_z_m = world.reset("standing").com_z_m
    columns = {k: np.asarray(v) for k, v in trace.columns.items()}
    fall = task.motion.fall
    ended_standing = bool(standing_upright(columns, fall, standing_com_z_m)[-1])
    reason = ("blown_up" if summary["blown_up"] else "fell" if summary["fell"]
              else "not_standing" if not ended_standing else "success")
    margins = locomotion_margins(task.kind, columns, summary, standing_com_z_m)
    return ReplayOutcome(reason == "success", reason, margins), summary


def locomotion_margins(kind: str, columns: dict[str, np.ndarray], summary: dict[str, Any],
                       standing_com_z_m: float) -> dict[str, Any]:
    """What decides a run's success, unit in each key: the trunk tilt from vertical and COM
    height at the end (standing: within fall.end_upright_deg, above fall.end_height_fraction),
    the largest tilt of a walk (fall.stand_tilt_deg) or the posture lost in a mode's cycles
    (fall.lost_posture_s), and the ZMP's share of ticks inside the support polygon."""
    tilt_deg = np.degrees(np.arccos(np.clip(columns["trunk_up_z"], -1.0, 1.0)))
    margins: dict[str, Any] = {
        "duration_s": round(float(columns["t_s"][-1]), 3),
        "final_trunk_tilt_deg": round(float(tilt_deg[-1]), 3),
        "final_com_height_fraction": round(float(columns["com_z_m"][-1]) / standing_com_z_m, 4),
        "zmp_in_support_fraction": round(summary["zmp_in_support_fraction"], 4),
    }
    if kind == "walk":
        return margins | {"max_trunk_tilt_deg": round(float(tilt_deg.max()), 3),
                          "forward_m": round(summary["forward_m"], 4),
                          "lateral_drift_m": round(summary["lateral_drift_m"], 4),
                          "heading_change_deg": round(summary["heading_change_deg"], 3)}
    stand_s = summary["time_to_stand_s"]
    if "attempts" in summary:  # a stock run: the get-ups Robotis' loop played
        margins["get_ups"] = len(summary["attempts"])
    return margins | {"cycles": summary["cycles"],
                      "lost_posture_s": round(summary["lost_posture_s"], 3),
                      "time_to_stand_s": None if stand_s is None else round(stand_s, 3),
                      "displacement_m_per_cycle": round(summary["displacement_m_per_cycle"], 4)}


# -- output ----------------------------------------------------------------------------------------

def format_replay(r: Replay) -> str:
    """A few lines: what was replayed, the outcome, the margins."""
    lines = [f"{r.stage} {r.dataset} run {r.run}"
             + (f" perturbation {r.perturbation}" if r.perturbation else "")
             + f": {'success' if r.success else 'FAILED'} ({r.reason})"]
    if r.overrides:
        lines.append(f"  overrides: {' '.join(r.overrides)}")
    lines.append("  world: " + " ".join(f"{k}={_number(v)}" for k, v in r.world.items()))
    width = max((len(k) for k in r.margins), default=0)
    lines += [f"  {k:<{width}}  {_number(v)}" for k, v in r.margins.items()]
    return "\n".join(lines)


def _number(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) and math.isfinite(value) else str(value)
