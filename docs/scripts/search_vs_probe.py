"""Why the search does not find a motion the optimiser probe (map_feasibility.py) found.

The probe's best motion tested against each of the search's own rules in turn, in the probe's
cell, with the search's own objects (the run `locomo.search.dfs.search` builds for a search of
the stage, captured before it expands its start). Quoted in docs/paper1.md ("Why the search
misses the probe's motion").

    python docs/scripts/search_vs_probe.py CHAIR_HEIGHT_MM SLOPE_DEG BEST_JSON [--label L]
        [--tolerance SAMPLES] [OVERRIDES...]
    python docs/scripts/search_vs_probe.py 100 7.5 \
        runs/2026-12-18/map_feasibility/chair_100_slope_+7.5_hold_seed1/best.json --tolerance 8

Per cause (each printed and written to runs/2026-12-18/map_search_vs_probe/<cell>_<label>.json):
(a) lattice: at each level, from the snapped parent, the child nearest the probe's keyframe
    (largest joint difference) among every child the search builds there (grid steps and
    library postures, before its reachability rule), the snap error, and whether standing is
    reachable from it at the move set's and at the servos' speeds; the snapped whole motion
    and the probe's own replayed through the search's robust acceptance;
(b) segment tests: the probe's motion and the snapped one played as the search plays them,
    segment by segment from saved states (WorldSegments.segment: per-tick watch, 15 mm slip
    margin, no-flight margin), the training envelope (dfs._stranded), and the continuous
    replay's slip at the same instants;
(c) guideposts: at each guidepost's time, the prefix's COM against the box (due or skipped
    before the search);
(d) ordering: the snapped child's rank in dfs._candidates (first pass: the search's ordering;
    late pass: hold-first at the servos' speeds) and whether the search's per-node limits
    (tries_per_node, max_children) let it be tried, the earlier siblings simulated to count
    those kept.
With --tolerance, how far the motion may be moved and still be accepted (tolerance()).
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.episodes import ReplayOutcome, run_standup, standup_episode
from locomo.lake import Lake
from locomo.pipeline import config_for_environment, environments, run_pipeline
from locomo.search import dfs
from locomo.search.acceptance import observed_replays
from locomo.search.simulator import LostBy, observed_segments
from locomo.stages import search as stage

OUT = Path(__file__).resolve().parents[2] / "runs" / "2026-12-18" / "map_search_vs_probe"


class _Captured(Exception):
    """Raised by the patched dfs._expand: the search's run is built, nothing expanded."""


def tasks_in_cell(height_mm: float, slope_deg: float, overrides: list[str]
                  ) -> dict[str, stage.SearchTask]:
    """The stage's search tasks in the cell, as docs/scripts/search_probe.py sets them up."""
    cell = f"+environments.cell={{chair_height_mm:{height_mm:g},slope_deg:{slope_deg:g}}}"
    cfg = compose_config(["+experiment=paper1", cell, *overrides])
    scoped = config_for_environment(cfg, environments(cfg)["cell"])
    training = scoped.copy()
    OmegaConf.set_readonly(training, False)
    training.pipeline = ["generate", "slice", "learn"]
    built = run_pipeline(training, Lake(cfg.lake.root))
    inputs = {k: built.single(k).dataset for k in ("generate", "learn")}
    return {t.label: t for t in stage.tasks_for(scoped, inputs)}


def captured_run(task: stage.SearchTask) -> tuple[Any, dfs.Node]:
    """The search's run (dfs._Run: its simulator, settings, guideposts, library moves, skips
    before the search) and its start node, as stage.run_search builds them."""
    box: dict[str, Any] = {}
    expand = dfs._expand

    def capture(run: Any, node: dfs.Node) -> None:
        box["run"], box["root"] = run, node
        raise _Captured

    dfs._expand = capture
    try:
        stage.run_search(task)
    except _Captured:
        pass
    finally:
        dfs._expand = expand
    run = box["run"]
    # The walk below pays no budget: its segments are this script's, not a search's.
    run.settings = replace(run.settings, node_budget=10 ** 9)
    run.pass_end = None
    return run, box["root"]


def legs_of(run: Any, q: np.ndarray) -> np.ndarray:
    return np.asarray(q)[run.joints[:, 0]]


def lattice(run: Any, node: dfs.Node, t_next: int) -> tuple[np.ndarray, list[str]]:
    """Every leg posture the search builds as a child of `node` at t_next before its
    reachability rule (dfs._candidates: grid steps scaled to the level, library postures),
    and what each is."""
    s = run.settings
    step = math.radians(s.step_deg) * (t_next - node.t_ms) / s.step_ms
    ks = list(itertools.product(range(-s.reach, s.reach + 1), repeat=3))
    grid = np.clip(legs_of(run, node.q) + np.array(ks) * step, run.lower, run.upper)
    names = [f"grid {k}" for k in ks]
    if run.hints is not None and t_next in run.hints.times_ms:
        lib = np.clip(run.hints.legs_at(t_next), run.lower, run.upper)
        names += [f"library {e}" for e in run.hints.episodes]
        grid = np.concatenate([grid, lib])
    return grid, names


def reachable(run: Any, legs: np.ndarray, t_ms: int, speed: np.ndarray) -> bool:
    target = legs_of(run, run.target_q)
    return bool(dfs.standing_reachable(target, legs[None, :], speed,
                                       (run.level_ms[-1] - t_ms) / 1000)[0])


def speeds_to_standing_deg_s(run: Any, legs: np.ndarray, t_ms: int) -> list[float]:
    left_s = (run.level_ms[-1] - t_ms) / 1000
    return np.degrees(np.abs(legs_of(run, run.target_q) - legs) / left_s).round(1).tolist()


@contextmanager
def last_segment_test() -> Iterator[list[LostBy | None]]:
    seen: list[LostBy | None] = []
    with observed_segments(seen.append):
        yield seen


def play_segment(run: Any, node: dfs.Node, q: np.ndarray, t_next: int
                 ) -> tuple[dfs.Node | None, dict[str, Any]]:
    """One segment as the search plays it (WorldSegments.segment, the per-tick watch and the
    whole segment's tests), the envelope and the guidepost due: what prunes it, if anything.
    The node it reaches (None if the segment is lost: the search saves no state there)."""
    with last_segment_test() as seen:
        state, values, lost, q_measured = run.sim.segment(node.state, node.q, q,
                                                          (t_next - node.t_ms) / 1000)
    root = node.path()[0].values
    slip_mm = 1000 * math.hypot(values["feet_x_m"] - root["feet_x_m"],
                                values["feet_y_m"] - root["feet_y_m"])
    com = np.array([values[run.attrs["COM_x"]], values[run.attrs["COM_z"]]])
    bound = run.envelope.get(t_next)
    gone = float(np.linalg.norm(com - run.target_com))
    row: dict[str, Any] = {
        "t_ms": t_next, "lost": bool(lost),
        "lost_by": seen[-1].value if seen and seen[-1] is not None else None,
        "slip_at_end_mm": round(slip_mm, 2) if not lost else None,
        "slip_when_stopped_mm": round(slip_mm, 2) if lost else None,
        "com_x_mm": round(1000 * com[0], 1), "com_z_mm": round(1000 * com[1], 1),
        "trunk_lift_mm": round(1000 * (values["trunk_z_m"] - root["trunk_z_m"]), 1),
        "com_from_gp_f_mm": round(1000 * gone, 1),
        "envelope_plus_margin_mm": None if bound is None
        else round(1000 * (bound + run.settings.envelope_margin_m), 1),
        "stranded": bool(dfs._stranded(run, t_next, values)) if not lost else None,
    }
    guidepost = run.guideposts.get(t_next)
    if guidepost is not None:
        attrs = dfs._attrs(run, values)
        row["guidepost"] = {"name": guidepost.name,
                            "skipped_before_search": guidepost.name in run.skipped,
                            "met": bool(guidepost.satisfied(attrs)),
                            "miss_mm": round(1000 * guidepost.distance(attrs), 2),
                            "bounds": {k: [round(v, 4) for v in b]
                                       for k, b in guidepost.bounds().items()}}
    if lost:
        return None, row
    return dfs.Node(t_next, q, state, values, q_measured, node), row


def acceptance(run: Any, keyframes: list[tuple[float, np.ndarray]]) -> dict[str, Any]:
    """The search's robust acceptance of a whole motion (the same replays, in order, stopping at
    the first failure), with each replay's outcome."""
    seen: list[ReplayOutcome] = []
    with observed_replays(lambda _task, outcome: seen.append(outcome)):
        checks = []
        for check in run.sim.acceptance.replays(keyframes):
            checks.append(check())
            if not checks[-1]:
                break
    worlds = ["nominal", *(f"acceptance world {i + 1}"
                           for i in range(len(run.sim.acceptance.perturbations)))]
    return {"accepted": bool(all(checks)
                             and len(checks) == len(run.sim.acceptance.perturbations) + 1),
            "replays": [{"world": w, "passed": ok, "reason": o.reason,
                         "slip_mm": round(o.margins.get("max_foot_slip_mm", math.nan), 2),
                         "both_feet_off_ticks": o.margins.get("both_feet_off_ticks")}
                        for w, ok, o in zip(worlds, checks, seen, strict=False)]}


def continuous_slip(run: Any, task: stage.SearchTask,
                    keyframes: list[tuple[float, np.ndarray]]) -> dict[int, float]:
    """The nominal continuous replay's foot slip (mm) at each level time."""
    episode = standup_episode(task.robot, task.env, task.seed, keyframes, task.library)
    rec = run_standup(episode).recording
    v, t_s = rec.values, rec.t_s
    slip = 1000 * np.hypot(v["feet_x_m"] - v["feet_x_m"][0], v["feet_y_m"] - v["feet_y_m"][0])
    return {t: round(float(slip[int(np.argmin(np.abs(t_s - t / 1000)))]), 2)
            for t in run.level_ms}


def with_legs(run: Any, base: np.ndarray, legs: np.ndarray) -> np.ndarray:
    return dfs._full(run, dfs.Node(0, base, None, {}, base), legs[None, :])[0]


def ordering(run: Any, node: dfs.Node, t_next: int, legs: np.ndarray, hold_first: bool,
             top_speed: np.ndarray) -> dict[str, Any]:
    """Where `legs` comes in the search's order of node's children at t_next (dfs._candidates,
    the first pass's ordering or the late pass's), and whether the per-node limits let the
    search try it: rank < tries_per_node and fewer than max_children earlier siblings kept
    (each simulated here as the search would, refinement included)."""
    saved = run.hold_first, run.top_speed
    run.hold_first, run.top_speed = hold_first, top_speed
    try:
        guidepost = dfs._due(run, t_next)
        subgoal = guidepost or dfs._next_guidepost(run, t_next)
        offered = list(dfs._candidates(run, node, t_next, subgoal))
    finally:
        run.hold_first, run.top_speed = saved
    rank = merged = None
    for i, q in enumerate(offered):
        d = np.max(np.abs(legs_of(run, q) - legs))
        if d < 1e-9:
            rank = i
            break
        if merged is None and d < dfs.DISTINCT_RAD:
            merged = i
    out: dict[str, Any] = {"offered": len(offered), "rank": rank, "merged_into_rank": merged,
                           "subgoal": subgoal.name if subgoal else "GP_F"}
    at = rank if rank is not None else merged
    if at is None:
        out["tried"] = False
        return out
    s = run.settings
    kept = tried = 0
    for q in offered[:at]:
        if kept >= s.max_children or tried >= s.tries_per_node:
            break
        tried += 1
        child = dfs._simulate_child(run, node, q, t_next, guidepost)
        if child is not None:
            kept += 1
            run.sim.release(child.state)
    out |= {"earlier_siblings_tried": tried, "earlier_siblings_kept": kept,
            "tried": at < s.tries_per_node and kept < s.max_children}
    return out


def walk(run: Any, root: dfs.Node, probe: np.ndarray, servo: np.ndarray, task: stage.SearchTask
         ) -> dict[str, Any]:
    """Causes (a)-(d) along the probe's motion and its lattice snap."""
    move_set = dfs.move_set_top_speed(run.settings, run.hints)
    levels = run.level_ms[:-1]
    if len(levels) != len(probe):
        raise SystemExit(f"the search has levels {run.level_ms} ms; the probe's motion has "
                         f"{len(probe)} free keyframes")
    out: dict[str, Any] = {"levels_ms": run.level_ms,
                           "skipped_before_search": list(run.skipped),
                           "move_set_speed_deg_s": np.degrees(move_set).round(1).tolist(),
                           "servo_speed_deg_s": np.degrees(servo).round(1).tolist()}
    # the probe's own motion, segment by segment as the search plays it
    exact = [(0.0, root.q)] + [(t / 1000, with_legs(run, root.q, x))
                               for t, x in zip(levels, probe, strict=True)]
    exact.append((run.level_ms[-1] / 1000, run.target_q))
    node: dfs.Node | None = root
    rows = []
    for t, q in exact[1:-1]:
        t_ms = round(1000 * t)
        legs = legs_of(run, q)
        row: dict[str, Any] = {
            "t_ms": t_ms, "legs_deg": np.degrees(legs).round(2).tolist(),
            "speed_to_standing_deg_s": speeds_to_standing_deg_s(run, legs, t_ms),
            "reachable_move_set": reachable(run, legs, t_ms, move_set),
            "reachable_servo": reachable(run, legs, t_ms, servo)}
        if node is not None:
            node, seg = play_segment(run, node, q, t_ms)
            row |= seg
        rows.append(row)
    if node is not None:
        with last_segment_test() as seen:
            _, values, lost, _ = run.sim.segment(node.state, node.q, run.target_q,
                                                 (run.level_ms[-1] - node.t_ms) / 1000)
        rows.append({"t_ms": run.level_ms[-1], "lost": bool(lost),
                     "lost_by": seen[-1].value if seen and seen[-1] else None})
    out["probe"] = {"segments": rows, "continuous_slip_mm": continuous_slip(run, task, exact),
                    "acceptance": acceptance(run, exact)}
    # its lattice snap, level by level from the snapped parent
    node = root
    snapped_frames = [(0.0, root.q)]
    rows = []
    chain_alive = True
    for t_ms, target in zip(levels, probe, strict=True):
        cands, names = lattice(run, node, t_ms)
        err = np.abs(cands - target)
        best = int(np.lexsort((np.linalg.norm(err, axis=1), err.max(axis=1)))[0])
        legs = cands[best]
        q = with_legs(run, node.q, legs)
        snapped_frames.append((t_ms / 1000, q))
        row = {"t_ms": t_ms, "child": names[best],
               "legs_deg": np.degrees(legs).round(2).tolist(),
               "snap_error_deg": np.degrees(legs - target).round(2).tolist(),
               "speed_to_standing_deg_s": speeds_to_standing_deg_s(run, legs, t_ms),
               "reachable_move_set": reachable(run, legs, t_ms, move_set),
               "reachable_servo": reachable(run, legs, t_ms, servo)}
        if chain_alive:
            row["first_pass_order"] = ordering(run, node, t_ms, legs, False, move_set)
            row["late_pass_order"] = ordering(run, node, t_ms, legs, True, servo)
            reached, seg = play_segment(run, node, q, t_ms)
            row |= seg
            if reached is None:
                chain_alive = False
                # go on along the lattice from the unpruned posture (no state: stop playing)
                node = dfs.Node(t_ms, q, None, node.values, q, node)
            else:
                node = reached
        else:
            node = dfs.Node(t_ms, q, None, node.values, q, node)
        rows.append(row)
    snapped_frames.append((run.level_ms[-1] / 1000, run.target_q))
    if chain_alive:
        with last_segment_test() as seen:
            _, values, lost, _ = run.sim.segment(node.state, node.q, run.target_q,
                                                 (run.level_ms[-1] - node.t_ms) / 1000)
        rows.append({"t_ms": run.level_ms[-1], "lost": bool(lost),
                     "lost_by": seen[-1].value if seen and seen[-1] else None})
    out["snapped"] = {"levels": rows,
                      "continuous_slip_mm": continuous_slip(run, task, snapped_frames),
                      "acceptance": acceptance(run, snapped_frames)}
    out["snapped_frames_deg"] = [[t, *np.degrees(legs_of(run, q)).round(3).tolist()]
                                 for t, q in snapped_frames]
    return out


TOLERANCE_DEG = (1.0, 2.0, 4.0, 7.5)  # the lattice's half step at 400 ms levels is 7.5 deg


def tolerance(run: Any, root: dfs.Node, probe: np.ndarray, samples: int) -> list[dict[str, Any]]:
    """How wide the accepted region around the probe's motion is: for each shift d, `samples`
    motions with every free keyframe's leg angles moved by +-d (each joint's sign at random,
    seed 0: largest joint difference exactly d, what a lattice d off the motion gives), each
    through the search's robust acceptance."""
    rng = np.random.default_rng(0)
    rows = []
    for d in TOLERANCE_DEG:
        nominal = accepted = 0
        for _ in range(samples):
            shifted = probe + np.radians(d) * rng.choice([-1.0, 1.0], size=probe.shape)
            frames = [(0.0, root.q)] + [
                (t / 1000, with_legs(run, root.q, np.clip(x, run.lower, run.upper)))
                for t, x in zip(run.level_ms[:-1], shifted, strict=True)]
            frames.append((run.level_ms[-1] / 1000, run.target_q))
            verdict = acceptance(run, frames)
            nominal += verdict["replays"][0]["passed"]
            accepted += verdict["accepted"]
        rows.append({"shift_deg": d, "samples": samples, "nominal_pass": nominal,
                     "accepted": accepted})
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("height_mm", type=float)
    parser.add_argument("slope_deg", type=float)
    parser.add_argument("best_json", type=Path)
    parser.add_argument("--label", default="all")
    parser.add_argument("--tolerance", type=int, default=0, metavar="SAMPLES",
                        help="also replay SAMPLES shifted copies of the motion per shift")
    parser.add_argument("--out", type=Path, default=OUT)
    args, overrides = parser.parse_known_args()
    try:
        probe = np.array(json.loads(args.best_json.read_text())["best_x_rad"], dtype=float)
    except (OSError, ValueError, KeyError) as err:
        raise SystemExit(f"best_json: {args.best_json}: no best_x_rad ({err})") from err
    tasks = tasks_in_cell(args.height_mm, args.slope_deg, overrides)
    if args.label not in tasks:
        raise SystemExit(f"--label: {args.label!r} is not one of {list(tasks)}")
    task = tasks[args.label]
    servo = stage.leg_servo_speed_rad_s(task.robot)
    run, root = captured_run(task)
    report = {"cell": f"chair_{args.height_mm:g}_slope_{args.slope_deg:+g}", "label": args.label,
              "overrides": overrides, "best_json": str(args.best_json),
              **walk(run, root, probe, servo, task)}
    if args.tolerance:
        report["tolerance"] = tolerance(run, root, probe, args.tolerance)
    args.out.mkdir(parents=True, exist_ok=True)
    name = f"{report['cell']}_{args.label}{'_' + '_'.join(overrides) if overrides else ''}"
    path = args.out / f"{name.replace('/', '_').replace('=', '-')}.json"
    path.write_text(json.dumps(report, indent=1))
    print(json.dumps(report, indent=1))
    print(f"written: {path}")


if __name__ == "__main__":
    main()
