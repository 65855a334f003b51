"""Paper 2's measurements (issue 6, part 4) over the per-tick columns of a run (see runner.Trace).

Displacement is signed along the robot's initial facing: the feet heading at the first tick,
from the COM position there. A mode's cycles are the passes of its cycle page; the displacement
of a cycle is the forward COM travel from the tick before the pass to its last tick.
Everything here is numpy over plain columns, so the report can recompute it from the lake.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from locomo.motions.locomotion import FallConfig, PageRunConfig

Columns = Mapping[str, Any]
FLOOR_PARTS = ("l_foot", "r_foot", "l_hand", "r_hand", "pelvis", "other")


def _col(columns: Columns, name: str) -> np.ndarray:
    return np.asarray(columns[name])


def facing_components(columns: Columns) -> tuple[np.ndarray, np.ndarray]:
    """COM travel since the first tick: (forward, left) along the initial feet heading (m)."""
    x, y = _col(columns, "com_world_x_m"), _col(columns, "com_world_y_m")
    yaw = float(_col(columns, "feet_yaw_rad")[0])
    dx, dy = x - x[0], y - y[0]
    c, s = math.cos(yaw), math.sin(yaw)
    return c * dx + s * dy, -s * dx + c * dy


def longest_true_s(mask: np.ndarray, dt_s: float) -> float:
    """Duration of the longest run of consecutive True values (s)."""
    best = count = 0
    for value in np.asarray(mask, dtype=bool):
        count = count + 1 if value else 0
        best = max(best, count)
    return best * dt_s


def on_floor(columns: Columns, parts: tuple[str, ...] = FLOOR_PARTS) -> np.ndarray:
    return np.logical_or.reduce([_col(columns, f"floor_{part}").astype(bool) for part in parts])


def flipped(columns: Columns, posture: str, fall: FallConfig) -> np.ndarray:
    """Per tick: down (see down) after having stood. A fall is going down after having
    stood, so the ticks before the robot first stands (stood_for_fall_rule: a get-up from
    lying) are not judged."""
    is_down = down(columns, posture, fall)
    judged = np.cumsum(stood_for_fall_rule(columns, fall, is_down)) > 0
    return is_down & judged


# On the back: the trunk's forward axis this far above horizontal (down).
ON_BACK_DEG = 45.0


def down(columns: Columns, posture: str, fall: FallConfig) -> np.ndarray:
    """Per tick: rolled onto a side, lying on the floor, or (unless inverted on purpose) on
    the back."""
    side = np.abs(_col(columns, "trunk_left_z")) > math.sin(math.radians(fall.side_roll_deg))
    lying = _col(columns, "com_world_z_m") < fall.lying_com_height_m
    is_down = side | lying
    if posture != "inverted":
        is_down |= _col(columns, "trunk_front_z") > math.sin(math.radians(ON_BACK_DEG))
    return is_down


def stood_for_fall_rule(columns: Columns, fall: FallConfig, is_down: np.ndarray) -> np.ndarray:
    """Per tick: the robot stands, as far as a fall is judged from (flipped): the trunk within
    fall.stand_tilt_deg of vertical (the stand posture) and not down by the same rule
    (is_down, the run's down). The cone alone reaches past ON_BACK_DEG leaning back
    (50 > 45 deg), so a get-up rising from the back through 45-50 deg was upright and on its
    back in the same tick; leaving out the down ticks removes only that contradiction."""
    return in_posture(columns, "stand", fall) & ~is_down


def blown_up(columns: Columns, max_speed_mps: float = 1.5, window_s: float = 0.1,
             max_com_z_m: float = 1.0) -> bool:
    """The physics left its valid range: the COM moved horizontally faster than max_speed_mps
    averaged over window_s (the MX-28 limbs' tips reach ~1.2 m/s; a fall is mostly vertical),
    rose above max_com_z_m, or is not finite. Counted as a fall."""
    x, y, z = (_col(columns, f"com_world_{a}_m") for a in "xyz")
    t = _col(columns, "t_s")
    if not np.all(np.isfinite(z)) or np.any(z > max_com_z_m):
        return True
    if len(t) < 2:
        return False
    lag = max(1, int(round(window_s / float(np.median(np.diff(t))))))
    if len(t) <= lag:
        return False
    speed = np.hypot(x[lag:] - x[:-lag], y[lag:] - y[:-lag]) / (t[lag:] - t[:-lag])
    return bool(np.any(speed > max_speed_mps))


def in_posture(columns: Columns, posture: str, fall: FallConfig) -> np.ndarray:
    """Per tick: whether the trunk holds the posture the mode needs."""
    up = _col(columns, "trunk_up_z")
    if posture in ("stand", "hop"):
        return up >= math.cos(math.radians(fall.stand_tilt_deg))
    if posture == "crawl":
        return _col(columns, "trunk_front_z") <= -math.sin(math.radians(fall.crawl_chest_down_deg))
    if posture == "inverted":
        head_down = up <= -math.sin(math.radians(fall.inverted_head_down_deg))
        return head_down & ~on_floor(columns, ("l_foot", "r_foot"))
    raise ValueError(f"posture: unknown posture '{posture}'")


def cycle_numbers(cycle: np.ndarray) -> list[int]:
    """The passes of the cycle page a `cycle` column holds, in order (-1, off the cycles,
    left out)."""
    return sorted(set(cycle[cycle >= 0].tolist()))


def cycle_displacements_m(columns: Columns, forward_m: np.ndarray) -> np.ndarray:
    """Forward travel (m) of each pass of the cycle page, in order."""
    cycle = _col(columns, "cycle")
    out = []
    for k in cycle_numbers(cycle):
        ticks = np.flatnonzero(cycle == k)
        before = max(ticks[0] - 1, 0)
        out.append(forward_m[ticks[-1]] - forward_m[before])
    return np.asarray(out, dtype=float)


def flight_per_cycle_s(columns: Columns, dt_s: float) -> np.ndarray:
    """Longest airborne time (no part on the floor) within each cycle (s)."""
    cycle = _col(columns, "cycle")
    airborne = ~on_floor(columns)
    cycles = cycle_numbers(cycle)
    return np.asarray([longest_true_s(airborne[cycle == k], dt_s) for k in cycles], dtype=float)


def com_rise_per_cycle_m(columns: Columns) -> np.ndarray:
    """Highest COM within each cycle above the COM at the cycle's start (m): the hop height."""
    cycle, z = _col(columns, "cycle"), _col(columns, "com_world_z_m")
    cycles = cycle_numbers(cycle)
    out = []
    for k in cycles:
        ticks = np.flatnonzero(cycle == k)
        out.append(z[ticks].max() - z[ticks[0]])
    return np.asarray(out, dtype=float)


def flight_com_rise_per_cycle_m(columns: Columns) -> np.ndarray:
    """Per cycle, the largest COM rise during a flight (no part on the floor) above the COM
    height on the last tick before lift-off (m); 0 for a cycle without flight. Unlike
    com_rise_per_cycle_m this is the jump itself, not a rise while still pushing."""
    cycle, z = _col(columns, "cycle"), _col(columns, "com_world_z_m")
    airborne = ~on_floor(columns)
    cycles = cycle_numbers(cycle)
    best = dict.fromkeys(cycles, 0.0)
    for start, stop in _true_runs(airborne):
        k = int(cycle[start])
        if k < 0 or start == 0:
            continue
        best[k] = max(best[k], float(z[start:stop].max() - z[start - 1]))
    return np.asarray([best[k] for k in cycles], dtype=float)


def _true_runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """(start, stop) index pairs of the runs of consecutive True values."""
    padded = np.r_[False, np.asarray(mask, dtype=bool), False].astype(np.int8)
    edges = np.flatnonzero(np.diff(padded))
    return list(zip(edges[::2].tolist(), edges[1::2].tolist(), strict=True))


def touchdowns(mask: np.ndarray) -> int:
    """How often a contact begins (False -> True) within the ticks; the first tick counts if
    it already touches."""
    return len(_true_runs(mask))


# Issue 15's judgement of a crawl (on every control tick of the cycles): no tick with nothing
# on the floor, and the floor's normal force never above this many body weights.
CRAWL_MAX_FORCE_BW = 6.0
# A hop is a jump when the COM rises at least this far in flight above its lift-off height.
HOP_MIN_RISE_M = 0.008
# A handstand: inverted on the hands with no other link on the floor, this long at a stretch.
HANDSTAND_MIN_HELD_S = 1.0


# crawl_quality's count of the cycle ticks over a force limit, per cycle (tuning's `impacts`)
IMPACTS_KEY = "ticks_over_force_limit_per_cycle"
# A trace's per-tick peak floor force over every physics step (N; locomo.tuning.substeps,
# the objective's force_every_step): where present, the peak and the impacts judge it instead
# of force_floor_n, the last physics step's, which stays with the parts' forces of that step.
FLOOR_STEP_PEAK_KEY = "force_floor_step_peak_n"


def floor_force_judged_n(columns: Columns) -> np.ndarray:
    """Per tick, the floor force the crawl's peak and impacts judge (FLOOR_STEP_PEAK_KEY)."""
    return _col(columns, FLOOR_STEP_PEAK_KEY if FLOOR_STEP_PEAK_KEY in columns
                else "force_floor_n")


def crawl_quality(columns: Columns, weight_n: float,
                  max_force_bw: float | None = None) -> dict[str, Any]:
    """How the cycles of a crawl meet the floor, on every control tick of the cycles: the share
    of ticks with nothing on the floor, the peak floor normal force in body weights, hand
    touchdowns per hand and cycle (1 = one clean placement; more = chattering), the feet's
    slip (their horizontal travel while on the floor on consecutive ticks, over the COM's
    travel: rolling on a sole edge counts as slip too, so it is an upper bound), how hands and
    feet alternate (limb_alternation), and whether that is a crawl (no airborne tick, force
    <= CRAWL_MAX_FORCE_BW). With `max_force_bw`, also the ticks whose floor normal force is
    above that many body weights, per cycle (IMPACTS_KEY: the peak is one sampled tick, the
    count is the smoother signal a search needs beside it)."""
    cycle = _col(columns, "cycle")
    ticks = cycle >= 0
    n_cycles = len(set(cycle[ticks].tolist()))
    impacts = ({} if max_force_bw is None
               else {IMPACTS_KEY: ticks_over_force_per_cycle(columns, weight_n, max_force_bw)})
    airborne = float(np.mean(~on_floor(columns)[ticks])) if ticks.any() else 0.0
    peak_bw = float(floor_force_judged_n(columns)[ticks].max()) / weight_n if ticks.any() \
        else 0.0
    hands = [touchdowns(_col(columns, f"floor_{h}").astype(bool)[ticks]) for h in ("l_hand",
                                                                               "r_hand")]
    return {
        **limb_alternation(columns, ticks),
        "airborne_tick_fraction": airborne,
        "peak_contact_force_bw": peak_bw,
        "hand_touchdowns_per_hand_per_cycle": float(np.mean(hands)) / max(n_cycles, 1),
        "hand_contact_tick_fraction": float(np.mean(on_floor(columns, ("l_hand", "r_hand"))[ticks]))
        if ticks.any() else 0.0,
        "foot_slip_fraction": foot_slip_fraction(columns, ticks),
        "is_crawl": airborne == 0.0 and peak_bw <= CRAWL_MAX_FORCE_BW,
        **impacts,
    }


def ticks_over_force_per_cycle(columns: Columns, weight_n: float, max_force_bw: float) -> float:
    """Cycle ticks whose floor normal force exceeds max_force_bw body weights, per cycle."""
    cycle = _col(columns, "cycle")
    over = floor_force_judged_n(columns)[cycle >= 0] > max_force_bw * weight_n
    return float(over.sum()) / max(1, len(cycle_numbers(cycle)))


CRAWL_LIMBS = ("l_hand", "r_hand", "l_foot", "r_foot")


def limb_alternation(columns: Columns, ticks: np.ndarray) -> dict[str, Any]:
    """Whether hands and feet carry the body in turn over the selected ticks: the share of
    ticks with at least one hand and at least one foot on the floor, and the fewest cycles, over
    the four limbs, in which a limb both lifts off (a tick off the floor) and is down (a tick
    on it), as a share of the cycles: 1 = every limb steps in every cycle."""
    hand = on_floor(columns, ("l_hand", "r_hand"))[ticks]
    foot = on_floor(columns, ("l_foot", "r_foot"))[ticks]
    cycle = _col(columns, "cycle")[ticks]
    cycles = cycle_numbers(cycle)
    stepping = []
    for limb in CRAWL_LIMBS:
        down = _col(columns, f"floor_{limb}").astype(bool)[ticks]
        stepping.append(sum(bool(down[cycle == k].any() and (~down[cycle == k]).any())
                            for k in cycles))
    return {"hand_and_foot_down_fraction": _share(hand & foot),
            "limbs_stepping_cycle_fraction": min(stepping) / len(cycles) if cycles else 0.0}


def foot_slip_fraction(columns: Columns, ticks: np.ndarray) -> float:
    """Mean over the feet of their horizontal travel between consecutive selected ticks on
    which the foot is on the floor, over the COM's horizontal travel across the ticks."""
    index = np.flatnonzero(ticks)
    if len(index) < 2:
        return 0.0
    x, y = _col(columns, "com_world_x_m")[index], _col(columns, "com_world_y_m")[index]
    travel = math.hypot(x[-1] - x[0], y[-1] - y[0])
    slips = []
    for side in "lr":
        fx = _col(columns, f"{side}_foot_x_m")[index]
        fy = _col(columns, f"{side}_foot_y_m")[index]
        down = _col(columns, f"floor_{side}_foot").astype(bool)[index]
        both = down[1:] & down[:-1] & (np.diff(index) == 1)
        slips.append(float(np.hypot(np.diff(fx), np.diff(fy))[both].sum()))
    return float(np.mean(slips)) / travel if travel > 0 else math.inf


def handstand_quality(columns: Columns, posture_ok: np.ndarray, dt_s: float) -> dict[str, Any]:
    """On what the inverted robot stands, over the cycle ticks: the share with a link other
    than hands, feet and pelvis on the floor (the head: the ticks have no separate head
    column), and the longest stretch inverted on the hands alone (both hands down, nothing
    else); a handstand needs HANDSTAND_MIN_HELD_S of it."""
    ticks = _col(columns, "cycle") >= 0
    head = _col(columns, "floor_other").astype(bool)
    hands = on_floor(columns, ("l_hand",)) & on_floor(columns, ("r_hand",))
    on_hands = posture_ok & hands & ~head & ~on_floor(columns, ("pelvis", "l_foot", "r_foot"))
    held_s = longest_true_s(on_hands & ticks, dt_s)
    return {"head_contact_tick_fraction": float(np.mean(head[ticks])) if ticks.any() else 0.0,
            "on_hands_held_s": held_s,
            "is_handstand": held_s >= HANDSTAND_MIN_HELD_S}


def stood(outcome: Mapping[str, Any]) -> bool:
    """A basic page run's robust success: it ended standing and did not fall on the way (a run
    that stood, fell and got up again ended standing, but did not stand robustly)."""
    return bool(outcome["ended_standing"]) and not outcome["fell"]


def mode_label(name: str, mode: Mapping[str, Any]) -> str:
    """What the measurements say the mode is (Table I's name), from its page name: a crawl
    with airborne ticks or force spikes is a bound, a hop without an 8 mm rise in flight a
    drop, an inverted mode whose head shares the load a headstand. Summaries measured before
    these keys existed keep the page name."""
    words = name.replace("_", " ")
    if "is_crawl" in mode and not mode["is_crawl"]:
        return (words.replace("crawl", "bound") + f" ({100 * mode['airborne_tick_fraction']:.1f} "
                f"% airborne, {mode['peak_contact_force_bw']:.1f} BW peak)")
    if "flight_com_rise_m" in mode and mode["flight_com_rise_m"] < HOP_MIN_RISE_M:
        return f"{words} (drop, {1000 * mode['flight_com_rise_m']:.1f} mm rise)"
    if "is_handstand" in mode and not mode["is_handstand"]:
        return (f"headstand (head on the floor {100 * mode['head_contact_tick_fraction']:.0f} % "
                "of cycle ticks)")
    return words


def steady_displacements(per_cycle_m: np.ndarray, body_length_m: float) -> dict[str, Any]:
    """Cycles 2..N (the steady state) apart from cycle 1, which also carries the entry's
    settling."""
    steady = per_cycle_m[1:]
    return {"entry_cycle_m": float(per_cycle_m[0]) if len(per_cycle_m) else 0.0,
            "entry_cycle_bl": float(per_cycle_m[0]) / body_length_m if len(per_cycle_m) else 0.0,
            "steady_cycles": int(len(steady)),
            "steady_m_per_cycle": _mean(steady),
            "steady_bl_per_cycle": _mean(steady) / body_length_m,
            "steady_std_bl": _std(steady) / body_length_m}


def peak_speed_rad_s(columns: Columns, joints: tuple[str, ...], mask: np.ndarray) -> float:
    """Fastest measured speed of the joints over the masked ticks (finite differences)."""
    t = _col(columns, "t_s")
    speeds = [np.abs(np.gradient(_col(columns, f"q_{j}_rad"), t))[mask] for j in joints]
    return float(max((s.max() for s in speeds if len(s)), default=0.0))


def standing_upright(columns: Columns, fall: FallConfig, standing_com_z_m: float) -> np.ndarray:
    """Per tick: trunk within end_upright_deg of vertical and the COM (above the soles) at
    least end_height_fraction of its standing height."""
    up = _col(columns, "trunk_up_z") >= math.cos(math.radians(fall.end_upright_deg))
    return up & (_col(columns, "com_z_m") >= fall.end_height_fraction * standing_com_z_m)


def time_to_stand_s(columns: Columns, fall: FallConfig, standing_com_z_m: float) -> float | None:
    """Seconds from the end of the cycles (the run's start if it has none) to the first tick
    of the standing stretch that lasts to the end; None if the run does not end standing."""
    upright = standing_upright(columns, fall, standing_com_z_m)
    if not upright[-1]:
        return None
    t, cycle = _col(columns, "t_s"), _col(columns, "cycle")
    since = int(np.flatnonzero(cycle >= 0)[-1]) + 1 if (cycle >= 0).any() else 0
    stood = len(upright) - int(np.argmin(upright[::-1])) if not upright.all() else 0
    start_t = float(t[since - 1]) if since > 0 else float(t[0]) - float(np.median(np.diff(t)))
    return float(t[min(max(stood, since), len(t) - 1)]) - start_t


def mode_summary(columns: Columns, run: PageRunConfig, fall: FallConfig, dt_s: float,
                 body_length_m: float, standing_com_z_m: float,
                 min_flight_s: float, weight_n: float | None = None,
                 knees: tuple[str, ...] = (), max_force_bw: float | None = None
                 ) -> dict[str, Any]:
    """The metrics of one mode run (issue 6 metrics.json layout, plus diagnostics, the steady
    state and issue 15's physical quality: crawl_quality, the hop's rise in flight,
    handstand_quality). `weight_n`: the robot's weight; a crawl's quality figures (forces in
    body weights) need it. `knees`: the robot's knee joints (locomo.robots.roles.knee_joint_names);
    a hop's peak knee speed needs them. `max_force_bw`: a crawl's figures also count its ticks
    over this force (crawl_quality; the tuning objective's limit)."""
    forward, left = facing_components(columns)
    per_cycle = cycle_displacements_m(columns, forward) * run.direction
    cycle = _col(columns, "cycle")
    in_cycles = cycle >= 0
    posture_ok = in_posture(columns, run.posture, fall)
    lost_s = longest_true_s(in_cycles & ~posture_ok, dt_s)
    # The mode is its entry and its cycles; the pages after the last cycle are the way back to
    # standing, judged (and reported) on their own: a way back may lie down on purpose.
    in_mode = np.arange(len(cycle)) <= (np.flatnonzero(in_cycles)[-1] if in_cycles.any()
                                        else len(cycle) - 1)
    down = flipped(columns, run.posture, fall)
    any_flip = bool(np.any(down & in_mode))
    exploded = blown_up(columns)
    stand_s = time_to_stand_s(columns, fall, standing_com_z_m)
    summary: dict[str, Any] = {
        "cycles": int(len(per_cycle)),
        "displacement_m_per_cycle": _mean(per_cycle),
        "displacement_bl_per_cycle": _mean(per_cycle) / body_length_m,
        "std_m": _std(per_cycle),
        "std_bl": _std(per_cycle) / body_length_m,
        "per_cycle_m": per_cycle.tolist(),
        "lateral_m": float(left[in_cycles][-1] - left[in_cycles][0]) if in_cycles.any() else 0.0,
        "flipped": any_flip,
        "lost_posture_s": lost_s,
        "blown_up": exploded,
        "fell": any_flip or exploded or lost_s > fall.lost_posture_s,
        "down_on_way_back": bool(np.any(down & ~in_mode)),
        "ended_standing": stand_s is not None,
        "time_to_stand_s": stand_s,
        "final_trunk_up_z": float(_col(columns, "trunk_up_z")[-1]),
        "final_trunk_front_z": float(_col(columns, "trunk_front_z")[-1]),
        "final_com_height_fraction": float(_col(columns, "com_z_m")[-1]) / standing_com_z_m,
        "peak_upright_height_fraction": float(np.max(
            _col(columns, "com_world_z_m") * np.clip(_col(columns, "trunk_up_z"), 0.0, 1.0)))
        / standing_com_z_m,
        "zmp_in_support_fraction": float(np.mean(_col(columns, "zmp_inside"))),
        **steady_displacements(per_cycle, body_length_m),
    }
    summary["held_and_stood"] = not summary["fell"] and summary["ended_standing"]
    if run.posture == "crawl" and weight_n is not None:
        summary |= crawl_quality(columns, weight_n, max_force_bw)
    if run.posture == "hop":
        flights = flight_per_cycle_s(columns, dt_s)
        summary["flight_s_per_cycle"] = _mean(flights)
        summary["flight_s_min"] = float(flights.min()) if len(flights) else 0.0
        summary["flight_every_cycle"] = bool(len(flights) and flights.min() >= min_flight_s)
        summary["com_rise_m_per_cycle"] = _mean(com_rise_per_cycle_m(columns))
        rises = flight_com_rise_per_cycle_m(columns)
        summary["flight_com_rise_m"] = _mean(rises)
        summary["flight_com_rise_m_max"] = float(rises.max()) if len(rises) else 0.0
        if not knees:
            raise ValueError("mode_summary: a hop's peak knee speed needs the robot's knee joints")
        summary["peak_knee_speed_rad_s"] = peak_speed_rad_s(columns, knees, in_cycles)
    if run.posture == "inverted":
        summary["held_s"] = longest_true_s(posture_ok, dt_s)
        head_down = -_col(columns, "trunk_up_z")
        summary["head_down_mean"] = float(head_down[in_cycles].mean()) if in_cycles.any() else -1.0
        summary["reached"] = summary["held_s"] > 0.0
        head = on_floor(columns, ("other",)) & posture_ok
        summary["head_on_floor_fraction"] = (
            float(head.sum() / posture_ok.sum()) if posture_ok.any() else 0.0)
        summary |= handstand_quality(columns, posture_ok, dt_s)
    return summary


# A foot is in stance when it carries at least this share of the floor's normal force.
STANCE_LOAD_FRACTION = 0.1
# The CoP counts as on the support boundary (a foot on its edge or corner) within this margin.
COP_BOUNDARY_M = 0.001
# Eq. 1's oscillators count as re-locked once every phase is this close to the pattern.
RELOCK_TOLERANCE_DEG = 1.0


def stance_feet(columns: Columns) -> np.ndarray:
    """Per tick and foot (l, r): the foot carries >= STANCE_LOAD_FRACTION of the floor force."""
    total = _col(columns, "force_floor_n")
    loads = np.stack([_col(columns, f"force_{side}_foot_n") for side in "lr"], axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        share = np.where(total[:, None] > 0.0, loads / total[:, None], 0.0)
    return share >= STANCE_LOAD_FRACTION


def feet_summary(columns: Columns, ticks: np.ndarray) -> dict[str, Any]:
    """How the feet meet the floor over the selected ticks: stance-foot tilt (deg, median and
    p90), the share of stance-foot ticks on a single contact point (a corner) and on >= 3
    (flat), the double-support share (both feet in stance), and the centre-of-pressure margin
    inside the support polygon (mm, median and p10; share within COP_BOUNDARY_M of its
    edge)."""
    stance = stance_feet(columns)[ticks]
    tilt = np.stack([_col(columns, f"{side}_foot_tilt_deg") for side in "lr"], axis=1)[ticks]
    points = np.stack([_col(columns, f"{side}_foot_points") for side in "lr"], axis=1)[ticks]
    margin = _col(columns, "cop_margin_m")[ticks]
    margin = margin[np.isfinite(margin)]
    stance_tilt = tilt[stance]
    return {
        "stance_foot_tilt_deg_median": _quantile(stance_tilt, 0.5),
        "stance_foot_tilt_deg_p90": _quantile(stance_tilt, 0.9),
        "stance_single_point_fraction": _share(points[stance] == 1),
        "stance_flat_fraction": _share(points[stance] >= 3),
        "double_support_fraction": _share(stance.all(axis=1)),
        "cop_margin_mm_median": 1000.0 * _quantile(margin, 0.5),
        "cop_margin_mm_p10": 1000.0 * _quantile(margin, 0.1),
        "cop_on_boundary_fraction": _share(margin < COP_BOUNDARY_M),
    }


def relock_summary(columns: Columns, kick_s: float | None, dt_s: float) -> dict[str, Any]:
    """Eq. 1's coupling at work: the largest coupling rate before a phase kick (0 while the
    phases stay locked), and, after the kick `kick_s` into the walk, the phase error it made,
    the peak coupling rate, and the time until every phase stays within RELOCK_TOLERANCE_DEG
    of the pattern (None if it never does)."""
    segment = np.asarray(columns["segment"])
    walking = np.flatnonzero(segment == "walk")
    error = _col(columns, "cpg_phase_error_rad")
    coupling = _col(columns, "cpg_coupling_rad_s")
    if kick_s is None:
        return {"cpg_coupling_max_rad_s": float(np.nanmax(coupling[walking]))}
    kick = walking[0] + round(kick_s / dt_s)
    locked = np.degrees(error[kick:]) <= RELOCK_TOLERANCE_DEG
    relock_s = None
    if locked[-1]:
        last_unlocked = np.flatnonzero(~locked)
        relock_s = float((last_unlocked[-1] + 1) * dt_s) if len(last_unlocked) else 0.0
    return {"cpg_coupling_max_rad_s": float(np.nanmax(coupling[walking[0]:kick])),
            "phase_kick_error_deg": math.degrees(float(error[kick])),
            "phase_kick_coupling_peak_rad_s": float(np.nanmax(coupling[kick:])),
            "relock_s": relock_s}


def walk_summary(columns: Columns, duration_s: float, fall: FallConfig,
                 kick_s: float | None = None) -> dict[str, Any]:
    """Speed along and across the initial facing, turn rate, drift, ZMP share, how the feet
    meet the floor, the Eq. 5 slow-down and Eq. 1's re-locking of one walk run."""
    forward, left = facing_components(columns)
    segment = np.asarray(columns["segment"])
    walking = np.flatnonzero(segment == "walk")
    start, end = max(walking[0] - 1, 0), walking[-1]
    yaw = np.unwrap(_col(columns, "trunk_yaw_rad"))
    gait = (segment == "walk") | (segment == "stop")
    tilt_ok = _col(columns, "trunk_up_z") >= math.cos(math.radians(fall.stand_tilt_deg))
    dt_s = float(np.median(np.diff(_col(columns, "t_s"))))
    scale = _col(columns, "walk_speed_scale")[walking]
    return {
        "forward_speed_mps": float(forward[end] - forward[start]) / duration_s,
        "strafe_speed_mps": float(left[end] - left[start]) / duration_s,
        "turn_rate_deg_s": math.degrees(float(yaw[end] - yaw[start])) / duration_s,
        "forward_m": float(forward[end] - forward[start]),
        "lateral_drift_m": float(left[end] - left[start]),
        "heading_change_deg": math.degrees(float(yaw[end] - yaw[start])),
        "zmp_in_support_fraction": float(np.mean(_col(columns, "zmp_inside")[gait])),
        **feet_summary(columns, segment == "walk"),
        "slowed_fraction": _share(scale < 1.0),
        "speed_scale_min": float(scale.min()),
        **relock_summary(columns, kick_s, dt_s),
        "blown_up": blown_up(columns),
        "fell": bool(np.any(~tilt_ok) or np.any(flipped(columns, "stand", fall))
                     or blown_up(columns)),
    }


def _quantile(values: np.ndarray, q: float) -> float:
    return float(np.quantile(values, q)) if len(values) else math.nan


def _share(mask: np.ndarray) -> float:
    return float(np.mean(mask)) if mask.size else 0.0


def _mean(values: np.ndarray) -> float:
    return float(np.mean(values)) if len(values) else 0.0


def _std(values: np.ndarray) -> float:
    return float(np.std(values)) if len(values) else 0.0
