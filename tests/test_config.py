"""The Hydra configs compose, validate and convert into their typed schemas (every group option,
every experiment), and `locomo.config.validate` rejects out-of-range values with a message that
names the key, the value and the allowed range."""

from __future__ import annotations

import copy
import re
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
import yaml
from hydra import compose, initialize_config_dir
from omegaconf import DictConfig, OmegaConf

from locomo.config import ConfigError, LocomoConfig, register_schemas, validate
from locomo.learn.config import C45LearnerConfig, CartLearnerConfig
from locomo.motions.locomotion import LocomotionConfig
from locomo.motions.standup import StandupLibraryConfig
from locomo.robots.spec import RobotSpec, load_robot_spec
from locomo.search.config import DfsConfig
from locomo.sim.config import EnvConfig, load_env_config
from locomo.stages import stage_names

CONF_DIR = Path(__file__).resolve().parents[1] / "conf"
GROUPS = ("robot", "env", "train_env", "motion", "learner", "search")

# The schema each group option must convert to: per group, or per (group, option) where a
# group's options have different schemas.
GROUP_TYPES: dict[str, type] = {
    "robot": RobotSpec,
    "env": EnvConfig,
    "train_env": EnvConfig,
    "search": DfsConfig,
}
OPTION_TYPES: dict[tuple[str, str], type] = {
    ("motion", "standup"): StandupLibraryConfig,
    ("motion", "locomotion"): LocomotionConfig,
    ("motion", "walk"): LocomotionConfig,
    ("learner", "c45"): C45LearnerConfig,
    ("learner", "cart"): CartLearnerConfig,
}


def _relative_defaults(path: Path) -> set[str]:
    """Names of same-group configs a file pulls in (`walk@_here_` -> `walk`)."""
    defaults = (yaml.safe_load(path.read_text()) or {}).get("defaults", [])
    return {
        entry.split("@", 1)[0]
        for entry in defaults
        if isinstance(entry, str) and not entry.startswith("/") and entry != "_self_"
    }


def group_options(group: str) -> list[str]:
    """Selectable options of a group: its top-level files, minus the parts other options include
    (conf/motion/walk.yaml is part of locomotion.yaml; +experiment=walk composes it)."""
    files = sorted((CONF_DIR / group).glob("*.yaml"))
    parts = set().union(*(_relative_defaults(f) for f in files))
    return [f.stem for f in files if f.stem not in parts]


def expected_type(group: str, option: str) -> type | None:
    return GROUP_TYPES.get(group) or OPTION_TYPES.get((group, option))


GROUP_OPTIONS = [(g, o) for g in GROUPS for o in group_options(g)]
# Every experiment file is selectable, also one that others build on (slope.yaml uses standup).
EXPERIMENTS = sorted(f.stem for f in (CONF_DIR / "experiment").glob("*.yaml"))


@pytest.fixture(scope="module")
def compose_cfg() -> Iterator[Callable[..., DictConfig]]:
    """compose(overrides) -> a fresh copy; each distinct composition runs once (~0.5 s each)."""
    register_schemas()
    composed: dict[tuple[str, ...], DictConfig] = {}
    with initialize_config_dir(version_base="1.3", config_dir=str(CONF_DIR), job_name="test"):
        def _compose(*overrides: str) -> DictConfig:
            if overrides not in composed:
                composed[overrides] = compose(config_name="config", overrides=list(overrides))
            return copy.deepcopy(composed[overrides])

        yield _compose


def with_value(cfg: DictConfig, key: str, value: object) -> DictConfig:
    # `environments` is a free dict, so a new environment may be added; other keys must exist.
    OmegaConf.update(cfg, key, value, force_add=key.startswith("environments."))
    return cfg


def test_every_group_has_options() -> None:
    for group in GROUPS:
        assert group_options(group), f"conf/{group} has no options"
    assert {"paper1", "paper2", "standup", "slope", "chair_height"} <= set(EXPERIMENTS)


@pytest.mark.parametrize(("group", "option"), GROUP_OPTIONS,
                         ids=[f"{g}={o}" for g, o in GROUP_OPTIONS])
def test_group_option_composes_into_its_schema(compose_cfg, group: str, option: str) -> None:
    schema = expected_type(group, option)
    assert schema is not None, f"conf/{group}/{option}.yaml: no schema listed in this test"
    cfg = compose_cfg(f"{group}={option}")
    validate(cfg)
    node = cfg[group]
    assert OmegaConf.get_type(node) is schema, f"{group}={option} is not typed as {schema}"
    typed = OmegaConf.to_object(node)
    assert type(typed) is schema
    if hasattr(typed, "name"):
        assert typed.name == option


@pytest.mark.parametrize("name", group_options("robot"))
def test_composed_robot_equals_the_file(compose_cfg, name: str) -> None:
    """The schema merge keeps every value of conf/robot/<name>.yaml and adds none that fail."""
    robot = OmegaConf.to_object(compose_cfg(f"robot={name}").robot)
    robot.validate()
    assert robot == load_robot_spec(name)


@pytest.mark.parametrize("name", group_options("env"))
def test_composed_env_equals_the_file(compose_cfg, name: str) -> None:
    env = OmegaConf.to_object(compose_cfg(f"env={name}").env)
    env.validate()
    assert env == load_env_config(name)


def test_train_env_is_the_chair_env_file(compose_cfg) -> None:
    cfg = compose_cfg("env=slope")
    assert OmegaConf.to_object(cfg.train_env) == load_env_config("chair")
    # Changing the searched environment must not change the training environment.
    assert cfg.env.slope_deg == 10.0
    assert cfg.train_env.slope_deg == 0.0
    assert cfg.train_env.chair_height_mm == 120.0


@pytest.mark.parametrize("name", EXPERIMENTS)
def test_experiment_file_is_global_package(name: str) -> None:
    first_line = (CONF_DIR / "experiment" / f"{name}.yaml").read_text().splitlines()[0]
    assert first_line.strip() == "# @package _global_"


@pytest.mark.parametrize("name", EXPERIMENTS)
def test_experiment_composes_and_validates(compose_cfg, name: str) -> None:
    cfg = compose_cfg(f"+experiment={name}")
    validate(cfg)
    assert cfg.experiment == name
    assert cfg.pipeline, f"experiment {name} runs no stage"
    assert set(cfg.pipeline) <= set(stage_names())
    for group in GROUPS:
        option = cfg[group].name
        schema = expected_type(group, option)
        assert type(OmegaConf.to_object(cfg[group])) is schema, f"{name}: {group}={option}"
    assert type(OmegaConf.to_object(cfg)) is LocomoConfig


def test_paper1_environments_are_the_papers_five(compose_cfg) -> None:
    cfg = compose_cfg("+experiment=paper1")
    envs = OmegaConf.to_container(cfg.environments)
    assert sorted((e["chair_height_mm"], e["slope_deg"]) for e in envs.values()) == [
        (100, 0), (120, -10), (120, 0), (120, 10), (140, 0)]


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("env.chair_height_mm", 300.5, "env.chair_height_mm=300.5 is out of range; "
                                       "allowed: 40..300 mm"),
        ("env.chair_height_mm", 39, "env.chair_height_mm=39.0 is out of range; "
                                    "allowed: 40..300 mm"),
        ("env.slope_deg", -30.5, "env.slope_deg=-30.5 is out of range; allowed: -30..30 deg"),
        ("env.slope_deg", 45, "env.slope_deg=45.0 is out of range; allowed: -30..30 deg"),
        ("env.slope_deg", float("nan"), "env.slope_deg=nan is out of range; allowed: -30..30 deg"),
        ("env.friction", 0, "env.friction=0.0 is out of range; allowed: > 0"),
        ("train_env.chair_height_mm", 500, "train_env.chair_height_mm=500.0 is out of range; "
                                           "allowed: 40..300 mm"),
        ("train_env.slope_deg", 31, "train_env.slope_deg=31.0 is out of range; "
                                    "allowed: -30..30 deg"),
        ("train_env.friction", -0.1, "train_env.friction=-0.1 is out of range; allowed: > 0"),
        ("workers", 0, "workers=0 is out of range; allowed: >= 1"),
        ("seed", -1, "seed=-1 is out of range; allowed: >= 0"),
        ("pipeline", ["generate", "fly"], "pipeline: unknown stage 'fly'; allowed: "),
        ("environments.wet.friction", 0, "environments.wet.friction=0 is out of range; "
                                         "allowed: > 0"),
        ("environments.wet.grip", 2, "environments.wet.grip: unknown env key"),
        # Ranges declared on the schemas (locomo.ranges), one per key, also for nested schemas.
        ("env.physics.time_step_s", -0.001, "env.physics.time_step_s=-0.001 is out of range; "
                                            "allowed: > 0 s"),
        ("env.chair.width_mm", 0, "env.chair.width_mm=0.0 is out of range; allowed: > 0 mm"),
        ("env.init_noise_deg", -1, "env.init_noise_deg=-1.0 is out of range; allowed: >= 0 deg"),
        ("train_env.physics.solver_iterations", 0, "train_env.physics.solver_iterations=0 is "
                                                   "out of range; allowed: >= 1"),
        ("motion.settle_ms", -1, "motion.settle_ms=-1 is out of range; allowed: >= 0 ms"),
        ("learner.guideposts.min_support", 0, "learner.guideposts.min_support=0 is out of "
                                              "range; allowed: >= 1"),
        ("learner.guideposts.selection", "best", "learner.guideposts.selection='best' is not "
                                                 "allowed; allowed: independent, joint"),
        ("search.step_deg", 0, "search.step_deg=0.0 is out of range; allowed: > 0 deg"),
        ("search.blind_budget_factor", 0.5, "search.blind_budget_factor=0.5 is out of range; "
                                            "allowed: >= 1"),
        ("viz.stages", ["locomote", "fly"], "viz.stages: unknown stage 'fly'; allowed: "),
        ("executor.name", "dask", "executor.name: unknown executor 'dask'; allowed: local, ray"),
    ],
)
def test_validate_rejects(compose_cfg, key: str, value: object, message: str) -> None:
    cfg = with_value(compose_cfg(), key, value)
    with pytest.raises(ConfigError, match=re.escape(message)) as err:
        validate(cfg)
    assert "\n" not in str(err.value)


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("learner.slices.times_ms", [400, 5000], "learner.slices.times_ms: 5000 is outside the "
                                                 "motion; allowed: 1..2000 ms"),
        ("learner.slices.times_ms", [0, 400], "learner.slices.times_ms: 0 is outside the motion"),
        ("motion.duration_ms", 1500, "learner.slices.times_ms: 1600 is outside the motion; "
                                     "allowed: 1..1500 ms"),
        ("learner.slices.times_ms", [800, 400], "learner.slices.times_ms=[800, 400] must be "
                                                "strictly increasing"),
        ("learner.slices.times_ms", [], "learner.slices.times_ms is empty"),
        ("motion.middle_at_ms", 2000, "motion.middle_at_ms=2000 is outside the motion; "
                                      "allowed: 1..1999 ms (below motion.duration_ms)"),
        ("search.ablation", ["all", "GP_0"], "search.ablation: 'GP_0' names ['GP_0']; allowed: "
                                             "'all' or '+'-joined guidepost names"),
    ],
)
def test_validate_runs_the_pipeline_stages_checks(compose_cfg, key: str, value: object,
                                                  message: str) -> None:
    """Checks a stage declares (Stage.checks: the middle instant, slice instants, search
    ablation labels) run when the stage is in the pipeline."""
    cfg = with_value(compose_cfg("+experiment=standup"), key, value)
    with pytest.raises(ConfigError, match=re.escape(message)) as err:
        validate(cfg)
    assert "\n" not in str(err.value)


@pytest.mark.parametrize(("key", "value"), [("learner.slices.times_ms", [400, 5000]),
                                            ("search.ablation", ["GP_0"])])
def test_a_stage_check_is_skipped_without_its_stage(compose_cfg, key: str, value: object) -> None:
    """A walk-only pipeline does not read slice instants or ablation labels: they do not stop
    it (the checks are declared by slice and search, not collected from every stage module)."""
    cfg = with_value(compose_cfg("+experiment=standup"), key, value)
    validate(with_value(cfg, "pipeline", ["generate"]))


def test_stage_checks_are_declared_by_the_stages() -> None:
    from locomo.config import stage_checks
    from locomo.stages import get_stage

    generate, slice_, search, locomote = (get_stage(name).checks for name in (
        "generate", "slice", "search", "locomote"))
    assert generate and slice_ and search and locomote
    assert stage_checks(["generate", "slice", "learn", "search", "evaluate"]) == \
        [*generate, *slice_, *search]
    assert stage_checks(["locomote"]) == list(locomote)


@pytest.mark.parametrize(("experiment", "pipeline", "message"), [
    ("+experiment=standup", ["locomote"],
     "motion: stage locomote runs a LocomotionConfig, not a StandupLibraryConfig"),
    ("+experiment=walk", ["generate"],
     "motion: stage generate runs a StandupLibraryConfig, not a LocomotionConfig"),
])
def test_a_stage_refuses_a_motion_of_another_kind(compose_cfg, experiment: str,
                                                  pipeline: list[str], message: str) -> None:
    """The motion checks are the stages' own (Stage.checks): a stage whose motion is of the
    other kind stops at start, instead of the motion's type picking which check runs."""
    cfg = with_value(compose_cfg(experiment), "pipeline", pipeline)
    with pytest.raises(ConfigError, match=f"^{re.escape(message)}$"):
        validate(cfg)


def test_the_middle_instant_is_checked_for_generate_only(compose_cfg) -> None:
    """The middle posture's instant is generate's check (it runs the library): a pipeline
    without generate is not stopped by it."""
    cfg = with_value(compose_cfg("+experiment=standup"), "motion.middle_at_ms", 2500)
    validate(with_value(cfg, "pipeline", []))
    with pytest.raises(ConfigError, match="motion.middle_at_ms=2500 is outside the motion"):
        validate(with_value(cfg, "pipeline", ["generate"]))


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("motion.body_length_m", 0, "motion.body_length_m=0.0 is out of range; allowed: > 0 m"),
        ("motion.walk_runs.forward.x_amp", 1.5, "motion.walk_runs.forward.x_amp=1.5 is out of "
                                                "range; allowed: -1..1"),
        ("motion.walk_runs.turn.duration_s", 0, "motion.walk_runs.turn.duration_s=0.0 is out of "
                                                "range; allowed: > 0 s"),
        ("motion.walk_runs.forward.stop_s", -1, "motion.walk_runs.forward.stop_s=-1.0 is out of "
                                                "range; allowed: >= 0 s"),
        ("motion.walk_runs.forward.zmp_action", "stop",
         "motion.walk_runs.forward.zmp_action='stop' is not allowed; allowed: log, slow"),
        ("motion.modes.forward_crawl.cycles", 256, "motion.modes.forward_crawl.cycles=256 is out "
                                                   "of range; allowed: 1..255"),
        ("motion.modes.handstand.posture", "fly", "motion.modes.handstand.posture='fly' is not "
                                                  "allowed; allowed: stand, crawl, inverted, hop"),
        ("motion.modes.backward_crawl.direction", 0.5, "motion.modes.backward_crawl.direction="
                                                       "0.5 is not allowed; allowed: 1, -1"),
        ("motion.basics.get_up_prone.start_posture", "sitting",
         "motion.basics.get_up_prone.start_posture='sitting' is not allowed; allowed: standing, "
         "prone, supine"),
        ("motion.basics.sit_stand.zmp_action", "slow", "motion.basics.sit_stand.zmp_action="
                                                       "'slow' is not allowed; allowed: log, stop, "
                                                       "exit"),
    ],
)
def test_one_locomotion_range_for_configs_and_code(compose_cfg, key: str, value: object,
                                                   message: str) -> None:
    """validate and check_locomotion on the dataclasses (as code builds them) refuse a walk run
    or page run value with the same line: the schemas' RANGES are the one rule."""
    from locomo.motions.locomotion import check_locomotion

    cfg = with_value(compose_cfg("+experiment=paper2"), key, value)
    with pytest.raises(ConfigError) as from_config:
        validate(cfg)
    with pytest.raises(ValueError) as from_code:
        check_locomotion(OmegaConf.to_object(cfg.motion), OmegaConf.to_object(cfg.robot))
    assert str(from_config.value) == str(from_code.value) == message


@pytest.mark.parametrize(
    ("key", "value", "message"),
    [
        ("environments.chair_140.chair_height_mm", 301,
         "environments.chair_140.chair_height_mm=301 is out of range; allowed: 40..300 mm"),
        ("environments.slope_+10.slope_deg", -31,
         "environments.slope_+10.slope_deg=-31 is out of range; allowed: -30..30 deg"),
    ],
)
def test_validate_rejects_paper1_environment(compose_cfg, key: str, value: object,
                                              message: str) -> None:
    cfg = with_value(compose_cfg("+experiment=paper1"), key, value)
    with pytest.raises(ConfigError, match=re.escape(message)):
        validate(cfg)


@pytest.mark.parametrize(
    ("key", "value"),
    [("env.chair_height_mm", 40), ("env.chair_height_mm", 300), ("env.slope_deg", -30),
     ("env.slope_deg", 30), ("env.friction", 1e-6), ("workers", 1), ("seed", 0),
     ("learner.slices.times_ms", [2000]), ("environments.low.chair_height_mm", 40)],
)
def test_validate_accepts_bounds(compose_cfg, key: str, value: object) -> None:
    # With slice and search in the pipeline, so their declared checks run too.
    validate(with_value(compose_cfg("+experiment=standup"), key, value))


def _schemas() -> list[type]:
    from locomo.config import ExecutorConfig, LakeConfig, VizConfig, _group_schemas
    from locomo.learn.config import GuidepostConfig
    from locomo.learn.guideposts import GuidepostOptions
    from locomo.motions.cpg import CpgWalkParams
    from locomo.motions.locomotion import PageRunConfig, WalkRunConfig
    from locomo.sim.config import ChairConfig, PhysicsConfig
    from locomo.sim.perturb import Perturbation

    return [LocomoConfig, LakeConfig, VizConfig, ExecutorConfig, ChairConfig, PhysicsConfig,
            GuidepostConfig, GuidepostOptions, WalkRunConfig, PageRunConfig, Perturbation,
            CpgWalkParams, *(node for _, _, node in _group_schemas())]


@pytest.mark.parametrize("schema", _schemas(), ids=lambda schema: schema.__name__)
def test_every_range_names_a_field_of_its_schema(schema: type) -> None:
    """A rule under a misspelt key would never be checked (validate walks the fields)."""
    import dataclasses

    fields = {f.name for f in dataclasses.fields(schema)}
    assert set(getattr(schema, "RANGES", {})) <= fields


@pytest.mark.parametrize("slope_deg", [-30.5, 30.5])
def test_one_slope_range_for_configs_and_worlds(compose_cfg, slope_deg: float) -> None:
    """A composed config and an EnvConfig built in code (as a world checks it) refuse the same
    slopes with the same line: EnvConfig.RANGES is the one range."""
    from locomo.robots.schema import SchemaError

    with pytest.raises(ConfigError) as from_config:
        validate(with_value(compose_cfg(), "env.slope_deg", slope_deg))
    env = OmegaConf.to_object(compose_cfg().env)
    env.slope_deg = slope_deg
    with pytest.raises(SchemaError) as from_code:
        env.validate()
    assert str(from_config.value) == str(from_code.value) == \
        f"env.slope_deg={slope_deg} is out of range; allowed: -30..30 deg"
