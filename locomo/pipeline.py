"""Run an experiment's pipeline: each named stage materialises its dataset in the lake, or
reuses it.

The pipeline is data (`cfg.pipeline`, a list of stage names); this module only wires inputs to
outputs, loops per-environment stages over the experiment's environments and records, per stage,
the dataset id, whether it was reused and its wall time.
"""

from __future__ import annotations

import logging
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from functools import partial
from typing import Any

from omegaconf import DictConfig, OmegaConf

from locomo.config import ConfigError, validate
from locomo.lake import Lake, Materialized
from locomo.naming import environment_name
from locomo.parallel import WorkerPool, default_workers, worker_pool
from locomo.run_datasets import StageKey
from locomo.stages import Stage, StageContext, get_stage

log = logging.getLogger(__name__)


def environments(cfg: DictConfig) -> dict[str, DictConfig]:
    """The environments the experiment evaluates: `cfg.environments` (named there), or just
    `cfg.env`, named against `cfg.train_env`."""
    if not cfg.get("environments"):
        env, train = cfg.env, cfg.train_env
        return {environment_name(env.chair_height_mm, env.slope_deg, train.chair_height_mm,
                                 train.slope_deg, chair_present=env.chair.present): env}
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
        """metrics.json's `stages` section: per dataset (StageKey.text), its id and build."""
        metrics = {}
        for stage, by_env in self.outputs.items():
            for env_name, m in by_env.items():
                metrics[StageKey(stage, env_name).text] = {
                    "dataset_id": m.dataset.id,
                    "reused": m.reused,
                    "verified_determinism": m.verified_determinism,
                    "wall_s": round(m.wall_s, 3),
                    **m.stats,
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
    materialized = lake.materialize(
        stage=stage.name,
        schema_version=stage.schema_version,
        config=stage.reads(cfg),
        inputs={k: m.dataset.id for k, m in inputs.items()},
        build=partial(stage.build, ctx),
        reuse=cfg.lake.reuse,
        catalogue_keys=stage.catalogue_keys,
    )
    log.info(stage_line(stage.name, env_name, materialized))
    materialized.stats.update(ctx.stats)
    return materialized


def stage_line(stage: str, env_name: str | None, m: Materialized) -> str:
    """The run log's line for one stage: name, environment, dataset, built or reused, wall
    time and the rows of each table."""
    where = f" [{env_name}]" if env_name else ""
    if m.reused:
        verb = "reused"
    else:
        verb = "rebuilt (determinism verified)" if m.verified_determinism else "built"
    rows = ", ".join(f"{table} {n}" for table, n in sorted(m.dataset.card["rows"].items()))
    return (f"stage {stage}{where}: {verb} {m.dataset.stage}/{m.dataset.id} in "
            f"{m.wall_s:.2f} s; rows: {rows or 'no tables'}")


def check_stage_order(pipeline: list[str]) -> None:
    """Every stage's inputs run earlier in the pipeline (else the run would stop at that stage,
    after simulating the ones before it)."""
    for index, name in enumerate(pipeline):
        missing = [need for need in get_stage(name).inputs if need not in pipeline[:index]]
        if missing:
            raise ConfigError(f"pipeline: stage {name!r} needs {', '.join(map(repr, missing))} "
                             f"earlier in the pipeline; pipeline: [{', '.join(pipeline)}]")


def check_start(cfg: DictConfig, lake: Lake) -> None:
    """The checks before a run's first stage (ConfigError, one line naming the key): every
    value (locomo.config.validate: ranges, environments, perturbations, the stages' own
    checks, and the lake root, here the root of the lake the stages write to) and the stage
    order. The command line makes them too (locomo.run), with its own (the robot file, the
    report's prerequisites)."""
    scoped = cfg.copy()
    OmegaConf.set_readonly(scoped, False)
    scoped.lake.root = str(lake.root)
    validate(scoped)
    check_stage_order(list(cfg.pipeline))


def run_pipeline(cfg: DictConfig, lake: Lake) -> PipelineResult:
    """A library caller's run: check_start, then run_checked. A bad value stops the run with
    one line before any stage, as on the command line."""
    check_start(cfg, lake)
    return run_checked(cfg, lake)


def run_checked(cfg: DictConfig, lake: Lake) -> PipelineResult:
    """Run the stages of a checked config (check_start, or the command line's checks) in
    order, with one worker pool for all of them. A run of consecutive per-environment stages
    (search, evaluate) goes environment by environment side by side, each in its own thread,
    so one environment's stages fill the workers another leaves idle; the datasets are the
    same as run one after another (every task is deterministic)."""
    result = PipelineResult()
    envs = environments(cfg)
    with worker_pool(cfg.workers or default_workers(), cfg.executor.name) as pool:
        for names in _blocks(list(cfg.pipeline)):
            stages = [get_stage(name) for name in names]
            for stage in stages:
                result.outputs[stage.name] = {}
            if not stages[0].per_environment:
                result.outputs[names[0]][None] = run_stage(
                    lake, stages[0], cfg, _inputs_for(stages[0], result, None), None)
                continue
            _run_environments(lake, stages, cfg, envs, result, pool)
    return result


def _blocks(names: list[str]) -> list[list[str]]:
    """The pipeline cut into single stages and runs of consecutive per-environment stages."""
    blocks: list[list[str]] = []
    for name in names:
        if blocks and get_stage(name).per_environment \
                and get_stage(blocks[-1][0]).per_environment:
            blocks[-1].append(name)
        else:
            blocks.append([name])
    return blocks


def _run_environments(lake: Lake, stages: list[Stage], cfg: DictConfig,
                      envs: dict[str, DictConfig], result: PipelineResult,
                      pool: WorkerPool) -> None:
    """The stages for every environment: one thread per environment when the pool has
    workers to share (each runs its code in this process in turn, see WorkerPool.turn), one
    environment after another otherwise. Environments with the same config (the same
    datasets) run after the others, which built them, so they reuse rather than wait on a lock
    held by another thread."""
    def chain(env_name: str) -> None:
        scoped = config_for_environment(cfg, envs[env_name])
        for stage in stages:
            inputs = _inputs_for(stage, result, env_name)
            result.outputs[stage.name][env_name] = run_stage(lake, stage, scoped, inputs,
                                                             env_name)

    def in_turn(env_name: str) -> None:
        with pool.turn():
            chain(env_name)

    first, repeats = _distinct(envs)
    if pool.workers == 1 or len(first) == 1:
        for env_name in first:
            chain(env_name)
    else:
        with ThreadPoolExecutor(max_workers=len(first)) as threads:
            futures = [threads.submit(in_turn, env_name) for env_name in first]
        for future in futures:  # all have ended: the first environment's error, if any
            future.result()
    for env_name in repeats:
        chain(env_name)
    for stage in stages:  # environment order, whichever finished first
        by_env = result.outputs[stage.name]
        result.outputs[stage.name] = {name: by_env[name] for name in envs}


def _distinct(envs: dict[str, DictConfig]) -> tuple[list[str], list[str]]:
    """Environment names with a config no earlier one has, and the others."""
    seen, first, repeats = set(), [], []
    for name, env in envs.items():
        key = repr(OmegaConf.to_container(env, resolve=True))
        (repeats if key in seen else first).append(name)
        seen.add(key)
    return first, repeats
