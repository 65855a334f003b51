"""Paper 2 report: Table I beside the paper's, the walking table, the basic pages, the real
robot's stock pages, the motor-position plots of forward and backward crawling (paper Figs. 5
and 7) and a snapshot strip per run. Reads only the `locomote` dataset."""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path
from typing import Any

import numpy as np
import polars as pl
from omegaconf import DictConfig
from PIL import Image

from locomo.motions.mode_metrics import CRAWL_MAX_FORCE_BW, HOP_MIN_RISE_M, mode_label, stood
from locomo.report.document import Document, Figure, Heading, Table, Text
from locomo.report.prerequisites import Prerequisites
from locomo.report.style import label, new_figure, save
from locomo.run_datasets import RunDatasets

REFERENCE = Path(__file__).parent / "reference" / "paper2_table1.csv"
MODES = ("forward_crawl", "backward_crawl", "handstand", "in_place_hop", "forward_hop")
HOPS = ("in_place_hop", "forward_hop")
FLOOR_PARTS = ("l_foot", "r_foot", "l_hand", "r_hand", "pelvis", "other")
MODE_KEYS = ("cycles", "displacement_m_per_cycle", "displacement_bl_per_cycle", "std_bl", "fell")
WALK_KEYS = ("forward_speed_mps", "turn_rate_deg_s", "strafe_speed_mps", "lateral_drift_m",
             "zmp_in_support_fraction", "fell")
# Issue 6's targets (what "met" means in the tables; not tunable on purpose).
WALK_TARGETS = {"forward_speed_mps": 0.1, "turn_rate_deg_s": 20.0, "strafe_speed_mps": 0.03}
CRAWL_TARGETS_BL = {"forward_crawl": 0.5, "backward_crawl": 0.25}
HANDSTAND_HELD_S = 1.0
HOP_DISPLACEMENT_BL = 0.05
# Issue 15's robust goals: each mode holds and returns to standing (and each crawl reaches its
# target in steady state) in at least this share of the evaluation perturbations.
ROBUST_GOAL_FRACTION = 0.9
# Paper 2's robot, and what the paper says of it (its servos; its simulator, Webots): said of a
# run on that robot only. Any other robot is named by its config (robot.name), and every figure
# (servo torque and speed, body length) comes from the dataset's recorded config.
PAPER_ROBOT, PAPER_ROBOT_TITLE = "darwin_op", "DARwIn-OP"
PAPER_SERVO, PAPER_SERVO_NOTE = "MX-28", "Webots' model allows 12.26 rad/s"
# The walks the walking table and the walk-path figure read.
WALK_RUNS = ("forward", "turn", "strafe")
# What build() reads besides the dataset: checked before anything is simulated.
PREREQUISITES = Prerequisites(
    stages=("locomote",),
    config_keys=("motion.body_length_m", "robot.joints"),
    entries={"motion.walk_runs": WALK_RUNS},
)


MODE_NOTES = (
    "The pages column names each mode's cycle page, as the dataset's config plays it "
    "(docs/paper2.md says what each page does, e.g. whether a crawl page is a walk or a trot). "
    "The handstand presses up from a pike on hands and feet onto the flat forearm ends, "
    "balanced by the IMU feedback on the shoulders (pages with balance: hands): 'held' counts "
    "ticks with the trunk head-down and the feet off the floor, the quality table the stretch "
    "on the hands alone. Table I names each mode after its measurements (table above), not its "
    "pages. Hop flight = no contact at all; the flight comes from tucking the legs after a push"
    " at the servos' speed limit, the COM hardly rises above its standing height. Every mode "
    "starts from standing and its pages end with the way back: the hops land in walk_ready; the"
    " crawls come down to hands and feet, walk the hands back, throw the body back onto the "
    "feet with a shoulder push and stand up; the handstand presses back down onto hands and "
    "feet, tucks, pushes back onto its feet, lies down face down on purpose and gets up as from"
    " prone. 'fell' judges the mode (its entry and cycles); 'returned to standing' = trunk "
    "within 25 deg of upright and the COM at >= 75 % of its standing height on the last tick, "
    "the time counted from the end of the cycles, and says when the way back went down to the "
    "floor (the fall rule's lying or rolled-over state, docs/paper2.md).")


def reference_table(path: Path = REFERENCE) -> dict[str, dict[str, str]]:
    with path.open() as f:
        return {row["mode"]: row for row in csv.DictReader(f)}


def mode_target_met(name: str, mode: dict[str, Any]) -> bool:
    """Issue 6's target for one mode (on the steady state, cycles 2..N, where measured), no
    fall, and issue 15's physical judgement where measured (a crawl without airborne ticks or
    force spikes, a hop rising >= 8 mm in flight, a handstand on the hands)."""
    return not missed_reasons(name, mode, None)


def missed_reasons(name: str, mode: dict[str, Any], paper_bl: str | None) -> list[str]:
    """The tests of a mode's nominal target it fails, in words (none: the target is met)."""
    bl = mode.get("steady_bl_per_cycle", mode["displacement_bl_per_cycle"])
    reasons = ["it fell"] if mode["fell"] else []
    if name in CRAWL_TARGETS_BL:
        if bl < CRAWL_TARGETS_BL[name]:
            reasons.append(f"steady {bl:.3f} BL/cycle against the paper's "
                           f"~{paper_bl or CRAWL_TARGETS_BL[name]}")
        if not mode.get("is_crawl", True):
            reasons.append("not a crawl (airborne ticks or contact force over "
                           f"{CRAWL_MAX_FORCE_BW:g} BW)")
    elif name == "handstand":
        if not mode.get("reached"):
            reasons.append("never inverted")
        if mode.get("held_s", 0.0) < HANDSTAND_HELD_S:
            reasons.append(f"held {mode.get('held_s', 0.0):.2f} s < {HANDSTAND_HELD_S:g} s")
        if not mode.get("is_handstand", True):
            reasons.append("not on the hands (a headstand)")
    elif name in ("in_place_hop", "forward_hop"):
        if not mode.get("flight_every_cycle"):
            reasons.append("no flight in every cycle")
        if name == "in_place_hop" and abs(bl) >= HOP_DISPLACEMENT_BL:
            reasons.append(f"moves {bl:.3f} BL/cycle, not in place")
        if name == "forward_hop" and bl <= HOP_DISPLACEMENT_BL:
            reasons.append(f"moves {bl:.3f} BL/cycle, not forward")
        if mode.get("flight_com_rise_m", HOP_MIN_RISE_M) < HOP_MIN_RISE_M:
            reasons.append(f"a drop, not a jump (COM rise in flight "
                           f"{1000 * mode['flight_com_rise_m']:.1f} mm < "
                           f"{1000 * HOP_MIN_RISE_M:g} mm)")
    else:
        raise KeyError(f"no target for mode '{name}'")
    return reasons


def missed_targets(modes: dict[str, dict[str, Any]], reference: dict[str, dict[str, str]]
                   ) -> str:
    """One sentence per mode that misses its target, saying why: Table I's 'no' in words."""
    lines = []
    for name, mode in modes.items():
        if mode["target_met"]:
            continue
        paper_bl = reference.get(name, {}).get("displacement_body_lengths_per_cycle")
        reasons = missed_reasons(name, mode, paper_bl)
        lines.append(f"{mode.get('label', name)} ({name}): {'; '.join(reasons)}.")
    return ("Targets missed nominally: " + " ".join(lines)) if lines else \
        "Every mode meets its nominal target."


# What a handstand's robust run carries beyond held and stood: on what it stood
# (mode_metrics.handstand_quality, and the head's share of the inverted ticks).
HANDSTAND_ROBUST_KEYS = ("on_hands_held_s", "head_contact_tick_fraction",
                         "head_on_floor_fraction", "is_handstand")


def _robust_run(run: dict[str, Any]) -> dict[str, Any]:
    """One evaluation world's outcome of a mode. A handstand held and stood only on the hands:
    'held' alone is the inverted posture, which a headstand also holds."""
    out = {"steady_bl_per_cycle": run.get("steady_bl_per_cycle"), "fell": run["fell"],
           "ended_standing": run["ended_standing"],
           "held_and_stood": not run["fell"] and run["ended_standing"]}
    if "is_handstand" in run:
        out |= {k: run[k] for k in HANDSTAND_ROBUST_KEYS if k in run}
        out["held_and_stood"] = out["held_and_stood"] and bool(run["is_handstand"])
    return out


def robust_of(name: str, runs: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """A mode's or basic's runs in the evaluation worlds: per perturbation its steady-state
    displacement, whether it held and returned to standing (a handstand: on the hands,
    _robust_run); across them the mean and SD of the steady displacement, the share that held
    and stood and (crawls) the share reaching the paper's value in steady state. Empty without
    robust runs (datasets of schema < 6)."""
    if not runs:
        return {}
    per = {p: _robust_run(r) for p, r in runs.items()}
    out: dict[str, Any] = {
        "perturbations": len(per),
        "held_and_stood_fraction": float(np.mean([r["held_and_stood"] for r in per.values()])),
        "per_perturbation": per,
    }
    steady = [r["steady_bl_per_cycle"] for r in per.values()
              if r["steady_bl_per_cycle"] is not None]
    if steady:
        out |= {"steady_bl_mean": float(np.mean(steady)), "steady_bl_sd": float(np.std(steady))}
    if name in CRAWL_TARGETS_BL:
        out["crawl_target_fraction"] = float(np.mean(
            [r["held_and_stood"] and r["steady_bl_per_cycle"] >= CRAWL_TARGETS_BL[name]
             for r in per.values()]))
    out["goal_met"] = out["held_and_stood_fraction"] >= ROBUST_GOAL_FRACTION and \
        out.get("crawl_target_fraction", 1.0) >= ROBUST_GOAL_FRACTION
    return out


def _robust_basic(runs: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """A basic page run (get-up, sit and stand) or stock run in the evaluation worlds: whether
    each ended standing without a fall (`per_perturbation`, mode_metrics.stood: the robust goal)
    and whether it ended standing at all, and the shares. Empty without robust runs."""
    if not runs:
        return {}
    per = {p: stood(r) for p, r in runs.items()}
    ended = {p: bool(r["ended_standing"]) for p, r in runs.items()}
    share = float(np.mean(list(per.values())))
    return {"robust": {"perturbations": len(per), "stood_fraction": share,
                       "ended_standing_fraction": float(np.mean(list(ended.values()))),
                       "goal_met": share >= ROBUST_GOAL_FRACTION, "per_perturbation": per,
                       "ended_standing_per_perturbation": ended}}


def _page_run_outcome(summary: dict[str, Any]) -> dict[str, Any]:
    """A basic or stock run's nominal outcome."""
    return {"ended_standing": summary["ended_standing"], "fell": summary["fell"],
            "time_to_stand_s": summary.get("time_to_stand_s")}


def stock_metrics(stock: dict[str, dict[str, Any]], robust: dict[str, dict[str, Any]]
                  ) -> dict[str, Any]:
    """Per stock run: its nominal outcome, the get-ups Robotis' loop played (nominal, and per
    evaluation world), and the robust shares (_robust_basic)."""
    out = {}
    for name, summary in stock.items():
        runs = robust.get(name, {})
        entry = (_page_run_outcome(summary) | {"played": summary["played"],
                                               "get_ups": len(summary["attempts"])}
                 | _robust_basic(runs))
        if runs:
            entry["robust"]["get_ups_per_perturbation"] = {p: len(r["attempts"])
                                                           for p, r in runs.items()}
        out[name] = entry
    return out


# Per walk run, the columns of the report's per-run table (metrics.json holds every key).
WALK_RUN_KEYS = ("forward_speed_mps", "strafe_speed_mps", "turn_rate_deg_s", "forward_m",
                 "lateral_drift_m", "heading_change_deg", "stance_foot_tilt_deg_median",
                 "double_support_fraction", "cop_margin_mm_median", "cop_on_boundary_fraction",
                 "zmp_in_support_fraction", "slowed_fraction", "fell")
FEET_KEYS = ("stance_foot_tilt_deg_median", "double_support_fraction", "cop_margin_mm_median",
             "cop_on_boundary_fraction")
# Issue 15's walk targets: flat stance feet (median tilt) and a real double support.
STANCE_TILT_TARGET_DEG = 2.0
DOUBLE_SUPPORT_TARGET = 0.05


def walk_metrics(walks: dict[str, dict[str, Any]]) -> dict[str, Any]:
    """The walk's headline numbers (speeds of the forward/turn/strafe runs, the forward walk's
    drift and feet), every run's drift and turning, and the CPG's re-locking after a kick."""
    forward, turn, strafe = walks["forward"], walks["turn"], walks["strafe"]
    gait_share = [w["zmp_in_support_fraction"] for w in walks.values()]
    kicked = {name: w for name, w in walks.items() if "relock_s" in w}
    return {
        "forward_speed_mps": forward["forward_speed_mps"],
        "turn_rate_deg_s": turn["turn_rate_deg_s"],
        "strafe_speed_mps": strafe["strafe_speed_mps"],
        "lateral_drift_m": forward["lateral_drift_m"],
        "heading_drift_deg": forward["heading_change_deg"],
        "zmp_in_support_fraction": forward["zmp_in_support_fraction"],
        "zmp_in_support_fraction_all_walks": float(np.mean(gait_share)),
        # None: a locomote dataset of schema < 5, from before the feet were measured.
        **{key: forward.get(key) for key in FEET_KEYS},
        "drift": {name: {"lateral_drift_m": w["lateral_drift_m"], "forward_m": w["forward_m"],
                         "heading_change_deg": w["heading_change_deg"]}
                  for name, w in walks.items()},
        "relock": {name: {k: w[k] for k in ("phase_kick_error_deg", "relock_s",
                                             "phase_kick_coupling_peak_rad_s",
                                             "cpg_coupling_max_rad_s")}
                   for name, w in kicked.items()},
        "fell": any(w["fell"] for w in walks.values()),
        "runs": walks,
    }


def walk_targets_met(walk: dict[str, Any]) -> dict[str, bool]:
    """Issue 6's speed targets, no fall, and issue 15's flat feet and double support (forward
    walk) and re-locking after every phase kick."""
    met = {k: walk[k] >= v for k, v in WALK_TARGETS.items()}
    return met | {
        "no_fall": not walk["fell"],
        "stance_foot_tilt": (walk["stance_foot_tilt_deg_median"] or math.inf)
        <= STANCE_TILT_TARGET_DEG,
        "double_support": (walk["double_support_fraction"] or 0.0) >= DOUBLE_SUPPORT_TARGET,
        "relocks": bool(walk["relock"]) and all(r["relock_s"] is not None
                                                for r in walk["relock"].values()),
    }


def metrics_from(summaries: dict[str, Any], body_length_m: float) -> dict[str, Any]:
    modes = {name: dict(summaries["mode"][name]) for name in MODES if name in summaries["mode"]}
    robust = summaries.get("robust", {})
    for name, mode in modes.items():
        mode["target_met"] = mode_target_met(name, mode)
        mode["label"] = mode_label(name, mode)
        mode["robust"] = robust_of(name, robust.get("mode", {}).get(name, {}))
    walk = walk_metrics(summaries["walk"])
    walk["targets_met"] = walk_targets_met(walk)
    basics = {name: _page_run_outcome(s) | _robust_basic(robust.get("basic", {}).get(name, {}))
              for name, s in summaries["basic"].items()}
    # Datasets of schema < 8 ran no stock pages.
    stock = stock_metrics(summaries.get("stock", {}), robust.get("stock", {}))
    return {"body_length_m": body_length_m, "modes": modes, "walk": walk, "basics": basics,
            "stock": stock}


# ----------------------------------------------------------------------------- tables


def _fmt(value: float | None, digits: int = 3) -> str:
    """The number, or '–' for one a dataset does not have (measured since a later schema)."""
    return "–" if value is None else f"{value:.{digits}f}"


def _mode_detail(mode: dict[str, Any]) -> str:
    if "held_s" in mode:
        return (f"held inverted {mode['held_s']:.2f} s; head on the floor "
                f"{100 * mode.get('head_on_floor_fraction', 0.0):.0f} % of it")
    if "flight_s_per_cycle" in mode:
        return (f"flight {1000 * mode['flight_s_per_cycle']:.0f} ms/cycle "
                f"(min {1000 * mode['flight_s_min']:.0f} ms), COM rise in flight "
                f"{1000 * mode.get('flight_com_rise_m', mode.get('com_rise_m_per_cycle', 0.0)):.1f}"
                " mm, peak knee speed "
                f"{mode.get('peak_knee_speed_rad_s', 0.0):.2f} rad/s")
    return f"sideways drift {mode.get('lateral_m', 0.0):+.3f} m over the cycles"


def _stand_time(summary: dict[str, Any]) -> str:
    seconds = summary.get("time_to_stand_s")
    if seconds is None:
        return "no"
    via = " (down on the floor on the way)" if summary.get("down_on_way_back") else ""
    return f"yes, {seconds:.1f} s{via}"


def _robust_cells(robust: dict[str, Any]) -> list[str]:
    """Table I's robust cells: steady displacement mean ± SD over the evaluation worlds, the
    share that held and returned to standing (and, crawls, reached the paper's value)."""
    if not robust:
        return ["–", "–"]
    held = f"{robust['held_and_stood_fraction']:.0%} of {robust['perturbations']}"
    if "crawl_target_fraction" in robust:
        held += f"; at target {robust['crawl_target_fraction']:.0%}"
    return [f"{robust['steady_bl_mean']:.3f} ± {robust['steady_bl_sd']:.3f}", held]


def table_one(modes: dict[str, dict[str, Any]], reference: dict[str, dict[str, str]],
              body_length_m: float) -> Table:
    rows = []
    for name, mode in modes.items():
        ref = reference.get(name)
        steady = mode.get("steady_bl_per_cycle")
        rows.append([
            mode.get("label", name.replace("_", " ")), mode.get("cycle_page", name),
            f"~{ref['displacement_body_lengths_per_cycle']}" if ref else "not achieved",
            f"{mode['displacement_bl_per_cycle']:.3f} ± {mode['std_bl']:.3f}" if steady is None
            else f"{steady:.3f} ± {mode['steady_std_bl']:.3f}",
            _fmt(mode.get("entry_cycle_bl")),
            *_robust_cells(mode.get("robust", {})),
            mode["fell"], _stand_time(mode), _mode_detail(mode), mode["target_met"],
            mode.get("robust", {}).get("goal_met", "–"),
        ])
    return Table(f"Table I: displacement per motion cycle (body length {body_length_m:g} m), "
                 "steady state = cycles 2..N (the entry cycle apart); backward crawl counts "
                 "distance travelled backwards. Nominal: the dataset's world; robust: mean ± SD "
                 "over the evaluation perturbations (conf/perturbations/default.yaml). 'Held "
                 "and stood': the mode did not fall and the robot ended standing (a handstand: "
                 "and stood on the hands alone in that world). Names follow "
                 "the measurements (page name beside them)",
                 ["mode (as measured)", "pages", "paper (BL/cycle)",
                  "nominal steady (BL/cycle, mean ± sd)", "entry cycle (BL)",
                  "robust steady (BL/cycle, mean ± SD)", "held and stood (robust)", "fell",
                  "returned to standing", "details", "target met",
                  f"robust goal (≥ {ROBUST_GOAL_FRACTION:.0%})"], rows)


def quality_table(modes: dict[str, dict[str, Any]]) -> Table:
    """Issue 15's physical figures, on every control tick of the nominal cycles."""
    rows = []
    for name, m in modes.items():
        if "is_crawl" in m:
            rows += [
                [name, "ticks with nothing on the floor", f"{m['airborne_tick_fraction']:.1%}",
                 "0", m["airborne_tick_fraction"] == 0.0],
                [name, "peak floor normal force", f"{m['peak_contact_force_bw']:.1f} BW",
                 f"≤ {CRAWL_MAX_FORCE_BW:g} BW", m["peak_contact_force_bw"] <= CRAWL_MAX_FORCE_BW],
                [name, "hand touchdowns per hand and cycle (chattering > 1)",
                 f"{m['hand_touchdowns_per_hand_per_cycle']:.1f}", "", ""],
                [name, "foot slip / COM travel (upper bound: rolling counts)",
                 f"{m['foot_slip_fraction']:.1%}", "", ""]]
        if "flight_com_rise_m" in m:
            rows.append([name, "COM rise in flight above lift-off, mean (max) per cycle",
                         f"{1000 * m['flight_com_rise_m']:.1f} "
                         f"({1000 * m['flight_com_rise_m_max']:.1f}) mm",
                         f"≥ {1000 * HOP_MIN_RISE_M:g} mm",
                         m["flight_com_rise_m"] >= HOP_MIN_RISE_M])
        if "is_handstand" in m:
            rows += [[name, "cycle ticks with the head (a link other than hands, feet, pelvis) "
                            "on the floor", f"{m['head_contact_tick_fraction']:.0%}", "", ""],
                     [name, "longest stretch inverted on the hands alone",
                      f"{m['on_hands_held_s']:.2f} s", f"≥ {HANDSTAND_HELD_S:g} s",
                      m["is_handstand"]]]
    return Table("What the modes physically are (issue 15), on every control tick of the "
                 "nominal cycles; BW = the model's weight",
                 ["mode", "quantity", "measured", "a real mode needs", "met"], rows)


def robot_title(robot_name: str) -> str:
    """How the report names the robot: paper 2's name for its own, else the config's name."""
    return PAPER_ROBOT_TITLE if robot_name == PAPER_ROBOT else robot_name


def servo_text(robot: dict[str, Any]) -> str:
    """The servos' stall torque and no-load speed as the robot config gives them
    (robot.joints[].servo; a range where joints differ), with the paper's servo model and
    simulator note on paper 2's robot."""
    torque = _spread([j["servo"]["max_torque_nm"] for j in robot["joints"]])
    speed = _spread([j["servo"]["max_velocity_rad_s"] for j in robot["joints"]])
    figures = f"{torque} N·m stall torque, {speed} rad/s no-load speed"
    if robot["name"] == PAPER_ROBOT:
        return f"Servo model: {PAPER_SERVO}, {figures} ({PAPER_SERVO_NOTE})."
    return f"Servos: {figures}."


def _spread(values: list[float]) -> str:
    low, high = min(values), max(values)
    return f"{low:g}" if low == high else f"{low:g}–{high:g}"


def walk_table(walk: dict[str, Any]) -> Table:
    met = walk["targets_met"]
    relock = ", ".join(f"{name}: {r['phase_kick_error_deg']:.0f} deg kick, "
                       + ("never" if r["relock_s"] is None else f"{r['relock_s']:.2f} s")
                       for name, r in walk["relock"].items()) or "no kick run"
    rows = [
        ["forward speed at full x_amp", _fmt(walk["forward_speed_mps"]), "m/s", "≥ 0.1",
         met["forward_speed_mps"]],
        ["turn rate at full a_amp", f"{walk['turn_rate_deg_s']:.1f}", "deg/s", "≥ 20",
         met["turn_rate_deg_s"]],
        ["strafe speed at full y_amp", _fmt(walk["strafe_speed_mps"]), "m/s", "≥ 0.03",
         met["strafe_speed_mps"]],
        ["stance-foot tilt, median (forward walk)",
         _fmt(walk["stance_foot_tilt_deg_median"], 2), "deg", f"≤ {STANCE_TILT_TARGET_DEG:g}",
         met["stance_foot_tilt"]],
        ["double support (forward walk)", _fmt(walk["double_support_fraction"]),
         "fraction of ticks", f"≥ {DOUBLE_SUPPORT_TARGET:g}", met["double_support"]],
        ["CoP margin inside the support polygon, median (forward walk)",
         _fmt(walk["cop_margin_mm_median"], 2), "mm", "", ""],
        ["CoP within 1 mm of the support boundary (forward walk)",
         _fmt(walk["cop_on_boundary_fraction"]), "fraction of ticks", "", ""],
        ["ZMP inside the support polygon (forward walk)",
         _fmt(walk["zmp_in_support_fraction"]), "fraction of ticks", "", ""],
        ["CPG re-locking after a phase kick (to 1 deg)", relock, "", "re-locks",
         met["relocks"]],
        ["fell in any walk", walk["fell"], "", "no", met["no_fall"]],
    ]
    return Table("Walking (CPG, Eq. 1-4), each command held 20 s (forward) / 10 s (turn, "
                 "strafe)", ["quantity", "ours", "unit", "target", "met"], rows)


def walk_runs_table(walk: dict[str, Any]) -> Table:
    """Every walk run: speeds, drift and turning, how the feet meet the floor, the Eq. 5
    slow-down's share of ticks."""
    rows = []
    for name, run in walk["runs"].items():
        rows.append([name, _fmt(run["forward_speed_mps"]), _fmt(run["strafe_speed_mps"]),
                     f"{run['turn_rate_deg_s']:.1f}", _fmt(run["forward_m"]),
                     _fmt(run["lateral_drift_m"]), f"{run['heading_change_deg']:.1f}",
                     _fmt(run.get("stance_foot_tilt_deg_median"), 2),
                     _fmt(run.get("double_support_fraction")),
                     _fmt(run.get("cop_margin_mm_median"), 2),
                     _fmt(run.get("cop_on_boundary_fraction")),
                     _fmt(run["zmp_in_support_fraction"]), _fmt(run.get("slowed_fraction")),
                     run["fell"]])
    return Table("Every walk run: travel along (forward) and across (drift, left > 0) the "
                 "initial facing and heading change over the walk; stance-foot tilt, double "
                 "support, CoP margin and ZMP share over the walking ticks; share of ticks the "
                 "Eq. 5 slow-down held the speed below the command",
                 ["run", "forward (m/s)", "strafe (m/s)", "turn (deg/s)", "forward (m)",
                  "drift (m)", "heading (deg)", "stance tilt (deg)", "double support",
                  "CoP margin (mm)", "CoP on edge", "ZMP inside", "slowed", "fell"], rows)


def basics_table(basics: dict[str, dict[str, Any]]) -> Table:
    rows = [[name.replace("_", " "), _stand_time(b), b["fell"], _robust_share(b, ENDED),
             _robust_share(b, STOOD)] for name, b in basics.items()]
    return Table("Basic pages (get-ups from lying face down / face up; sit down and stand up); "
                 "robust: the share of evaluation perturbations ending standing, and ending "
                 "standing without a fall (the robust goal)",
                 ["pages", "ended standing (time from the start)", "fell on the way",
                  "ended standing (robust)", "stood (robust)"], rows)


def stock_table(stock: dict[str, dict[str, Any]], runs: dict[str, dict[str, Any]]) -> Table:
    """The stock runs; `runs`: their config (motion.stock: pages, start posture, recover)."""
    rows = []
    for name, s in stock.items():
        run = runs[name]
        # A single shot plays no loop: its get-up columns are "–", not a count of none.
        recovers = bool(run.get("recover"))
        per = s.get("robust", {}).get("get_ups_per_perturbation", {})
        looped = sum(1 for n in per.values() if n)
        rows.append([name.replace("_", " "), " → ".join(run["pages"]),
                     run.get("start_posture", "standing"),
                     "Robotis' loop" if recovers else "single shot", _stand_time(s), s["fell"],
                     s["get_ups"] if recovers else "–", _robust_share(s, ENDED),
                     _robust_share(s, STOOD),
                     f"{looped} of {len(per)}" if per and recovers else "–"])
    return Table("The real robot's pages (the stock DARwIn-OP motion file): each sequence as "
                 "Robotis plays it, single shot and followed by Robotis' get-up loop "
                 "(StatusCheck: `f up` / `b up` while the fall flag says fallen); robust: the "
                 "share of evaluation perturbations ending standing, and ending standing "
                 "without a fall",
                 ["run", "pages", "from", "get-up loop", "ended standing (time from the start)",
                  "fell on the way", "get-ups played", "ended standing (robust)",
                  "ended standing without a fall (robust)", "worlds with a get-up (robust)"],
                 rows)


# _robust_share's two outcomes: ended standing; ended standing without a fall.
ENDED = ("ended_standing_fraction", "ended_standing_per_perturbation")
STOOD = ("stood_fraction", "per_perturbation")


def _robust_share(run: dict[str, Any], which: tuple[str, str]) -> str:
    """The share of evaluation worlds with the outcome, naming those without it."""
    robust = run.get("robust")
    fraction, per = which
    if not robust or fraction not in robust:  # ended standing: since locomote schema 8
        return "–"
    failed = [p for p, ok in robust[per].items() if not ok]
    return (f"{robust[fraction]:.0%} of {robust['perturbations']}"
            + (f" (not: {', '.join(failed)})" if failed else ""))


def robust_table(modes: dict[str, dict[str, Any]]) -> Table:
    """Per mode and evaluation perturbation: steady displacement, held and returned to
    standing (what `python -m locomo.replay ID --run NAME --perturbation P` re-runs)."""
    names = sorted({p for m in modes.values() for p in m.get("robust", {})
                    .get("per_perturbation", {})})
    rows = []
    for name, mode in modes.items():
        per = mode.get("robust", {}).get("per_perturbation", {})
        rows.append([name] + [_robust_cell(per.get(p)) for p in names])
    return Table("Table I robust, per evaluation perturbation: steady displacement (BL/cycle); "
                 "✗ = fell or did not return to standing; a handstand also gives its longest "
                 "stretch on the hands alone, and is ✗ when that is not a handstand",
                 ["mode", *names], rows)


def _robust_cell(run: dict[str, Any] | None) -> str:
    if run is None:
        return "–"
    hands = (f" (on the hands {run['on_hands_held_s']:.2f} s)" if "on_hands_held_s" in run
             else "")
    return f"{run['steady_bl_per_cycle']:.3f}{hands}" + ("" if run["held_and_stood"] else " ✗")


# ----------------------------------------------------------------------------- figures


def motor_figure(ticks: pl.DataFrame, run: str, joint_names: list[str], run_dir: Path,
                 name: str, title: str) -> Path:
    """Every joint's commanded and measured angle (deg) over the run; cycles shaded."""
    rows = ticks.filter(pl.col("run") == run)
    t = rows["timestamp"].to_numpy()
    cycle = rows["cycle"].to_numpy()
    cols = 4
    fig, axes = new_figure(math.ceil(len(joint_names) / cols), cols, width_in=11,
                           height_in=1.5 * math.ceil(len(joint_names) / cols), sharex=True)
    for ax, joint in zip(np.ravel(axes), joint_names, strict=False):
        ax.plot(t, np.degrees(rows[f"q_cmd_{joint}_rad"].to_numpy()), "--", label="commanded")
        ax.plot(t, np.degrees(rows[f"q_{joint}_rad"].to_numpy()), label="measured")
        if (cycle >= 0).any():
            ax.axvspan(t[cycle >= 0][0], t[cycle >= 0][-1], color="0.9", zorder=0)
        ax.set_title(joint, fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in np.ravel(axes)[len(joint_names):]:
        ax.axis("off")
    for ax in np.ravel(axes)[-cols:]:
        label(ax, "time", "s", "", None)
    for ax in np.ravel(axes)[::cols]:
        ax.set_ylabel("angle (deg)", fontsize=7)
    np.ravel(axes)[0].legend(loc="best", fontsize=6)
    fig.suptitle(title, fontsize=10)
    return save(fig, run_dir, name)


def measured_name(modes: dict[str, Any], run: str) -> str:
    """A run as the measurements name it (a mode's label, e.g. "forward bound (...)") with its
    pages' name; other runs (walks, basics) by their name."""
    if run in modes:
        return f"{modes[run]['label']} ({run} pages)"
    return run.replace("_", " ")


def hop_figure(ticks: pl.DataFrame, runs: list[str], names: dict[str, str], run_dir: Path
               ) -> Path:
    """Height of the lower sole above the floor over the hop cycles; airborne ticks marked."""
    fig, axes = new_figure(len(runs), 1, height_in=1.9 * len(runs), sharex=True, squeeze=False)
    for ax, run in zip(axes[:, 0], runs, strict=True):
        rows = ticks.filter((pl.col("run") == run) & (pl.col("cycle") >= 0))
        t = rows["timestamp"].to_numpy()
        airborne = ~np.logical_or.reduce([rows[f"floor_{p}"].to_numpy() for p in FLOOR_PARTS])
        ax.plot(t, 1000 * rows["feet_z_m"].to_numpy(), label="lower sole above the floor")
        ax.fill_between(t, 0, 1, where=airborne, transform=ax.get_xaxis_transform(),
                        color="0.85", label="airborne (no contact)")
        ax.legend(loc="upper right")
        label(ax, "", None, "height", "mm", names[run])
    label(axes[-1, 0], "time", "s", "height", "mm")
    fig.tight_layout()
    return save(fig, run_dir, "hop_flight")


def snapshot_strip(snapshots: pl.DataFrame, run: str, run_dir: Path) -> Path | None:
    rows = snapshots.filter(pl.col("run") == run).sort("timestamp")
    if rows.height == 0:
        return None
    images = [np.asarray(Image.open(io.BytesIO(png)).convert("RGB")) for png in rows["png"]]
    fig, axes = new_figure(1, len(images), width_in=1.45 * len(images), height_in=1.6)
    for ax, image, t_s in zip(np.atleast_1d(axes), images, rows["timestamp"], strict=True):
        ax.imshow(image)
        ax.set_title(f"t = {t_s:.1f} s", fontsize=7)
        ax.axis("off")
    return save(fig, run_dir, f"snapshots_{run}")


def walk_paths_figure(ticks: pl.DataFrame, run_dir: Path) -> Path:
    fig, ax = new_figure(width_in=5.0, height_in=4.0)
    walks = ticks.filter(pl.col("kind") == "walk")
    for run in walks["run"].unique(maintain_order=True).to_list():
        rows = walks.filter(pl.col("run") == run)
        ax.plot(rows["com_world_x_m"], rows["com_world_y_m"], label=run)
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend()
    label(ax, "COM x", "m", "COM y", "m", "Walk paths seen from above (start at the origin)")
    return save(fig, run_dir, "walk_paths")


# ----------------------------------------------------------------------------- build


def build(cfg: DictConfig, datasets: RunDatasets, run_dir: Path
          ) -> tuple[dict[str, Any], Document]:
    data = datasets.get("locomote")
    summaries = data.json("summaries")
    robot = data.config["robot"]  # what the dataset ran on, whatever the run's config says
    body_length_m = float(data.config["motion"]["body_length_m"])
    metrics = {"robot": robot["name"], **metrics_from(summaries, body_length_m)}
    for name, mode in metrics["modes"].items():
        mode["cycle_page"] = data.config["motion"]["modes"][name]["cycle_page"]
    ticks = data.table("ticks")
    snapshots = data.table("snapshots")
    joint_names = [j["name"] for j in robot["joints"]]
    doc = Document(f"Paper 2: multi-modal locomotion of the {robot_title(robot['name'])} "
                   "(pybullet)")
    doc.add(Text(f"Dataset {data.id}. {servo_text(robot)}"))
    if data.card["schema_version"] < 8:
        doc.add(Text(f"locomote schema {data.card['schema_version']}: falls judged from the "
                     "first tick within the stand cone (the older fall rule, docs/motions.md "
                     '"The fall rule"); no stock runs.'))
    doc.add(Heading("Table I: alternative locomotion modes"))
    if metrics["modes"]:
        doc.add(table_one(metrics["modes"], reference_table(), body_length_m),
                Text(missed_targets(metrics["modes"], reference_table())),
                robust_table(metrics["modes"]), quality_table(metrics["modes"]), Text(MODE_NOTES))
    else:
        doc.add(Text("No modes ran (motion.modes is empty, e.g. +experiment=walk): no Table I."))
    doc.add(Heading("Walking"), walk_table(metrics["walk"]), walk_runs_table(metrics["walk"]),
            Figure("COM paths of the walks", walk_paths_figure(ticks, run_dir)),
            Heading("Basic pages"),
            basics_table(metrics["basics"]) if metrics["basics"]
            else Text("No basic pages ran (motion.basics is empty)."))
    if metrics["stock"]:
        doc.add(Heading("The real robot's pages"),
                stock_table(metrics["stock"], data.config["motion"]["stock"]))
    names = {run: measured_name(metrics["modes"], run)
             for run in snapshots["run"].unique().to_list() + list(metrics["modes"])}
    crawls = [run for run in ("forward_crawl", "backward_crawl") if run in metrics["modes"]]
    if crawls:
        doc.add(Heading("Motor positions of the crawl pages (paper Figs. 5 and 7)"))
    for run, fig_name in (("forward_crawl", "Fig. 5"), ("backward_crawl", "Fig. 7")):
        if run in crawls:
            path = motor_figure(ticks, run, joint_names, run_dir, f"motors_{run}",
                                f"{names[run]}: commanded (dashed) and measured "
                                "joint angles; grey = measured cycles")
            doc.add(Figure(f"{fig_name}: {names[run]} motor positions", path))
    hops = [run for run in HOPS if run in metrics["modes"]]
    if hops:
        doc.add(Heading("Hop pages: flights"),
                Figure("Hop pages: the lower sole's height over the cycles; grey = airborne",
                       hop_figure(ticks, hops, names, run_dir)))
    doc.add(Heading("Snapshots"))
    for run in snapshots["run"].unique(maintain_order=True).to_list():
        path = snapshot_strip(snapshots, run, run_dir)
        if path is not None:
            doc.add(Figure(names[run], path))
    return metrics, doc
