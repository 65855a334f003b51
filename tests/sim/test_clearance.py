"""Sole clearance: the lower sole's height above the (sloped) floor, per recorded tick, and the
flight margin built on it."""

from __future__ import annotations

import numpy as np
import pytest
from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.episodes import world_for
from locomo.motions.playback import play
from locomo.motions.standup import both_feet_off, margins
from locomo.search.acceptance import NominalMargins
from locomo.sim.clearance import SoleClearance


@pytest.mark.parametrize("slope_deg", [0.0, 10.0])
def test_soles_resting_on_the_floor_are_at_zero_and_a_lifted_robot_is_not(slope_deg):
    cfg = compose_config(["+experiment=standup", f"env.slope_deg={slope_deg}"])
    robot, env = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env)
    world = world_for(robot, env, 0)
    world.reset("standing")
    q = world.joint_positions()
    recording = play(world, [(0.0, q), (0.1, q)], 0.1)
    clearance = SoleClearance(robot, slope_deg)
    resting = clearance(recording.q, recording.values)
    assert np.all(np.abs(resting) < 0.0005)  # on the floor (contact penetration only)
    lifted = dict(recording.values)
    normal = clearance.normal
    for axis, key in enumerate(("trunk_x_m", "trunk_y_m", "trunk_world_z_m")):
        lifted[key] = recording.values[key] + 0.01 * normal[axis]  # 1 cm along the floor normal
    np.testing.assert_allclose(clearance(recording.q, lifted), resting + 0.01, atol=1e-9)


def test_a_flight_is_both_feet_lifted_not_contact_chatter():
    n = 10
    values = {"t_s": np.arange(n) * 0.004, "feet_x_m": np.zeros(n), "feet_y_m": np.zeros(n),
              "body_pitch_rad": np.zeros(n), "body_roll_rad": np.zeros(n),
              "trunk_z_m": np.full(n, 0.2), "floor_l_foot": np.zeros(n, bool),
              "floor_r_foot": np.zeros(n, bool)}
    chatter, hop = np.full(n, 0.0005), np.r_[np.zeros(7), 0.004, 0.006, 0.001]
    assert margins(values, 0.2, chatter)["both_feet_off_ticks"] == 0
    assert margins(values, 0.2, chatter)["both_feet_off_contact_ticks"] == n
    assert margins(values, 0.2, hop)["both_feet_off_ticks"] == 2
    assert margins(values, 0.2, hop)["max_both_feet_lift_mm"] == 6.0
    strict = NominalMargins(max_foot_slip_mm=15.0, max_both_feet_off_ticks=0)
    assert not strict.broken_by(values, (0.0, 0.0), chatter)
    assert strict.broken_by(values, (0.0, 0.0), hop)
    assert list(both_feet_off(hop)) == [False] * 7 + [True, True, False]
