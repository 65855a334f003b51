"""search.check = kinematic: nodes are checked by forward kinematics (no physics stepped),
whole motions still by the physics' success test."""

from __future__ import annotations

import numpy as np
from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.episodes import StandupTask, standing_posture, standing_trunk_z, world_for
from locomo.search.acceptance import RobustAcceptance
from locomo.search.dfs import LIFT_OFF_M
from locomo.search.simulator import FootPlantedCom, KinematicSegments, WorldSegments
from locomo.stages.search import SearchTask, run_search

GP_F = {"name": "GP_F", "t_ms": 2000, "conditions": [
    {"attr": "COM_x", "op": "=", "value": 0.0085}, {"attr": "COM_z", "op": "=", "value": 0.237}]}


def parts():
    cfg = compose_config(["+experiment=standup", "search.check=kinematic",
                          "search.library_moves=false", "search.node_budget=12"])
    return cfg, OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env)


def test_kinematic_nodes_are_the_planted_feet_posture_and_step_no_physics():
    cfg, robot, env = parts()
    world = world_for(robot, env, 0)
    library = OmegaConf.to_object(cfg.motion)
    nominal = StandupTask(robot, env, 0, (), 0.0, library.success,
                          standing_trunk_z(robot, env, 0))
    physics = WorldSegments(world, robot, env.slope_deg, library.success,
                            RobustAcceptance(nominal, 1.0))
    sim = KinematicSegments(physics, LIFT_OFF_M)
    q_seated, values, _ = sim.root()
    planted = FootPlantedCom(robot, env.slope_deg)
    np.testing.assert_allclose([values["com_x_m"], values["com_z_m"], values["trunk_z_m"]],
                               planted(q_seated[None])[0])
    clock = world.t_s
    standing = standing_posture(robot, env)
    _, upright, lost, _ = sim.segment(q_seated, q_seated, standing, 0.4)
    assert not lost and upright["com_z_m"] > values["com_z_m"] + 0.05
    leaning_back = standing.copy()
    for side in ("l", "r"):  # ankles pitched back 40 deg: the COM far behind the heels
        leaning_back[robot.joint_names.index(f"{side}_ankle_pitch")] = np.radians(40.0)
    _, behind, lost, _ = sim.segment(q_seated, q_seated, leaning_back, 0.4)
    assert lost and behind["com_x_m"] < planted.support_x[0]
    assert world.t_s == clock  # nothing was simulated


def test_a_kinematic_search_simulates_only_whole_motions(monkeypatch):
    cfg, robot, env = parts()
    task = SearchTask("unguided", robot, env, OmegaConf.to_object(cfg.motion),
                      OmegaConf.to_object(cfg.search), cfg.seed, (), GP_F)
    tested = []
    accept = WorldSegments.accept

    def no_segments(*args):
        raise AssertionError("a kinematic search simulated a segment")

    def counted(self, keyframes, charge):
        tested.append(len(keyframes))
        return accept(self, keyframes, charge)

    monkeypatch.setattr(WorldSegments, "segment", no_segments)
    monkeypatch.setattr(WorldSegments, "accept", counted)
    result = run_search(task)
    assert result.nodes_expanded == 12 and tested  # the budget, with whole motions tested
    assert all(n == 6 for n in tested)  # seated + 5 keyframes, 400 ms apart
