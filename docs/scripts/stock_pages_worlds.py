"""The stock DARwIn-OP pages issue 15 names (`walkready`, `sit down` -> `stand up`, `f up`,
`b up`) played on the model nominally, in the 8 evaluation perturbations of the suite and in
the 8 held-out worlds of docs/scripts/fresh_worlds.py (values and seeds the suite never uses).
Plays as `python -m locomo.motions.play FILE --page ... --from ...` does (its `play` and
`outcome`; the CLI reaches the evaluation worlds with --perturbation, not the fresh ones).
Prints one markdown row per sequence: the worlds it ended standing in, and those it ended
standing in without a fall (the report's robust rule, locomo.report.paper2._robust_basic: a
rise that stood, fell and got up again ended standing, but fell); quoted in docs/motions.md.
--servo-model picks the robot
config's servo model (locomo.sim.servos: `velocity`, the default, or `torque`, the MX-28 law).
--own plays the project's own get-ups (`get_up_prone`, `get_up_supine` of the `darwin_op`
page library) instead of the stock pages. --override adds a config override to every world (e.g.
`env.physics.time_step_s=0.0005`: the physics step, docs/paper2.md's step study). --recover
plays as `play ... --recover` does: Robotis' get-up loop after the pages (locomo.motions.recovery,
motion.recovery: `f up` / `b up`, with --own `get_up_prone` / `get_up_supine`), and then also
prints one row per world with its attempts (fall flag before -> page -> flag after); --gap-s S
holds the last targets S seconds before each get-up (motion.recovery.gap_s). --world NAME
plays only that world of world_names() (repeat for several; then only the per-world rows).

    python docs/scripts/stock_pages_worlds.py [--sequence f_up ...] [--servo-model torque]
        [--own] [--override KEY=VALUE ...] [--recover [--gap-s S]] [--world NAME ...]
        [--workers 2]
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any, NamedTuple

from locomo.config import compose_config
from locomo.motions.locomotion import PageRunConfig
from locomo.motions.mode_metrics import stood
from locomo.motions.play import (
    STOCK_MOTION_FILE,
    STOCK_SEQUENCES,
    Setup,
    compose_setup,
    describe_attempt,
    play_and_judge,
    stock_library,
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


class Result(NamedTuple):
    """One sequence in one world, judged as the play CLI judges it."""

    sequence: str
    world: str
    ended_standing: bool
    fell: bool
    time_to_stand_s: float | None
    attempts: list[dict[str, Any]]

    @property
    def stood(self) -> bool:
        """Ended standing without a fall: the report's rule (mode_metrics.stood)."""
        return stood(self._asdict())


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


def stands(job: tuple[str, str, str, tuple[str, ...], bool]) -> Result:
    """The Result of one run with that servo model and those extra config overrides, with
    Robotis' get-up loop if asked."""
    sequence, world, servo_model, overrides, with_recovery = job
    own = sequence in OWN_SEQUENCES
    pages, posture = (OWN_SEQUENCES if own else STOCK_SEQUENCES)[sequence]
    setup = setup_of(world, [f"robot.servo_model={servo_model}", *overrides,
                             *(OWN_RECOVERY if own else ())])
    run = PageRunConfig(pages=list(pages), start_posture=posture, hold_s=HOLD_S)
    library = stock_library(setup.robot, OWN_LIBRARY if own else STOCK_MOTION_FILE)
    _, result = play_and_judge(setup, library, run, with_recovery=with_recovery)
    return Result(sequence, world, bool(result["ended_standing"]), bool(result["fell"]),
                  result["time_to_stand_s"], result["attempts"])


def attempts_row(result: Result) -> str:
    """| sequence | world | standing | fell | time to stand | get-ups | flag -> page -> flag |"""
    steps = "; ".join(describe_attempt(a) for a in result.attempts) or "none"
    when = f"{result.time_to_stand_s:.2f} s" if result.time_to_stand_s is not None else "-"
    return (f"| {result.sequence} | {result.world} | {'yes' if result.ended_standing else 'NO'} "
            f"| {'yes' if result.fell else 'no'} | {when} | {len(result.attempts)} | {steps} |")


def _count(group: Sequence[Result], ok: str) -> str:
    """n/N of the group with `ok` true, naming the others."""
    failed = [r.world.removeprefix("fresh ") for r in group if not getattr(r, ok)]
    return f"{len(group) - len(failed)}/{len(group)}" + (
        f" (not: {', '.join(failed)})" if failed else "")


def row(sequence: str, results: Sequence[Result]) -> str:
    """| sequence | nominal | evaluation: ended standing n/8, without a fall n/8 | fresh: the
    same |, each count naming the worlds it misses."""
    mine = [r for r in results if r.sequence == sequence]
    nominal = next(r for r in mine if r.world == "nominal")
    cells = [(f"yes ({nominal.time_to_stand_s:.2f} s)" if nominal.ended_standing else "NO")
             + (", fell" if nominal.fell else "")]
    for fresh in (False, True):
        group = [r for r in mine if r.world != "nominal" and r.world.startswith("fresh ") == fresh]
        cells += [_count(group, "ended_standing"), _count(group, "stood")]
    return f"| {sequence} | " + " | ".join(cells) + " |"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sequence", action="append", choices=[*STOCK_SEQUENCES, *OWN_SEQUENCES])
    parser.add_argument("--servo-model", choices=SERVO_MODELS, default="velocity")
    parser.add_argument("--own", action="store_true", help="the project's own get-ups")
    parser.add_argument("--override", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--recover", action="store_true", help="Robotis' get-up loop after")
    parser.add_argument("--gap-s", type=float, metavar="S",
                        help="with --recover: seconds held before each get-up (default 0)")
    parser.add_argument("--world", action="append", choices=world_names(),
                        help="only this world (repeat for several)")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    if args.gap_s is not None and not args.recover:
        parser.error("--gap-s: used only with --recover")
    overrides = (*args.override,
                 *(() if args.gap_s is None else (f"motion.recovery.gap_s={args.gap_s}",)))
    sequences = args.sequence or list(OWN_SEQUENCES if args.own else STOCK_SEQUENCES)
    jobs = [(s, w, args.servo_model, overrides, args.recover) for s in sequences
            for w in args.world or world_names()]
    with ProcessPoolExecutor(args.workers) as pool:
        results = list(pool.map(stands, jobs))
    if not args.world:
        print("| pages | nominal | evaluation: ended standing | evaluation: ended standing "
              "without a fall | fresh: ended standing | fresh: ended standing without a fall |")
        print("|---|---|---|---|---|---|")
        for sequence in sequences:
            print(row(sequence, results))
    if args.recover or args.world:
        print("\n| pages | world | ended standing | fell | time to stand | get-ups | fall flag -> "
              "get-up -> fall flag |")
        print("|---|---|---|---|---|---|---|")
        for result in results:
            print(attempts_row(result))


if __name__ == "__main__":
    main()
