"""search.optimiser_replays: where every guided search fails, a cross-entropy optimiser over the
search's level keyframes, judged by the search's robust acceptance, looks for a motion off the
depth-first search's lattice (docs/paper1.md, "Why the search misses the probe's motion")."""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
import pytest
from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.episodes import ReplayOutcome, StandupTask
from locomo.motions.standup import leg_pitch_indices
from locomo.parallel import worker_pool
from locomo.search import acceptance
from locomo.search.acceptance import NominalMargins, RobustAcceptance
from locomo.search.config import DfsConfig
from locomo.search.optimiser import KeyframeSpace, cem
from locomo.sim.perturb import Perturbation, perturbed
from locomo.stages import get_stage
from locomo.stages import search as stage

WORLDS = (Perturbation(friction_scale=0.85), Perturbation(mass_scale=1.03))
STRICT = NominalMargins(15.0, 0)
# The 1600 ms leg posture a toy world accepts (within WIDTH_DEG of it in every joint), as a
# change from sitting: no multiple of the search's 15 deg (or 7.5 deg) grid step.
OFFSET_DEG = np.array([-11.0, 17.0, -26.0])
WIDTH_DEG = 4.0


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
    seated + OFFSET_DEG the robot stands (slip below 15 mm), farther it slides (the slip grows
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
        slip_mm = 5.0 if worlds_fail else 5.0 + 2.5 * off_deg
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
    levels = stage.library_levels_ms(task.settings, library)
    space = KeyframeSpace(problem.start_q, problem.target_q, problem.joints, problem.lower_rad,
                          problem.upper_rad, np.array(levels[:-1]) / 1000, levels[-1] / 1000)
    checked = RobustAcceptance(problem.acceptance.task, problem.acceptance.settle_s, WORLDS,
                               STRICT)
    return space, checked


def test_the_optimiser_finds_a_motion_off_the_lattice(monkeypatch, paper1) -> None:
    robot, env, library = paper1
    space, checked = space_and_acceptance(robot, env, library)
    seated = space.held()[0]
    asked = toy_replays(monkeypatch, robot, env, seated)
    found = cem(space, checked, 400, seed=0)
    assert found.accepted and found.replays == len(asked) <= 400
    legs_1600 = found.best_x[list(space.times_s).index(1.6)]
    off = np.degrees(legs_1600 - seated)
    assert np.max(np.abs(off - OFFSET_DEG)) <= WIDTH_DEG
    # no lattice posture of the search lies in the accepted box: each joint's change from
    # sitting there is a sum of grid steps, multiples of 7.5 deg, all farther than WIDTH_DEG
    # from OFFSET_DEG in at least one joint
    nearest = np.round(OFFSET_DEG / 7.5) * 7.5
    assert np.max(np.abs(nearest - OFFSET_DEG)) > WIDTH_DEG - 1.0
    keyframes = space.keyframes(found.best_x)
    assert [t for t, _ in keyframes] == [0.0, 0.4, 0.8, 1.0, 1.2, 1.6, 2.0]
    assert np.array_equal(keyframes[-1][1], space.target_q)


def test_the_replays_never_exceed_the_budget(monkeypatch, paper1) -> None:
    robot, env, library = paper1
    space, checked = space_and_acceptance(robot, env, library)
    asked = toy_replays(monkeypatch, robot, env, space.held()[0], worlds_fail=True)
    found = cem(space, checked, 10, seed=0)
    assert not found.accepted
    assert found.replays == len(asked) == 10  # cut inside a candidate's acceptance replays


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


def test_the_key_is_left_out_of_the_ids_at_its_default(tmp_path) -> None:
    paper1 = ["+experiment=paper1", f"lake.root={tmp_path}"]
    assert DfsConfig().optimiser_replays == 0
    search = get_stage("search")
    assert "optimiser_replays" not in search.reads(compose_config(paper1))["search"]
    assert search.reads(compose_config([*paper1, "search.optimiser_replays=700"])
                        )["search"]["optimiser_replays"] == 700
