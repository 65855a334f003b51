"""The paper 2 report on a small hand-made locomote dataset: metrics layout, tables, figures."""

from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np
import polars as pl
import pytest
from PIL import Image

from locomo.config import compose_config
from locomo.lake import DatasetWriter, Lake
from locomo.report import write_report
from locomo.report.paper2 import MODES, missed_reasons, mode_target_met
from locomo.run_datasets import RunDatasets, StageKey
from locomo.stages import get_stage


def mode(d_bl: float, **extra: object) -> dict:
    return {"cycles": 5, "displacement_m_per_cycle": d_bl * 0.4545,
            "displacement_bl_per_cycle": d_bl, "std_bl": 0.01, "std_m": 0.0045, "fell": False,
            "ended_standing": True, "lateral_m": 0.0, "lost_posture_s": 0.0, **extra}


SUMMARIES = {
    "mode": {
        "forward_crawl": mode(0.6, time_to_stand_s=4.25), "backward_crawl": mode(0.2),
        "handstand": mode(0.0, held_s=1.5, reached=True, ended_standing=False,
                          time_to_stand_s=None),
        "in_place_hop": mode(0.01, flight_s_per_cycle=0.03, flight_s_min=0.02,
                             flight_every_cycle=True),
        "forward_hop": mode(0.02, flight_s_per_cycle=0.02, flight_s_min=0.0,
                            flight_every_cycle=False),
    },
    "walk": {name: {"forward_speed_mps": 0.12, "strafe_speed_mps": 0.04, "turn_rate_deg_s": 30.0,
                    "forward_m": 2.4, "lateral_drift_m": 0.1 * (i + 1),
                    "heading_change_deg": -30.5 * i, "zmp_in_support_fraction": 0.5,
                    "stance_foot_tilt_deg_median": 1.5, "double_support_fraction": 0.1,
                    "cop_margin_mm_median": 0.2, "cop_on_boundary_fraction": 0.9,
                    "slowed_fraction": 0.8, "cpg_coupling_max_rad_s": 0.0, "fell": False,
                    **({"phase_kick_error_deg": 60.0, "relock_s": 0.33,
                        "phase_kick_coupling_peak_rad_s": 9.0} if name == "phase_kick" else {})}
             for i, name in enumerate(("forward", "turn", "strafe", "phase_kick"))},
    "basic": {"sit_stand": {"ended_standing": True, "fell": False, "time_to_stand_s": 3.2},
              "get_up_supine": {"ended_standing": False, "fell": False,
                                "time_to_stand_s": None}},
}


def stock_run(ended: bool, fell: bool, get_ups: int, stand_s: float | None = 2.7) -> dict:
    attempt = {"page": "f up", "start_s": 3.32, "flag_before": "FORWARD",
               "flag_after": "STANDUP", "trunk_up_z_after": 0.97}
    return {"ended_standing": ended, "fell": fell, "time_to_stand_s": stand_s if ended else None,
            "played": ["f up"] * (1 + get_ups), "attempts": [attempt] * get_ups}


# The stock runs: f up single shot and in Robotis' loop, nominal and in two evaluation worlds;
# at 90 % torque the single shot ends face down, the loop's second f up stands it up (fell).
STOCK = {"f_up": stock_run(True, False, 0), "f_up_recover": stock_run(True, False, 0)}
STOCK_ROBUST = {
    "f_up": {"friction_75pct": stock_run(True, False, 0),
             "torque_90pct": stock_run(False, True, 0)},
    "f_up_recover": {"friction_75pct": stock_run(True, False, 0),
                     "torque_90pct": stock_run(True, True, 1, 6.02)}}
SUMMARIES = {**SUMMARIES, "stock": STOCK, "robust": {"stock": STOCK_ROBUST}}


def fake_dataset(tmp_path: Path, cfg, summaries: dict = SUMMARIES, schema: int | None = None):
    """A locomote dataset recording `cfg` as the stage does (its reads), with `summaries` and
    ticks for each of their walks and modes, at the stage's schema (or `schema`)."""
    joint_names = [j.name for j in cfg.robot.joints]
    n = 50
    rows = []
    for kind, run in [("walk", w) for w in summaries["walk"]] + [
            ("mode", m) for m in summaries["mode"]]:
        cols = {"kind": [kind] * n, "run": [run] * n, "timestamp": np.arange(n) * 0.008,
                "cycle": np.r_[np.full(10, -1), np.zeros(30, int), np.full(10, -1)],
                "com_world_x_m": np.linspace(0, 0.2, n), "com_world_y_m": np.zeros(n),
                "feet_z_m": np.abs(np.sin(np.arange(n) / 4)) * 0.01}
        for part in ("l_foot", "r_foot", "l_hand", "r_hand", "pelvis", "other"):
            cols[f"floor_{part}"] = cols["feet_z_m"] < 0.005
        for j in joint_names:
            cols[f"q_cmd_{j}_rad"] = np.sin(np.arange(n) / 5)
            cols[f"q_{j}_rad"] = np.sin(np.arange(n) / 5 - 0.2)
        rows.append(pl.DataFrame(cols))
    png = io.BytesIO()
    Image.fromarray(np.zeros((8, 8, 3), np.uint8)).save(png, format="png")

    def build(out: DatasetWriter) -> None:
        out.write_table("ticks", pl.concat(rows))
        out.write_table("snapshots", pl.DataFrame(
            {"kind": ["mode"] * 2, "run": ["forward_crawl"] * 2, "timestamp": [0.0, 1.0],
             "png": [png.getvalue()] * 2}))
        out.write_json("summaries", summaries)

    config = get_stage("locomote").reads(cfg)
    stage = get_stage("locomote")
    return Lake(tmp_path / "lake").materialize(
        "locomote", stage.schema_version if schema is None else schema, config, {}, build).dataset


@pytest.fixture(scope="module")
def report(tmp_path_factory: pytest.TempPathFactory):
    tmp_path = tmp_path_factory.mktemp("paper2_report")
    cfg = compose_config(["+experiment=paper2"])
    data = fake_dataset(tmp_path, cfg)
    run_dir = tmp_path / "run"
    metrics = write_report(cfg, RunDatasets({StageKey("locomote"): data}),
                           {"locomote": {"dataset_id": data.id}}, run_dir)
    return metrics, run_dir


def test_metrics_have_the_issue_layout(report) -> None:
    metrics, run_dir = report
    assert json.loads((run_dir / "metrics.json").read_text()) == metrics
    assert (metrics["experiment"], metrics["robot"]) == ("paper2", "darwin_op")
    assert metrics["body_length_m"] == pytest.approx(0.4545)
    assert set(metrics["modes"]) == set(MODES)
    for body in metrics["modes"].values():
        for key in ("cycles", "displacement_m_per_cycle", "displacement_bl_per_cycle",
                    "std_bl", "fell"):
            assert key in body
    assert metrics["modes"]["handstand"]["held_s"] == 1.5
    assert metrics["modes"]["in_place_hop"]["flight_s_per_cycle"] == 0.03
    for key in ("forward_speed_mps", "turn_rate_deg_s", "strafe_speed_mps", "lateral_drift_m",
                "zmp_in_support_fraction", "fell"):
        assert key in metrics["walk"]
    assert "stages" in metrics


def test_the_robot_and_its_figures_are_the_datasets_paper_2s_in_its_own_words(report) -> None:
    _, run_dir = report
    md = (run_dir / "report.md").read_text()
    assert md.startswith("# Paper 2: multi-modal locomotion of the DARwIn-OP (pybullet)\n")
    assert ("Servo model: MX-28, 2.5 N·m stall torque, 5.76 rad/s no-load speed (Webots' "
            "model allows 12.26 rad/s).") in md
    assert "Table I: displacement per motion cycle (body length 0.4545 m)" in md


def test_a_walk_on_another_robot_states_its_own_facts_and_no_empty_tables(tmp_path) -> None:
    cfg = compose_config(["+experiment=walk", "robot=op3"])
    walks = {name: SUMMARIES["walk"][name] for name in ("forward", "turn", "strafe")}
    data = fake_dataset(tmp_path, cfg, {"mode": {}, "walk": walks, "basic": {}})
    metrics = write_report(cfg, RunDatasets({StageKey("locomote"): data}),
                           {"locomote": {"dataset_id": data.id}}, tmp_path / "run")
    md = (tmp_path / "run" / "report.md").read_text()
    assert (metrics["robot"], metrics["body_length_m"]) == ("op3", 0.51)
    assert md.startswith("# Paper 2: multi-modal locomotion of the op3 (pybullet)\n")
    assert "Servos: 4.1 N·m stall torque, 4.82 rad/s no-load speed." in md
    for darwin_fact in ("DARwIn-OP", "MX-28", "Webots", "0.4545"):
        assert darwin_fact not in md
    assert "No modes ran" in md and "No basic pages ran" in md
    assert "| mode (as measured) |" not in md and "Motor positions of the crawl pages" not in md
    assert "forward speed at full x_amp" in md


def test_targets_follow_the_issue(report) -> None:
    metrics, _ = report
    met = {name: body["target_met"] for name, body in metrics["modes"].items()}
    assert met == {"forward_crawl": True, "backward_crawl": False, "handstand": True,
                   "in_place_hop": True, "forward_hop": False}
    assert not mode_target_met("forward_crawl", {**mode(0.9), "fell": True})


def test_report_shows_table_one_the_walk_table_and_figures(report) -> None:
    _, run_dir = report
    md = (run_dir / "report.md").read_text()
    assert "Table I" in md and "~0.5" in md and "not achieved" in md  # paper column
    assert "forward speed at full x_amp" in md
    for name in ("motors_forward_crawl", "motors_backward_crawl", "snapshots_forward_crawl",
                 "walk_paths", "hop_flight"):
        assert (run_dir / "figures" / f"{name}.png").is_file()
        assert f"figures/{name}.png" in md
    assert "data:image/png;base64" in (run_dir / "report.html").read_text()


def test_figures_name_modes_by_their_measurements(report) -> None:
    # The captions say what the motion measured as (the Table I label), not the page name only.
    metrics, run_dir = report
    md = (run_dir / "report.md").read_text()
    label = metrics["modes"]["forward_crawl"]["label"]
    assert f"*{label} (forward_crawl pages)*" in md  # its snapshot strip
    assert f"Fig. 5: {metrics['modes']['forward_crawl']['label']} (forward_crawl pages)" in md
    assert "Fig. 5: forward crawl motor positions" not in md


def test_report_says_whether_each_mode_and_get_up_returned_to_standing(report) -> None:
    metrics, run_dir = report
    assert metrics["modes"]["forward_crawl"]["time_to_stand_s"] == 4.25
    assert metrics["modes"]["handstand"]["ended_standing"] is False
    assert metrics["basics"]["get_up_supine"] == {"ended_standing": False, "fell": False,
                                                  "time_to_stand_s": None}
    md = (run_dir / "report.md").read_text()
    assert "returned to standing" in md and "yes, 4.2 s" in md
    assert "yes, 3.2 s" in md  # sit_stand, from the start of its pages


def test_every_walk_run_reports_its_drift_turning_feet_and_relocking(report) -> None:
    metrics, run_dir = report
    walk = metrics["walk"]
    assert walk["drift"]["strafe"] == {"lateral_drift_m": pytest.approx(0.3),
                                       "forward_m": 2.4, "heading_change_deg": -61.0}
    assert set(walk["drift"]) == {"forward", "turn", "strafe", "phase_kick"}
    assert walk["relock"]["phase_kick"]["relock_s"] == 0.33
    assert walk["targets_met"]["stance_foot_tilt"] and walk["targets_met"]["double_support"]
    assert walk["targets_met"]["relocks"]
    md = (run_dir / "report.md").read_text()
    assert "Every walk run" in md and "| strafe |" in md and "-61.0" in md
    assert "60 deg kick, 0.33 s" in md


def test_a_schema_4_walk_without_feet_measurements_still_reports() -> None:
    from locomo.report.paper2 import walk_metrics, walk_runs_table, walk_table, walk_targets_met

    old_keys = ("forward_speed_mps", "strafe_speed_mps", "turn_rate_deg_s", "forward_m",
                "lateral_drift_m", "heading_change_deg", "zmp_in_support_fraction", "fell")
    walks = {name: {k: v for k, v in SUMMARIES["walk"][name].items() if k in old_keys}
             for name in ("forward", "turn", "strafe")}
    walk = walk_metrics(walks)
    walk["targets_met"] = walk_targets_met(walk)
    assert walk["stance_foot_tilt_deg_median"] is None
    assert not walk["targets_met"]["stance_foot_tilt"] and not walk["targets_met"]["relocks"]
    assert "–" in str(walk_table(walk).rows) and "–" in str(walk_runs_table(walk).rows)


def test_table_one_names_modes_by_their_measurements_and_reports_them_robustly() -> None:
    """A head on the floor most of the time is a headstand, whatever the page is called; the
    robust columns are over the evaluation worlds, steady state."""
    from locomo.report.paper2 import metrics_from, table_one

    head = {"head_contact_tick_fraction": 0.85, "on_hands_held_s": 0.2, "is_handstand": False}
    robust_hand = {p: mode(0.0, steady_bl_per_cycle=0.01 * i, ended_standing=i != 0)
                   for i, p in enumerate(("friction_75pct", "torque_90pct", "mass_105pct"))}
    crawl = {p: mode(0.6, steady_bl_per_cycle=v) for p, v in
             (("friction_75pct", 0.55), ("torque_90pct", 0.45))}
    summaries = {**SUMMARIES,
                 "mode": {**SUMMARIES["mode"], "handstand": {
                     **SUMMARIES["mode"]["handstand"], **head}},
                 "robust": {"mode": {"handstand": robust_hand, "forward_crawl": crawl},
                            "basic": {"sit_stand": {"friction_75pct": SUMMARIES["basic"][
                                "sit_stand"]}}}}
    metrics = metrics_from(summaries, 0.4545)
    hand = metrics["modes"]["handstand"]
    assert hand["label"].startswith("headstand") and "85 %" in hand["label"]
    assert not hand["target_met"]
    assert hand["robust"]["held_and_stood_fraction"] == pytest.approx(2 / 3)
    assert hand["robust"]["steady_bl_mean"] == pytest.approx(0.01)
    assert hand["robust"]["steady_bl_sd"] == pytest.approx(np.std([0.0, 0.01, 0.02]))
    assert metrics["modes"]["forward_crawl"]["robust"]["crawl_target_fraction"] == 0.5
    assert metrics["basics"]["sit_stand"]["robust"]["stood_fraction"] == 1.0
    labels = [row[0] for row in table_one(metrics["modes"], {}, 0.4545).rows]
    assert "handstand" not in labels and any(lab.startswith("headstand") for lab in labels)


def test_a_robust_handstand_holds_and_stands_only_on_the_hands() -> None:
    """Per evaluation world the handstand carries on what it stood; a world held inverted on
    the head (a headstand) that returned to standing does not count as held and stood."""
    from locomo.report.paper2 import metrics_from, robust_table

    hands = {"head_contact_tick_fraction": 0.0, "on_hands_held_s": 5.04,
             "head_on_floor_fraction": 0.0, "is_handstand": True}
    head = {"head_contact_tick_fraction": 0.9, "on_hands_held_s": 0.1,
            "head_on_floor_fraction": 0.95, "is_handstand": False}
    robust_hand = {"friction_75pct": mode(0.0, steady_bl_per_cycle=0.0, **hands),
                   "torque_90pct": mode(0.0, steady_bl_per_cycle=0.0, **head)}
    summaries = {**SUMMARIES, "mode": {"handstand": {**SUMMARIES["mode"]["handstand"], **hands}},
                 "robust": {"mode": {"handstand": robust_hand}}}
    robust = metrics_from(summaries, 0.4545)["modes"]["handstand"]["robust"]
    per = robust["per_perturbation"]
    assert per["friction_75pct"]["held_and_stood"] and not per["torque_90pct"]["held_and_stood"]
    assert per["torque_90pct"] | head == per["torque_90pct"]
    assert robust["held_and_stood_fraction"] == 0.5 and not robust["goal_met"]
    row = robust_table({"handstand": {"robust": robust}}).rows[0]
    assert row[1:] == ["0.000 (on the hands 5.04 s)", "0.000 (on the hands 0.10 s) ✗"]


def test_missed_targets_say_why_in_words() -> None:
    """Table I's 'no' in words: a slow crawl gives its speed against the paper's, a crawl with
    a force spike says it is no crawl, a drop says its rise; met modes are not listed."""
    from locomo.report.paper2 import metrics_from, missed_targets, reference_table

    summaries = {**SUMMARIES, "mode": {
        "forward_crawl": mode(0.228, steady_bl_per_cycle=0.228, is_crawl=True),
        "backward_crawl": mode(0.3, steady_bl_per_cycle=0.3, is_crawl=False,
                               airborne_tick_fraction=0.0, peak_contact_force_bw=10.5),
        "in_place_hop": mode(0.0, flight_every_cycle=True, flight_com_rise_m=0.0038)}}
    text = missed_targets(metrics_from(summaries, 0.4545)["modes"], reference_table())
    assert "steady 0.228 BL/cycle against the paper's ~0.5" in text
    assert "backward_crawl): not a crawl" in text
    assert "COM rise in flight 3.8 mm < 8 mm" in text
    summaries["mode"] = {"backward_crawl": mode(0.3, steady_bl_per_cycle=0.3, is_crawl=True)}
    assert missed_targets(metrics_from(summaries, 0.4545)["modes"], reference_table()) == \
        "Every mode meets its nominal target."


def test_every_missed_test_is_named_in_words() -> None:
    """The words and the yes/no come from one list of failed tests: a hop without a flight in
    every cycle, or a handstand held too briefly, is named (not 'its cycles miss the target')."""
    hop = {**mode(0.0), "flight_every_cycle": False, "flight_com_rise_m": 0.01}
    assert missed_reasons("in_place_hop", hop, None) == ["no flight in every cycle"]
    assert not mode_target_met("in_place_hop", hop)
    stand = {**mode(0.1), "reached": True, "held_s": 0.5, "is_handstand": True}
    assert missed_reasons("handstand", stand, None) == ["held 0.50 s < 1 s"]
    assert mode_target_met("handstand", {**stand, "held_s": 1.0})


def test_the_stock_pages_report_ending_standing_and_without_a_fall_per_sequence(report) -> None:
    """Issue 15 item 5: each stock sequence's nominal outcome and, over the evaluation worlds,
    the share ending standing and the share ending standing without a fall."""
    metrics, run_dir = report
    single, loop = metrics["stock"]["f_up"], metrics["stock"]["f_up_recover"]
    assert (single["ended_standing"], single["fell"], single["get_ups"]) == (True, False, 0)
    assert single["robust"]["ended_standing_fraction"] == 0.5
    assert single["robust"]["stood_fraction"] == 0.5
    assert loop["robust"]["ended_standing_fraction"] == 1.0
    assert loop["robust"]["stood_fraction"] == 0.5  # stood up again after a fall
    assert loop["robust"]["get_ups_per_perturbation"] == {"friction_75pct": 0, "torque_90pct": 1}
    md = (run_dir / "report.md").read_text()
    assert "The real robot's pages" in md
    assert ("| f up recover | f up | prone | Robotis' loop | yes, 2.7 s | no | 0 | 100% of 2 "
            "| 50% of 2 (not: torque_90pct) | 1 of 2 |") in md
    # A single shot played no loop: no count of get-ups, none of worlds with one.
    assert ("| f up | f up | prone | single shot | yes, 2.7 s | no | – | 50% of 2 "
            "(not: torque_90pct) | 50% of 2 (not: torque_90pct) | – |") in md
    assert "older fall rule" not in md


def test_an_old_schema_7_report_says_its_falls_were_judged_by_the_older_rule(
        tmp_path: Path) -> None:
    cfg = compose_config(["+experiment=paper2"])
    old = {k: v for k, v in SUMMARIES.items() if k != "stock"}
    old["robust"] = {k: v for k, v in SUMMARIES["robust"].items() if k != "stock"}
    data = fake_dataset(tmp_path, cfg, old, schema=7)
    write_report(cfg, RunDatasets({StageKey("locomote"): data}),
                 {"locomote": {"dataset_id": data.id}}, tmp_path / "run")
    md = (tmp_path / "run" / "report.md").read_text()
    assert "locomote schema 7: falls judged from the first tick within the stand cone" in md
    assert "The real robot's pages" not in md
