"""Run an experiment's pipeline: each named stage materialises its dataset in the lake, or
reuses it.

The pipeline is data (`cfg.pipeline`, a list of stage names); this module only wires inputs to
outputs, loops per-environment stages over the experiment's environments and records, per stage,
the dataset id, whether it was reused and its wall time.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import partial
from typing import Any

from omegaconf import DictConfig, OmegaConf

from locomo.lake import Lake, Materialized
from locomo.parallel import default_workers
from locomo.stages import Stage, StageContext, get_stage

# Paper 1's training chair (conf/train_env/chair.yaml): a name compares with it by default.
TRAIN_CHAIR_HEIGHT_MM, TRAIN_SLOPE_DEG = 120.0, 0.0


def environment_name(chair_height_mm: float, slope_deg: float,
                     train_chair_height_mm: float = TRAIN_CHAIR_HEIGHT_MM,
                     train_slope_deg: float = TRAIN_SLOPE_DEG) -> str:
    """The environment named by each geometry key (chair height, slope) that differs from the
    training environment's: `chair_<mm>`, `slope_<±deg>` or both (`chair_100_slope_+7.5`), so
    no two cells of a chair x slope map share a name; the training environment is `chair_<mm>`.
    """
    parts = []
    if chair_height_mm != train_chair_height_mm:
        parts.append(f"chair_{chair_height_mm:g}")
    if slope_deg != train_slope_deg:
        parts.append(f"slope_{slope_deg:+g}")
    return "_".join(parts) or f"chair_{chair_height_mm:g}"


def environments(cfg: DictConfig) -> dict[str, DictConfig]:
    """The environments the experiment evaluates: `cfg.environments` (named there), or just
    `cfg.env`, named against `cfg.train_env`."""
    if not cfg.get("environments"):
        env, train = cfg.env, cfg.train_env
        return {environment_name(env.chair_height_mm, env.slope_deg, train.chair_height_mm,
                                 train.slope_deg): env}
    out = {}
    for name, overrides in cfg.environments.items():
        env = cfg.env.copy()
        env.merge_with(overrides)
        out[str(name)] = env
    return out


def config_for_environment(cfg: DictConfig, env: DictConfig) -> DictConfig:
    scoped = cfg.copy()
    OmegaConf.set_readonly(scoped, False)
    scoped.env = env
    return scoped


@dataclass
class PipelineResult:
    """Datasets by stage name; per-environment stages map environment name -> dataset."""

    outputs: dict[str, dict[str | None, Materialized]] = field(default_factory=dict)

    def stage_metrics(self) -> dict[str, dict[str, Any]]:
        metrics = {}
        for stage, by_env in self.outputs.items():
            for env_name, m in by_env.items():
                key = stage if env_name is None else f"{stage}[{env_name}]"
                metrics[key] = {
                    "dataset_id": m.dataset.id,
                    "reused": m.reused,
                    "verified_determinism": m.verified_determinism,
                    "wall_s": round(m.wall_s, 3),
                }
        return metrics

    def single(self, stage: str) -> Materialized:
        return self.outputs[stage][None]


def _inputs_for(stage: Stage, result: PipelineResult, env_name: str | None) -> dict:
    inputs = {}
    for upstream in stage.inputs:
        if upstream not in result.outputs:
            raise KeyError(f"stage {stage.name!r} needs {upstream!r} earlier in the pipeline")
        by_env = result.outputs[upstream]
        inputs[upstream] = by_env[env_name] if env_name in by_env else by_env[None]
    return inputs


def run_stage(
    lake: Lake, stage: Stage, cfg: DictConfig, inputs: dict[str, Materialized], env_name: str | None
) -> Materialized:
    workers = cfg.workers or default_workers()
    ctx = StageContext(
        cfg=cfg,
        inputs={k: m.dataset for k, m in inputs.items()},
        workers=workers,
        environment=env_name,
    )
    return lake.materialize(
        stage=stage.name,
        schema_version=stage.schema_version,
        config=stage.reads(cfg),
        inputs={k: m.dataset.id for k, m in inputs.items()},
        build=partial(stage.build, ctx),
        reuse=cfg.lake.reuse,
    )


def run_pipeline(cfg: DictConfig, lake: Lake) -> PipelineResult:
    result = PipelineResult()
    envs = environments(cfg)
    for name in cfg.pipeline:
        stage = get_stage(name)
        targets = envs.items() if stage.per_environment else [(None, cfg.env)]
        result.outputs[name] = {}
        for env_name, env in targets:
            scoped = config_for_environment(cfg, env) if env_name else cfg
            inputs = _inputs_for(stage, result, env_name)
            result.outputs[name][env_name] = run_stage(lake, stage, scoped, inputs, env_name)
    return result
