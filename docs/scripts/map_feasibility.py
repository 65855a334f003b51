"""Is a generalisation-map miss the search's or the physics'? A cross-entropy optimiser (CEM)
over the stand-up motion's keyframes, independent of the guideposts and of the training library,
scored on whole continuous replays by the success test's margins, and judged by the search's own
robust acceptance (locomo.search.acceptance: the success test and the 15 mm / no-flight nominal
margins, then every acceptance world). Quoted in docs/paper1.md ("Is the miss the search or the
physics?").

    python docs/scripts/map_feasibility.py CHAIR_HEIGHT_MM SLOPE_DEG [--iterations N]
        [--population N] [--elites N] [--sigma-deg D] [--seed S] [--max-replays N] [--out DIR]
    python docs/scripts/map_feasibility.py 120 0 --iterations 20 --seed 1 --max-replays 500
    python docs/scripts/map_feasibility.py CHAIR_HEIGHT_MM SLOPE_DEG --lake-motion DATASET_ID
    python docs/scripts/map_feasibility.py CHAIR_HEIGHT_MM SLOPE_DEG --best-of BEST_JSON

`--lake-motion` runs no optimiser: it plays a lake search dataset's motion (its leg angles at the
free keyframe times, on this cell's seated start) through the same acceptance and prints its
score and rise physics, the comparison with what the search found; `--best-of` does the same
for the best motion of a run (best.json); `--search-view` adds how the guided search's own rules
(reachability of standing, training envelope, guideposts) treat that motion.

The motion is the search's (locomo.stages.search.search_problem: the same seated start, standing
target, free joints, joint limits and acceptance): keyframes at the level times of a search with
library moves (locomo.stages.search.library_levels_ms: every search.step_ms and the library's
middle time, 1000 ms; the blind search, without library moves, has no 1000 ms level), the leg
pitch joints (hip, knee, ankle, the same on both legs) free within the robot's joint limits,
every other joint at the seated start (the arms held as the library holds them), the last
keyframe the standing target. The CEM's start mean (--start) is `hold` (the seated leg angles at
every free keyframe) or `line` (the straight line in joint space from seated to standing); no
lean, no library. Writes history.json (per iteration), best.json (the best motion, its
acceptance replays, its evaluation-set outcomes and its physics during the rise) and log.txt
under OUT/<cell>_<start>_seed<S>/ (OUT: runs/2026-12-18/map_feasibility in the repository).
"""

from __future__ import annotations

import argparse
import json
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pybullet as p
from omegaconf import DictConfig, OmegaConf

from locomo.config import compose_config
from locomo.episodes import (
    StandupTask,
    replay_perturbed,
    run_standup,
    standup_episode,
)
from locomo.lake import Lake
from locomo.motions.standup import StandupLibraryConfig
from locomo.pipeline import config_for_environment, environments
from locomo.search import optimiser
from locomo.search.acceptance import RobustAcceptance
from locomo.search.config import DfsConfig
from locomo.search.dfs import move_set_top_speed, standing_reachable
from locomo.search.keyframes import keyframes_of as lake_keyframes
from locomo.search.optimiser import Motion, Scored
from locomo.sim.perturb import Perturbation
from locomo.stages.search import (
    SearchTask,
    acceptance_set,
    library_levels_ms,
    optimiser_space,
    search_problem,
)

OUT = Path(__file__).resolve().parents[2] / "runs" / "2026-12-18" / "map_feasibility"


@dataclass(frozen=True)
class Cell:
    """One environment's stand-up problem as the search poses it."""

    name: str
    task: StandupTask  # nominal; keyframes and duration replaced per motion
    acceptance: RobustAcceptance
    evaluation: dict[str, Perturbation]
    lake_root: str
    scoped: DictConfig  # paper1's config scoped to the cell (for --search-view)
    library: StandupLibraryConfig
    start_q: np.ndarray
    target_q: np.ndarray
    legs: np.ndarray  # (3, 2) joint indices: hip, knee, ankle pitch x left, right
    lower_rad: np.ndarray  # (3,)
    upper_rad: np.ndarray
    times_s: np.ndarray  # free keyframe times (the last level, the target, excluded)
    duration_s: float  # the motion's (the target's time)
    friction: float  # the floor's Coulomb coefficient (robot links have 1.0: pybullet multiplies)
    space: optimiser.KeyframeSpace  # the motions above, as the search's optimiser poses them


def cell_for(height_mm: float, slope_deg: float, overrides: list[str] | None = None) -> Cell:
    """paper1's config in the cell (chair height, slope), as docs/scripts/search_probe.py sets
    it up, posed as the search stage poses it (search_problem: start, target, joint limits and
    acceptance, search.robust_acceptance honoured)."""
    cell = f"+environments.cell={{chair_height_mm:{height_mm},slope_deg:{slope_deg}}}"
    cfg = compose_config(["+experiment=paper1", cell, *(overrides or [])])
    scoped = config_for_environment(cfg, environments(cfg)["cell"])
    robot, env = OmegaConf.to_object(scoped.robot), OmegaConf.to_object(scoped.env)
    library = OmegaConf.to_object(scoped.motion)
    dfs: DfsConfig = OmegaConf.to_object(scoped.search)
    # no guideposts, no GP_F, no library moves: search_problem reads none of them
    problem = search_problem(SearchTask("probe", robot, env, library, dfs, scoped.seed, (), {},
                                        None, acceptance_set(scoped)))
    space = optimiser_space(problem, library_levels_ms(dfs, library))
    evaluation = dict(OmegaConf.to_object(scoped.perturbations).evaluation)
    return Cell(f"chair_{height_mm:g}_slope_{slope_deg:+g}", problem.acceptance.task,
                problem.acceptance, evaluation, str(cfg.lake.root), scoped, library,
                space.start_q, space.target_q, space.legs, space.lower_rad, space.upper_rad,
                space.times_s, space.duration_s, env.friction, space)


def keyframes_of(cell: Cell, x_rad: np.ndarray) -> Motion:
    """The motion of a parameter vector: (n_free, 3) leg pitch angles, clipped to the joint
    limits as the search clips its candidates, from seated to the standing target."""
    return space_of(cell).keyframes(x_rad)


def lake_motion(cell: Cell, dataset_id: str) -> np.ndarray:
    """A lake search dataset's chosen motion as this probe's parameters: its leg pitch angles
    at the cell's free keyframe times (a motion with other keyframe times is refused)."""
    dataset = Lake(cell.lake_root).open(dataset_id)
    if dataset.stage != "search":
        raise SystemExit(f"--lake-motion: {dataset_id} is a {dataset.stage} dataset, not search")
    frames = dict(lake_keyframes(dataset.table("motion"), cell.task.robot.joint_names))
    missing = [t for t in cell.times_s.tolist() if t not in frames]
    if missing:
        raise SystemExit(f"--lake-motion: {dataset_id} has no keyframe at {missing} s")
    return np.stack([frames[t][cell.legs[:, 0]] for t in cell.times_s.tolist()])


def start_mean(cell: Cell, rule: str) -> np.ndarray:
    """The CEM's start mean, from the cell's own seated and standing postures only: `hold`
    keeps the seated leg angles at every free keyframe (the robot rises in the last segment),
    `line` puts them on the straight line from seated to standing."""
    seated, standing = (np.array([q[cell.legs[k, 0]] for k in range(3)])
                        for q in (cell.start_q, cell.target_q))
    if rule == "hold":
        return np.stack([seated] * len(cell.times_s))
    if rule == "line":
        return np.stack([seated + (standing - seated) * t / cell.duration_s
                         for t in cell.times_s])
    raise ValueError(f"--start: {rule!r} is not one of {START_RULES}")


START_RULES = ("hold", "line")


def score(cell: Cell, keyframes: Motion) -> Scored:
    """The search's robust acceptance of the motion, scored (locomo.search.optimiser.score)."""
    return optimiser.score(cell.acceptance, keyframes)


@dataclass(frozen=True)
class CemRun:
    """What a CEM run did: per-iteration records, its best motion and what it cost."""

    history: list[dict[str, Any]]
    best_score: float
    best_x: np.ndarray  # (n_free, 3) leg pitch angles, rad
    best: Scored
    replays: int
    cpu_s: float


def iteration_record(iteration: int, scored: list[tuple[float, np.ndarray, Scored]],
                     best_score: float, sigma: np.ndarray, replays: int, cpu_s: float
                     ) -> dict[str, Any]:
    """One iteration's log line: scores, how the candidates' nominal replays ended (the
    reasons, counted) and the highest final hip height ratio any of them reached."""
    scores = np.array([s for s, _, _ in scored])
    nominal = [r.outcomes[0] for _, _, r in scored if r.outcomes]
    reasons: dict[str, int] = {}
    for o in nominal:
        reasons[o["reason"]] = reasons.get(o["reason"], 0) + 1
    hips = [o["margins"]["hip_height_ratio"] for o in nominal
            if "hip_height_ratio" in o["margins"]]
    return {"iteration": iteration, "best_score": round(float(best_score), 4),
            "iteration_best": round(float(scores.min()), 4),
            "iteration_median": round(float(np.median(scores)), 4),
            "nominal_passes": sum(r.nominal for _, _, r in scored),
            "nominal_reasons": dict(sorted(reasons.items())),
            "hip_height_ratio_max": _r(max(hips)) if hips else None,
            "sigma_deg_mean": round(math.degrees(float(sigma.mean())), 2),
            "replays": replays, "cpu_s": round(cpu_s, 1)}


def cem(cell: Cell, iterations: int, population: int, elites: int, sigma_deg: float,
        seed: int, max_replays: int, log: Callable[[str], None], start: str = "hold"
        ) -> CemRun:
    """The search's optimiser (locomo.search.optimiser.cem) from start_mean(cell, start), with a
    log line per iteration; stops at the first accepted motion, after `iterations`, or once
    `max_replays` whole-motion replays are spent."""
    history: list[dict[str, Any]] = []
    started = time.process_time()

    def record(iteration: int, scored: list[tuple[float, np.ndarray, Scored]],
               best_score: float, sigma: np.ndarray, replays: int) -> None:
        history.append(iteration_record(iteration, scored, best_score, sigma, replays,
                                        time.process_time() - started))
        log(json.dumps(history[-1]))

    run = optimiser.cem(space_of(cell), cell.acceptance, max_replays, seed, iterations,
                        start_mean(cell, start), population, elites, sigma_deg, record)
    return CemRun(history, run.best_score, run.best_x, run.best, run.replays,
                  time.process_time() - started)


def space_of(cell: Cell) -> optimiser.KeyframeSpace:
    """The cell's motions as the optimiser's keyframe space (stages.search.optimiser_space)."""
    return cell.space


def episode(cell: Cell, keyframes: Motion) -> StandupTask:
    """The motion's nominal episode as evaluate plays it (standup_episode: the motion, then the
    library's settle time)."""
    return standup_episode(cell.task.robot, cell.task.env, cell.task.seed, keyframes,
                           cell.library)


def evaluation_outcomes(cell: Cell, keyframes: Motion) -> dict[str, dict[str, Any]]:
    """The motion in each world of the evaluation set, replayed as stages/evaluate.py replays
    it (report only: nothing is chosen on it)."""
    task = episode(cell, keyframes)
    return {name: replay_perturbed((task, world)).as_dict()
            for name, world in cell.evaluation.items()}


def rise_physics(cell: Cell, keyframes: Motion) -> dict[str, Any]:
    """The nominal replay's physics around the rise: per tick the feet's floor contacts' total
    tangential (friction) and normal force, their ratio against the floor's friction
    coefficient, the COM's forward velocity (world x, finite difference), the feet's slip;
    summarised at seat-off (the last tick the chair bears load) and over the 300 ms after it.
    A motion whose chair still bears load at its last tick never left the seat (or sat back
    down): its seat-off and rise fields (RISE_FIELDS) are None, its "before seat-off" fields
    cover the whole replay."""
    forces: list[tuple[float, float]] = []

    def on_tick(world: Any, ticks: int) -> None:
        if ticks == 0:
            return
        tangential, normal = np.zeros(3), 0.0
        feet = set(world.foot_sides)
        for c in p.getContactPoints(bodyA=world.body, bodyB=world.scene.floor_id,
                                    physicsClientId=world.client_id):
            if c[3] in feet:
                normal += c[9]
                tangential += c[10] * np.array(c[11]) + c[12] * np.array(c[13])
        forces.append((float(np.linalg.norm(tangential)), normal))

    result = run_standup(episode(cell, keyframes), on_tick=on_tick)
    v, t_s = result.recording.values, result.recording.t_s
    f = np.array(forces[:len(t_s)])
    ratio = np.where(f[:, 1] > 1e-6, f[:, 0] / np.maximum(f[:, 1], 1e-6), np.nan)
    com_vx = np.gradient(v["com_world_x_m"], t_s)
    slip_mm = 1000 * np.hypot(v["feet_x_m"] - v["feet_x_m"][0], v["feet_y_m"] - v["feet_y_m"][0])
    # Seat-off: the last tick the chair still bears 5 % of the weight (the seated robot's
    # floor and chair forces at the start): the pelvis contact alone flickers while leaning.
    weight_n = float(v["force_floor_n"][0] + v["force_chair_n"][0])
    on_chair = np.flatnonzero(v["force_chair_n"] > 0.05 * weight_n)
    seated = bool(len(on_chair) and on_chair[-1] == len(t_s) - 1)  # never rose, or sat back
    seat_off = len(t_s) - 1 if seated else int(on_chair[-1]) if len(on_chair) else 0
    dt_s = float(t_s[1] - t_s[0])
    # the feet pulling at the friction limit (sliding) while the chair bears load: before
    # seat-off, or over the whole replay for a motion that never leaves the seat
    sliding = np.zeros(len(t_s), dtype=bool)
    sliding[:seat_off + 1] = ratio[:seat_off + 1] > 0.95 * cell.friction
    whole = {
        "outcome": result.outcome.reason,
        "back_on_chair_at_end": seated,
        "friction_coefficient": cell.friction,
        "force_ratio_max_before_seat_off": _nan_stat(np.nanmax, ratio[:seat_off + 1]),
        "ticks_at_95pct_friction_before_seat_off": int(np.sum(sliding)),
        "first_at_95pct_friction_ms": round(1000 * float(t_s[sliding][0])) if sliding.any()
        else None,
        "last_at_95pct_friction_before_seat_off_ms": round(1000 * float(t_s[sliding][-1]))
        if sliding.any() else None,
        "com_forward_velocity_max_before_seat_off_mps": _r(com_vx[:seat_off + 1].max()),
        "slip_at_400_800_1200_ms_mm": [_r(slip_mm[min(len(t_s) - 1, round(t / dt_s) - 1)])
                                       for t in (0.4, 0.8, 1.2)],
        "slip_max_mm": _r(slip_mm.max()),
    }
    if seated:
        return whole | dict.fromkeys(RISE_FIELDS)
    # the rise: 100 ms before the pelvis leaves the seat to 300 ms after
    rise = slice(max(0, seat_off - round(0.1 / dt_s)), seat_off + round(0.3 / dt_s))
    in_rise = ratio[rise]
    return whole | {
        "seat_off_ms": round(1000 * float(t_s[seat_off])),
        "force_ratio_median_rise": _nan_stat(np.nanmedian, in_rise),
        "force_ratio_max_rise": _nan_stat(np.nanmax, in_rise),
        "rise_ticks": len(in_rise),
        "rise_ticks_at_95pct_friction": int(np.sum(in_rise > 0.95 * cell.friction)),
        "rise_ticks_no_foot_load": int(np.sum(np.isnan(in_rise))),
        "com_forward_velocity_at_seat_off_mps": _r(com_vx[seat_off]),
        "com_x_ahead_of_ankle_at_seat_off_mm": _r(1000 * v["com_x_m"][seat_off]),
        "trunk_pitch_at_seat_off_deg": _r(math.degrees(v["body_pitch_rad"][seat_off])),
        "slip_at_seat_off_mm": _r(slip_mm[seat_off]),
        "slip_end_of_rise_mm": _r(slip_mm[rise][-1]),
    }


# rise_physics' fields of a motion that leaves the seat (None for one that never does)
RISE_FIELDS = ("seat_off_ms", "force_ratio_median_rise", "force_ratio_max_rise", "rise_ticks",
               "rise_ticks_at_95pct_friction", "rise_ticks_no_foot_load",
               "com_forward_velocity_at_seat_off_mps", "com_x_ahead_of_ankle_at_seat_off_mm",
               "trunk_pitch_at_seat_off_deg", "slip_at_seat_off_mm", "slip_end_of_rise_mm")


def _nan_stat(stat: Callable[[np.ndarray], Any], x: np.ndarray) -> float | None:
    """stat (np.nanmax, np.nanmedian) of x, None where every value is NaN (no foot load)."""
    return None if np.all(np.isnan(x)) else _r(stat(x))


def search_view(cell: Cell, keyframes: Motion) -> dict[str, Any]:
    """How the guided search's own rules (locomo.search.dfs) would treat this motion's
    keyframes in the cell: at each free keyframe time, the joint speed standing would still
    need from there against the move set's top speeds (dfs.standing_reachable: the search
    offers no posture from which standing is out of reach at those speeds), the nominal
    replay's COM distance from GP_F against the training envelope plus its margin
    (dfs._stranded), and each guidepost met at its time or not. The training datasets come from
    the lake (built if missing)."""
    from locomo.learn import guideposts_from_records
    from locomo.pipeline import run_pipeline
    from locomo.stages import search as stage

    training = cell.scoped.copy()
    OmegaConf.set_readonly(training, False)
    training.pipeline = ["generate", "slice", "learn"]
    built = run_pipeline(training, Lake(cell.lake_root))
    inputs = {k: built.single(k).dataset for k in ("generate", "learn")}
    task = next(t for t in stage.tasks_for(cell.scoped, inputs) if t.label == "all")
    dfs, hints = task.settings, task.hints
    top_speed = move_set_top_speed(dfs, hints)
    target_com = np.array([c["value"] for c in task.target["conditions"]])
    envelope = hints.envelope(target_com) if hints is not None else {}
    result = run_standup(episode(cell, keyframes))
    v, t_s = result.recording.values, result.recording.t_s
    target_legs = cell.target_q[cell.legs[:, 0]]
    levels = []
    for t, q in keyframes[1:-1]:
        k = int(np.argmin(np.abs(t_s - t)))
        com = np.array([v["com_x_m"][k], v["com_z_m"][k]])
        legs = q[cell.legs[:, 0]]
        left_s = cell.duration_s - t
        t_ms = round(1000 * t)
        levels.append({
            "t_ms": t_ms,
            "speed_to_standing_deg_s": np.degrees(np.abs(target_legs - legs) / left_s)
            .round(1).tolist(),
            "standing_reachable": bool(standing_reachable(target_legs, legs, top_speed, left_s)),
            "com_from_gp_f_mm": _r(1000 * np.linalg.norm(com - target_com)),
            "envelope_plus_margin_mm": _r(1000 * (envelope[t_ms] + dfs.envelope_margin_m))
            if t_ms in envelope else None,
        })
    met = {}
    for g in guideposts_from_records(list(task.guideposts)):
        k = int(np.argmin(np.abs(t_s - g.t_ms / 1000)))
        met[g.name] = bool(g.satisfied({"COM_x": v["com_x_m"][k], "COM_z": v["com_z_m"][k]}))
    return {"top_speed_deg_s": np.degrees(top_speed).round(1).tolist(), "levels": levels,
            "guideposts_met": met}


def _r(x: float | np.floating) -> float:
    return round(float(x), 3)


def best_of(path: Path, cell: Cell) -> np.ndarray:
    """A run's best motion (best.json's best_x_rad), checked against the cell's keyframes."""
    try:
        x = np.array(json.loads(path.read_text())["best_x_rad"], dtype=float)
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise SystemExit(f"--best-of: {path}: no best_x_rad list of numbers ({err})") from err
    if x.shape != (len(cell.times_s), 3):
        raise SystemExit(f"--best-of: {path}: best_x_rad has shape {x.shape}, {cell.name} needs "
                         f"({len(cell.times_s)}, 3) (a keyframe per {cell.times_s.tolist()} s)")
    return x


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    """The command line, its bad values refused with a one-line error naming the option."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("height_mm", type=float)
    parser.add_argument("slope_deg", type=float)
    parser.add_argument("--iterations", type=int, default=12)
    parser.add_argument("--population", type=int, default=16)
    parser.add_argument("--elites", type=int, default=4)
    parser.add_argument("--sigma-deg", type=float, default=20.0)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--start", default="hold", choices=START_RULES)
    parser.add_argument("--max-replays", type=int, default=400)
    parser.add_argument("--out", type=Path, default=OUT)
    motion = parser.add_mutually_exclusive_group()
    motion.add_argument("--lake-motion", metavar="DATASET_ID")
    motion.add_argument("--best-of", type=Path, metavar="BEST_JSON",
                        help="play the best motion a run wrote (its best_x_rad) instead")
    parser.add_argument("--search-view", action="store_true",
                        help="with --lake-motion/--best-of: how the search's rules see it")
    args = parser.parse_args(argv)
    if args.search_view and not (args.lake_motion or args.best_of):
        parser.error("--search-view needs --lake-motion or --best-of")
    for name, value, least in (("--iterations", args.iterations, 1),
                               ("--max-replays", args.max_replays, 1),
                               ("--population", args.population, 2)):
        if value < least:
            parser.error(f"{name} {value}: must be at least {least}")
    if not 1 <= args.elites <= args.population:
        parser.error(f"--elites {args.elites}: must be 1..--population ({args.population})")
    if not args.sigma_deg > 0:
        parser.error(f"--sigma-deg {args.sigma_deg}: must be > 0")
    return args


def replay_one(cell: Cell, args: argparse.Namespace) -> None:
    """--lake-motion/--best-of: the motion's acceptance, score and rise physics (and with
    --search-view the search's rules' view of it), printed."""
    x = lake_motion(cell, args.lake_motion) if args.lake_motion else best_of(args.best_of, cell)
    keyframes = keyframes_of(cell, x)
    result = score(cell, keyframes)
    print(json.dumps({"cell": cell.name, "motion": args.lake_motion or str(args.best_of),
                      "accepted": result.accepted, "score": round(result.score, 4),
                      "replays": [(o["reason"], o["margins"].get("max_foot_slip_mm"))
                                  for o in result.outcomes],
                      "physics": rise_physics(cell, keyframes)}))
    if args.search_view:
        print(json.dumps(search_view(cell, keyframes)))


def main() -> None:
    args = parse_args()
    cell = cell_for(args.height_mm, args.slope_deg)
    if args.lake_motion or args.best_of:
        replay_one(cell, args)
        return
    out = args.out / f"{cell.name}_{args.start}_seed{args.seed}"
    out.mkdir(parents=True, exist_ok=True)
    lines: list[str] = []

    def log(line: str) -> None:
        print(line, flush=True)
        lines.append(line)

    log(f"{cell.name}: keyframes at {cell.times_s.tolist()} s + target at {cell.duration_s} s, "
        f"{len(cell.acceptance.perturbations)} acceptance worlds, seed {args.seed}")
    run = cem(cell, args.iterations, args.population, args.elites, args.sigma_deg, args.seed,
              args.max_replays, log, args.start)
    keyframes = keyframes_of(cell, run.best_x)
    best: dict[str, Any] = {
        "cell": cell.name, "seed": args.seed, "args": {k: str(v) for k, v in vars(args).items()},
        "accepted": run.best.accepted, "best_score": run.best_score,
        "nominal_passed": run.best.nominal, "worlds_passed": run.best.worlds_passed,
        "replays": run.replays, "cpu_s": round(run.cpu_s, 1),
        "acceptance_replays": run.best.outcomes,
        "keyframes_deg": [[t, *np.degrees(q[cell.legs[:, 0]]).round(2).tolist()]
                          for t, q in keyframes],
        "best_x_rad": np.asarray(run.best_x).tolist(),  # the free keyframes, exactly
        "physics": rise_physics(cell, keyframes),
    }
    if run.best.accepted:
        best["evaluation"] = evaluation_outcomes(cell, keyframes)
    log(json.dumps({k: best[k] for k in ("accepted", "best_score", "worlds_passed", "replays",
                                         "cpu_s", "physics")}))
    if "evaluation" in best:
        log("evaluation: " + ", ".join(f"{k} {v['reason']}" for k, v in best["evaluation"].items()))
    (out / "history.json").write_text(json.dumps(run.history, indent=1))
    (out / "best.json").write_text(json.dumps(best, indent=1))
    (out / "log.txt").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
