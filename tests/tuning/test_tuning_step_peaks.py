"""The floor force over every physics step (locomo.tuning.substeps): a tuning objective with
`force_every_step` judges the peak between the stored ticks, and the backward crawl's plants
stay under issue 15's 6 body weights on every physics step nominally (docs/paper2.md)."""

from __future__ import annotations

import numpy as np
import pytest

from locomo.motions.runner import Trace
from locomo.motions.runs import simulate_run, weight_n
from locomo.robots.spec import load_robot_spec
from locomo.sim.config import load_env_config
from locomo.tuning.heldout import heldout_tasks
from locomo.tuning.pages import load_tuning
from locomo.tuning.substeps import StepPeakWorld, with_step_peaks


def test_the_world_keeps_one_peak_per_tick_at_least_the_stored_force() -> None:
    with StepPeakWorld(load_robot_spec("darwin_op"), load_env_config("flat")) as world:
        world.reset("standing")
        world.step_peak_n.clear()
        stored_n = [world.step().force_floor_n for _ in range(20)]
        assert world.substeps > 1  # else there is nothing between the ticks
        assert len(world.step_peak_n) == 20
        # a tick stores its last physics step, which the peak includes
        assert all(peak >= f - 1e-9 for peak, f in zip(world.step_peak_n, stored_n, strict=True))
        assert min(stored_n) > 0.0  # standing: the feet carry the robot


def test_step_peaks_replace_the_stored_force_only() -> None:
    columns = {"cycle": [0, 0, 1], "force_floor_n": [1.0, 2.0, 3.0]}
    out = with_step_peaks(columns, [1.5, 9.0, 3.0])
    assert out["force_floor_n"] == [1.5, 9.0, 3.0] and out["cycle"] == [0, 0, 1]
    assert columns["force_floor_n"] == [1.0, 2.0, 3.0]  # the trace is left alone
    with pytest.raises(ValueError, match="2 physics-step peaks for 3 ticks"):
        with_step_peaks(columns, [1.0, 2.0])


def test_the_backward_crawl_config_scores_every_physics_step() -> None:
    objective = load_tuning("conf/tuning/backward_crawl.yaml").objective
    assert objective.force_every_step and objective.max_force_bw < 6.0


@pytest.mark.slow
def test_the_backward_crawl_stays_under_6_bw_on_every_physics_step_nominally() -> None:
    task = heldout_tasks("conf/tuning/backward_crawl.yaml", None)[0]
    with StepPeakWorld(task.robot, task.env, seed=task.seed) as world:
        trace = Trace(task.robot.joint_names)
        summary = simulate_run(task, world, trace)
        every_n = np.asarray(world.step_peak_n)
    cycle = np.asarray(trace.columns["cycle"])
    every_bw = every_n[-len(cycle):][cycle >= 0] / weight_n(task.robot, task.env)
    assert summary["is_crawl"] and summary["held_and_stood"]
    assert every_bw.max() <= 6.0  # the page before session 9: 7.5 BW
