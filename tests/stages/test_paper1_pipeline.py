"""Paper 1's pipeline end to end on a tiny library: datasets, metrics layout, reuse."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from omegaconf import OmegaConf

from locomo.config import compose_config, validate
from locomo.lake import Lake
from locomo.pipeline import environment_name, run_pipeline
from locomo.report import rebuild_report, write_run_report
from locomo.sim.world import World

REPO = Path(__file__).resolve().parents[2]
TINY = [
    "+experiment=standup",
    "motion.n_motions=24",
    "learner.guideposts.min_support=1",
    "search.node_budget=40",
    "search.ablation=[all,GP_1]",
    "workers=1",
]


def compose_cfg(overrides: list[str]):
    return compose_config(overrides)


@pytest.fixture(scope="module")
def first_run(tmp_path_factory, standup_24_training_lake):
    # The session's 24-motion training datasets (TINY's own: tests/conftest.py), copied: the
    # run reuses them and computes the search and evaluate datasets.
    lake_root = standup_24_training_lake(tmp_path_factory.mktemp("pipeline") / "lake")
    run_dir = tmp_path_factory.mktemp("run")
    cfg = compose_cfg(TINY + [f"lake.root={lake_root}"])
    validate(cfg)
    lake = Lake(cfg.lake.root)
    result = run_pipeline(cfg, lake)
    assert all(result.single(stage).reused for stage in ("generate", "slice", "learn"))
    metrics = write_run_report(cfg, result, lake, run_dir)
    return cfg, lake, result, metrics, run_dir


def test_every_stage_writes_a_dataset(first_run):
    _, lake, result, _, _ = first_run
    keys = set(result.stage_metrics())
    assert keys == {"generate", "slice", "learn", "search[chair_120]", "evaluate[chair_120]"}
    generated = result.single("generate").dataset
    motions = generated.table("motions")
    assert motions.height == 24
    assert set(motions["reason"]) <= {"success", "fell_backward", "fell_forward",
                                      "stayed_seated", "slipped", "not_upright", "sim_unstable"}
    assert generated.table("ticks")["episode_index"].n_unique() == 24
    slices = result.single("slice").dataset.table("slices")
    assert sorted(slices["t_ms"].unique().to_list()) == [400, 800, 1200, 1600, 2000]
    assert slices.height == 5 * 24
    assert lake.verify() == []


def test_metrics_layout(first_run):
    _, _, _, metrics, run_dir = first_run
    assert metrics["experiment"] == "standup"
    assert metrics["training"]["n_motions"] == 24
    names = [g["name"] for g in metrics["guideposts"]]
    assert names[-1] == "GP_F"
    assert set(names[:-1]) <= {"GP_1", "GP_2", "GP_3", "GP_4", "GP_5"}
    env = metrics["environments"]["chair_120"]
    for key in ("chair_height_mm", "slope_deg", "success", "nodes_expanded",
                "unguided_nodes_expanded", "unguided_success", "search_s",
                "final_body_pitch_deg", "guidepost_dataset_id"):
        assert key in env
    assert env["guidepost_dataset_id"] == metrics["guidepost_dataset_id"]
    assert env["nodes_expanded"] <= 40 and env["unguided_nodes_expanded"] <= 40
    evaluation = compose_cfg(TINY).perturbations.evaluation
    assert set(env["robust"]) == set(evaluation)  # every held-out world, reported
    assert env["success"], "the tiny search should find a motion (see TINY)"
    assert 0 <= env["robust_success_rate"] <= 1
    assert env["robust_success_rate"] == pytest.approx(
        sum(r["success"] for r in env["robust"].values()) / len(evaluation))
    assert env["blind_node_budget"] >= 40 and env["blind_nodes_expanded"] <= \
        env["blind_node_budget"] and isinstance(env["blind_success"], bool)
    assert env["guided_nodes_expanded"] >= env["nodes_expanded"]
    report = (run_dir / "report.md").read_text()
    assert "Robustness" in report and "blind_over_guided" in report
    assert set(metrics["ablation"]["chair_120"]) == {"all", "GP_1"}
    tracked = metrics["ablation_tracked"]["chair_120"]
    assert set(tracked) == {k for k, ok in metrics["ablation"]["chair_120"].items() if ok}
    learned = set(names[:-1])
    assert all(set(filter(None, met.split("+"))) <= (learned if k == "all" else set(k.split("+")))
               for k, met in tracked.items())
    assert (run_dir / "report.md").read_text().count("Table 1") >= 1
    assert (run_dir / "report.html").exists() and (run_dir / "metrics.json").exists()


def test_the_report_rebuilds_from_the_saved_stage_keys(first_run, tmp_path):
    """metrics.json names per-environment datasets `search[chair_120]`: a rebuild reads them
    back into the same report."""
    cfg, lake, _, metrics, run_dir = first_run
    saved = tmp_path / "run"
    (saved / ".hydra").mkdir(parents=True)
    OmegaConf.save(cfg, saved / ".hydra" / "config.yaml")
    (saved / "metrics.json").write_text((run_dir / "metrics.json").read_text())
    assert rebuild_report(saved, tmp_path / "rebuilt", lake.root) == metrics
    assert (tmp_path / "rebuilt" / "report.md").read_text() == (run_dir / "report.md").read_text()


def test_second_run_reuses_every_dataset(first_run, monkeypatch):
    cfg, lake, first, _, _ = first_run

    def no_simulation(*args, **kwargs):
        raise AssertionError("a reused pipeline must not simulate")

    monkeypatch.setattr(World, "step", no_simulation)
    monkeypatch.setattr(World, "__init__", no_simulation)
    again = run_pipeline(cfg, lake)
    stages = again.stage_metrics()
    assert all(m["reused"] for m in stages.values())
    assert {k: m["dataset_id"] for k, m in stages.items()} == {
        k: m["dataset_id"] for k, m in first.stage_metrics().items()}


def test_changing_env_keeps_the_training_ids(first_run):
    cfg, lake, first, _, _ = first_run
    sloped = compose_cfg(TINY + [f"lake.root={lake.root}", "env.slope_deg=7",
                                 "pipeline=[generate,slice,learn]"])
    result = run_pipeline(sloped, lake)
    for stage in ("generate", "slice", "learn"):
        assert result.single(stage).reused
        assert result.single(stage).dataset.id == first.single(stage).dataset.id


def test_environment_names():
    assert environment_name(100, 0) == "chair_100"
    assert environment_name(120, 7) == "slope_+7"
    assert environment_name(120, -10) == "slope_-10"
    assert environment_name(97.5, 0) == "chair_97.5"


# Slow: a second cold build of the training library and the search. The default suite's
# rebuild check is tests/stages/test_parallel_environments.py (lake.reuse=false, every stage's
# files verified against the first build).
@pytest.mark.slow
def test_recomputing_confirms_the_checksums(first_run, tmp_path):
    """lake.reuse=false in a new run (as a user would) rebuilds and finds identical files."""
    _, lake, _, _, _ = first_run
    overrides = [*TINY, f"lake.root={lake.root}", "lake.reuse=false",
                 "pipeline=[generate,slice,learn,search]", "report=none",
                 f"hydra.run.dir={tmp_path}"]
    done = subprocess.run([sys.executable, "-m", "locomo", *overrides], cwd=REPO,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-2000:]
    stages = json.loads((tmp_path / "metrics.json").read_text())["stages"]
    assert set(stages) == {"generate", "slice", "learn", "search[chair_120]"}
    assert not any(m["reused"] for m in stages.values())
    unverified = {k: m["verified_determinism"] for k, m in stages.items()
                  if m["verified_determinism"] is not True}
    assert not unverified, (unverified, stages, first_run[2].stage_metrics())


# Slow: a second cold generate of 24 motions. The default suite's check is
# tests/stages/test_parallel_environments.py, whose 2-worker rebuild of generate is verified
# file for file against the 1-worker build.
@pytest.mark.slow
def test_two_workers_give_the_same_training_data(first_run, tmp_path):
    cfg, _, first, _, _ = first_run
    parallel = compose_cfg(TINY + [f"lake.root={tmp_path}", "workers=2", "pipeline=[generate]"])
    result = run_pipeline(parallel, Lake(tmp_path))
    ours = result.single("generate").dataset
    assert ours.id == first.single("generate").dataset.id
    assert ours.card["files"] == first.single("generate").dataset.card["files"]


def test_training_episodes_go_to_mcap_when_asked(tmp_path):
    from mcap.reader import make_reader

    cfg = compose_cfg([*TINY, f"lake.root={tmp_path}", "motion.n_motions=2", "lake.mcap=true",
                       "pipeline=[generate]"])
    dataset = run_pipeline(cfg, Lake(tmp_path)).single("generate").dataset
    episodes = dataset.episodes()
    assert [p.name for p in episodes] == ["motion_0000.mcap", "motion_0001.mcap"]
    with episodes[0].open("rb") as f:
        topics = {channel.topic for _, channel, _ in make_reader(f).iter_messages()}
    assert topics == {"/joint_states", "/stability", "/tf", "/scene"}
