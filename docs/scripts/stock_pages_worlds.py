"""The stock DARwIn-OP pages issue 15 names (`walkready`, `sit down` -> `stand up`, `f up`,
`b up`) played on the model nominally, in the 8 evaluation perturbations of the suite and in
the 8 held-out worlds of docs/scripts/fresh_worlds.py (values and seeds the suite never uses).
Plays as `python -m locomo.motions.play FILE --page ... --from ...` does (its `play` and
`outcome`; the CLI reaches the evaluation worlds with --perturbation, not the fresh ones).
Prints one markdown row per sequence; quoted in docs/motions.md. --servo-model picks the robot
config's servo model (locomo.sim.servos: `velocity`, the default, or `torque`, the MX-28 law).
--own plays the project's own get-ups (`get_up_prone`, `get_up_supine` of the `darwin_op`
page library) instead of the stock pages. --override adds a config override to every world (e.g.
`env.physics.time_step_s=0.0005`: the physics step, docs/paper2.md's step study). --recover
plays as `play ... --recover` does: Robotis' get-up loop after the pages (locomo.motions.recovery,
motion.recovery: `f up` / `b up`, with --own `get_up_prone` / `get_up_supine`), and then also
prints one row per world with its attempts (fall flag before -> page -> flag after).

    python docs/scripts/stock_pages_worlds.py [--sequence f_up ...] [--servo-model torque]
        [--own] [--override KEY=VALUE ...] [--recover] [--workers 2]
"""

from __future__ import annotations

import argparse
import sys
import warnings
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

from locomo.config import compose_config
from locomo.motions.locomotion import PageRunConfig
from locomo.motions.pages import PageLibrary
from locomo.motions.play import (
    STOCK_MOTION_FILE,
    STOCK_SEQUENCES,
    Setup,
    compose_setup,
    load_library,
    play_and_judge,
)
from locomo.robots.spec import SERVO_MODELS
from locomo.sim.perturb import perturbed

sys.path.insert(0, str(Path(__file__).parent))
from fresh_worlds import FRESH  # noqa: E402

HOLD_S = 1.0
OWN_LIBRARY = "darwin_op"
OWN_SEQUENCES: dict[str, tuple[tuple[str, ...], str]] = {
    "get_up_prone": (("get_up_prone",), "prone"), "get_up_supine": (("get_up_supine",), "supine")}
# The own library's get-ups in Robotis' loop (the stock names are motion.recovery's defaults).
OWN_RECOVERY = ("motion.recovery.forward_page=get_up_prone",
                "motion.recovery.backward_page=get_up_supine")
Result = tuple[str, str, bool, float | None, list[dict[str, Any]]]


def world_names() -> list[str]:
    """nominal, the suite's evaluation perturbations (conf/perturbations/default.yaml), then
    the fresh worlds."""
    return ["nominal", *compose_config().perturbations.evaluation, *[f"fresh {n}" for n in FRESH]]


def setup_of(world: str, overrides: Sequence[str] = ()) -> Setup:
    """The play CLI's setup of a world of world_names() (or with overrides, e.g. a torque)."""
    if not world.startswith("fresh "):
        return compose_setup(overrides, None if world == "nominal" else world)
    base = compose_setup(overrides)
    change = FRESH[world.removeprefix("fresh ")]
    robot, env, seed = perturbed(base.robot, base.env, base.seed, change)
    return Setup(robot, env, base.motion, seed)


def stock_library(setup: Setup, source: str = str(STOCK_MOTION_FILE)) -> PageLibrary:
    """The stock motion file (or another library the play CLI takes) for the setup's robot,
    as the play CLI loads it."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the import warnings are the CLI's business
        return load_library(source, setup.robot, setup.robot.control_dt_s)


def stands(job: tuple[str, str, str, tuple[str, ...], bool]) -> Result:
    """(sequence, world, ended standing, time to stand s, get-up attempts) of one run with that
    servo model and those extra config overrides, with Robotis' get-up loop if asked."""
    sequence, world, servo_model, overrides, recover = job
    own = sequence in OWN_SEQUENCES
    pages, posture = (OWN_SEQUENCES if own else STOCK_SEQUENCES)[sequence]
    setup = setup_of(world, [f"robot.servo_model={servo_model}", *overrides,
                             *(OWN_RECOVERY if own else ())])
    run = PageRunConfig(pages=list(pages), start_posture=posture, hold_s=HOLD_S)
    library = stock_library(setup, OWN_LIBRARY) if own else stock_library(setup)
    _, result = play_and_judge(setup, library, run, recover=recover)
    return (sequence, world, bool(result["ended_standing"]), result["time_to_stand_s"],
            result["attempts"])


def attempts_row(result: Result) -> str:
    """| sequence | world | standing | time to stand | attempts: flag -> page -> flag, ... |"""
    sequence, world, standing, stand_s, attempts = result
    steps = "; ".join(f"{a['flag_before']} at {a['start_s']:.2f} s -> '{a['page']}' -> "
                      f"{a['flag_after']}" for a in attempts) or "none"
    when = f"{stand_s:.2f} s" if stand_s is not None else "-"
    return (f"| {sequence} | {world} | {'yes' if standing else 'NO'} | {when} | {len(attempts)} "
            f"| {steps} |")


def row(sequence: str, results: Sequence[Result]) -> str:
    """| sequence | nominal | evaluation n/8 (failing) | fresh n/8 (failing) |"""
    mine = [r for r in results if r[0] == sequence]
    nominal = next(r for r in mine if r[1] == "nominal")
    cells = [f"yes ({nominal[3]:.2f} s)" if nominal[2] else "NO"]
    for fresh in (False, True):
        group = [r for r in mine if r[1] != "nominal" and r[1].startswith("fresh ") == fresh]
        failed = [r[1].removeprefix("fresh ") for r in group if not r[2]]
        cells.append(f"{len(group) - len(failed)}/{len(group)}"
                     + (f" (not: {', '.join(failed)})" if failed else ""))
    return f"| {sequence} | " + " | ".join(cells) + " |"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sequence", action="append", choices=[*STOCK_SEQUENCES, *OWN_SEQUENCES])
    parser.add_argument("--servo-model", choices=SERVO_MODELS, default="velocity")
    parser.add_argument("--own", action="store_true", help="the project's own get-ups")
    parser.add_argument("--override", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--recover", action="store_true", help="Robotis' get-up loop after")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    sequences = args.sequence or list(OWN_SEQUENCES if args.own else STOCK_SEQUENCES)
    jobs = [(s, w, args.servo_model, tuple(args.override), args.recover) for s in sequences
            for w in world_names()]
    with ProcessPoolExecutor(args.workers) as pool:
        results = list(pool.map(stands, jobs))
    print("| pages | nominal | evaluation worlds standing | fresh worlds standing |")
    print("|---|---|---|---|")
    for sequence in sequences:
        print(row(sequence, results))
    if args.recover:
        print("\n| pages | world | standing | time to stand | get-ups | fall flag -> get-up -> "
              "fall flag |")
        print("|---|---|---|---|---|---|")
        for result in results:
            print(attempts_row(result))


if __name__ == "__main__":
    main()
