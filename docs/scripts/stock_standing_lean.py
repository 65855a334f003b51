"""The straight-legged `standing` posture after the reset's settle, per servo model: trunk pitch
(deg, negative backwards) and the COM's forward distance from the ankle axis (mm), and then the
stock `walkready` played from it as the play CLI plays it: the trunk pitch at 0.75 s and
whether it ended standing. The numbers behind docs/motions.md's "walkready and sit down → stand
up fail with it".

    python docs/scripts/stock_standing_lean.py
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from locomo.motions.locomotion import PageRunConfig
from locomo.motions.play import STOCK_SEQUENCES, compose_setup, play_and_judge, stock_library
from locomo.robots.spec import SERVO_MODELS
from locomo.sim.world import World

sys.path.insert(0, str(Path(__file__).parent))
from stock_pages_worlds import HOLD_S  # noqa: E402

FALL_AT_S = 0.75


def row(servo_model: str) -> str:
    setup = compose_setup([f"robot.servo_model={servo_model}"])
    with World(setup.robot, setup.env, setup.seed) as world:
        settled = world.reset("standing")
    pages, posture = STOCK_SEQUENCES["walkready"]
    run = PageRunConfig(pages=list(pages), start_posture=posture, hold_s=HOLD_S)
    played, result = play_and_judge(setup, stock_library(setup.robot), run)
    t_s = played.columns["t_s"]
    at = int(np.argmin(np.abs(t_s - FALL_AT_S)))
    pitch_deg = math.degrees(played.columns["body_pitch_rad"][at])
    return (f"| {servo_model} | {math.degrees(settled.body_pitch_rad):.1f}° | "
            f"{settled.com_x_m * 1000:.0f} mm | {pitch_deg:.1f}° at {t_s[at]:.3f} s | "
            f"{'yes' if result['ended_standing'] else 'NO'} |")


def main() -> None:
    print("| servo model | trunk pitch after the settle | COM ahead of the ankle axis | "
          "walkready: trunk pitch | walkready stands |")
    print("|---|---|---|---|---|")
    for servo_model in SERVO_MODELS:
        print(row(servo_model))


if __name__ == "__main__":
    main()
