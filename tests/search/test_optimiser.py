"""search.optimiser_replays: where every guided search fails, a cross-entropy optimiser over the
search's level keyframes, judged by the search's robust acceptance, looks for a motion off the
depth-first search's lattice (docs/paper1.md, "Why the search misses the probe's motion"); it
runs only there, within its replays, and its budget holds at least one whole acceptance."""

from __future__ import annotations

import math
from collections.abc import Iterator
from typing import Any

import numpy as np
import polars as pl
import pytest
from omegaconf import OmegaConf

from locomo.config import ConfigError, compose_config, validate
from locomo.episodes import ReplayOutcome, StandupTask
from locomo.motions.standup import leg_pitch_indices
from locomo.parallel import worker_pool
from locomo.search import acceptance
from locomo.search.acceptance import NominalMargins, RobustAcceptance
from locomo.search.config import DfsConfig
from locomo.search.dfs import SearchResult
from locomo.search.optimiser import KeyframeSpace, Scored, cem, score
from locomo.sim.perturb import Perturbation, perturbed
from locomo.stages import get_stage
from locomo.stages import search as stage
from locomo.stages.base import StageContext

WORLDS = (Perturbation(friction_scale=0.85), Perturbation(mass_scale=1.03))
STRICT = NominalMargins(15.0, 0)
# The 1600 ms leg posture a toy world accepts (within WIDTH_DEG of it in every joint), as a
# change from sitting: every joint 3.75 deg, more than WIDTH_DEG, from every multiple of 7.5 deg
# (the search's lattice: sums of its 15 deg grid steps, scaled by the level's duration).
OFFSET_DEG = np.array([-11.25, 18.75, -26.25])
WIDTH_DEG = 2.0
SLIP_MM_PER_DEG = 10.0 / WIDTH_DEG  # 5 mm at the posture, the 15 mm limit at WIDTH_DEG off


@pytest.fixture(autouse=True)
def own_memos() -> Iterator[None]:
    with worker_pool(1):
        yield


@pytest.fixture
def paper1():
    cfg = compose_config(["+experiment=standup"])
    return (OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env),
            OmegaConf.to_object(cfg.motion))


def toy_replays(monkeypatch, robot, env, seated_legs: np.ndarray, worlds_fail: bool = False
                ) -> list[bool]:
    """replay_standup answering from the motion's 1600 ms keyframe alone: within WIDTH_DEG of
    seated + OFFSET_DEG the robot stands (slip at most 15 mm), farther it slides (the slip grows
    with the distance, so the optimiser's score leads it there). With `worlds_fail` every
    nominal replay passes and every perturbed world fails. Returns, per replay asked, whether
    it was a perturbed world's."""
    legs = leg_pitch_indices(robot)[:, 0]
    want = seated_legs + np.radians(OFFSET_DEG)
    asked: list[bool] = []

    def replay(task, stop_at_fall=False):
        perturbed_world = task.robot.mass_scale != 1.0 or task.env.friction != env.friction
        asked.append(perturbed_world)
        q = dict(task.keyframes)[1.6]
        off_deg = math.degrees(float(np.max(np.abs(np.asarray(q)[legs] - want))))
        slip_mm = 5.0 if worlds_fail else 5.0 + SLIP_MM_PER_DEG * off_deg
        ok = slip_mm <= 15.0 and not (worlds_fail and perturbed_world)
        margins = {"hip_height_ratio": 1.0, "final_trunk_pitch_deg": 0.0,
                   "final_trunk_roll_deg": 0.0, "max_foot_slip_mm": slip_mm,
                   "both_feet_off_ticks": 0}
        return ReplayOutcome(ok, "success" if ok else "slipped", margins, 750)

    monkeypatch.setattr(acceptance, "replay_standup", replay)
    monkeypatch.setattr(acceptance, "perturbed_task", lambda task, p: StandupTask(
        *perturbed(task.robot, task.env, task.seed, p)[:2], task.seed, (), 0.0,
        task.success, task.standing_trunk_z_m))
    return asked


def space_and_acceptance(robot, env, library) -> tuple[KeyframeSpace, RobustAcceptance]:
    task = stage.SearchTask("probe", robot, env, library, DfsConfig(optimiser_replays=400), 0,
                            (), {}, None, WORLDS)
    problem = stage.search_problem(task)
    space = stage.optimiser_space(problem, stage.library_levels_ms(task.settings, library))
    checked = RobustAcceptance(problem.acceptance.task, problem.acceptance.settle_s, WORLDS,
                               STRICT)
    return space, checked


def lattice_motion(space: KeyframeSpace, step_deg: float) -> np.ndarray:
    """The held motion with the 1600 ms posture at the lattice point nearest the accepted one."""
    x = space.held()
    nearest_deg = np.round(OFFSET_DEG / step_deg) * step_deg
    x[list(space.times_s).index(1.6)] += np.radians(nearest_deg)
    return x


def test_the_optimiser_finds_a_motion_off_the_lattice(monkeypatch, paper1) -> None:
    robot, env, library = paper1
    space, checked = space_and_acceptance(robot, env, library)
    seated = space.held()[0]
    asked = toy_replays(monkeypatch, robot, env, seated)
    # the lattice's nearest postures (7.5 deg, and the 15 deg grid step) are refused here
    for step_deg in (7.5, 15.0):
        nearest_deg = np.round(OFFSET_DEG / step_deg) * step_deg
        assert np.min(np.abs(nearest_deg - OFFSET_DEG)) > WIDTH_DEG
        assert not score(checked, space.keyframes(lattice_motion(space, step_deg))).accepted
    del asked[:]
    found = cem(space, checked, 400, seed=0)
    assert found.accepted and found.replays == len(asked) <= 400
    legs_1600 = found.best_x[list(space.times_s).index(1.6)]
    off = np.degrees(legs_1600 - seated)
    assert np.max(np.abs(off - OFFSET_DEG)) <= WIDTH_DEG
    keyframes = space.keyframes(found.best_x)
    assert [t for t, _ in keyframes] == [0.0, 0.4, 0.8, 1.0, 1.2, 1.6, 2.0]
    assert np.array_equal(keyframes[-1][1], space.target_q)


def test_the_replays_never_exceed_the_budget(monkeypatch, paper1) -> None:
    """Each candidate costs 2 replays here (nominal passes, the first world fails): a budget of
    11 cuts the sixth candidate's acceptance after its nominal replay."""
    robot, env, library = paper1
    space, checked = space_and_acceptance(robot, env, library)
    asked = toy_replays(monkeypatch, robot, env, space.held()[0], worlds_fail=True)
    iterations: list[list[Scored]] = []
    found = cem(space, checked, 11, seed=0,
                on_iteration=lambda _i, scored, *_: iterations.append([r for _, _, r in scored]))
    assert not found.accepted
    assert found.replays == len(asked) == 11
    (scored,) = iterations
    assert [len(r.outcomes) for r in scored] == [2] * 5 + [1]
    assert scored[-1].nominal and not scored[-1].accepted


def test_run_optimiser_is_a_search_result_of_its_replays(monkeypatch, paper1) -> None:
    robot, env, library = paper1
    task = stage.SearchTask(stage.OPTIMISER, robot, env, library,
                            DfsConfig(optimiser_replays=400), 0, (), {}, None, WORLDS)
    asked = toy_replays(monkeypatch, robot, env, stage.search_problem(task).start_q[
        leg_pitch_indices(robot)[:, 0]])
    result = stage.run_optimiser(task)
    assert result.success and result.nodes_expanded == len(asked) <= 400
    assert [t for t, _ in result.keyframes] == [0.0, 0.4, 0.8, 1.0, 1.2, 1.6, 2.0]
    assert result.depth == 6 and not result.budget_exhausted


def test_run_optimiser_is_judged_by_the_acceptance_worlds(monkeypatch, paper1) -> None:
    """Every nominal replay passes and every acceptance world fails: no motion, all 9 replays
    spent (an acceptance without its worlds would accept the first candidate)."""
    robot, env, library = paper1
    task = stage.SearchTask(stage.OPTIMISER, robot, env, library,
                            DfsConfig(optimiser_replays=9), 0, (), {}, None, WORLDS)
    asked = toy_replays(monkeypatch, robot, env, stage.search_problem(task).start_q[
        leg_pitch_indices(robot)[:, 0]], worlds_fail=True)
    result = stage.run_optimiser(task)
    assert not result.success and result.budget_exhausted
    assert result.nodes_expanded == len(asked) == 9 and sum(asked) == 4
    assert result.keyframes == [] and result.depth == 0


class Written:
    """A DatasetWriter keeping what the stage writes."""

    def __init__(self) -> None:
        self.tables: dict[str, pl.DataFrame] = {}
        self.json: dict[str, Any] = {}

    def write_table(self, name: str, frame: pl.DataFrame, schema: Any = None) -> None:
        self.tables[name] = frame

    def write_json(self, name: str, obj: Any) -> None:
        self.json[name] = obj


def build_with(monkeypatch, robot, env, library, guided_success: bool) -> tuple[Written, list]:
    """The stage's build over toy searches: `all` and the library-unguided search succeed or
    fail together (50 or 400 nodes), the optimiser finds a motion in 5 replays, blind fails at its
    budget. Returns what was written and the optimiser runs asked for."""
    dfs = DfsConfig(ablation=["all"], optimiser_replays=7)
    tasks = [stage.SearchTask(label, robot, env, library, dfs, 0, (), {}, None, WORLDS)
             for label in stage.labels(dfs)]
    motion = [(0.0, np.zeros(len(robot.joint_names))), (2.0, np.ones(len(robot.joint_names)))]

    def run_search(task: stage.SearchTask) -> SearchResult:
        if task.label == stage.BLIND:
            return SearchResult(False, task.settings.node_budget, 0, 0.0, budget_exhausted=True)
        if guided_success:
            return SearchResult(True, 50, 1, 0.0, motion)
        return SearchResult(False, 400, 0, 0.0, budget_exhausted=True)

    optimised: list[stage.SearchTask] = []

    def run_optimiser(task: stage.SearchTask) -> SearchResult:
        optimised.append(task)
        return SearchResult(True, 5, 1, 0.0, [(t, q + 0.5) for t, q in motion])

    monkeypatch.setattr(stage, "tasks_for", lambda cfg, inputs: tasks)
    monkeypatch.setattr(stage, "run_search", run_search)
    monkeypatch.setattr(stage, "run_optimiser", run_optimiser)
    out = Written()
    stage.build(StageContext(OmegaConf.create({}), {}, 1, "toy"), out)
    return out, optimised


def test_the_optimiser_runs_only_where_every_guided_search_fails(monkeypatch, paper1) -> None:
    out, optimised = build_with(monkeypatch, *paper1, guided_success=True)
    budgets = dict(out.tables["searches"].select("label", "node_budget").iter_rows())
    assert optimised == [] and stage.OPTIMISER not in budgets
    assert out.json["search"]["run"] == "all"
    assert budgets[stage.BLIND] == 10 * 50  # blind_budget_factor x the guided nodes

    out, optimised = build_with(monkeypatch, *paper1, guided_success=False)
    rows = {r["label"]: r for r in out.tables["searches"].iter_rows(named=True)}
    assert [t.label for t in optimised] == [stage.OPTIMISER]
    assert rows[stage.OPTIMISER]["node_budget"] == 7 and rows[stage.OPTIMISER]["success"]
    assert rows[stage.OPTIMISER]["nodes_expanded"] == 5
    # the blind search gets node_budget where guided failed, the optimiser's motion or not
    assert rows[stage.BLIND]["node_budget"] == 400
    chosen = out.json["search"]
    assert chosen["run"] == stage.OPTIMISER and chosen["guided_nodes"] == 400
    assert out.tables["motion"]["t_ms"].to_list() == [0, 2000]
    assert out.tables["motion"].row(0)[-1] == 0.5  # the optimiser's motion, not `all`'s


def test_a_budget_below_one_acceptance_is_refused(tmp_path) -> None:
    paper1 = ["+experiment=paper1", f"lake.root={tmp_path}"]
    stage.check_optimiser_replays(compose_config([*paper1, "search.optimiser_replays=7"]))
    stage.check_optimiser_replays(compose_config(paper1))
    with pytest.raises(ConfigError, match=r"search\.optimiser_replays=3 .* \(7\)"):
        stage.check_optimiser_replays(compose_config([*paper1, "search.optimiser_replays=3"]))
    with pytest.raises(ConfigError, match=r"search\.optimiser_replays"):
        validate(compose_config([*paper1, "search.optimiser_replays=-1"]))


def test_the_key_is_left_out_of_the_ids_at_its_default(tmp_path) -> None:
    paper1 = ["+experiment=paper1", f"lake.root={tmp_path}"]
    assert DfsConfig().optimiser_replays == 0
    search = get_stage("search")
    assert "optimiser_replays" not in search.reads(compose_config(paper1))["search"]
    assert search.reads(compose_config([*paper1, "search.optimiser_replays=700"])
                        )["search"]["optimiser_replays"] == 700
