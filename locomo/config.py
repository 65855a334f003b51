"""Structured-config schemas (Hydra ConfigStore) and the value checks run right after composition.

Types and unknown keys are checked by Hydra while it composes (the schemas below). Each key's
allowed values live on its schema dataclass (`RANGES`, locomo.ranges), and `validate` checks
every composed node against its schema's rules; checks that only a stage needs are declared by
that stage (`Stage.checks`) and run for the stages in `pipeline` only. So a bad value fails
before any stage runs, with one line naming the key.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any, ClassVar

from hydra.core.config_store import ConfigStore
from omegaconf import MISSING, DictConfig, OmegaConf

from locomo.plugins import EXECUTORS, STAGES, register_plugins, registries
from locomo.ranges import Range, Registered, Rule, check


class ConfigError(ValueError):
    """A composed config value is out of its allowed range."""


@dataclass
class LakeConfig:
    root: str = "data/lake"
    reuse: bool = True
    mcap: bool = False


@dataclass
class VizConfig:
    """rerun replays written into the run directory (locomo.viz) for these stages' episodes."""

    rerun: bool = True
    stages: list[str] = field(default_factory=lambda: ["evaluate", "locomote"])

    RANGES: ClassVar[dict[str, Rule]] = {"stages": Registered(STAGES)}


@dataclass
class ExecutorConfig:
    """Where a stage's episodes run (conf/executor/*.yaml): `local` (this machine's process
    pool) or `ray` (Ray tasks); a name in locomo.plugins.EXECUTORS."""

    name: str = "local"

    RANGES: ClassVar[dict[str, Rule]] = {"name": Registered(EXECUTORS)}


@dataclass
class LocomoConfig:
    robot: Any = MISSING
    env: Any = MISSING
    train_env: Any = MISSING
    motion: Any = MISSING
    learner: Any = MISSING
    search: Any = MISSING
    perturbations: Any = MISSING
    experiment: str = "none"
    pipeline: list[str] = field(default_factory=list)
    # Environment name -> overrides of `env` keys; empty = just `env` (see locomo.pipeline).
    environments: dict[str, Any] = field(default_factory=dict)
    # Which report (locomo.plugins.REPORTS) turns the datasets into metrics.json and report.md.
    report: str = "none"
    seed: int = 0
    workers: int | None = None
    executor: ExecutorConfig = field(default_factory=ExecutorConfig)
    # A team's own plugins, registered at start: kind -> name -> "package.module:attribute",
    # e.g. {learner: {majority: "my_team.learners:Majority"}} (docs/guide.md).
    plugins: dict[str, dict[str, str]] = field(default_factory=dict)
    lake: LakeConfig = field(default_factory=LakeConfig)
    viz: VizConfig = field(default_factory=VizConfig)

    RANGES: ClassVar[dict[str, Rule]] = {
        "workers": Range(1, None),
        "seed": Range(0, None),
        "pipeline": Registered(STAGES),
    }


def _lookup(cfg: DictConfig, key: str) -> Any:
    return OmegaConf.select(cfg, key, default=None, throw_on_missing=False)


def check_schema_ranges(cfg: DictConfig) -> None:
    """Every key against its schema's RANGES (group options by the schema they composed from)."""
    check(cfg, LocomoConfig, "", ConfigError)


def check_environments(cfg: DictConfig) -> None:
    """`environments.<name>` overrides name env keys, each within the env schema's range."""
    from locomo.sim.config import EnvConfig

    for name, overrides in cfg.environments.items():
        for key in overrides:
            if key not in cfg.env:
                raise ConfigError(f"environments.{name}.{key}: unknown env key")
        check(overrides, EnvConfig, f"environments.{name}.", ConfigError)


def check_plugins(cfg: DictConfig) -> None:
    """Register the config's own plugins and import each now, so a wrong target stops the run
    at start, naming its key."""
    plugins = OmegaConf.to_container(cfg.plugins) if "plugins" in cfg else {}
    try:
        for kind, name in register_plugins(plugins):
            _import_plugin(kind, name)
    except ValueError as error:
        raise ConfigError(str(error)) from None


def _import_plugin(kind: str, name: str) -> None:
    registry = registries()[kind]
    try:
        registry.get(name)
    except Exception as error:  # a team's module may fail in any way while it is imported
        target = registry.target(name)
        registry.unregister(name)
        raise ConfigError(f"plugins.{kind}.{name}: cannot load {target!r} "
                          f"({type(error).__name__}: {error})") from None


def stage_checks(pipeline: Sequence[str]) -> list[Callable[[DictConfig], None]]:
    """The checks the pipeline's stages declare (Stage.checks), each once, in pipeline order."""
    checks: list[Callable[[DictConfig], None]] = []
    for name in pipeline:
        checks += [check for check in STAGES.get(name).checks if check not in checks]
    return checks


def check_lake_root(cfg: DictConfig) -> None:
    """lake.root must be a writable folder (or creatable): checked before anything else runs,
    by making it and writing a probe file there (the run writes there next)."""
    from locomo.lake import LakeError
    from locomo.lake.lake import check_root

    root = _lookup(cfg, "lake.root")
    if root is None:
        return
    try:
        check_root(Path(str(root)).expanduser().absolute(), write_probe=True)
    except LakeError as error:
        raise ConfigError(f"lake.root: {error}") from None


def check_standup_motion(cfg: DictConfig) -> None:
    """generate's motion check (Stage.checks): a stand-up library the robot can run (its
    posture box, leg-pitch roles and held joints; locomo.motions.standup.check_robot_has)."""
    from locomo.motions.standup import StandupLibraryConfig, check_robot_has

    _check_motion(cfg, "generate", StandupLibraryConfig, check_robot_has)


def check_locomotion_motion(cfg: DictConfig) -> None:
    """locomote's motion check (Stage.checks): a locomotion library whose pages and runs the
    robot can play (locomo.motions.locomotion.check_locomotion)."""
    from locomo.motions.hand_balance import HandBalanceConfig
    from locomo.motions.locomotion import LocomotionConfig, check_locomotion

    _check_motion(cfg, "locomote", LocomotionConfig, check_locomotion)
    # Hydra's `+key=` adds a key even to a structured node, and to_object then drops it: a
    # misspelt gain would run silently at its default.
    allowed = {f.name for f in fields(HandBalanceConfig)}
    unknown = sorted(set(cfg.motion.hand_balance) - allowed)
    if unknown:
        raise ConfigError(f"motion.hand_balance.{unknown[0]}: unknown key "
                          f"(allowed: {sorted(allowed)})")


def _check_motion(cfg: DictConfig, stage: str, library: type,
                  check_robot: Callable[[Any, Any], None]) -> None:
    """The run's motion is the `library` the stage runs, and `check_robot(motion, robot)`
    passes on the plain dataclasses: the motion's own values and what it needs of the robot.
    Its ValueError (PageLibraryError, MissingRole, ...) becomes one ConfigError line."""
    kind = OmegaConf.get_type(cfg, "motion")
    if not (isinstance(kind, type) and issubclass(kind, library)):
        name = getattr(kind, "__name__", kind)
        raise ConfigError(f"motion: stage {stage} runs a {library.__name__}, not a {name}")
    try:
        check_robot(OmegaConf.to_object(cfg.motion), OmegaConf.to_object(cfg.robot))
    except ValueError as error:
        raise ConfigError(str(error)) from None


def check_perturbations(cfg: DictConfig) -> None:
    """The perturbation suite perturbs, keeps the control tick whole and keeps its acceptance
    and evaluation sets disjoint (locomo.sim.perturb.check_suite)."""
    from locomo.sim.perturb import PerturbationError, check_suite

    if _lookup(cfg, "perturbations") is None or _lookup(cfg, "robot.control_dt_s") is None:
        return
    try:
        check_suite(OmegaConf.to_object(cfg.perturbations), cfg.robot.control_dt_s,
                    cfg.env.physics.time_step_s, cfg.env.init_noise_deg)
    except PerturbationError as error:
        raise ConfigError(str(error)) from None


def check_robot_file(cfg: DictConfig, robot_choice: str | None) -> None:
    """The robot config chosen (`robot=NAME`: conf/robot/NAME.yaml) names the robot NAME, so a
    copied file that keeps another robot's `name:` stops at start instead of running that robot
    under a new file name."""
    name = _lookup(cfg, "robot.name")
    if robot_choice is not None and name is not None and name != robot_choice:
        raise ConfigError(f"robot.name={name!r} differs from its config file robot/"
                          f"{robot_choice}.yaml; a robot config's name is its file's name")


def validate(cfg: DictConfig) -> None:
    """Raise ConfigError (one line, naming the key) on the first bad value."""
    check_plugins(cfg)
    check_schema_ranges(cfg)
    check_environments(cfg)
    check_perturbations(cfg)
    check_lake_root(cfg)
    for stage_check in stage_checks(cfg.pipeline):
        stage_check(cfg)


CONF_DIR = Path(__file__).resolve().parents[1] / "conf"


def compose_config(overrides: Sequence[str] = (), hydra_config: bool = False) -> DictConfig:
    """The primary config with these overrides, composed as `python -m locomo` would (for
    scripts and tests); `hydra_config` keeps the `hydra` node (launcher, sweeper, ...)."""
    from hydra import compose, initialize_config_dir

    register_schemas()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        return compose(config_name="config", overrides=list(overrides),
                       return_hydra_config=hydra_config)


def register_schemas() -> None:
    """Register the primary schema and the per-group schemas that conf/ files extend."""
    cs = ConfigStore.instance()
    cs.store(name="locomo_schema", node=LocomoConfig)
    for group, name, node in _group_schemas():
        cs.store(group=f"schema/{group}", name=name, node=node)


def _group_schemas() -> list[tuple[str, str, type]]:
    from locomo.learn.config import C45LearnerConfig, CartLearnerConfig
    from locomo.motions.locomotion import LocomotionConfig
    from locomo.motions.standup import StandupLibraryConfig
    from locomo.robots.spec import RobotSpec
    from locomo.search.config import DfsConfig
    from locomo.sim.config import EnvConfig
    from locomo.sim.perturb import PerturbationSuite

    return [
        ("perturbations", "suite", PerturbationSuite),
        ("robot", "robot", RobotSpec),
        ("env", "env", EnvConfig),
        ("learner", "c45", C45LearnerConfig),
        ("learner", "cart", CartLearnerConfig),
        ("search", "dfs", DfsConfig),
        ("motion", "standup", StandupLibraryConfig),
        ("motion", "locomotion", LocomotionConfig),
    ]
