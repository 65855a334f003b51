"""A smoke test over everything locomo knows by name (like mujoco_playground's over its registry):
every registered plugin loads, every stage, report, learner and executor is usable, every robot
config builds its URDF, every env config builds a world, every experiment composes and
validates through the real configs. The lists come from locomo.plugins and conf/ at collection
time, so a newly registered plugin or a new config file is tested without editing this file."""

from __future__ import annotations

import inspect
import json
from pathlib import Path

import numpy as np
import pybullet as p
import pytest
from omegaconf import DictConfig, OmegaConf

from locomo.config import CONF_DIR, compose_config, validate
from locomo.learn.learners import STAGE_SECTIONS, build_learner, learner_keys
from locomo.parallel import parallel_map
from locomo.plugins import EXECUTORS, LEARNERS, REPORTS, ROBOTS, STAGES, registries
from locomo.report.prerequisites import Prerequisites
from locomo.stages import Stage

EXPERIMENTS = sorted(f.stem for f in (CONF_DIR / "experiment").glob("*.yaml"))
ROBOT_CONFIGS = sorted(f.stem for f in (CONF_DIR / "robot").glob("*.yaml"))
ENV_CONFIGS = sorted(f.stem for f in (CONF_DIR / "env").glob("*.yaml"))
ROBOT_NAMES = ROBOTS.names()
# A robot's optional per-experiment defaults (docs/guide.md, adding a robot): each present file
# gets its short smoke run below.
WALKING = [name for name in ROBOT_NAMES if (CONF_DIR / f"motion/robot_walk/{name}.yaml").is_file()]
STANDING_UP = [name for name in ROBOT_NAMES
               if (CONF_DIR / f"motion/robot_standup/{name}.yaml").is_file()]
SHORT_WALK_S = 2.0  # Eq. 4 reaches full amplitude in ~1.2 s: the walk is under way by then
ENTRIES = [(kind, name) for kind, registry in sorted(registries().items()) for name in registry]
# Executors whose start-up alone takes seconds (a local Ray instance: ~15 s here) run with -m slow.
SLOW_TO_START = {"ray"}


def _composed(overrides: tuple[str, ...], cache: dict = {}) -> DictConfig:  # noqa: B006
    """compose_config, each distinct composition once per session (~0.5 s each)."""
    if overrides not in cache:
        cache[overrides] = compose_config(overrides)
    return cache[overrides].copy()


def _experiments_running(stage: str) -> list[str]:
    return [name for name in EXPERIMENTS
            if stage in _composed((f"+experiment={name}",)).pipeline]


def test_everything_has_entries() -> None:
    assert EXPERIMENTS and ROBOT_CONFIGS and ENV_CONFIGS
    assert {"stage", "report", "learner", "executor"} <= set(registries())


@pytest.mark.parametrize(("kind", "name"), ENTRIES, ids=[f"{k}:{n}" for k, n in ENTRIES])
def test_every_registered_target_loads(kind: str, name: str) -> None:
    assert registries()[kind].get(name) is not None


@pytest.mark.parametrize("name", STAGES.names())
def test_stage_is_declared_and_run_by_an_experiment(name: str) -> None:
    stage = STAGES.get(name)
    assert isinstance(stage, Stage) and stage.name == name  # the name its datasets carry
    assert isinstance(stage.schema_version, int) and stage.schema_version >= 1
    assert all(needed in STAGES for needed in stage.inputs), stage.inputs
    assert all(callable(check) for check in stage.checks)
    experiments = _experiments_running(name)
    assert experiments, f"stage {name}: no experiment in conf/experiment runs it"
    # The config subset hashed into its dataset ids is plain data.
    read = stage.reads(_composed((f"+experiment={experiments[0]}",)))
    assert isinstance(read, dict) and json.dumps(read, sort_keys=True)


@pytest.mark.parametrize("name", REPORTS.names())
def test_report_builds_from_datasets_and_states_its_needs(name: str) -> None:
    module = REPORTS.get(name)
    assert list(inspect.signature(module.build).parameters) == ["cfg", "datasets", "run_dir"]
    needs = getattr(module, "PREREQUISITES", Prerequisites())
    assert isinstance(needs, Prerequisites)
    assert all(stage in STAGES for stage in needs.stages)
    assert any(_composed((f"+experiment={e}",)).report == name for e in EXPERIMENTS), \
        f"report {name}: no experiment in conf/experiment names it"


def _tiny_dataset(seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """40 motions, two COM-like attributes; success iff the first is above 0.01."""
    X = np.random.default_rng(seed).uniform(-0.03, 0.05, size=(40, 2))
    return X, np.where(X[:, 0] > 0.01, "success", "failure")


@pytest.mark.parametrize("name", LEARNERS.names())
def test_learner_fits_a_tiny_dataset_from_its_config(name: str) -> None:
    """conf/learner/<name>.yaml holds only settings the learner has, and the estimator built
    from it learns a one-threshold rule."""
    group = OmegaConf.to_container(_composed((f"learner={name}",)).learner)
    assert set(group) - {"name"} - STAGE_SECTIONS <= set(learner_keys(name))
    X, y = _tiny_dataset()
    model = build_learner(group).fit(X, y, feature_names=["COM_x", "COM_z"])
    X_test, y_test = _tiny_dataset(seed=1)
    assert np.mean(model.predict(X_test) == y_test) >= 0.9
    assert model.learned_tree_.feature_names == ["COM_x", "COM_z"]


@pytest.mark.parametrize("name", [
    pytest.param(name, marks=pytest.mark.slow) if name in SLOW_TO_START else name
    for name in EXECUTORS.names()])
def test_executor_runs_tasks_in_order(name: str) -> None:
    """One worker: the local executor runs the tasks in this process (its process pool, whose
    spawn costs seconds, is tests/test_worker_pool.py's)."""
    tasks = [-3, 1, -2, 5]  # abs: a function every worker can import (Ray's too)
    try:
        assert parallel_map(abs, tasks, workers=1, executor=name, progress=False,
                            chunk_size=1) == [3, 1, 2, 5]
    finally:
        if name == "ray":
            import ray

            ray.shutdown()
    cfg = _composed((f"executor={name}",))
    validate(cfg)
    assert cfg.executor.name == name  # conf/executor/<name>.yaml selects it


@pytest.mark.parametrize("name", ROBOT_CONFIGS)
def test_robot_config_builds_its_urdf(name: str, tmp_path: Path,
                                      monkeypatch: pytest.MonkeyPatch) -> None:
    from locomo.robots import urdf_path

    monkeypatch.setenv("LOCOMO_CACHE", str(tmp_path))
    spec = OmegaConf.to_object(_composed((f"robot={name}",)).robot)
    spec.validate()
    assert spec.name == name
    client = p.connect(p.DIRECT)
    try:
        body = p.loadURDF(str(urdf_path(spec)), physicsClientId=client)
        joints = [p.getJointInfo(body, i, physicsClientId=client)
                  for i in range(p.getNumJoints(body, physicsClientId=client))]
        moving = [info[1].decode() for info in joints if info[2] != p.JOINT_FIXED]
    finally:
        p.disconnect(client)
    assert sorted(moving) == sorted(joint.name for joint in spec.joints)


def test_robot_configs_are_the_registered_robots_each_named_as_its_file() -> None:
    """conf/robot/<name>.yaml exists exactly for the registered robots, and its `name:` is
    <name> (a copy that keeps another robot's name would run that robot's postures)."""
    assert ROBOT_CONFIGS == ROBOT_NAMES
    for stem in ROBOT_CONFIGS:
        assert OmegaConf.load(CONF_DIR / "robot" / f"{stem}.yaml").name == stem


@pytest.mark.parametrize(("piece", "tested"), [("robot_walk", WALKING),
                                               ("robot_standup", STANDING_UP)])
def test_every_robot_piece_file_gets_its_smoke_run(piece: str, tested: list[str]) -> None:
    """The smoke runs below are collected from the piece files, so a piece named after no
    registered robot, or a folder the glob no longer finds, would silently test nothing."""
    files = sorted(f.stem for f in (CONF_DIR / "motion" / piece).glob("*.yaml"))
    assert files, f"no conf/motion/{piece}/*.yaml found"
    assert sorted(tested) == files


@pytest.mark.parametrize("name", WALKING)
def test_robot_with_walking_defaults_walks_a_moment(name: str) -> None:
    """`+experiment=walk robot=NAME`'s forward run, shortened: the CPG walk drives the robot's
    own leg joints (through its roles) and moves it forward without a fall."""
    from dataclasses import replace

    from locomo.motions.cpg import CpgWalker, WalkerBody
    from locomo.motions.locomotion import page_library, walk_params
    from locomo.motions.mode_metrics import walk_summary
    from locomo.motions.runner import Trace, run_walk
    from locomo.robots.roles import LEG_ROLES, SIDES, side_role
    from locomo.sim import World

    cfg = _composed(("+experiment=walk", f"robot={name}"))
    validate(cfg)
    robot, env = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env)
    motion = OmegaConf.to_object(cfg.motion)
    run = replace(motion.walk_runs["forward"], duration_s=SHORT_WALK_S, stop_s=0.5)
    trace = Trace(robot.joint_names)
    with World(robot, env, seed=0) as world:
        walker = CpgWalker(walk_params(motion), WalkerBody.from_spec(robot))
        run_walk(world, page_library(motion, robot.joint_names), walker, run, trace)
    summary = walk_summary(trace.columns, run.duration_s, motion.fall, run.phase_kick_s)
    assert not summary["fell"] and summary["forward_m"] > 0.05  # darwin_op 0.19 m, op3 0.12 m
    legs = [robot.role(side_role(side, role)) for side in SIDES for role in LEG_ROLES]
    assert all(np.ptp(trace.columns[f"q_cmd_{joint}_rad"]) > 0 for joint in legs)


@pytest.mark.parametrize("name", STANDING_UP)
def test_robot_with_standup_defaults_runs_training_motions(name: str) -> None:
    """`+experiment=standup robot=NAME`'s first two training motions, simulated on its
    training chair without the physics breaking."""
    from locomo.episodes import run_standup
    from locomo.stages.generate import library_tasks

    cfg = _composed(("+experiment=standup", f"robot={name}", "motion.n_motions=2"))
    validate(cfg)
    robot, env = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.train_env)
    _, tasks = library_tasks(robot, env, OmegaConf.to_object(cfg.motion), 0)
    results = [run_standup(task) for task in tasks]
    assert all(r.outcome.reason != "sim_unstable" and len(r.recording.t_s) for r in results)


@pytest.mark.parametrize("name", STANDING_UP)
def test_standup_middle_postures_are_within_the_joint_limits(name: str) -> None:
    """The stand-up box and the middle keyframes against the robot's joint limits (its robot
    config, from its URDF or CAD), not against the box the postures are sampled from."""
    from locomo.motions.standup import BOX_KEYS, leg_pitch_indices
    from locomo.stages.generate import library_tasks

    cfg = _composed(("+experiment=standup", f"robot={name}", "motion.n_motions=24"))
    robot, env = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.train_env)
    library = OmegaConf.to_object(cfg.motion)
    lower_deg = np.array([joint.lower_deg for joint in robot.joints])
    upper_deg = np.array([joint.upper_deg for joint in robot.joints])
    legs = leg_pitch_indices(robot)  # (3, 2): hip, knee, ankle pitch x left, right
    box = np.array([getattr(library, key) for key in BOX_KEYS])  # (3, 2) low, high
    # Every posture the box can give (its corners bound it) is one each leg joint can take.
    assert (lower_deg[legs] <= box.min(1, keepdims=True)).all(), (box, lower_deg[legs])
    assert (box.max(1, keepdims=True) <= upper_deg[legs]).all(), (box, upper_deg[legs])
    # The motions' middle keyframes (the sampled legs, the held joints, the rest as seated;
    # the seated angles are measured, so within a settling error of the limits).
    middles, tasks = library_tasks(robot, env, library, 0)
    middle_deg = np.degrees([task.keyframes[1][1] for task in tasks])
    assert np.allclose(middle_deg[:, legs], middles[:, :, None])
    assert ((lower_deg - 1e-4 <= middle_deg) & (middle_deg <= upper_deg + 1e-4)).all()


@pytest.mark.parametrize("name", ENV_CONFIGS)
def test_env_config_builds_a_world(name: str) -> None:
    """The default robot stands in the env's world for 20 ticks without falling."""
    from locomo.sim import World

    cfg = _composed((f"env={name}",))
    validate(cfg)
    env, robot = OmegaConf.to_object(cfg.env), OmegaConf.to_object(cfg.robot)
    with World(robot, env) as world:
        standing_z_m = world.reset("standing").com_z_m
        for _ in range(20):
            values = world.step()
    assert values.com_z_m > 0.9 * standing_z_m


@pytest.mark.parametrize("name", EXPERIMENTS)
def test_experiment_composes_and_validates(name: str) -> None:
    """What `python -m locomo +experiment=NAME` checks before its first stage: the values, the
    stages' declared checks, the stage order and the report's needs."""
    from locomo.run import check_prerequisites

    cfg = _composed((f"+experiment={name}",))
    validate(cfg)
    check_prerequisites(cfg)
    assert cfg.pipeline, f"experiment {name} runs no stage"
    assert cfg.report == "none" or cfg.report in REPORTS
