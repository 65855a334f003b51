"""The floor force over every physics step (locomo.tuning.substeps): a tuning objective with
`force_every_step` judges the peak between the stored ticks, and the backward crawl's plants
stay under issue 15's 6 body weights on every physics step nominally (docs/paper2.md)."""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np
import pybullet as p
import pytest

from locomo.motions.mode_metrics import (
    FLOOR_STEP_PEAK_KEY,
    IMPACTS_KEY,
    crawl_quality,
    stance_feet,
)
from locomo.motions.runner import Trace
from locomo.motions.runs import simulate_run, weight_n
from locomo.robots.spec import load_robot_spec
from locomo.sim.config import load_env_config
from locomo.sim.world import World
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


class OldStepPeakWorld(World):
    """StepPeakWorld as merged first: its own stepping loop (the floor counters skipped)."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.step_peak_n: list[float] = []

    def step_physics(self) -> None:
        peak_n = 0.0
        for _ in range(self.substeps):
            p.stepSimulation(physicsClientId=self.client_id)
            contacts = p.getContactPoints(bodyA=self.body, bodyB=self.meter.floor_id,
                                          physicsClientId=self.client_id)
            peak_n = max(peak_n, math.fsum(c[9] for c in contacts if c[9] > 0.0))
        self.step_peak_n.append(peak_n)


def test_the_world_counts_its_physics_steps_and_keeps_the_same_peaks() -> None:
    robot, env = load_robot_spec("darwin_op"), load_env_config("flat")
    runs = {}
    for kind in (World, StepPeakWorld, OldStepPeakWorld):
        with kind(robot, env) as world:
            world.reset("standing")
            world.set_joint_targets(world.joint_positions() + 0.3)  # a jolt: peaks between ticks
            stored_n = [world.step().force_floor_n for _ in range(15)]
            runs[kind] = (stored_n, world.physics_steps, world.physics_cpu_s,
                          getattr(world, "step_peak_n", [])[-15:])
    plain, peaks, old = runs[World], runs[StepPeakWorld], runs[OldStepPeakWorld]
    assert peaks[0] == plain[0] == old[0]  # the same physics
    assert peaks[1] == plain[1] > 0 and peaks[2] > 0.0  # counted as any World's steps
    assert peaks[3] == old[3]  # bit for bit the peaks of the first version
    assert any(peak > f for peak, f in zip(peaks[3], peaks[0], strict=True))


@pytest.mark.parametrize("servo_model", ["velocity", "torque"])
def test_the_world_and_the_step_peak_world_run_the_same_physics(servo_model: str) -> None:
    """Under the torque servo model too, whose law reads its place in the tick (ServoBank.drive):
    StepPeakWorld's one-step-at-a-time stepping must not restart it every physics step."""
    robot = replace(load_robot_spec("darwin_op"), servo_model=servo_model)
    env = load_env_config("flat")
    angles = []
    for kind in (World, StepPeakWorld):
        with kind(robot, env) as world:
            world.reset("prone")
            world.set_joint_targets(world.joint_positions() + 0.3)
            for _ in range(40):
                world.step()
            angles.append(world.joint_positions())
    assert np.array_equal(angles[0], angles[1])


def crawl_columns() -> dict[str, list[Any]]:
    """Made-up crawl ticks: two cycles of hands and feet on the floor, the feet loaded."""
    rng = np.random.default_rng(3)
    n = 40
    columns: dict[str, list[Any]] = {"cycle": [-1] * 4 + [0] * 18 + [1] * 18}
    for part in ("l_hand", "r_hand", "l_foot", "r_foot", "pelvis", "other"):
        columns[f"floor_{part}"] = (rng.random(n) < (0.7 if "_" in part else 0.0)).tolist()
    for name in ("com_world_x_m", "com_world_y_m", "l_foot_x_m", "l_foot_y_m", "r_foot_x_m",
                 "r_foot_y_m"):
        columns[name] = np.cumsum(rng.random(n) * 0.002).tolist()
    columns["force_l_foot_n"] = (rng.random(n) * 4.0).tolist()
    columns["force_r_foot_n"] = (rng.random(n) * 4.0).tolist()
    columns["force_floor_n"] = (np.asarray(columns["force_l_foot_n"])
                                + np.asarray(columns["force_r_foot_n"]) + 2.0).tolist()
    return columns


def test_step_peaks_are_a_column_of_their_own() -> None:
    columns = {"cycle": [0, 0, 1], "force_floor_n": [1.0, 2.0, 3.0]}
    out = with_step_peaks(columns, [1.5, 9.0, 3.0])
    assert out[FLOOR_STEP_PEAK_KEY] == [1.5, 9.0, 3.0]
    assert out["force_floor_n"] == [1.0, 2.0, 3.0] and out["cycle"] == [0, 0, 1]
    assert FLOOR_STEP_PEAK_KEY not in columns  # the trace is left alone
    with pytest.raises(ValueError, match="2 physics-step peaks for 3 ticks"):
        with_step_peaks(columns, [1.0, 2.0])


def test_the_peak_and_impacts_judge_the_step_peaks_the_stance_the_stored_force() -> None:
    columns = crawl_columns()
    stored_n = np.asarray(columns["force_floor_n"])
    peaks_n = (stored_n * np.where(np.arange(len(stored_n)) % 5 == 0, 6.0, 1.0)).tolist()
    weight_n, limit_bw = 3.0, 5.0
    judged = crawl_quality(with_step_peaks(columns, peaks_n), weight_n, limit_bw)
    # every crawl figure as when the peaks replaced the stored force (the first version): the
    # objective's force, impacts and other terms of a kept page score the same
    assert judged == crawl_quality({**columns, "force_floor_n": peaks_n}, weight_n, limit_bw)
    assert judged["peak_contact_force_bw"] > crawl_quality(columns, weight_n)[
        "peak_contact_force_bw"] and judged[IMPACTS_KEY] > 0
    # a foot's share of the floor force compares loads of the same (last) physics step
    stance = stance_feet(with_step_peaks(columns, peaks_n))
    assert (stance == stance_feet(columns)).all()
    assert (stance != stance_feet({**columns, "force_floor_n": peaks_n})).any()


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
