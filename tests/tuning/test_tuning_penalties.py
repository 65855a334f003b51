"""Issue 15, robust tuning: the physical penalties of the objective (force spikes, airborne
ticks, chattering hands, parameters pinned at a bound), the displacement cap, and the worlds a
candidate is scored in (nominal and the acceptance set, never the evaluation set)."""

from __future__ import annotations

import numpy as np
import pytest

from locomo.motions.mode_metrics import ticks_over_force_per_cycle
from locomo.tuning import pages
from locomo.tuning.pages import (
    NOMINAL,
    ObjectiveConfig,
    TuningConfig,
    aggregate_worlds,
    candidate_scores,
    load_tuning,
    penalties,
    pinned_params,
    score,
    world_names,
)
from locomo.tuning.params import PageTuningConfig, ParamConfig, SlotConfig

# A clean crawl's summary: 0.2 m per cycle, 3 BW peak, never airborne, one touchdown per hand,
# a hand and a foot on the floor on every tick.
CLEAN = {"blown_up": False, "displacement_m_per_cycle": 0.2, "cycles": 4, "lateral_m": 0.0,
         "ended_standing": False, "final_trunk_up_z": 0.0, "final_trunk_front_z": 0.0,
         "final_com_height_fraction": 0.3, "peak_upright_height_fraction": 0.3, "fell": False,
         "lost_posture_s": 0.0, "peak_contact_force_bw": 3.0, "airborne_tick_fraction": 0.0,
         "hand_touchdowns_per_hand_per_cycle": 1.0, "hand_and_foot_down_fraction": 1.0}


def test_force_above_the_threshold_costs_per_body_weight() -> None:
    objective = ObjectiveConfig(displacement=1.0, force=0.05, max_force_bw=6.0)
    assert score(objective, 1.0, CLEAN) == pytest.approx(0.2)  # 3 BW: under the threshold
    spiky = CLEAN | {"peak_contact_force_bw": 19.0}
    assert penalties(objective, spiky)["force"] == pytest.approx(0.05 * 13.0)
    assert score(objective, 1.0, spiky) == pytest.approx(0.2 - 0.65)


def test_every_impact_over_the_limit_costs_beside_the_peak() -> None:
    """Two cycles of four ticks at 0.8 kN weight: the 5 BW and 9 BW ticks are over a 4 BW
    limit, one impact per cycle; the same peak with one impact costs half as much."""
    columns = {"cycle": np.array([-1, 0, 0, 0, 0, 1, 1, 1, 1]),
               "force_floor_n": 0.8 * np.array([20.0, 1.0, 5.0, 1.0, 2.0, 1.0, 1.0, 9.0, 3.0])}
    assert ticks_over_force_per_cycle(columns, 0.8, 4.0) == pytest.approx(1.0)
    assert ticks_over_force_per_cycle(columns, 0.8, 6.0) == pytest.approx(0.5)  # the 9 BW tick
    objective = ObjectiveConfig(displacement=1.0, impacts=0.2, max_force_bw=4.0)
    twice = CLEAN | {pages.IMPACTS_KEY: 1.0, "peak_contact_force_bw": 9.0}
    once = twice | {pages.IMPACTS_KEY: 0.5}
    assert penalties(objective, twice)["impacts"] == pytest.approx(0.2)
    assert score(objective, 1.0, once) - score(objective, 1.0, twice) == pytest.approx(0.1)
    with pytest.raises(ValueError, match=r"objective\.impacts needs"):
        score(objective, 1.0, CLEAN)


def test_airborne_ticks_cost_their_share() -> None:
    objective = ObjectiveConfig(displacement=1.0, airborne=10.0)
    bounding = CLEAN | {"airborne_tick_fraction": 0.03}
    assert score(objective, 1.0, bounding) == pytest.approx(0.2 - 0.3)
    assert score(objective, 1.0, bounding) < score(objective, 1.0, CLEAN)


def test_chattering_hands_cost_per_touchdown_above_the_allowance() -> None:
    objective = ObjectiveConfig(displacement=1.0, chatter=0.05, max_hand_touchdowns=2.0)
    assert score(objective, 1.0, CLEAN | {"hand_touchdowns_per_hand_per_cycle": 2.0}) \
        == pytest.approx(0.2)
    chattering = CLEAN | {"hand_touchdowns_per_hand_per_cycle": 6.8}
    assert score(objective, 1.0, chattering) == pytest.approx(0.2 - 0.05 * 4.8)


def test_ticks_without_a_hand_and_a_foot_down_cost_their_share() -> None:
    objective = ObjectiveConfig(displacement=1.0, unsupported=0.5)
    assert score(objective, 1.0, CLEAN) == pytest.approx(0.2)
    on_the_legs = CLEAN | {"hand_and_foot_down_fraction": 0.26}
    assert penalties(objective, on_the_legs)["unsupported"] == pytest.approx(0.5 * 0.74)


def test_a_penalty_on_a_run_without_crawl_figures_names_the_weight() -> None:
    hop = {k: v for k, v in CLEAN.items() if k != "peak_contact_force_bw"}
    with pytest.raises(ValueError, match=r"objective\.force needs a crawl's quality figures"):
        score(ObjectiveConfig(force=1.0), 1.0, hop)
    assert penalties(ObjectiveConfig(), hop) == {}  # no penalty weighted: nothing needed


def test_displacement_past_the_cap_earns_nothing() -> None:
    objective = ObjectiveConfig(displacement=1.0, displacement_cap_m=0.25)
    fast = CLEAN | {"displacement_m_per_cycle": 0.32}
    assert score(objective, 1.0, fast) == pytest.approx(0.25)
    assert score(objective, 1.0, CLEAN) == pytest.approx(0.2)


def _two_params(pinned: float = 0.0) -> TuningConfig:
    return TuningConfig(mode="forward_crawl", worlds=[NOMINAL],
                        objective=ObjectiveConfig(pinned=pinned, pinned_fraction=0.01),
                        tune=PageTuningConfig(page="forward_crawl", params=[
                            ParamConfig("shoulder", -150.0, -80.0),
                            ParamConfig("push_s", 0.1, 0.6)]))


def test_pinned_parameters_are_named_and_cost_per_parameter(monkeypatch) -> None:
    tuning = _two_params(pinned=0.02)
    assert pinned_params(tuning, np.array([-80.0, 0.3])) == ["shoulder"]
    assert pinned_params(tuning, np.array([-80.5, 0.1])) == ["shoulder", "push_s"]  # 0.7 deg
    assert pinned_params(tuning, np.array([-81.0, 0.3])) == []
    monkeypatch.setattr(pages, "_score_task", lambda task: 1.0)  # no physics: every world 1
    scores = candidate_scores(tuning, [np.array([-100.0, 0.3]), np.array([-80.0, 0.1])], 1)
    assert scores == pytest.approx([1.0, 1.0 - 2 * 0.02])


def test_worlds_are_nominal_and_the_acceptance_set_never_the_evaluation_set() -> None:
    default = world_names(TuningConfig(mode="forward_crawl"))
    assert default[0] == NOMINAL and "friction_85pct" in default
    assert "friction_75pct" not in default  # an evaluation world
    with pytest.raises(ValueError, match="'friction_75pct' is in the evaluation set"):
        world_names(TuningConfig(mode="forward_crawl", worlds=["friction_75pct"]))
    with pytest.raises(ValueError, match="'moon' is neither nominal nor in the acceptance"):
        world_names(TuningConfig(mode="forward_crawl", worlds=["moon"]))
    with pytest.raises(ValueError, match="aggregate: 'max'"):
        world_names(TuningConfig(mode="forward_crawl", aggregate="max"))


def test_worlds_aggregate_as_mean_or_low_quantile() -> None:
    scores = [0.0, 1.0, 2.0, 3.0, 4.0]
    assert aggregate_worlds(TuningConfig(), scores) == pytest.approx(2.0)
    assert aggregate_worlds(TuningConfig(aggregate="quantile", quantile=0.25), scores) \
        == pytest.approx(1.0)


def test_a_candidate_is_measured_in_a_perturbed_world_with_that_worlds_weight() -> None:
    """Physics: the crawl from its saved state, nominal and in the heavier acceptance world;
    the tuning's summary carries the crawl's quality figures, forces in that world's BW."""
    tuning = TuningConfig(mode="forward_crawl", cycles=1, hold_s=0.0,
                          overrides=load_tuning("conf/tuning/forward_walk.yaml").overrides,
                          tune=PageTuningConfig(page="forward_walk", params=[
                              ParamConfig("swap_s", 0.05, 0.3, [SlotConfig(
                                  step=0, time="move_s")])]))
    heavy = "mass_103pct_torque_93pct"
    nominal_b, heavy_b = pages.bench(tuning), pages.bench(tuning, None, heavy)
    assert heavy_b.weight_n == pytest.approx(1.03 * nominal_b.weight_n)
    summary = pages.evaluate(tuning, np.array([0.226]), None, heavy)
    assert summary["peak_contact_force_bw"] > 0.5 and "airborne_tick_fraction" in summary
    assert pages.IMPACTS_KEY in summary  # counted at the objective's limit, for `impacts`


def test_held_out_judging_swaps_in_the_tuned_page_and_names_an_unknown_one(tmp_path) -> None:
    from locomo.tuning.heldout import heldout_tasks, with_page

    page = tmp_path / "best.yaml"
    page.write_text("# tuned\nforward_crawl:\n  repeat: 6\n  steps:\n  - move_s: 0.3\n"
                    "    joints_deg: {l_knee: 40.0}\n")
    library = {"modes": {}, "pages": {"forward_crawl": {"steps": []}, "init": {"steps": []}}}
    swapped = with_page(library, page)
    assert swapped["pages"]["forward_crawl"]["steps"][0]["move_s"] == 0.3
    assert library["pages"]["forward_crawl"] == {"steps": []}  # the input stays as it was
    tasks = heldout_tasks("conf/tuning/forward_crawl.yaml", page)
    assert [t.perturbation for t in tasks][:2] == [None, "friction_75pct"]  # evaluation set
    assert len(tasks) == 9
    assert tasks[0].motion.pages["pages"]["forward_crawl"]["steps"][0]["move_s"] == 0.3
    page.write_text("crawl_fast: {steps: []}\n")
    with pytest.raises(ValueError, match="page 'crawl_fast' is not in the library"):
        with_page(library, page)


def test_a_search_checks_its_worlds_once_and_simulates_the_best_page_once_per_world(
        monkeypatch) -> None:
    """No physics: a two-generation search of one parameter over nominal and two acceptance
    worlds. The worlds are checked once per search (not per generation), and after it the
    best page is simulated once in each world (its summary is the first world's)."""
    from locomo.motions.pages import Page, PageLibrary, Step
    from locomo.tuning.cem import CemResult

    library = PageLibrary({"gait": Page("gait", (Step({"l_knee": 0.5}, 0.2),))}, ("l_knee",))
    monkeypatch.setattr(pages, "bench", lambda tuning, *rest: type("B", (), {"library": library}))
    monkeypatch.setattr(pages, "_score_task", lambda task: 1.0)
    checks, runs = [], []
    real_world_names = pages.world_names
    monkeypatch.setattr(pages, "world_names", lambda t: checks.append(1) or real_world_names(t))
    monkeypatch.setattr(pages, "evaluate", lambda tuning, x, ref, world: runs.append(
        (ref, world)) or {"displacement_bl_per_cycle": 0.1, "world": world})

    def two_generations(score, x0, low, high, cfg, many, log):
        many([x0]), many([x0, x0])
        return CemResult(np.asarray(x0), 1.0)

    monkeypatch.setattr(pages, "cem_maximise", two_generations)
    tuning = TuningConfig(mode="forward_crawl", worlds=[NOMINAL, "friction_85pct",
                                                        "friction_115pct"],
                          tune=PageTuningConfig(page="gait", params=[
                              ParamConfig("knee", 0.0, 60.0, [SlotConfig(joint="l_knee")])]))
    _, summary = pages.tune(tuning, 1, log=lambda m: None)
    assert len(checks) == 1
    assert sorted(runs) == sorted(("modes.forward_crawl", w) for w in tuning.worlds)
    assert summary["world"] == NOMINAL and set(summary["per_world"]) == set(tuning.worlds)
