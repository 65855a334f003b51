"""`python -m locomo.replay`: lake motions replayed in one continuous simulation, in the
dataset's world or a changed one, agree with what the stages recorded and write nothing."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import pytest

from locomo.config import compose_config
from locomo.lake import Dataset, Lake
from locomo.pipeline import run_pipeline
from locomo.replay.__main__ import main

REPO = Path(__file__).resolve().parents[1]
# Paper 1 on a 24-motion library: a guided and a library-unguided search that find a motion
# within a few nodes (no robust acceptance, no blind baseline: they cost minutes, not seconds).
PAPER1_TINY = [
    "+experiment=standup",
    "motion.n_motions=24",
    "learner.guideposts.min_support=1",
    "search.node_budget=60",
    "search.ablation=[all]",
    "search.robust_acceptance=false",
    "search.run_blind=false",
    "workers=1",
]
# Paper 2: one 0.6 s walk and one hop cycle (~5 s of physics).
PAPER2_TINY = [
    "+experiment=paper2",
    "motion.walk_runs.forward.duration_s=0.6",
    "motion.walk_runs.forward.stop_s=0.3",
    "~motion.walk_runs.turn",
    "~motion.walk_runs.strafe",
    "~motion.walk_runs.phase_kick",
    "motion.modes.in_place_hop.cycles=1",
    *(f"~motion.modes.{m}" for m in ("forward_crawl", "backward_crawl", "handstand",
                                     "forward_hop")),
    *(f"~motion.basics.{b}" for b in ("get_up_prone", "get_up_supine", "sit_stand")),
    # one stock run, the shortest, in Robotis' get-up loop
    *(f"~motion.stock.{s}" for s in ("sit_down_stand_up", "f_up", "b_up", "f_up_recover",
                                      "b_up_recover")),
    "motion.stock.walkready.recover=true",
    "motion.snapshots.frames=1",
    # Table I robust: the hop also runs in one evaluation world (not all 8: seconds, not a minute)
    "motion.robust_perturbations=[friction_125pct]",
    "workers=1",
]


@pytest.fixture(scope="module")
def lake(tmp_path_factory: pytest.TempPathFactory,
         standup_24_training_lake: Callable[[Path], Path]) -> Lake:
    # PAPER1_TINY's training datasets: the session's (tests/conftest.py), copied.
    root = standup_24_training_lake(tmp_path_factory.mktemp("replay") / "lake")
    lake = Lake(root)
    paper1 = run_pipeline(compose_config([*PAPER1_TINY, f"lake.root={root}"]), lake)
    assert all(paper1.single(stage).reused for stage in ("generate", "slice", "learn"))
    run_pipeline(compose_config([*PAPER2_TINY, f"lake.root={root}"]), lake)
    return lake


def only(lake: Lake, stage: str) -> Dataset:
    (dataset,) = lake.find(stage)
    return dataset


@pytest.fixture(scope="module")
def evaluated(lake: Lake) -> Dataset:
    evaluate = only(lake, "evaluate")
    assert lake.open(evaluate.inputs["search"]).json("search")["success"], \
        "the tiny search found no motion: nothing to replay"
    return evaluate


def replay_json(capsys: pytest.CaptureFixture, lake: Lake, *args: str) -> tuple[int, list[dict]]:
    code = main([*args, f"lake.root={lake.root}", "--json"])
    return code, [json.loads(line) for line in capsys.readouterr().out.splitlines()]


def test_evaluate_replay_agrees_with_the_stage_and_prints_only_json(evaluated: Dataset,
                                                                     lake: Lake) -> None:
    """A fresh process, the lake from LOCOMO_LAKE: the nominal outcome and margins of the
    evaluate stage, one JSON object on stdout and nothing else."""
    result = subprocess.run([sys.executable, "-m", "locomo.replay", evaluated.id[:8], "--json"],
                            cwd=REPO, env={**os.environ, "LOCOMO_LAKE": str(lake.root)},
                            capture_output=True, text=True, timeout=300)
    (line,) = result.stdout.splitlines()
    replayed = json.loads(line)
    outcome = evaluated.json("outcome")
    assert result.returncode == (0 if outcome["success"] else 1), result.stderr
    assert (replayed["success"], replayed["reason"], replayed["margins"]) == (
        outcome["success"], outcome["reason"], outcome["margins"])
    search = lake.open(evaluated.inputs["search"]).json("search")
    assert replayed["dataset"] == evaluated.id and replayed["run"] == search["run"]
    assert replayed["perturbation"] is None and replayed["overrides"] == []


def test_search_replay_plays_the_reported_run_or_the_one_named(
        evaluated: Dataset, lake: Lake, capsys: pytest.CaptureFixture) -> None:
    search = lake.open(evaluated.inputs["search"])
    _, (reported,) = replay_json(capsys, lake, search.id)
    outcome = evaluated.json("outcome")
    assert (reported["run"], reported["margins"]) == (search.json("search")["run"],
                                                      outcome["margins"])
    assert search.table("searches").filter(label="unguided")["success"].item()
    _, (unguided,) = replay_json(capsys, lake, search.id, "--run", "unguided")
    assert unguided["run"] == "unguided" and unguided["stage"] == "search"
    assert unguided["margins"] != reported["margins"]  # other keyframes


def test_an_override_changes_the_world_and_is_reported(
        evaluated: Dataset, lake: Lake, capsys: pytest.CaptureFixture) -> None:
    overrides = ["env.friction=0.6", "env.chair.friction=0.6", "robot.torque_scale=0.95"]
    code, (replayed,) = replay_json(capsys, lake, evaluated.id, *overrides)
    assert code == (0 if replayed["success"] else 1)
    assert replayed["overrides"] == overrides
    world = replayed["world"]
    assert (world["friction"], world["chair_friction"], world["torque_scale"]) == (0.6, 0.6, 0.95)
    assert world["servo_model"] == "velocity"  # the dataset's, shown as simulated
    assert replayed["margins"] != evaluated.json("outcome")["margins"]


def test_a_perturbation_agrees_with_the_evaluate_stage(
        evaluated: Dataset, lake: Lake, capsys: pytest.CaptureFixture) -> None:
    robust = evaluated.json("outcome")["robust"]
    name = next(iter(robust))
    _, (replayed,) = replay_json(capsys, lake, evaluated.id, "--perturbation", name)
    assert replayed["perturbation"] == name
    assert {k: replayed[k] for k in ("success", "reason", "margins")} == robust[name]


def test_human_output_names_the_outcome_and_the_margins_with_units(
        evaluated: Dataset, lake: Lake, capsys: pytest.CaptureFixture) -> None:
    code = main([evaluated.id, f"lake.root={lake.root}", "seed=3"])
    out = capsys.readouterr().out
    assert code in (0, 1)
    assert out.startswith(f"evaluate {evaluated.id} run ") and "overrides: seed=3" in out
    for key in ("final_trunk_pitch_deg", "hip_height_ratio", "max_foot_slip_mm",
                "both_feet_off_ticks"):
        assert key in out


@pytest.mark.parametrize(("args", "named"), [
    (["0123456789abcdef0123"], "0123456789abcdef0123"),
    (["{search}", "--run", "GP_9"], "GP_9"),
    (["{locomote}", "--run", "moonwalk"], "moonwalk"),
    (["{search}", "env.fricton=0.6"], "env.fricton"),
    (["{search}", "env.friction=-1"], "env.friction"),
    (["{search}", "robot.mass_scale=heavy"], "robot.mass_scale"),
    (["{search}", "motion.duration_ms=10"], "motion.duration_ms"),
    (["{search}", "env.physics.time_step_s=0.003"], "env.physics.time_step_s"),
    (["{search}", "--perturbation", "earthquake"], "earthquake"),
    (["{generate}"], "generate"),
])
def test_bad_input_exits_2_with_one_line(args: list[str], named: str, lake: Lake,
                                         capsys: pytest.CaptureFixture) -> None:
    ids = {stage: only(lake, stage).id for stage in ("search", "locomote", "generate")}
    code = main([a.format(**ids) for a in args] + [f"lake.root={lake.root}"])
    captured = capsys.readouterr()
    assert code == 2
    assert captured.out == ""
    (line,) = captured.err.splitlines()
    assert line.startswith("locomo.replay: error:") and named in line


def test_replays_write_nothing_into_the_lake(evaluated: Dataset, lake: Lake,
                                             capsys: pytest.CaptureFixture) -> None:
    def listing() -> dict[str, tuple[int, int]]:
        return {str(p.relative_to(lake.root)): (p.stat().st_mtime_ns, p.stat().st_size)
                for p in lake.root.rglob("*")}

    before = listing()
    main([evaluated.id, f"lake.root={lake.root}", "env.friction=0.7", "--perturbation",
          next(iter(evaluated.json("outcome")["robust"]))])
    main([only(lake, "locomote").id, f"lake.root={lake.root}", "--run", "forward"])
    capsys.readouterr()
    assert listing() == before


def test_locomote_walk_replay_re_runs_the_controller_and_agrees(
        lake: Lake, capsys: pytest.CaptureFixture) -> None:
    locomote = only(lake, "locomote")
    code, (replayed,) = replay_json(capsys, lake, locomote.id, "--run", "forward")
    expected = locomote.json("summaries")["walk"]["forward"]
    assert replayed["run"] == "walk_forward" and replayed["summary"] == expected
    assert code == (0 if replayed["success"] else 1)
    if expected["fell"]:
        assert replayed["reason"] in ("fell", "blown_up")
    for key in ("final_trunk_tilt_deg", "final_com_height_fraction", "max_trunk_tilt_deg"):
        assert key in replayed["margins"]


def test_locomote_without_run_replays_every_run(lake: Lake,
                                                capsys: pytest.CaptureFixture) -> None:
    """The hop mode succeeds only if it held and ended standing, as its summary reports."""
    locomote = only(lake, "locomote")
    _, replays = replay_json(capsys, lake, locomote.id)
    assert [r["run"] for r in replays] == ["walk_forward", "mode_in_place_hop",
                                           "stock_walkready"]
    hop = replays[1]
    expected = locomote.json("summaries")["mode"]["in_place_hop"]
    assert hop["summary"] == expected
    assert hop["success"] == (not expected["fell"] and expected["ended_standing"])


def test_a_perturbed_locomote_replay_agrees_with_the_stage_and_the_report(
        lake: Lake, capsys: pytest.CaptureFixture) -> None:
    """`--run in_place_hop --perturbation friction_125pct` re-runs the stage's robust run: the
    same measurements, and the outcome Table I robust reports for it."""
    from locomo.report.paper2 import robust_of

    locomote = only(lake, "locomote")
    summaries = locomote.json("summaries")
    code, (replayed,) = replay_json(capsys, lake, locomote.id, "--run", "in_place_hop",
                                    "--perturbation", "friction_125pct")
    expected = summaries["robust"]["mode"]["in_place_hop"]["friction_125pct"]
    assert replayed["summary"] == expected
    assert replayed["world"]["friction"] == pytest.approx(1.25 * locomote.config["env"]["friction"])
    robust = robust_of("in_place_hop", summaries["robust"]["mode"]["in_place_hop"])
    reported = robust["per_perturbation"]["friction_125pct"]
    assert replayed["success"] == reported["held_and_stood"]
    assert replayed["margins"]["displacement_m_per_cycle"] == pytest.approx(
        expected["displacement_m_per_cycle"], abs=1e-4)
    assert code == (0 if replayed["success"] else 1)


def test_a_perturbed_stock_replay_agrees_with_the_stage_and_the_report(
        lake: Lake, capsys: pytest.CaptureFixture) -> None:
    """`--run walkready --perturbation friction_125pct` re-runs the stage's robust stock
    run (the real robot's page, Robotis' get-up loop after it): the same measurements and
    get-ups, and the outcome the report's stock table counts. The test's own stock run
    (walkready standing, so the loop plays no get-up): the loop's no-attempt path only."""
    from locomo.report.paper2 import stock_metrics

    locomote = only(lake, "locomote")
    summaries = locomote.json("summaries")
    code, (replayed,) = replay_json(capsys, lake, locomote.id, "--run", "walkready",
                                    "--perturbation", "friction_125pct")
    expected = summaries["robust"]["stock"]["walkready"]["friction_125pct"]
    assert replayed["run"] == "stock_walkready" and replayed["summary"] == expected
    assert replayed["margins"]["get_ups"] == len(expected["attempts"])
    reported = stock_metrics(summaries["stock"], summaries["robust"]["stock"])[
        "walkready"]["robust"]
    assert replayed["success"] == reported["per_perturbation"]["friction_125pct"]
    assert code == (0 if replayed["success"] else 1)


@pytest.mark.parametrize("file_bytes", [None, b"another file"])
def test_a_stock_replay_refuses_a_missing_or_another_stock_file(
        file_bytes: bytes | None, monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    from types import SimpleNamespace

    import locomo.motions.play as play
    from locomo.replay import ReplayError, check_stock_file

    path = tmp_path / "motion_4096.bin"
    if file_bytes is not None:
        path.write_bytes(file_bytes)
    monkeypatch.setattr(play, "STOCK_MOTION_FILE", path)
    dataset = SimpleNamespace(id="d0", config={"stock_motion_file_sha256": "45f1f3a7c84b" * 5})
    with pytest.raises(ReplayError) as err:
        check_stock_file(dataset)
    assert ("not found" if file_bytes is None else "sha256 ") in str(err.value)
    assert "dataset d0 played one of sha256 45f1f3a7c84b" in str(err.value)
