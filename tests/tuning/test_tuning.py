"""The tuning package without physics: CEM on a known function, parameter slots and mirrors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from locomo.motions.pages import Page, PageLibrary, Step
from locomo.tuning.cem import CemConfig, cem_maximise
from locomo.tuning.params import (
    PageTuningConfig,
    ParamConfig,
    SlotConfig,
    apply,
    current_values,
    mirror_joint,
)

JOINTS = ("l_hip_pitch", "r_hip_pitch", "l_hip_roll", "r_hip_roll")


def test_cem_finds_the_maximum_of_a_quadratic_inside_the_box() -> None:
    target = np.array([0.3, -0.7])
    result = cem_maximise(lambda x: -float(np.sum((x - target) ** 2)), np.zeros(2),
                          np.full(2, -1.0), np.full(2, 1.0),
                          CemConfig(population=24, elite=6, iterations=15, seed=1))
    assert result.best_x == pytest.approx(target, abs=0.05)
    assert result.history[-1]["best"] >= result.history[0]["best"]


def test_cem_is_deterministic_for_a_seed() -> None:
    def run() -> np.ndarray:
        return cem_maximise(lambda x: -abs(x[0] - 0.2), np.zeros(1), -np.ones(1), np.ones(1),
                            CemConfig(population=6, elite=2, iterations=3, seed=4)).best_x
    assert np.array_equal(run(), run())


def test_mirror_swaps_sides_and_flips_roll_and_yaw() -> None:
    assert mirror_joint("l_hip_pitch") == ("r_hip_pitch", 1.0)
    assert mirror_joint("r_ankle_roll") == ("l_ankle_roll", -1.0)
    assert mirror_joint("l_hip_yaw") == ("r_hip_yaw", -1.0)
    assert mirror_joint("head_pan") == ("head_pan", -1.0)


def test_apply_sets_slots_then_mirrors_steps() -> None:
    page = Page("gait", (Step({"l_hip_pitch": 0.0}, 0.2), Step({}, 0.2)))
    library = PageLibrary({"gait": page}, JOINTS)
    tuning = PageTuningConfig(page="gait", mirror_steps={1: 0}, params=[
        ParamConfig("hip", -90, 0, [SlotConfig(step=0, joint="l_hip_pitch")]),
        ParamConfig("roll", -20, 20, [SlotConfig(step=0, joint="l_hip_roll")]),
        ParamConfig("time", 0.1, 1.0, [SlotConfig(step=0, time="move_s")]),
    ])
    tuned = apply(tuning, library, np.array([-40.0, 10.0, 0.35]))["gait"]
    assert tuned.steps[0].targets_rad["l_hip_pitch"] == pytest.approx(math.radians(-40))
    assert tuned.steps[0].move_s == pytest.approx(0.35)
    assert tuned.steps[1].targets_rad == pytest.approx(
        {"r_hip_pitch": math.radians(-40), "r_hip_roll": math.radians(-10)})
    assert current_values(tuning, PageLibrary({"gait": tuned}, JOINTS)) == pytest.approx(
        [-40.0, 10.0, 0.35])


def test_replace_page_block_swaps_one_page_and_keeps_the_rest() -> None:
    from locomo.tuning.pages import replace_page_block

    library = ("pages:\n  # about a\n  a:\n    steps:\n      - move_s: 1.0\n\n"
               "  # about b\n  b:\n    steps:\n      - move_s: 2.0\n")
    out = replace_page_block(library, "a", "a:\n  steps:\n  - move_s: 0.5\n")
    assert out == ("pages:\n  # about a\n  a:\n    steps:\n    - move_s: 0.5\n\n"
                   "  # about b\n  b:\n    steps:\n      - move_s: 2.0\n")
    with pytest.raises(ValueError, match="page 'c' not found"):
        replace_page_block(library, "c", "c: {}\n")


def test_a_blown_up_candidate_never_wins() -> None:
    from locomo.tuning.pages import BLOWN_UP_SCORE, ObjectiveConfig, score

    summary = {"blown_up": True, "displacement_m_per_cycle": 5.0, "cycles": 3}
    assert score(ObjectiveConfig(displacement=1.0), 1.0, summary) == BLOWN_UP_SCORE


def test_several_runs_and_the_chain_of_the_tuned_page() -> None:
    from locomo.tuning.pages import TuningConfig, _chain_has, _without_next, run_refs

    assert run_refs(TuningConfig(mode="get_up_prone", group="basics")) == ["basics.get_up_prone"]
    refs = ["modes.forward_crawl", "modes.handstand"]
    assert run_refs(TuningConfig(mode="x", runs=refs)) == refs
    with pytest.raises(ValueError, match="combine"):
        run_refs(TuningConfig(runs=refs, combine="max"))
    steps = (Step({}, 0.1),)
    library = PageLibrary({"a": Page("a", steps, next="b"), "b": Page("b", steps, next="c"),
                           "c": Page("c", steps)}, JOINTS)
    assert _chain_has(library, "a", "c") and not _chain_has(library, "b", "a")
    cut = _without_next(library, "a")
    assert cut["a"].next is None and cut["b"].next == "c"


def test_chest_down_term_rewards_lying_face_down() -> None:
    from locomo.tuning.pages import ObjectiveConfig, score

    base = {"blown_up": False, "displacement_m_per_cycle": 0.0, "cycles": 0, "lateral_m": 0.0,
            "ended_standing": False, "final_trunk_up_z": 0.0, "final_com_height_fraction": 0.1,
            "peak_upright_height_fraction": 0.1, "fell": False, "lost_posture_s": 0.0}
    objective = ObjectiveConfig(final_chest_down=1.0, fall=0.0)
    face_down = score(objective, 1.0, base | {"final_trunk_front_z": -1.0})
    face_up = score(objective, 1.0, base | {"final_trunk_front_z": 1.0})
    assert face_down == pytest.approx(1.0) and face_up == pytest.approx(-1.0)


def test_add_slots_write_a_centre_plus_a_phase_weighted_reach_and_read_back() -> None:
    # a stance limb at phases +1 and -1/3: hip = centre - phase * reach
    page = Page("gait", (Step({"l_hip_pitch": 0.0}, 0.2), Step({"l_hip_pitch": 0.0}, 0.2)))
    library = PageLibrary({"gait": page}, JOINTS)
    tuning = PageTuningConfig(page="gait", params=[
        ParamConfig("centre", -90, -50, [SlotConfig(step=0, joint="l_hip_pitch"),
                                         SlotConfig(step=1, joint="l_hip_pitch")]),
        ParamConfig("reach", 0, 30, [SlotConfig(step=0, joint="l_hip_pitch", scale=-1.0, add=True),
                                     SlotConfig(step=1, joint="l_hip_pitch", scale=1 / 3,
                                                add=True)]),
    ])
    tuned = apply(tuning, library, np.array([-70.0, 15.0]))["gait"]
    assert math.degrees(tuned.steps[0].targets_rad["l_hip_pitch"]) == pytest.approx(-85.0)
    assert math.degrees(tuned.steps[1].targets_rad["l_hip_pitch"]) == pytest.approx(-65.0)
    assert current_values(tuning, PageLibrary({"gait": tuned}, JOINTS)) == pytest.approx(
        [-70.0, 15.0])


def test_an_add_slot_without_an_earlier_setter_is_refused() -> None:
    page = Page("gait", (Step({"l_hip_pitch": 0.0}, 0.2),))
    tuning = PageTuningConfig(page="gait", params=[
        ParamConfig("reach", 0, 30, [SlotConfig(step=0, joint="l_hip_pitch", add=True)])])
    with pytest.raises(ValueError, match="reach: an add slot .*needs an earlier parameter"):
        current_values(tuning, PageLibrary({"gait": page}, JOINTS))
