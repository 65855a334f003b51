"""search.late_rise_share: when the first pass finds no motion within its share of the budget,
a second pass from the start orders each node's children hold-first (least leg movement from
the node's keyframe) with standing reachable at the servos' limits, so it tries the "hold
flexed, rise late" motions the default ordering ranks behind every early riser
(docs/paper1.md, "Hold flexed, rise late")."""

from __future__ import annotations

import itertools
import math
from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest
from test_dfs import ATTRS, LEGS, START, TARGET, ToySim, toy_com
from test_reachable_speed import SERVO_RAD_S, HoldingSim

from locomo.config import ConfigError, compose_config, validate
from locomo.robots import get_robot
from locomo.search import dfs
from locomo.search.config import DfsConfig
from locomo.stages import get_stage
from locomo.stages import search as stage
from locomo.stages.search import (
    blind_settings,
    check_late_rise_share,
    leg_servo_speed_rad_s,
    search_servo_limits,
)

LOWER, UPPER = np.radians([-120.0, 0.0, -60.0]), np.radians([0.0, 130.0, 30.0])


def late_rise_search(sim: HoldingSim, **settings) -> dfs.SearchResult:
    config = DfsConfig(library_moves=False, **{"reachable_speed": "servo", **settings})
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


class RecordingSim(HoldingSim):
    """HoldingSim that records where each segment starts (t, legs)."""

    def __init__(self):
        super().__init__()
        self.starts: list[tuple[float, np.ndarray]] = []

    def segment(self, state, q_from, q_to, duration_s):
        self.starts.append((state[0], q_from[LEGS[:, 0]].copy()))
        return super().segment(state, q_from, q_to, duration_s)


def test_the_first_pass_stops_at_its_share_and_the_budget_still_holds() -> None:
    sim = RecordingSim()
    found = late_rise_search(sim, late_rise_share=0.5, node_budget=10, tries_per_node=125)
    assert found.nodes_expanded <= 10 and len(sim.segments) <= 10
    # The first pass gets nodes 1..5 (children of the start, all lost: each extends the legs);
    # node 6 is the late pass's first, from the start, holding the seated legs.
    held = START[LEGS[:, 0]]
    assert not any(np.allclose(q[LEGS[:, 0]], held) for q in sim.segments[:5])
    t_s, legs = sim.starts[5]
    assert t_s == 0.0 and np.allclose(legs, held)
    assert np.allclose(sim.segments[5][LEGS[:, 0]], held)
    assert dfs.late_rise_nodes(DfsConfig(node_budget=400, late_rise_share=0.25)) == 100
    assert dfs.late_rise_nodes(DfsConfig()) == 0


class RefusingSim(ToySim):
    """ToySim whose every segment is kept and every whole motion refused, recording the states
    it made and those the search released."""

    def __init__(self):
        super().__init__(accept_if=lambda keyframes: False)
        self.made: list[np.ndarray] = []
        self.released: list[int] = []

    def segment(self, state, q_from, q_to, duration_s):
        out = super().segment(state, q_from, q_to, duration_s)
        self.made.append(out[0])
        return out

    def release(self, state):
        self.released.append(id(state))


def test_the_cut_first_pass_releases_the_states_it_held() -> None:
    # The first pass goes straight down (every segment kept) and is cut at node 5 with its path
    # of four states held; the late pass starts from the start and needs none of them.
    sim = RefusingSim()
    late_rise_search(sim, late_rise_share=0.5, node_budget=10)
    assert {id(state) for state in sim.made[:4]} <= set(sim.released)


def test_the_late_pass_keeps_standing_reachable_at_the_servo_limits() -> None:
    # At the move set's speeds (the default rule) no posture held flexed to 1600 ms can still
    # stand; the late pass judges reachability at the servo limits, which admit one.
    assert not late_rise_search(HoldingSim(), reachable_speed="move_set").success
    found = late_rise_search(HoldingSim(), reachable_speed="move_set", late_rise_share=0.5)
    assert found.success and found.late_pass
    t_s, q = found.keyframes[-2]
    assert t_s == pytest.approx(1.6) and math.degrees(q[LEGS[1, 0]]) >= 80.0


def test_the_search_stage_gives_the_search_servo_limits_for_the_late_pass() -> None:
    robot = get_robot("hoap1").spec
    assert search_servo_limits(robot, DfsConfig()) is None
    assert np.array_equal(search_servo_limits(robot, DfsConfig(late_rise_share=0.5)),
                          SERVO_RAD_S)
    i = robot.joint_names.index("l_knee")
    joints = list(robot.joints)
    joints[i] = replace(joints[i], servo=replace(joints[i].servo, max_velocity_rad_s=math.inf))
    with pytest.raises(ConfigError, match=r"search\.late_rise_share=0\.5 needs"):
        search_servo_limits(replace(robot, joints=joints), DfsConfig(late_rise_share=0.5))
    assert np.array_equal(leg_servo_speed_rad_s(robot), SERVO_RAD_S)


class Captured(Exception):
    """Raised by the stand-in search once it has seen what run_search passes it."""


def servo_passed_by_run_search(monkeypatch, settings: DfsConfig):
    """The servo limits run_search hands the search for a library-unguided task with these
    settings (the world, problem and search stood in for: only the wiring is under test)."""
    seen = {}

    def stand_in(*args, **kwargs):
        seen["servo_rad_s"] = args[12] if len(args) > 12 else kwargs.get("servo_rad_s")
        raise Captured

    problem = SimpleNamespace(start_q=START, target_q=TARGET, joints=LEGS, lower_rad=LOWER,
                              upper_rad=UPPER, acceptance=None)
    monkeypatch.setattr(stage, "world_for", lambda *args: None)
    monkeypatch.setattr(stage, "search_problem", lambda task: problem)
    monkeypatch.setattr(stage, "WorldSegments", lambda *args: ToySim())
    monkeypatch.setattr(stage, "search", stand_in)
    task = SimpleNamespace(guideposts=(), label=stage.UNGUIDED, robot=get_robot("hoap1").spec,
                           env=SimpleNamespace(slope_deg=0.0), seed=0, settings=settings,
                           library=SimpleNamespace(success=None, duration_ms=2000),
                           target={"conditions": [{"value": 0.0}, {"value": 0.3}]}, hints=None)
    with pytest.raises(Captured):
        stage.run_search(task)
    return seen["servo_rad_s"]


def test_run_search_passes_the_servo_limits_when_the_late_pass_is_on(monkeypatch) -> None:
    assert servo_passed_by_run_search(monkeypatch, DfsConfig()) is None
    late = servo_passed_by_run_search(monkeypatch, DfsConfig(late_rise_share=0.5))
    assert np.array_equal(late, SERVO_RAD_S)


def test_blind_is_the_default_search_whatever_the_late_rise_share() -> None:
    # Issue 14's blind: grid children by the kinematic distance to the standing COM, standing
    # reachable as the move set allows. The late pass (which would find this motion) is not it.
    def blind(share: float) -> dfs.SearchResult:
        settings = blind_settings(DfsConfig(reachable_speed="move_set", late_rise_share=share),
                                  400)
        return late_rise_search(HoldingSim(), **{
            k: getattr(settings, k) for k in ("node_budget", "late_rise_share",
                                              "reachable_speed")})
    default, late = blind(0.0), blind(0.5)
    assert (late.success, late.nodes_expanded, late.late_pass) == \
        (default.success, default.nodes_expanded, False)
    assert [t for t, _ in late.keyframes] == [t for t, _ in default.keyframes]
    assert all(np.array_equal(a, b) for (_, a), (_, b) in zip(late.keyframes, default.keyframes,
                                                            strict=True))
    assert late_rise_search(HoldingSim(), reachable_speed="move_set", node_budget=400,
                            late_rise_share=0.5).success  # what the late pass would change


def test_a_share_that_buys_no_node_is_refused(tmp_path) -> None:
    paper1 = ["+experiment=paper1", f"lake.root={tmp_path}"]
    check_late_rise_share(compose_config([*paper1, "search.late_rise_share=0.5"]))
    with pytest.raises(ConfigError, match=r"search\.late_rise_share=0\.0001 .*search\.node_budget"):
        check_late_rise_share(compose_config([*paper1, "search.late_rise_share=0.0001"]))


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
