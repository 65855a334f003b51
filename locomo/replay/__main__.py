"""`python -m locomo.replay DATASET_ID [--run NAME] [OVERRIDES...] [--perturbation NAME] [--json]`.

Replays a lake motion (see locomo.replay) and prints each run's outcome and margins; --json
prints one JSON object per run instead, and nothing else, on stdout. Exit status: 0 when every
replay succeeds, 1 when one fails, 2 on bad input (one line on stderr).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager

from locomo.lake import LakeError
from locomo.replay import ReplayError, format_replay, replay

EXIT_FAILED = 1
EXIT_BAD_INPUT = 2


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m locomo.replay",
                                description="replay a lake motion in one continuous simulation")
    p.add_argument("dataset_id", help="search, evaluate or locomote dataset id (or prefix)")
    p.add_argument("overrides", nargs="*", metavar="KEY=VALUE",
                   help="robot.*, env.*, seed, lake.root (Hydra syntax)")
    p.add_argument("--run", help="paper 1: a search run label (default: the reported motion); "
                                 "paper 2: a walk, mode, basic or stock run (default: every "
                                 "run)")
    p.add_argument("--perturbation", help="a named perturbation of the suite, on top")
    p.add_argument("--json", action="store_true", help="one JSON object per run on stdout")
    return p


@contextmanager
def stdout_to_stderr() -> Iterator[None]:
    """Whatever the simulation writes to fd 1 (pybullet's C code) goes to stderr instead, so
    stdout holds only the outcome."""
    sys.stdout.flush()
    saved = os.dup(1)
    os.dup2(2, 1)
    try:
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_intermixed_args(argv)
    try:
        with stdout_to_stderr():
            replays = replay(args.dataset_id, args.run, tuple(args.overrides), args.perturbation)
    except (ReplayError, LakeError) as error:
        print(f"locomo.replay: error: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    for r in replays:
        print(json.dumps(r.as_dict(), sort_keys=True) if args.json else format_replay(r))
    return 0 if all(r.success for r in replays) else EXIT_FAILED


if __name__ == "__main__":
    sys.exit(main())
