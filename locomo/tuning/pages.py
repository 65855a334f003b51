"""Tune one motion page of a mode in pybullet with the cross-entropy method.

    python -m locomo.tuning.pages conf/tuning/forward_crawl.yaml [--out FILE] [--workers N]

The mode (a run of `motion.modes` in the experiment's composed config) is played from its
start posture up to the first pass of the tuned page; that world state is saved once per
process and world. Each candidate restores it, plays `cycles` passes of the page with the
candidate's parameters and is scored by `objective` on paper 2's measurements
(locomo.motions.mode_metrics), physical penalties included (force spikes, airborne ticks,
chattering hands, parameters pinned at a bound). With `runs` (e.g. [modes.forward_crawl,
modes.handstand]) a page that several runs reach is scored from each run's state and the scores
combined (`combine`: mean or min), so it works from all of them. Every candidate is scored in
each of `worlds` ("nominal" and the perturbation suite's acceptance set; never its evaluation
set, which only reports) and the worlds' scores aggregated (`aggregate`: mean or a low
`quantile`). The best page is written as YAML to paste into conf/motion/pages/<robot>.yaml.
"""

from __future__ import annotations

import argparse
import functools
import json
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from omegaconf import OmegaConf

from locomo.config import compose_config
from locomo.motions.hand_balance import HandBalance
from locomo.motions.locomotion import LocomotionConfig, page_library, with_cycles
from locomo.motions.mode_metrics import IMPACTS_KEY, mode_summary
from locomo.motions.pages import MotionManager, PageLibrary
from locomo.motions.runner import (
    Trace,
    balance_for,
    balanced_targets,
    inside_flag,
    play_pages,
)
from locomo.motions.runs import weight_n
from locomo.parallel import parallel_map, worker_pool
from locomo.robots.roles import hop_knees
from locomo.sim.perturb import PerturbationSuite, perturbed
from locomo.sim.world import World
from locomo.tuning.cem import CemConfig, cem_maximise
from locomo.tuning.params import PageTuningConfig, apply, current_values, page_yaml
from locomo.tuning.substeps import StepPeakWorld, with_step_peaks


@dataclass
class ObjectiveConfig:
    """score = displacement * direction * d - abs_displacement * |d| - lateral * |lat| / cycle
    + min_flight * shortest flight (s) + held * handstand hold (s)
    + inversion * mean head-down component of the trunk axis during the cycles (-1..1)
    + ended_standing * (ended standing) + final_up * trunk up-axis z at the end (-1..1)
    + final_height * end COM height / standing COM height
    + final_chest_down * how far the chest faces the floor at the end (-trunk x axis z, -1..1)
    + peak_upright * highest (COM height x trunk uprightness) / standing COM height
    - fall * fell - lost_posture * seconds out of posture
    - the physical penalties (see `penalties`; a crawl's quality figures, mode_metrics)
    (d: mean displacement per cycle, m, signed by the mode's direction, capped at
    displacement_cap_m when that is set: past the paper's speed a faster gait earns nothing,
    so the search spends its freedom on the penalties)."""

    displacement: float = 0.0
    abs_displacement: float = 0.0
    lateral: float = 0.0
    min_flight: float = 0.0
    held: float = 0.0
    inversion: float = 0.0
    ended_standing: float = 0.0
    final_up: float = 0.0
    final_height: float = 0.0
    final_chest_down: float = 0.0
    peak_upright: float = 0.0
    fall: float = 1.0
    lost_posture: float = 0.0
    displacement_cap_m: float | None = None
    # Physical penalties (issue 15); weight 0 = off.
    force: float = 0.0  # per body weight of peak floor force above max_force_bw
    max_force_bw: float = 6.0
    # per cycle tick above max_force_bw, per cycle: the peak is one sampled tick (the floor
    # force of a tick's last physics step), so it jumps with where an impact falls; the count
    # of impacts over the limit is the smoother signal the search needs beside it
    impacts: float = 0.0
    # True: force and impacts judge each tick's peak over all its physics steps (a foot plant
    # can spike between the stored ticks; locomo.tuning.substeps), not the stored tick's force
    force_every_step: bool = False
    airborne: float = 0.0  # times the share of cycle ticks with nothing on the floor
    chatter: float = 0.0  # per hand touchdown per hand and cycle above max_hand_touchdowns
    max_hand_touchdowns: float = 2.0  # one clean placement per cycle is 1
    unsupported: float = 0.0  # times the share of cycle ticks without a hand and a foot down
    pinned: float = 0.0  # per parameter within pinned_fraction of its range from a bound
    pinned_fraction: float = 0.01


NOMINAL = "nominal"  # the experiment's own world, in `worlds` beside the acceptance set's
WORLD_AGGREGATES = ("mean", "quantile")


@dataclass
class TuningConfig:
    mode: str = ""
    group: str = "modes"  # where `mode` is: motion.modes or motion.basics
    # Several runs that reach the tuned page ("modes.<name>" / "basics.<name>"); empty = mode.
    runs: list[str] = field(default_factory=list)
    combine: str = "mean"  # how the runs' scores make the candidate's score: mean | min
    # Where a candidate is scored: "nominal" and names of the perturbation suite's acceptance
    # set; None = nominal and the whole acceptance set. The evaluation set is refused.
    worlds: list[str] | None = None
    aggregate: str = "mean"  # how the worlds' scores make one: mean | quantile
    quantile: float = 0.25  # with aggregate: quantile, this low quantile of the worlds' scores
    chain: bool = True  # False: score the tuned page alone (its `next` cut off)
    cycles: int = 3
    hold_s: float = 0.5
    overrides: list[str] = field(default_factory=lambda: ["+experiment=paper2"])
    search: CemConfig = field(default_factory=CemConfig)
    objective: ObjectiveConfig = field(default_factory=ObjectiveConfig)
    tune: PageTuningConfig = field(default_factory=PageTuningConfig)


def load_tuning(path: str | Path) -> TuningConfig:
    merged = OmegaConf.merge(OmegaConf.structured(TuningConfig), OmegaConf.load(path))
    return OmegaConf.to_object(merged)


@functools.cache
def composed(overrides: tuple[str, ...]) -> Any:
    return compose_config(overrides)


@dataclass
class Bench:
    """A world saved at the start of the tuned page, and what the candidates need."""

    world: World
    state: int
    q_cmd: dict[str, float]
    motion: LocomotionConfig
    library: PageLibrary
    standing_com_z_m: float
    weight_n: float  # the robot's weight in this world (forces in body weights)


_BENCHES: dict[str, Bench] = {}


def run_refs(tuning: TuningConfig) -> list[str]:
    """The runs a candidate is scored on, as "group.name"."""
    refs = tuning.runs or [f"{tuning.group}.{tuning.mode}"]
    if tuning.combine not in ("mean", "min"):
        raise ValueError(f"tuning: combine: '{tuning.combine}' is not mean or min")
    return refs


def world_names(tuning: TuningConfig) -> list[str]:
    """The worlds a candidate is scored in; raises (naming `worlds`) on an evaluation world,
    an unknown name or a bad aggregate."""
    suite: PerturbationSuite = OmegaConf.to_object(composed(tuple(tuning.overrides)).perturbations)
    names = [NOMINAL, *suite.acceptance] if tuning.worlds is None else list(tuning.worlds)
    for name in names:
        if name in suite.evaluation:
            raise ValueError(f"tuning: worlds: '{name}' is in the evaluation set of suite "
                             f"'{suite.name}', which only reports; tune on its acceptance set")
        if name != NOMINAL and name not in suite.acceptance:
            raise ValueError(f"tuning: worlds: '{name}' is neither nominal nor in the acceptance "
                             f"set ({', '.join(suite.acceptance)})")
    if not names:
        raise ValueError("tuning: worlds: empty")
    if tuning.aggregate not in WORLD_AGGREGATES:
        raise ValueError(f"tuning: aggregate: '{tuning.aggregate}' is not mean or quantile")
    if not 0.0 <= tuning.quantile <= 1.0:
        raise ValueError(f"tuning: quantile: {tuning.quantile} is not in 0..1")
    return names


def bench(tuning: TuningConfig, ref: str | None = None, world_name: str = NOMINAL) -> Bench:
    """Per process, run and world: play the run's pages until the tuned page starts, save the
    world."""
    ref = ref or run_refs(tuning)[0]
    key = (json.dumps(OmegaConf.to_container(OmegaConf.structured(tuning)), sort_keys=True)
           + ref + "@" + world_name)
    if key not in _BENCHES:
        cfg = composed(tuple(tuning.overrides))
        motion: LocomotionConfig = OmegaConf.to_object(cfg.motion)
        run = run_of(tuning, motion, ref)
        robot, env, seed = OmegaConf.to_object(cfg.robot), OmegaConf.to_object(cfg.env), cfg.seed
        if world_name != NOMINAL:
            suite: PerturbationSuite = OmegaConf.to_object(cfg.perturbations)
            robot, env, seed = perturbed(robot, env, seed, suite.acceptance[world_name])
        world_type = StepPeakWorld if tuning.objective.force_every_step else World
        world = world_type(robot, env, seed)
        standing_com_z_m = world.reset("standing").com_z_m
        library = page_library(motion, robot.joint_names)
        world.reset(run.start_posture)
        q_cmd = _play_until(world, library, run.pages, tuning.tune.page,
                            balance_for(world, library, motion.hand_balance))
        _BENCHES[key] = Bench(world, world.save_state(), q_cmd, motion, library,
                              standing_com_z_m, weight_n(robot, env))
    return _BENCHES[key]


def run_of(tuning: TuningConfig, motion: LocomotionConfig, ref: str | None = None) -> Any:
    """The run (a PageRunConfig) `ref` ("group.name", default: the first run) names."""
    group, _, name = (ref or run_refs(tuning)[0]).partition(".")
    runs = {"modes": motion.modes, "basics": motion.basics}.get(group)
    if runs is None or name not in runs:
        raise ValueError(f"tuning: no run '{name}' in motion.{group}")
    return runs[name]


def _play_until(world: World, library: PageLibrary, pages: list[str], stop_page: str,
                balance: HandBalance | None) -> dict[str, float]:
    """Play `pages` up to the start of `stop_page`, balanced pages with `balance` as the
    locomote stage plays them (the state the tuned page starts from)."""
    names = world.robot.joint_names
    q_cmd = dict(zip(names, world.joint_positions().tolist(), strict=True))
    manager = MotionManager(library, world.control_dt_s)
    for page in pages:
        manager.start(page)
        while manager.page != stop_page:
            playing = library[manager.page]  # the page these targets come from
            targets = manager.tick(q_cmd)
            if targets is None:
                break
            q_cmd = targets
            world.set_joint_targets(balanced_targets(world, playing, q_cmd, balance))
            world.step()
        if manager.page == stop_page:
            return q_cmd
    raise ValueError(f"tuning: page '{stop_page}' is never reached from pages {pages}")


def evaluate(tuning: TuningConfig, values: np.ndarray, ref: str | None = None,
             world_name: str = NOMINAL) -> dict[str, Any]:
    """Measurements of run `ref` (default: the first) in world `world_name` from the tuned
    page on, with these parameter values.

    Plays the tuned page and its next-chain up to the end of the `cycles` passes of the mode's
    cycle page (the way back, e.g. from_crawl, is left to the full run); a page after the
    cycles (e.g. a return to standing) plays its whole chain."""
    b = bench(tuning, ref, world_name)
    run = run_of(tuning, b.motion, ref)
    run = type(run)(**{**run.__dict__, "cycles": tuning.cycles})
    library = with_cycles(apply(tuning.tune, b.library, np.asarray(values)), run)
    if not tuning.chain:
        library = _without_next(library, tuning.tune.page)
    if run.cycle_page is not None and _chain_has(library, tuning.tune.page, run.cycle_page):
        library = _without_next(library, run.cycle_page)
    return evaluate_library(tuning, b, run, library, tuning.tune.page)


def evaluate_library(tuning: TuningConfig, b: Any, run: Any, library: PageLibrary,
                     page: str) -> dict[str, Any]:
    """Measurements of `run` on bench `b` (bench()'s world, restored to its start) playing
    `library` from `page` on, as evaluate scores a candidate (with the every-step force peaks
    where the bench's world records them)."""
    b.world.restore_state(b.state)
    manager = MotionManager(library, b.world.control_dt_s, zmp_inside=inside_flag)
    trace = Trace(b.world.robot.joint_names)
    if isinstance(b.world, StepPeakWorld):
        b.world.step_peak_n.clear()
    play_pages(b.world, manager, [page], trace, run.cycle_page, tuning.hold_s, b.q_cmd,
               balance=balance_for(b.world, library, b.motion.hand_balance))
    columns = (with_step_peaks(trace.columns, b.world.step_peak_n)
               if isinstance(b.world, StepPeakWorld) else trace.columns)
    # the objective's force limit, so a crawl's figures count the impacts over it
    return mode_summary(columns, run, b.motion.fall, b.world.control_dt_s,
                        b.motion.body_length_m, b.standing_com_z_m, b.motion.min_flight_s,
                        b.weight_n, knees=hop_knees(b.world.robot),
                        max_force_bw=tuning.objective.max_force_bw)


BLOWN_UP_SCORE = -100.0  # a candidate that breaks the physics is never acceptable


CRAWL_FIGURES = ("peak_contact_force_bw", "airborne_tick_fraction",
                 "hand_touchdowns_per_hand_per_cycle", "hand_and_foot_down_fraction")


def penalties(objective: ObjectiveConfig, summary: dict[str, Any]) -> dict[str, float]:
    """The physical penalties of one run (each >= 0, subtracted from the score): peak floor
    force above max_force_bw (per BW), airborne ticks (share of the cycle ticks), hand
    touchdowns per hand and cycle above max_hand_touchdowns (chattering), cycle ticks without
    at least one hand and one foot on the floor (a bound on the legs, hands waving), cycle
    ticks over max_force_bw per cycle (impacts)."""
    weights = {"force": objective.force, "impacts": objective.impacts,
               "airborne": objective.airborne, "chatter": objective.chatter,
               "unsupported": objective.unsupported}
    if not any(weights.values()):
        return {}
    missing = [key for key in CRAWL_FIGURES if key not in summary]
    if missing:
        used = next(name for name, w in weights.items() if w)
        raise ValueError(f"tuning: objective.{used} needs a crawl's quality figures "
                         f"({missing[0]} is not measured for this run)")
    if objective.impacts and IMPACTS_KEY not in summary:
        raise ValueError(f"tuning: objective.impacts needs {IMPACTS_KEY} (measured by "
                         "evaluate for a crawl)")
    return {
        "impacts": objective.impacts * summary.get(IMPACTS_KEY, 0.0),
        "force": objective.force * max(0.0, summary["peak_contact_force_bw"]
                                       - objective.max_force_bw),
        "airborne": objective.airborne * summary["airborne_tick_fraction"],
        "chatter": objective.chatter * max(0.0, summary["hand_touchdowns_per_hand_per_cycle"]
                                           - objective.max_hand_touchdowns),
        "unsupported": objective.unsupported * (1.0 - summary["hand_and_foot_down_fraction"]),
    }


def pinned_params(tuning: TuningConfig, values: np.ndarray) -> list[str]:
    """Names of the parameters within objective.pinned_fraction of their range from a bound:
    the search wanted to go further (widen the bound, or say why it holds)."""
    out = []
    for param, value in zip(tuning.tune.params, np.asarray(values, dtype=float), strict=True):
        margin = tuning.objective.pinned_fraction * (param.high - param.low)
        if value <= param.low + margin or value >= param.high - margin:
            out.append(param.name)
    return out


def score(objective: ObjectiveConfig, run_direction: float, summary: dict[str, Any]) -> float:
    if summary["blown_up"]:
        return BLOWN_UP_SCORE
    d = summary["displacement_m_per_cycle"]  # already signed by the run's direction
    if objective.displacement_cap_m is not None:
        d = min(d, objective.displacement_cap_m)
    cycles = max(1, summary["cycles"])
    return (objective.displacement * d
            - objective.abs_displacement * abs(d * run_direction)
            - objective.lateral * abs(summary["lateral_m"]) / cycles
            + objective.min_flight * summary.get("flight_s_min", 0.0)
            + objective.held * summary.get("held_s", 0.0)
            + objective.inversion * summary.get("head_down_mean", 0.0)
            + objective.ended_standing * float(summary["ended_standing"])
            + objective.final_up * summary["final_trunk_up_z"]
            + objective.final_height * summary["final_com_height_fraction"]
            + objective.final_chest_down * -summary["final_trunk_front_z"]
            + objective.peak_upright * summary["peak_upright_height_fraction"]
            - objective.fall * float(summary["fell"])
            - objective.lost_posture * summary["lost_posture_s"]
            - sum(penalties(objective, summary).values()))


def _without_next(library: PageLibrary, name: str) -> PageLibrary:
    page = library[name]
    pages = {**library.pages, name: type(page)(**{**page.__dict__, "next": None})}
    return PageLibrary(pages, library.joint_names, library.source, library.modes)


def _chain_has(library: PageLibrary, start: str, page: str) -> bool:
    """Whether `page` is on the next-chain from `start` (start included)."""
    seen: set[str] = set()
    name: str | None = start
    while name is not None and name not in seen:
        if name == page:
            return True
        seen.add(name)
        name = library[name].next
    return False


def _score_task(task: tuple[TuningConfig, tuple[float, ...], str]) -> float:
    """One candidate's score in one world: its runs' scores combined."""
    tuning, values, world_name = task
    scores = []
    for ref in run_refs(tuning):
        direction = run_of(tuning, bench(tuning, ref, world_name).motion, ref).direction
        scores.append(score(tuning.objective, direction,
                            evaluate(tuning, np.asarray(values), ref, world_name)))
    return min(scores) if tuning.combine == "min" else float(np.mean(scores))


def aggregate_worlds(tuning: TuningConfig, scores: list[float]) -> float:
    """The candidate's score from its worlds' scores: their mean or their low quantile."""
    if tuning.aggregate == "quantile":
        return float(np.quantile(scores, tuning.quantile))
    return float(np.mean(scores))


def candidate_scores(tuning: TuningConfig, xs: list[np.ndarray], workers: int,
                     worlds: list[str] | None = None) -> list[float]:
    """Every candidate scored in every world (one task per candidate and world, so the workers
    stay busy), aggregated over the worlds, minus the pinned-parameter penalty. `worlds`: the
    checked world_names(tuning), which a search computes once; None computes them here."""
    worlds = world_names(tuning) if worlds is None else worlds
    tasks = [(tuning, tuple(float(v) for v in x), w) for x in xs for w in worlds]
    flat = parallel_map(_score_task, tasks, workers, desc="tuning", progress=False)
    out = []
    for i, x in enumerate(xs):
        per_world = flat[i * len(worlds):(i + 1) * len(worlds)]
        out.append(aggregate_worlds(tuning, per_world)
                   - tuning.objective.pinned * len(pinned_params(tuning, x)))
    return out


def tune(tuning: TuningConfig, workers: int, log=print) -> tuple[PageLibrary, dict[str, Any]]:
    """Run the search; the library with the best page and that page's measurements (the first
    run's in each world; `summary` itself is the nominal one, or the first world's)."""
    worlds = world_names(tuning)
    b = bench(tuning)
    params = tuning.tune.params
    low = np.array([p.low for p in params])
    high = np.array([p.high for p in params])
    x0 = current_values(tuning.tune, b.library)
    with worker_pool(workers):  # one pool for the search: each worker builds its benches once
        def many(xs: list[np.ndarray]) -> list[float]:
            return candidate_scores(tuning, xs, workers, worlds)

        result = cem_maximise(lambda x: many([x])[0], x0, low, high, tuning.search, many, log)
    best = apply(tuning.tune, b.library, result.best_x)
    refs = run_refs(tuning)
    # the first run in every world, the other runs in the first world: each simulated once
    per_world = {w: evaluate(tuning, result.best_x, refs[0], w) for w in worlds}
    per_run = {refs[0]: per_world[worlds[0]],
               **{ref: evaluate(tuning, result.best_x, ref, worlds[0]) for ref in refs[1:]}}
    figures = {w: _world_figures(s) for w, s in per_world.items()}
    summary = per_run[refs[0]]
    if len(refs) > 1:
        summary["ended_standing_per_run"] = {ref: s["ended_standing"] for ref, s in per_run.items()}
    summary["per_world"] = figures
    summary["score"] = result.best_score
    summary["params"] = {p.name: float(v) for p, v in zip(params, result.best_x, strict=True)}
    summary["pinned_params"] = pinned_params(tuning, result.best_x)
    summary["history"] = result.history
    return best, summary


WORLD_FIGURES = ("displacement_bl_per_cycle", "steady_bl_per_cycle", "fell", *CRAWL_FIGURES)


def _world_figures(summary: dict[str, Any]) -> dict[str, Any]:
    return {key: summary[key] for key in WORLD_FIGURES if key in summary}


def replace_page_block(library_text: str, page_name: str, page_text: str) -> str:
    """Swap one page's block in a page-library YAML file for `page_text` (a `name: {...}`
    mapping at top level), keeping everything else, comments above the page included.
    The block runs from `  <name>:` to the next line indented by at most two spaces."""
    lines = library_text.splitlines()
    start = next((i for i, line in enumerate(lines) if line == f"  {page_name}:"), None)
    if start is None:
        raise ValueError(f"tuning: page '{page_name}' not found in the library file")
    end = start + 1
    while end < len(lines) and (not lines[end].strip() or lines[end].startswith("    ")):
        end += 1
    while end > start + 1 and not lines[end - 1].strip():
        end -= 1  # keep the blank line(s) before the next block
    block = ["  " + line for line in page_text.rstrip().splitlines()]
    return "\n".join([*lines[:start], *block, *lines[end:]]) + "\n"


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m locomo.tuning.pages",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("config", help="tuning config, e.g. conf/tuning/forward_crawl.yaml")
    parser.add_argument("--out", help="write the best page here (YAML); default: stdout")
    parser.add_argument("--into", help="also replace the page in this page-library YAML file")
    parser.add_argument("--workers", type=int, default=1)
    args = parser.parse_args(argv)
    tuning = load_tuning(args.config)
    best, summary = tune(tuning, args.workers, log=lambda m: print(m, file=sys.stderr))
    page = best[tuning.tune.page]
    page_text = yaml.safe_dump({page.name: page_yaml(page)}, sort_keys=False)
    text = (f"# tuned by python -m locomo.tuning.pages {args.config}\n"
            f"# score {summary['score']:.4f}; params {json.dumps(summary['params'])}\n"
            + page_text)
    if args.into:
        path = Path(args.into)
        path.write_text(replace_page_block(path.read_text(), page.name, page_text))
    if args.out:
        Path(args.out).write_text(text)
    else:
        print(text)
    shown = {k: v for k, v in summary.items() if k not in ("history", "per_cycle_m")}
    print(json.dumps(shown, indent=1), file=sys.stderr)


if __name__ == "__main__":
    main()
