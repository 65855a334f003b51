"""Same config and seed give bit-identical trajectories, whatever ran before."""

from __future__ import annotations

import hashlib
import math
from dataclasses import astuple, replace

import numpy as np
import pytest

from locomo.robots import get_robot
from locomo.sim import World, load_env_config

TICKS = 150


def rise(world: World, ticks: int = TICKS, amplitude_deg: float = 30.0) -> str:
    """Drive hips, knees and ankles away from the current targets; hash every tick's values and
    joint angles."""
    digest = hashlib.sha256()
    start = world.servos.targets.copy()
    names = world.kinematics.joint_names
    for k in range(ticks):
        q = start.copy()
        swing = math.radians(amplitude_deg) * math.sin(2 * math.pi * k / ticks)
        for side in "lr":
            q[names.index(f"{side}_hip_pitch")] -= swing
            q[names.index(f"{side}_knee")] += swing
            q[names.index(f"{side}_ankle_pitch")] -= 0.5 * swing
        world.set_joint_targets(q)
        values = world.step()
        digest.update(np.array(astuple(values), dtype=float).tobytes())
        digest.update(world.joint_positions().tobytes())
    return digest.hexdigest()


def hoap_world(env: str = "slope", seed: int = 0) -> World:
    return World(get_robot("hoap1").spec, load_env_config(env), seed=seed)


def test_two_fresh_worlds_give_identical_trajectories() -> None:
    hashes = []
    for _ in range(2):
        with hoap_world() as world:
            world.reset("seated")
            hashes.append(rise(world))
    assert hashes[0] == hashes[1]


def test_reset_does_not_depend_on_what_ran_before() -> None:
    with hoap_world() as fresh:
        fresh.reset("seated")
        expected = rise(fresh)
    with hoap_world() as used:
        used.reset("standing")
        rise(used, amplitude_deg=10.0)
        used.reset("seated")
        rise(used, amplitude_deg=45.0)
        used.reset("seated")
        assert rise(used) == expected


def test_branches_from_a_saved_state_replay_exactly() -> None:
    with hoap_world() as world:
        world.reset("seated")
        rise(world, ticks=40)
        state = world.save_state()
        first = rise(world)
        world.restore_state(state)
        rise(world, amplitude_deg=50.0)  # another branch
        world.restore_state(state)
        assert rise(world) == first
        world.discard_state(state)


def test_init_noise_is_seeded() -> None:
    env = replace(load_env_config("chair"), init_noise_deg=2.0)
    angles = []
    for seed in (1, 1, 2):
        with World(get_robot("hoap1").spec, env, seed=seed) as world:
            world.reset("standing")
            angles.append(world.servos.targets.copy())
    assert np.array_equal(angles[0], angles[1])
    assert not np.array_equal(angles[0], angles[2])
    assert np.abs(angles[2] - angles[0]).max() <= math.radians(4.0)


@pytest.mark.parametrize("servo_model", ["velocity", "torque"])
def test_a_compliant_command_does_not_outlive_a_reset(servo_model: str) -> None:
    """A command with kp_scale (a soft servo) and then a reset to a posture the world has not
    placed yet: the placement's settle runs at the spec's gains, as in a fresh world."""
    spec = replace(get_robot("darwin_op").spec, servo_model=servo_model)
    with World(spec, load_env_config("flat")) as fresh:
        fresh.reset("standing")
        expected = rise(fresh, ticks=40)
    with World(spec, load_env_config("flat")) as used:
        used.reset("prone")
        used.servos.command(used.servos.targets, np.full(len(spec.joints), 0.25))
        used.step()
        used.reset("standing")
        assert rise(used, ticks=40) == expected
