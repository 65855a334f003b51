"""The generate stage measures its own in-loop stepping: every physics step of its training
motions and the thread CPU time of their stepSimulation calls, in metrics.json's stage entry
(never in the dataset), which the benchmarks' generation figures read
(benchmarks.generate.stage_floor, beside the raw-replay floor)."""

from __future__ import annotations

from benchmarks.training import training_tasks
from locomo.config import compose_config, validate
from locomo.episodes import run_standup, world_for
from locomo.lake import Lake
from locomo.pipeline import run_pipeline
from locomo.stages.generate import generate_motion, physics_stats


def test_an_episode_counts_its_physics_steps_and_their_cpu_time() -> None:
    task = training_tasks(1)[0]
    run_standup(task)  # its world built and settled: from here on only the episode steps
    substeps = world_for(task.robot, task.env, task.seed).substeps
    made = generate_motion(task.robot.joint_names, None, (0, task))
    result = run_standup(task)
    assert made.physics_steps == result.physics_steps == len(result.recording.t_s) * substeps
    assert 0 < made.physics_cpu_s < made.job_cpu_s
    stats = physics_stats([made, made], 2)
    assert stats["steps"] == 2 * made.physics_steps and stats["workers"] == 2
    assert stats["step_cpu_s"] < stats["jobs_cpu_s"]


def test_a_cold_generate_stage_reports_its_physics_and_a_reused_one_none(tmp_path) -> None:
    cfg = compose_config(["+experiment=standup", "pipeline=[generate]", "motion.n_motions=2",
                          "workers=1", f"lake.root={tmp_path}"])
    validate(cfg)
    built = run_pipeline(cfg, Lake(tmp_path)).stage_metrics()["generate"]
    physics = built["physics"]
    assert physics["steps"] > 0 and 0 < physics["step_cpu_s"] < physics["jobs_cpu_s"]
    reused = run_pipeline(cfg, Lake(tmp_path)).stage_metrics()["generate"]
    assert reused["reused"] and "physics" not in reused
    assert reused["dataset_id"] == built["dataset_id"]
