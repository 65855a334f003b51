"""search.late_rise_share: when the first pass finds no motion within its share of the budget,
a second pass from the start orders each node's children hold-first (least leg movement from
the node's keyframe) with standing reachable at the servos' limits, so it tries the "hold
flexed, rise late" motions the default ordering ranks behind every early riser
(docs/paper1.md, "Hold flexed, rise late")."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from test_dfs import ATTRS, LEGS, START, TARGET, toy_com
from test_reachable_speed import SERVO_RAD_S, HoldingSim

from locomo.config import ConfigError, compose_config, validate
from locomo.search import dfs
from locomo.search.config import DfsConfig
from locomo.stages import get_stage

LOWER, UPPER = np.radians([-120.0, 0.0, -60.0]), np.radians([0.0, 130.0, 30.0])


def late_rise_search(sim: HoldingSim, **settings) -> dfs.SearchResult:
    config = DfsConfig(library_moves=False, reachable_speed="servo", **settings)
    return dfs.search(sim, config, START, TARGET, LEGS, LOWER, UPPER, 2000, [], ATTRS,
                      target_com=toy_com(TARGET)[0, :2], servo_rad_s=SERVO_RAD_S)


def first_children(hold_first: bool, tries: int) -> list[np.ndarray]:
    """The leg postures of the first `tries` candidates the search offers from the start."""
    settings = DfsConfig(library_moves=False, reachable_speed="servo")
    sim = HoldingSim()
    state, values, q_measured = sim.root()
    run = dfs._Run(sim, settings, LEGS, LOWER, UPPER, TARGET, [400, 800, 1200, 1600, 2000],
                   {}, ATTRS, None, toy_com(TARGET)[0, :2], SERVO_RAD_S, {},
                   seated_trunk_z_m=values["trunk_z_m"], hold_first=hold_first)
    node = dfs.Node(0, START.copy(), state, values, q_measured)
    offered = dfs._candidates(run, node, 400, None)
    return [q[LEGS[:, 0]] for q in itertools.islice(offered, tries)]


def test_the_default_ordering_never_offers_the_held_posture_within_the_tries() -> None:
    held = START[LEGS[:, 0]]
    tries = DfsConfig().tries_per_node
    default = first_children(hold_first=False, tries=tries)
    assert not any(np.allclose(legs, held) for legs in default)  # every one extends towards GP_F
    late = first_children(hold_first=True, tries=tries)
    assert np.allclose(late[0], held)
    step = math.radians(DfsConfig().step_deg)
    moved = [round(float(np.linalg.norm(legs - held)), 6) for legs in late]
    assert moved == sorted(moved) and moved[1] == pytest.approx(step, abs=1e-6)


def test_the_late_rise_pass_finds_the_motion_held_flexed_the_first_pass_misses() -> None:
    # HoldingSim loses every segment before 2 s with the knee below 80 deg: only a posture held
    # flexed to the last level stands. The default ordering at 16 tries never offers one.
    first = late_rise_search(HoldingSim())
    assert not first.success and not first.budget_exhausted
    sim = HoldingSim()
    found = late_rise_search(sim, late_rise_share=0.5)
    assert found.success
    assert found.nodes_expanded == len(sim.segments) + 1  # every segment and the replay count
    assert found.nodes_expanded > first.nodes_expanded  # the first pass ran first, in full
    t_s, q = found.keyframes[-2]
    assert t_s == pytest.approx(1.6) and math.degrees(q[LEGS[1, 0]]) >= 80.0


def test_the_first_pass_stops_at_its_share_and_the_budget_still_holds() -> None:
    sim = HoldingSim()
    late_rise_search(sim, late_rise_share=0.5, node_budget=10, tries_per_node=125)
    assert len(sim.segments) <= 10
    assert dfs.late_rise_nodes(DfsConfig(node_budget=400, late_rise_share=0.25)) == 100
    assert dfs.late_rise_nodes(DfsConfig()) == 0


def test_the_late_rise_pass_needs_servo_limits() -> None:
    config = DfsConfig(library_moves=False, late_rise_share=0.5)
    with pytest.raises(ValueError, match="search.late_rise_share"):
        dfs.search(HoldingSim(), config, START, TARGET, LEGS, LOWER, UPPER, 2000, [], ATTRS,
                   target_com=toy_com(TARGET)[0, :2])


def test_the_share_is_checked_and_left_out_of_the_ids_at_its_default(tmp_path) -> None:
    paper1 = ["+experiment=paper1", f"lake.root={tmp_path}"]
    with pytest.raises(ConfigError, match="search.late_rise_share"):
        validate(compose_config([*paper1, "search.late_rise_share=1.5"]))
    stage = get_stage("search")
    assert "late_rise_share" not in stage.reads(compose_config(paper1))["search"]
    assert stage.reads(compose_config([*paper1, "search.late_rise_share=0.5"])
                       )["search"]["late_rise_share"] == 0.5
