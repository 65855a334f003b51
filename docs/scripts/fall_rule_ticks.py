"""Where the fall rule (locomo.motions.mode_metrics.flipped, docs/motions.md "The fall rule")
starts judging a stock sequence and where it first finds the robot down: per world, the first
tick within the stand cone (motion.fall.stand_tilt_deg), the first tick the robot stands
(mode_metrics.stood_for_fall_rule: in the cone and not down), the first down tick after it, the
trunk's axes there, and `fell` / `ended_standing` as the play CLI reports them (single shot).

    python docs/scripts/fall_rule_ticks.py --sequence b_up --world nominal [--world ...]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from locomo.motions.locomotion import PageRunConfig
from locomo.motions.mode_metrics import down, flipped, in_posture, stood_for_fall_rule
from locomo.motions.play import STOCK_SEQUENCES, play_and_judge, stock_library

sys.path.insert(0, str(Path(__file__).parent))
from stock_pages_worlds import HOLD_S, setup_of, world_names  # noqa: E402


def first(mask: np.ndarray, columns: dict[str, np.ndarray]) -> str:
    """The first True tick: its time and the trunk's forward and up axes' world z."""
    if not mask.any():
        return "none"
    i = int(np.argmax(mask))
    return (f"{columns['t_s'][i]:.3f} s (forward axis z {columns['trunk_front_z'][i]:+.3f}, "
            f"up axis z {columns['trunk_up_z'][i]:.3f})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sequence", required=True, choices=list(STOCK_SEQUENCES))
    parser.add_argument("--world", action="append", required=True, choices=world_names())
    args = parser.parse_args()
    pages, posture = STOCK_SEQUENCES[args.sequence]
    print("| sequence | world | first in the cone | first stood | first down after | fell "
          "| ended standing |")
    print("|---|---|---|---|---|---|---|")
    for world in args.world:
        setup = setup_of(world)
        run = PageRunConfig(pages=list(pages), start_posture=posture, hold_s=HOLD_S)
        played, result = play_and_judge(setup, stock_library(setup.robot), run)
        columns, fall = played.columns, setup.motion.fall
        stood = stood_for_fall_rule(columns, fall, down(columns, "stand", fall))
        print(f"| {args.sequence} | {world} | {first(in_posture(columns, 'stand', fall), columns)} "
              f"| {first(stood, columns)} "
              f"| {first(flipped(columns, 'stand', fall), columns)} | {result['fell']} "
              f"| {result['ended_standing']} |")


if __name__ == "__main__":
    main()
